// The results of grading: one CheckResult per check of an exercise, as the grader writes
// them (JSON, one object per exercise) and as `shadelab grade` reads them back and prints
// them: a text table, Gradescope's results.json or JUnit XML. docs/exercises.md.
#pragma once

#include <string>
#include <vector>

namespace shadelab::exercises {

enum class CheckStatus {
    Passed,
    Failed,    // an assertion failed (the output says what was expected and what came)
    Crashed,   // the check's process died on a signal (SIGSEGV, SIGFPE, SIGABRT …)
    TimedOut,  // it ran past the time limit and was killed (an endless loop?)
    Error,     // it exited without a verdict (exit() in the student's code, a missing check)
    NotBuilt,  // the student's file did not compile or link: every check counts 0
};
const char* to_string(CheckStatus s);
CheckStatus check_status_from(const std::string& name);  // "passed" … ; Error when unknown

struct CheckResult {
    std::string name;  // "hand-worked cases", in the chosen language
    double points = 0.0, max_points = 0.0;
    CheckStatus status = CheckStatus::Error;
    std::string output;  // the feedback: expected, got, where, hint
    double seconds = 0.0;
    std::string id;  // the check's own name in the grader's list (English); empty: none
};

struct ExerciseResult {
    std::string exercise;  // the folder name, e.g. "edge_I"
    std::string title;     // one line, in the chosen language
    std::vector<CheckResult> checks;
    std::string sandbox;  // what the student's code ran in (sandbox.h); empty: not said
    double points() const;
    double max_points() const;
};

// The grader's JSON (one exercise) and back. from_json throws std::runtime_error naming what
// is missing or of the wrong type.
std::string to_json(const ExerciseResult& result);
ExerciseResult exercise_result_from_json(const std::string& text);

// Gradescope's results.json: {"score", "output", "tests": [{"name", "score", "max_score",
// "output", "visibility"}], "stdout_visibility"}.
std::string to_gradescope_json(const std::vector<ExerciseResult>& results);
// GitHub Classroom's runner result, as its grading reporter reads it (base64-encoded, from a
// step's output): {"version": 1, "status": "pass"|"fail", "max_score", "tests": [{"name",
// "status", "score", "message", "line_no", "execution_time"}]}, one test per check.
std::string to_classroom_json(const std::vector<ExerciseResult>& results);
// JUnit XML: <testsuites name tests failures errors time><testsuite name tests failures errors
// skipped time><testcase name classname time><failure message type>text</failure>…
std::string to_junit_xml(const std::vector<ExerciseResult>& results);
// A score table with the failed checks' feedback under it. `ja`: Japanese headings.
std::string to_text(const std::vector<ExerciseResult>& results, bool ja, bool en);

}  // namespace shadelab::exercises
