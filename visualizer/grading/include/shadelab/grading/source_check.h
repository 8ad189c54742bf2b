// What a student's exercise file may not use, checked before it is built: the library's own
// formulas (the answer: lambert_diffuse, interpolate_edge, reference_steps …), headers other
// than the standard library's, GLM's and the exercise contracts' (no path into ShadeLab's
// sources, no absolute path, no /dev/stdin), and the ways around the check (a `using
// namespace shadelab`, an alias of the namespace, an include by macro, dlopen/dlsym, asm).
// Comments and string literals are not looked at. (The contracts a student's module is built
// against hold no formula either: the check names the line before the compiler would fail.)
#pragma once

#include <filesystem>
#include <string>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/language.h"

namespace shadelab::exercises {

// Why `text` (the file `name` of exercise e) is refused, naming the line; empty when it may
// be built.
std::string refused_text(const std::string& text, const std::string& name, const ExerciseEntry& e,
                         Language lang);
// The same for the file at `source` (empty when it cannot be read: the build says why), and
// a file of a contract's name beside it (shadelab/steps.h …, which a quoted #include would
// take in the contract's place) refused too.
std::string refused_source(const std::filesystem::path& source, const ExerciseEntry& e,
                           Language lang);

}  // namespace shadelab::exercises
