// One exercise of a student's project built and run through the grader (student_grade.h).
#include "shadelab/grading/student_grade.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "shadelab/grading/student_build.h"
#include "shadelab/grading/subprocess.h"

namespace shadelab::exercises {

namespace fs = std::filesystem;

namespace {

std::string limit_text(double seconds) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", seconds);
    return limit;
}

std::string text_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Whether the student's file is the exercise's shipped starter, but for white space.
bool is_unchanged_starter(const fs::path& file, const ExerciseEntry& e) {
    auto squeezed = [](const std::string& s) {
        std::string out;
        for (char c : s)
            if (!std::isspace(static_cast<unsigned char>(c))) out += c;
        return out;
    };
    const std::string shipped = text_of(fs::path(SHADELAB_EXERCISES_SOURCE) / e.name / e.starter);
    return !shipped.empty() && squeezed(text_of(file)) == squeezed(shipped);
}

}  // namespace

ExerciseResult not_built_result(const ExerciseEntry& e, Language lang, const std::string& why) {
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

void check_against_list(const ExerciseResult& r, const ExerciseEntry& e) {
    if (r.exercise != e.name)
        throw std::runtime_error("results for \"" + r.exercise + "\", not \"" + e.name + "\"");
    if (r.checks.size() != e.checks.size())
        throw std::runtime_error(std::to_string(r.checks.size()) + " checks, not " +
                                 std::to_string(e.checks.size()));
    for (std::size_t i = 0; i < r.checks.size(); ++i) {
        const CheckResult& c = r.checks[i];
        const CheckEntry& want = e.checks[i];
        const std::string where = "check " + std::to_string(i + 1) + " (" + want.id + ")";
        if (c.id != want.id) throw std::runtime_error(where + " is named \"" + c.id + "\"");
        if (c.max_points != want.points)
            throw std::runtime_error(where + " is worth " + limit_text(c.max_points));
        const bool passed = c.status == CheckStatus::Passed;
        if (c.points != (passed ? want.points : 0.0))
            throw std::runtime_error(where + " scores " + limit_text(c.points) + " of " +
                                     limit_text(want.points) + " (" + to_string(c.status) + ")");
    }
}

ExerciseResult grade_student_exercise(const fs::path& dir, const ExerciseEntry& e,
                                      const StudentGrading& how) {
    const ModuleBuild built = build_exercise_module(dir, e, how.lang, how.build_time_limit);
    if (!built.error.empty()) return not_built_result(e, how.lang, built.error);
    std::vector<std::string> grader = {grader_path(),
                                       "--exercise",
                                       e.name,
                                       "--module",
                                       built.module.string(),
                                       "--lang",
                                       std::string(to_string(how.lang)),
                                       "--time-limit",
                                       limit_text(how.time_limit)};
    if (is_unchanged_starter(dir / e.starter, e)) grader.push_back("--starter-unchanged");
    if (!how.images.empty()) {
        std::error_code ec;
        fs::create_directories(how.images, ec);
        grader.insert(grader.end(), {"--images", how.images});
    }
    // The grader's whole run: its checks' limits and the module's loading, with room to spare.
    SubprocessOptions options;
    options.capture_stderr = false;
    options.time_limit = double(e.checks.size() + 1) * (how.time_limit + 2.0) + 20.0;
    options.max_output = std::size_t(4) << 20;
    const SubprocessResult run = run_subprocess(grader, options);
    const std::string grader_fault = pick(
        how.lang, "The grader itself failed (a fault of ShadeLab's grader, not of your file): ",
        "採点プログラム自身が失敗しました (あなたのファイルではなく ShadeLab "
        "の採点プログラムの不具合): ");
    if (run.timed_out)
        return not_built_result(
            e, how.lang,
            grader_fault + pick(how.lang, "it ran past its limit of ", "制限時間 ") +
                limit_text(options.time_limit) + pick(how.lang, " s", " 秒を超えた"));
    if (run.signaled())
        return not_built_result(
            e, how.lang,
            grader_fault + pick(how.lang, "it died on signal ", "シグナルで終了: ") +
                std::to_string(run.signal()) + " (" + strsignal(run.signal()) + ")");
    if (run.shell_status() != 0)
        return not_built_result(e, how.lang,
                                grader_fault + pick(how.lang, "exit status ", "終了ステータス ") +
                                    std::to_string(run.shell_status()));
    try {
        ExerciseResult r = exercise_result_from_json(run.output);
        check_against_list(r, e);
        return r;
    } catch (const std::exception& error) {
        return not_built_result(
            e, how.lang,
            grader_fault + pick(how.lang, "its results are not valid: ", "結果が正しくない: ") +
                error.what());
    }
}

}  // namespace shadelab::exercises
