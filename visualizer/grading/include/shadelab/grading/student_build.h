// A student's exercise project built the way `shadelab grade` builds it: the CMake project
// that `shadelab exercise start` fills (lessons/exercises/student/CMakeLists.txt), configured
// against this build's ShadeLabExercises package, one module (.so) per exercise.
// `shadelab grade` and `shadelab app --exercise` share it.
#pragma once

#include <filesystem>
#include <string>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/language.h"

namespace shadelab::exercises {

// The last `count` lines of a text (a compiler's errors come last); a text of fewer lines
// is given whole.
std::string last_lines(const std::string& text, int count);

// Configures the student's CMake project in `dir` (once: again only when its build/ has no
// cache). Throws InputError when `dir` has no CMakeLists.txt or cmake fails, with cmake's words.
void configure_exercises(const std::filesystem::path& dir, Language lang);
// Builds exercise e's module from dir/<starter> (re-reading the project once when the target
// is new). `module` is dir/build/modules/<name>.so, or `error` says why there is none: the
// file is missing, or the compiler's last lines.
struct ModuleBuild {
    std::filesystem::path module;
    std::string error;
};
ModuleBuild build_exercise_module(const std::filesystem::path& dir, const ExerciseEntry& e,
                                  Language lang);

}  // namespace shadelab::exercises
