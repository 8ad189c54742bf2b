// The project's own files from any working directory: an input path "lessons/…" that does not
// exist where the program runs is read from the source tree this build was made from, so that
// `shadelab render lessons/scenes/four_spheres.json` and the app's File → Open find the
// lessons anywhere. One rule for the command line's arguments and the app's dialog.
#pragma once

#include <filesystem>
#include <string>

namespace shadelab::formats {

// The source tree this build was made from (its lessons/ holds the scenes and lessons).
const std::filesystem::path& project_dir();

// `given` as an input is read: itself when it exists (or does not start with "lessons/",
// "tests/" or "build/"),
// else `project / given` when that is a regular file, else `given` unchanged (its reader then
// says it is missing). Outputs are never resolved so.
std::string resolve_input_path(const std::string& given, const std::filesystem::path& project);
std::string resolve_input_path(const std::string& given);  // in project_dir()

// A folder of the project's lessons/ ("scenes", "lessons"): the working directory's when it
// has one, else the source tree's, else (neither there) the working directory itself.
std::filesystem::path lessons_folder(const std::string& name);

}  // namespace shadelab::formats
