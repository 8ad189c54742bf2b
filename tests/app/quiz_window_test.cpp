// The lesson window as a course: the answer box's refusal beside the field, cleared by the
// next Check or step (it stayed on later steps); "show the answer" reveals what the open
// question hides; the course's lessons in the picker with their progress; "next lesson" at
// the end of a lesson (Next was disabled there); while a question is open the player's panels
// hide what it asks (the formula panel, the canvas's labels, the comparison's counts).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/support/headless.h"
#include "shadelab/app/app.h"
#include "shadelab/course/concealment.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;

namespace {
const std::filesystem::path kLessons =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons";

void type(LessonSession& s, const char* text) {
    std::snprintf(s.answer.data(), s.answer.size(), "%s", text);
}
}  // namespace

TEST_CASE(
    "lesson window: a malformed answer's error stays beside the field until the next "
    "Check or step",
    "[app][lessons][quiz]") {
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLessons / "10_gouraud_triangle.json", ui, {});
    REQUIRE(s.question);
    type(s, "0,94");  // a comma for the decimal point
    press_check(s, ui, Language::English);
    CHECK_THAT(s.answer_error, Contains("expected a number"));
    CHECK_FALSE(s.feedback);
    CHECK(s.message.empty());  // not the window's general message, which outlived the step
    type(s, "0.941");
    press_check(s, ui, Language::English);
    CHECK(s.answer_error.empty());
    REQUIRE(s.feedback);
    CHECK(s.feedback->correct);
    REQUIRE(next_step(s, ui));
    type(s, "abc");
    press_check(s, ui, Language::English);
    CHECK_FALSE(s.answer_error.empty());
    s.message = "an earlier failure";
    REQUIRE(previous_step(s, ui));
    CHECK(s.answer_error.empty());
    CHECK(s.message.empty());
}

TEST_CASE(
    "lesson window: the open question's value is hidden in the player until Check or "
    "\"show the answer\"",
    "[app][lessons][quiz]") {
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLessons / "10_gouraud_triangle.json", ui, {});
    REQUIRE(s.question);
    // Step 1 asks I (r) at vertex v2; by hand (tests/CMakeLists.txt) I(v2) = (0.941, 0.632,
    // 0.322). The formula panel shows the formula and "?", not the value.
    REQUIRE(ui.conceal);
    auto panel = [&] {
        std::string out;
        for (const auto& [f, line] :
             formula_panel_text(*ui.player, Language::English, ui.conceal ? &*ui.conceal : nullptr))
            out += line + "\n";
        return out;
    };
    const std::string hidden = panel();
    INFO(hidden);
    CHECK_THAT(hidden, !Contains("0.941"));
    CHECK_THAT(hidden, Contains("= ?"));
    reveal_answer(s, ui);
    CHECK_FALSE(ui.conceal);
    CHECK(can_advance(s));
    CHECK_THAT(panel(), Contains("0.941"));
    // Step 2 asks which vertex is vertex 1 on a scanline: the roles read "?".
    REQUIRE(next_step(s, ui));
    REQUIRE(ui.conceal);
    CHECK(ui.conceal->roles);
    const std::string roles = panel();
    INFO(roles);
    CHECK_THAT(roles, Contains("1, 2, 3 = ?"));
    CHECK_THAT(roles, !Contains(": 1 = v"));
}

TEST_CASE("lesson window: the course's lessons in the picker, and the next lesson at the end",
          "[app][lessons][quiz]") {
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLessons / "01_what_is_shading.json", ui, {});
    load_course(s);
    REQUIRE(s.course.size() == 15);
    CHECK(s.course[1].file.filename() == "02_rendering_equation.json");
    // At the last step of lesson 01, Next cannot go on within it; the next lesson is 02.
    while (true) {
        if (s.question && !s.answered)
            check_answer(s, course::answer_text(*s.question), Language::English);
        if (!next_step(s, ui)) break;
    }
    CHECK(s.step + 1 == s.lesson->steps.size());
    const auto after = next_lesson(s);
    REQUIRE(after);
    CHECK(after->filename() == "02_rendering_equation.json");
    switch_lesson(s, *after, ui);
    CHECK(s.lesson->id == "02_rendering_equation");
    CHECK(s.step == 0);
    CHECK(s.course.size() == 15);  // the course is kept
    // Lesson 14 leads to 15, and the last lesson has none after it.
    switch_lesson(s, kLessons / "14_shadows.json", ui);
    const auto last = next_lesson(s);
    REQUIRE(last);
    CHECK(last->filename() == "15_gouraud_meets_phong.json");
    switch_lesson(s, *last, ui);
    CHECK_FALSE(next_lesson(s));
}
