// One exercise of a student's project graded as `shadelab grade` grades it: its module built
// (student_build.h), the grader run on it (every check in its own process with a time limit),
// and the grader's results read back (results.h).
#pragma once

#include <filesystem>
#include <string>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/results.h"
#include "shadelab/language.h"

namespace shadelab::exercises {

struct StudentGrading {
    Language lang = Language::English;
    double time_limit = 10.0;  // seconds each check may run
    std::string images;        // where a render that differs is written as a PNG; empty: none
    double build_time_limit = 300.0;  // seconds configuring or building the file may take
};

// Exercise e of the project in `dir` (configure_exercises has run). When the file does not
// build, one check "build" of e's points at 0 (CheckStatus::NotBuilt) says why; so does it
// when the grader itself fails (a crash, its time limit) or its results do not match its own
// list of e's checks (names, count, points), saying that the grader failed.
// The grader's results checked against its own list of e's checks (exercise_list.h): the
// same exercise, the same checks in the same order with the same points, each scored all or
// nothing. Throws std::runtime_error naming what differs.
void check_against_list(const ExerciseResult& r, const ExerciseEntry& e);

ExerciseResult grade_student_exercise(const std::filesystem::path& dir, const ExerciseEntry& e,
                                      const StudentGrading& how);
// Exercise e's result when nothing of it could be graded: one check "build" at 0 (of e's
// points) with `why` (the project did not configure, the file did not build).
ExerciseResult not_built_result(const ExerciseEntry& e, Language lang, const std::string& why);

}  // namespace shadelab::exercises
