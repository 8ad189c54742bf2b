// The student's progress file (course/progress.h): where it lives, a round trip, a malformed
// or newer file refused with its place; writers holding old copies merged, keys this build
// does not know kept, and eight `shadelab lesson answer` runs at once losing no answer.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "shadelab/course/progress.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace {

using Catch::Matchers::Contains;
using namespace shadelab;
using namespace shadelab::course;
namespace fs = std::filesystem;

const fs::path kRoot(SHADELAB_SOURCE_DIR);
const fs::path kOut = fs::path(SHADELAB_BINARY_DIR) / "test-output/lesson-progress-unit";

TEST_CASE("progress: the file follows XDG_DATA_HOME, else ~/.local/share", "[lessons][progress]") {
    const char* saved_xdg = std::getenv("XDG_DATA_HOME");
    const std::string xdg = saved_xdg ? saved_xdg : "";
    setenv("XDG_DATA_HOME", "/data/me", 1);
    CHECK(progress_file() == fs::path("/data/me/shadelab/lessons-progress.json"));
    setenv("XDG_DATA_HOME", "relative/is/ignored", 1);  // the spec: absolute paths only
    setenv("HOME", "/home/student", 1);
    CHECK(progress_file() == fs::path("/home/student/.local/share/shadelab/lessons-progress.json"));
    if (saved_xdg)
        setenv("XDG_DATA_HOME", xdg.c_str(), 1);
    else
        unsetenv("XDG_DATA_HOME");
}

TEST_CASE("progress: recorded, written and read back; a wrong answer counts no step",
          "[lessons][progress]") {
    fs::remove_all(kOut);
    const fs::path file = kOut / "shadelab/lessons-progress.json";
    CHECK(read_progress(file).lessons.empty());  // no file yet: no progress
    const Lesson lesson = load_lesson(kRoot / "lessons/lessons/09_normal_averaging.json", false);
    Progress p;
    record(p, lesson, 0, true);
    record(p, lesson, 2, false);
    record(p, lesson, 1, true);
    CHECK(summary(p, lesson) == "2/5");
    write_progress(file, p);  // creates the directories
    const Progress back = read_progress(file);
    REQUIRE(back.lessons.count("09_normal_averaging") == 1);
    const LessonProgress& l = back.lessons.at("09_normal_averaging");
    CHECK(l.step == 2);
    CHECK(l.answered == std::set<std::size_t>{0, 1});
}

TEST_CASE("progress: the attempts of random questions, optional beside an older file's keys",
          "[lessons][progress]") {
    fs::create_directories(kOut);
    const Lesson lesson = load_lesson(kRoot / "lessons/lessons/10_gouraud_triangle.json", false);
    const fs::path file = kOut / "attempts.json";
    // A file written before attempts were remembered reads as every attempt 0.
    std::ofstream(file)
        << R"({"shadelab_progress": 1, "lessons": {"10_gouraud_triangle": {"step": 5, "answered": [4]}}})";
    Progress p = read_progress(file);
    CHECK(attempt_of(p, lesson, 5) == 0);
    CHECK(p.lessons.at("10_gouraud_triangle").answered == std::set<std::size_t>{4});
    // Recorded, written, read back; the other keys are as before.
    record_attempt(p, lesson, 5, 3);
    write_progress(file, p);
    const Progress back = read_progress(file);
    CHECK(attempt_of(back, lesson, 5) == 3);
    CHECK(attempt_of(back, lesson, 4) == 0);
    CHECK(back.lessons.at("10_gouraud_triangle").step == 5);
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    CHECK_THAT(text, Contains("\"attempts\"") && Contains("\"5\": 3"));
    // Without an attempt above 0 the key is not written: the file stays as older builds wrote.
    Progress plain;
    record(plain, lesson, 2, true);
    record_attempt(plain, lesson, 5, 0);
    write_progress(file, plain);
    std::ifstream in2(file);
    const std::string text2((std::istreambuf_iterator<char>(in2)), {});
    CHECK(text2.find("attempts") == std::string::npos);
    // Malformed attempts are refused with their place.
    std::ofstream(file)
        << R"({"shadelab_progress": 1, "lessons": {"x": {"step": 1, "answered": [], "attempts": {"five": 2}}}})";
    CHECK_THROWS_WITH(read_progress(file), Contains("attempts.json: /lessons/x/attempts/five") &&
                                               Contains("step number"));
    std::ofstream(file)
        << R"({"shadelab_progress": 1, "lessons": {"x": {"step": 1, "answered": [], "attempts": {"5": -2}}}})";
    CHECK_THROWS_WITH(read_progress(file), Contains("/lessons/x/attempts/5"));
    std::ofstream(file)
        << R"({"shadelab_progress": 1, "lessons": {"x": {"step": 1, "answered": [], "attempts": [1]}}})";
    CHECK_THROWS_WITH(read_progress(file), Contains("/lessons/x/attempts"));
}

TEST_CASE("progress: a malformed or newer file is refused with its place", "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "bad.json";
    std::ofstream(file)
        << R"({"shadelab_progress": 1, "lessons": {"x": {"step": -1, "answered": []}}})";
    CHECK_THROWS_WITH(read_progress(file), Contains("bad.json: /lessons/x"));
    std::ofstream(file) << R"({"shadelab_progress": 7, "lessons": {}})";
    CHECK_THROWS_WITH(read_progress(file), Contains("newer than this build reads"));
    std::ofstream(file) << "{ not json";
    CHECK_THROWS_AS(read_progress(file), InputError);
}

}  // namespace

