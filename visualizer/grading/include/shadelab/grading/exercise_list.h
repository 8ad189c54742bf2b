// The exercises the grader knows, as `shadelab-grader --list` writes them (JSON lines, one
// object per exercise) and the command line reads them back: name, starter file, titles and
// points. Also where the grader executable of this build is.
#pragma once

#include <string>
#include <vector>

#include "shadelab/language.h"

namespace shadelab::exercises {

struct CheckEntry {
    std::string id;  // its name in English, e.g. "hand-worked cases"
    double points = 0.0;
};
struct ExerciseEntry {
    std::string name, starter, title_en, title_ja;
    double points = 0.0;  // the sum of its checks' points
    std::vector<CheckEntry> checks;
    std::vector<std::string> functions;  // the student's functions, as the starter names them
};

// One line of --list: {"name": …, "starter": …, "title_en": …, "title_ja": …, "points": …,
// "checks": [{"id": …, "points": …}, …], "functions": […]}.
std::string to_json(const ExerciseEntry& entry);
// The entries of --list's output. A line that is not such an object (a warning the grader
// printed on its standard error) is passed over.
std::vector<ExerciseEntry> exercise_list_from_json(const std::string& text);

// The grader executable (shadelab-grader) built with this module.
const char* grader_path();
// The exercises the grader knows (it runs `shadelab-grader --list`). Throws InputError when
// the grader does not run.
std::vector<ExerciseEntry> list_exercises();
// The exercise named so; throws InputError(BadArgument) listing the exercises there are.
const ExerciseEntry& find_entry(const std::vector<ExerciseEntry>& list, const std::string& name,
                                Language lang);

}  // namespace shadelab::exercises
