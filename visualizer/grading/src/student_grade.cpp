// One exercise of a student's project built and run through the grader (student_grade.h).
#include "shadelab/grading/student_grade.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "shadelab/grading/student_build.h"
#include "shadelab/grading/subprocess.h"

namespace shadelab::exercises {

namespace fs = std::filesystem;

namespace {

// One exercise's checks all at 0: its file did not build (or its module did not load).
ExerciseResult not_built(const ExerciseEntry& e, Language lang, const std::string& why) {
    ExerciseResult r;
    r.exercise = e.name;
    r.title = pick(lang, e.title_en, e.title_ja);
    CheckResult c;
    c.name = pick(lang, "build", "ビルド");
    c.max_points = e.points;
    c.status = CheckStatus::NotBuilt;
    c.output = why;
    r.checks.push_back(c);
    return r;
}

}  // namespace

ExerciseResult grade_student_exercise(const fs::path& dir, const ExerciseEntry& e,
                                      const StudentGrading& how) {
    const ModuleBuild built = build_exercise_module(dir, e, how.lang);
    if (!built.error.empty()) return not_built(e, how.lang, built.error);
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", how.time_limit);
    std::vector<std::string> grader = {grader_path(),
                                       "--exercise",
                                       e.name,
                                       "--module",
                                       built.module.string(),
                                       "--lang",
                                       std::string(to_string(how.lang)),
                                       "--time-limit",
                                       limit};
    if (!how.images.empty()) {
        std::error_code ec;
        fs::create_directories(how.images, ec);
        grader.insert(grader.end(), {"--images", how.images});
    }
    std::string json;
    const int code = run_program(grader, json);
    try {
        if (code != 0) throw std::runtime_error(json);
        return exercise_result_from_json(json);
    } catch (const std::exception& error) {
        return not_built(e, how.lang,
                         pick(how.lang, "the grader could not load the module: ",
                              "採点プログラムがモジュールを読み込めなかった: ") +
                             error.what());
    }
}

}  // namespace shadelab::exercises
