// The student's side of the graded exercises as the command line reaches it (cmd_grade.cpp):
// the exercises the grader knows, and a student's module built the way `shadelab grade`
// builds it. `shadelab grade` and `shadelab app --exercise` share these.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lang.h"

namespace shadelab::cli {

// Runs a program (no shell), its standard output and error into `output`; the exit status,
// or 127 when it could not be started.
int run_program(const std::vector<std::string>& args, std::string& output);
// The last `count` lines of a text (a compiler's errors come last).
std::string last_lines(const std::string& text, int count);

struct ExerciseEntry {
    std::string name, starter, title_en, title_ja;
    double points = 0.0;
};
// The exercises the grader knows (shadelab-grader --list). Throws InputError when the grader
// does not run.
std::vector<ExerciseEntry> list_exercises();
// The exercise named so; throws InputError(BadArgument) listing the exercises there are.
const ExerciseEntry& find_entry(const std::vector<ExerciseEntry>& list, const std::string& name,
                                Lang lang);

// Configures the student's CMake project in `dir` (once: again only when its build/ has no
// cache). Throws InputError when `dir` has no CMakeLists.txt or cmake fails, with cmake's words.
void configure_exercises(const std::filesystem::path& dir, Lang lang);
// Builds exercise e's module from dir/<starter> (re-reading the project once when the target
// is new). `module` is dir/build/modules/<name>.so, or `error` says why there is none: the
// file is missing, or the compiler's last lines.
struct ModuleBuild {
    std::filesystem::path module;
    std::string error;
};
ModuleBuild build_exercise_module(const std::filesystem::path& dir, const ExerciseEntry& e,
                                  Lang lang);

}  // namespace shadelab::cli
