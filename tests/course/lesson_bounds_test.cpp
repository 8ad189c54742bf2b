// What a lesson or a progress file can make the engine do, bounded: steps in one state
// rendered once (the lesson check and the window's opening), a lesson id too long for the
// progress file refused, a file name that is not UTF-8 kept as an id the progress file can
// hold, and a progress file that is a device or a directory refused by what it is.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "shadelab/course/lesson.h"
#include "shadelab/course/progress.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace {

using Catch::Matchers::Contains;
using namespace shadelab;
using namespace shadelab::course;
namespace fs = std::filesystem;

const fs::path kRoot(SHADELAB_SOURCE_DIR);
const fs::path kData = kRoot / "tests/course/data";
const fs::path kOut = fs::path(SHADELAB_BINARY_DIR) / "test-output/lesson-bounds";

// A lesson on the single triangle whose steps all point at one pixel; `steps` of them, the
// first `set_every`-th of each run setting K_d (so it starts a new state), with a question.
std::string lesson_text(int steps, int set_every, const std::string& id = "") {
    std::string s = R"({"shadelab_lesson": 1,)";
    if (!id.empty()) s += R"("id": ")" + id + R"(",)";
    s += R"("title": {"ja": "t", "en": "t"},
             "scene": "../../../lessons/scenes/single_triangle.json", "shading": "phong",
             "steps": [)";
    for (int k = 0; k < steps; ++k) {
        if (k) s += ",";
        s += R"({"narration": {"ja": "n", "en": "n"}, "pixel": [20, 14])";
        if (set_every > 0 && k % set_every == 0)
            s += R"(, "set": {"K_d": )" + std::to_string(0.3 + 0.01 * k) + "}";
        if (k % 2 == 1)
            s += R"(, "question": {"kind": "number", "quantity": "cos_theta",
                     "prompt": {"ja": "?", "en": "?"}})";
        s += "}";
    }
    return s + "]}";
}

}  // namespace

TEST_CASE("lesson check: steps in one state are rendered once", "[lessons][check]") {
    // 64 steps that set nothing after the first, half of them with a question: one render
    // (it was one per target and one more per question, 96).
    std::uint64_t before = render_state_count();
    const Lesson one = parse_lesson(lesson_text(64, 0), "same.json", kData);
    CHECK(render_state_count() - before == 1);
    CHECK(one.steps.size() == 64);
    // A new state every 8 steps: 8 renders, each step's target checked in its own state.
    before = render_state_count();
    (void)parse_lesson(lesson_text(64, 8), "runs.json", kData);
    CHECK(render_state_count() - before == 8);
    // The question asked in the window is the same as before the sharing.
    const QuestionInstance q = pose(one, 1);
    CHECK(q.expected > 0.0);
    CHECK(q.expected <= 1.0);
}

TEST_CASE("lesson ids: bounded in length, and always UTF-8", "[lessons][progress]") {
    const std::string long_id(kMaxLessonIdBytes + 1, 'a');
    CHECK_THROWS_WITH(parse_lesson(lesson_text(1, 0, long_id), "long.json", kData, false),
                      Contains("long.json: /id") && Contains("kMaxLessonIdBytes"));
    CHECK_NOTHROW(parse_lesson(lesson_text(1, 0, std::string(kMaxLessonIdBytes, 'a')), "long.json",
                               kData, false));
    // "レッスン" in Shift_JIS (a name from a Windows zip): not UTF-8, each byte outside a
    // valid sequence as %XX, so the progress file (JSON) can keep it; valid UTF-8 stays.
    const std::string sjis = "\x83\x8C\x83\x62\x83\x5C\x83\x93";
    const Lesson l =
        parse_lesson(lesson_text(1, 0), (kOut / (sjis + ".json")).string(), kData, false);
    CHECK(l.id == "%83%8C%83b%83\\%83%93");  // 0x62 and 0x5C are ASCII: b, backslash
    CHECK(parse_lesson(lesson_text(1, 0), "レッスン%.json", kData, false).id == "レッスン%25");
    // Its progress is saved and read back (it used to end in json type_error.316).
    fs::create_directories(kOut);
    const fs::path file = kOut / "sjis-progress.json";
    fs::remove(file);
    Progress p;
    record(p, l, 0, true);
    CHECK(save_progress(file, p, l.id).lessons.at(l.id).answered.count(0) == 1);
    CHECK(read_progress(file).lessons.count(l.id) == 1);
}

