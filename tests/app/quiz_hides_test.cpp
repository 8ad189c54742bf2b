// A quiz that hides what it asks: every question of every shipped lesson, while it is open,
// shows nowhere the value it asks for (the window's text in ImGui's frames without a window,
// `shadelab lesson show --step N`'s lines, the question's slide), and after Check (or with
// `--answers`, or on the answer's slide) the value is there. The answer's telltales are the
// lessons module's (concealment.h): the number at 3 and 4 decimals and as typed, a choice's
// telling form ("1 = v2", the counts, the shadow test's outcome), the pixel "x, y".
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "app/support/headless.h"
#include "shadelab/app/app.h"
#include "shadelab/course/concealment.h"
#include "shadelab/course/question.h"
#include "shadelab/course/step_text.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {
const std::filesystem::path kLessons =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons";

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

// The first telltale of the answer in `text`, or "" (for the messages).
std::string told(const std::string& text, const course::Concealment& c) {
    return course::telltale_in(text, c).value_or("");
}
}  // namespace

TEST_CASE("quiz: no shipped question shows its answer before Check, and every one after",
          "[app][lessons][imgui][quiz]") {
    // A tall window, so that the panels draw (and log) every line of their text.
    const testing::HeadlessImGui imgui(1600.0f, 4000.0f);
    std::size_t questions = 0, walked = 0;
    for (const auto& file : course::list_lessons(kLessons)) {
        const course::Lesson lesson = course::load_lesson(file, false);
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        s.tab = Tab::Player;
        s.view.language = Language::English;
        open_lesson(s.lesson, file, s.player, {});
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (k > 0) {
                if (s.lesson.question && !s.lesson.answered)
                    check_answer(s.lesson, course::answer_text(*s.lesson.question),
                                 Language::English);
                REQUIRE(next_step(s.lesson, s.player));
            }
            if (!s.lesson.question) continue;
            ++questions;
            const course::QuestionInstance& q = *s.lesson.question;
            const course::Concealment c = course::concealment_of(q);
            INFO(file.filename().string()
                 << " step " << k + 1 << ": " << to_string(q.question.quantity) << ", answer "
                 << course::answer_text(q));
            // The step's title, narration and prompt do not state a number's answer, also when
            // it is 0 or a whole number below 10, which has no telltale ("L_c = 0", "m = 4").
            for (const course::Text* t :
                 {&lesson.steps[k].title, &lesson.steps[k].narration, &q.question.prompt})
                for (const std::string* text : {&t->en, &t->ja}) {
                    INFO(*text);
                    CHECK(course::statement_in(*text, q).value_or("") == "");
                }
            // (A whole number below 10 or a zero has no telltale: its lines are hidden by name.)
            if (c.telltales.empty()) continue;
            ++walked;
            // The inspector on the step's pixel, as a student clicking it would see it.
            if (lesson.steps[k].target && lesson.steps[k].target->kind == StepName::Kind::Pixel) {
                s.player.inspect_x = lesson.steps[k].target->x;
                s.player.inspect_y = lesson.steps[k].target->y;
            }
            // The window: two frames (the second draws the settled layout).
            testing::headless_frame(s);
            const std::string before = testing::frame_text(s);
            INFO(before);
            CHECK(told(before, c).empty());
            // `lesson show --step N`, in both languages at once, and with --answers.
            course::StepTextOptions o;
            o.language = Language::JapaneseEnglish;
            const std::string shown = joined(course::step_text(lesson, k, o).lines);
            CHECK(told(shown, c).empty());
            o.answers = true;
            const std::string answers = joined(course::step_text(lesson, k, o).lines);
            CHECK_FALSE(told(answers, c).empty());
            // Checked: the value is in the window.
            check_answer(s.lesson, course::answer_text(q), Language::English);
            testing::headless_frame(s);
            const std::string after = testing::frame_text(s);
            INFO("after Check:\n" << after);
            CHECK_FALSE(told(after, c).empty());
            s.player.inspect_x = s.player.inspect_y = -1;
        }
    }
    CHECK(questions >= 40);
    CHECK(walked >= 36);
}
