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
// The first errors of a compiler's output: `count` lines from the first line that reports an
// error (with the "In function" line before it); without one, the last `count` lines.
std::string first_errors(const std::string& text, int count);

// Configures the student's CMake project in `dir` (once: again only when its build/ has no
// cache), cmake in a sandbox with a time limit (seconds). Throws InputError when `dir` has no
// CMakeLists.txt or cmake fails, with cmake's words.
void configure_exercises(const std::filesystem::path& dir, Language lang,
                         double time_limit = 300.0);
// Builds exercise e's module from dir/<starter> (re-reading the project once when the target
// is new), each cmake run in a sandbox with the time limit (seconds). `module` is
// dir/build/modules/<name>.so, or `error` says why there is none: the file is missing, it
// uses what an exercise may not (source_check.h), the compiler's first errors, or the time.
struct ModuleBuild {
    std::filesystem::path module;
    std::string error;
};
ModuleBuild build_exercise_module(const std::filesystem::path& dir, const ExerciseEntry& e,
                                  Language lang, double time_limit = 300.0);

}  // namespace shadelab::exercises