namespace {

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST_CASE("progress: two writers holding old copies merge, on different lessons and on one",
          "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "merge/lessons-progress.json";
    fs::remove_all(file.parent_path());
    // Two windows open at once: each read the (missing) file at start, then saves its lesson.
    Progress a = read_progress(file), b = read_progress(file);
    a.lessons["09_normal_averaging"].answered = {0, 1};
    a.lessons["09_normal_averaging"].step = 1;
    b.lessons["10_gouraud_triangle"].answered = {4};
    b.lessons["10_gouraud_triangle"].step = 4;
    save_progress(file, a, "09_normal_averaging");
    const Progress merged = save_progress(file, b, "10_gouraud_triangle");
    Progress back = read_progress(file);
    REQUIRE(back.lessons.size() == 2);  // b's save did not erase a's lesson
    CHECK(back.lessons.at("09_normal_averaging").answered == std::set<std::size_t>{0, 1});
    CHECK(back.lessons.at("10_gouraud_triangle").answered == std::set<std::size_t>{4});
    CHECK(merged.lessons.size() == 2);  // what the file holds now, returned to the writer
    // The same lesson: the answers of both are kept; step and attempts are the writer's.
    a.lessons["10_gouraud_triangle"].answered = {1};
    a.lessons["10_gouraud_triangle"].step = 5;
    a.lessons["10_gouraud_triangle"].attempts[5] = 2;
    save_progress(file, a, "10_gouraud_triangle");
    back = read_progress(file);
    const LessonProgress& g = back.lessons.at("10_gouraud_triangle");
    CHECK(g.answered == std::set<std::size_t>{1, 4});
    CHECK(g.step == 5);
    CHECK(g.attempts == std::map<std::size_t, std::uint64_t>{{5, 2}});
    CHECK(back.lessons.at("09_normal_averaging").answered == std::set<std::size_t>{0, 1});
    // merge_lesson alone: union of the answers, the writer's step and attempts.
    LessonProgress disk{3, {0, 2}, {{2, 7}}};
    merge_lesson(disk, LessonProgress{1, {1}, {}});
    CHECK(disk.step == 1);
    CHECK(disk.answered == std::set<std::size_t>{0, 1, 2});
    CHECK(disk.attempts.empty());
}

TEST_CASE("progress: keys this build does not know survive a save", "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "unknown.json";
    std::ofstream(file) << R"({"shadelab_progress": 1, "written_by": "a newer build",
        "lessons": {"x": {"step": 1, "answered": [0], "notes": {"0": "asked twice"}},
                    "10_gouraud_triangle": {"step": 2, "answered": [], "hints_seen": [1, 2]}}})";
    Progress p;
    p.lessons["10_gouraud_triangle"].answered = {4};
    p.lessons["10_gouraud_triangle"].step = 4;
    save_progress(file, p, "10_gouraud_triangle");
    write_progress(file, p);  // the other writer: every lesson it holds, merged the same way
    const std::string text = read_text(file);
    CHECK_THAT(text, Contains("\"written_by\": \"a newer build\""));
    CHECK_THAT(text, Contains("\"asked twice\""));
    CHECK_THAT(text, Contains("\"hints_seen\""));
    const Progress back = read_progress(file);
    CHECK(back.lessons.at("x").answered == std::set<std::size_t>{0});
    CHECK(back.lessons.at("10_gouraud_triangle").answered == std::set<std::size_t>{4});
    // A malformed file is not replaced by a save: the student's record is theirs.
    std::ofstream(file) << "{ not json";
    CHECK_THROWS_AS(save_progress(file, p, "10_gouraud_triangle"), InputError);
    CHECK(read_text(file) == "{ not json");
}

TEST_CASE("progress: eight `lesson answer` runs at once on different lessons keep every answer",
          "[lessons][progress]") {
    const fs::path data = kOut / "concurrent";
    fs::remove_all(data);
    fs::create_directories(data);
    // Every question of the first eight lessons that have questions, with its right answer.
    struct Answer {
        std::string lesson_id;
        std::size_t step;
    };
    std::vector<Answer> expected;
    std::string script;
    int lessons = 0;
    for (const fs::path& f : list_lessons(kRoot / "lessons/lessons")) {
        const Lesson lesson = load_lesson(f, false);
        std::string runs;
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (!lesson.steps[k].question) continue;
            const std::string answer = answer_text(pose(lesson, k, 0));
            runs += "\"$1\" lesson answer '" + f.string() + "' --step " + std::to_string(k + 1) +
                    " '" + answer + "' >/dev/null || echo \"FAIL " + lesson.id + " " +
                    std::to_string(k + 1) + "\"\n";
            expected.push_back({lesson.id, k});
        }
        if (runs.empty()) continue;
        // Each lesson's answers one after the other, twice, beside the seven other lessons'.
        script += "(\n" + runs + runs + ") &\n";
        if (++lessons == 8) break;
    }
    REQUIRE(lessons == 8);
    REQUIRE(expected.size() >= 16);
    script += "wait\n";
    const fs::path script_file = data / "answers.sh";
    std::ofstream(script_file) << script;
    const std::string command = "XDG_DATA_HOME='" + data.string() + "' sh '" +
                                script_file.string() + "' '" SHADELAB_CLI "'";
    REQUIRE(std::system(command.c_str()) == 0);
    const Progress p = read_progress(data / "shadelab/lessons-progress.json");
    std::size_t kept = 0;
    for (const Answer& a : expected) {
        const auto it = p.lessons.find(a.lesson_id);
        kept += it != p.lessons.end() && it->second.answered.count(a.step) > 0;
    }
    CHECK(kept == expected.size());
}
