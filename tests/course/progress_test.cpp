// The student's progress file (lessons/progress.h): where it lives, a round trip, and a
// malformed or newer file refused with its place.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "shadelab/course/progress.h"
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
    CHECK(summary(p, lesson) == "2/4");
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