TEST_CASE("progress: a device, a FIFO or a directory is refused by what it is, at once",
          "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path link = kOut / "progress-to-zero.json";
    fs::remove(link);
    fs::create_symlink("/dev/zero", link);
    // It used to be read without end (every lesson command hung, growing 50 MB/s).
    CHECK_THROWS_WITH(read_progress(link),
                      Contains("is a device (character special file), expected a progress file"));
    CHECK_THROWS_WITH(update_progress(link, "x", [](Progress&) {}),
                      Contains("is a device (character special file)"));
    fs::remove(link);
    const fs::path dir = kOut / "progress-dir.json";
    fs::create_directories(dir);
    // It used to be "not JSON".
    CHECK_THROWS_WITH(read_progress(dir), Contains("is a directory, expected a progress file"));
}

TEST_CASE("progress: never written larger than its reader takes", "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "full-progress.json";
    fs::remove(file);
    // Lessons of the longest id, 2 000 bytes an entry with its answers: the writer stops
    // before the file would pass kMaxProgressFileBytes, and the file stays readable.
    Progress p;
    const std::size_t lessons = kMaxProgressFileBytes / kMaxLessonIdBytes + 1;
    for (std::size_t i = 0; i < lessons; ++i) {
        std::string id = std::to_string(i);
        id += std::string(kMaxLessonIdBytes - id.size(), 'x');
        p.lessons[id].step = 1;
    }
    CHECK_THROWS_WITH(write_progress(file, p),
                      Contains("kMaxProgressFileBytes") && Contains("kept as it was"));
    CHECK(read_progress(file).lessons.empty());
}

TEST_CASE("lesson text: control characters refused; an empty trace region refused",
          "[lessons][check]") {
    // A NUL cut the printed narration; ESC [2J cleared the student's terminal.
    for (const std::string& bad : {std::string("\\u0000"), std::string("\\u001b[2J")}) {
        std::string text = lesson_text(1, 0);
        text.replace(text.find(R"("en": "n")"), 9, R"("en": "n)" + bad + R"(")");
        CHECK_THROWS_WITH(parse_lesson(text, "ctl.json", kData, false),
                          Contains("ctl.json: /steps/0/narration/en: a control character U+00") &&
                              Contains("at byte 1"));
    }
    std::string text = lesson_text(1, 0);
    text.replace(text.find(R"("en": "n")"), 9, R"("en": "a\n\tb")");
    CHECK_NOTHROW(parse_lesson(text, "lines.json", kData, false));
    // [x0, y0, x1, y1) with x1 < x0 used to pass, then fail as "not in the trace".
    text = lesson_text(1, 0);
    text.replace(text.find(R"("shading")"), 0, R"("trace": {"region": [30, 0, 10, 36]}, )");
    CHECK_THROWS_WITH(parse_lesson(text, "region.json", kData, false),
                      Contains("region.json: /trace/region: an empty region [30, 0, 10, 36)"));
}

TEST_CASE("answers: full-width digits as a Japanese input method types them",
          "[lessons][progress]") {
    const Lesson l = parse_lesson(lesson_text(2, 0), "fw.json", kData);
    const QuestionInstance q = pose(l, 1);
    char ascii[32];
    std::snprintf(ascii, sizeof ascii, "%.4f", q.expected);
    // "０" is EF BC 90: the digit d is EF BC 90+d; an ideographic space before it.
    std::string wide = "\u3000";
    for (const char* c = ascii; *c; ++c) {
        if (*c == '.') {
            wide += "．";
        } else {
            wide += "\xEF\xBC";
            wide += char(0x90 + (*c - '0'));
        }
    }
    CHECK(grade(q, ascii, Language::English).correct);
    CHECK(grade(q, wide, Language::Japanese).correct);  // it used to be refused
    CHECK_THROWS_WITH(grade(q, "０．４ｘ", Language::English), Contains("got \"０．４ｘ\""));
}

TEST_CASE("progress: a read-only file is not replaced", "[lessons][progress]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "read-only-progress.json";
    fs::remove(file);
    const Lesson l = parse_lesson(lesson_text(2, 0), "ro.json", kData, false);
    Progress p;
    record(p, l, 1, true);
    save_progress(file, p, l.id);
    fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    record(p, l, 0, true);
    CHECK_THROWS_WITH(save_progress(file, p, l.id), Contains("read-only"));
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
    CHECK(read_progress(file).lessons.at(l.id).answered == std::set<std::size_t>{1});
}
