// The lesson panel's model without a window: a shipped lesson walked step by step through a
// Player, each question answered with the answer the lessons module computes from the render.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "shadelab/app/lesson_panel.h"
#include "shadelab/error.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {
const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;
const std::filesystem::path kLesson = kSource / "lessons/lessons/01_what_is_shading.json";
}  // namespace

TEST_CASE("lesson panel: every step of lesson 01 applied to a Player, answered, to the end") {
    const auto dir = std::filesystem::temp_directory_path() / "shadelab_lesson_panel_test";
    std::filesystem::remove_all(dir);
    const auto progress = dir / "progress.json";
    Player player;
    LessonSession s;
    open_lesson(s, kLesson, player, progress);
    REQUIRE(s.lesson);
    const std::size_t n = s.lesson->steps.size();
    REQUIRE(n >= 2);
    std::size_t questions = 0;
    for (std::size_t k = 0; k < n; ++k) {
        REQUIRE(s.step == k);
        const lessons::Step& st = s.lesson->steps[k];
        // The player shows the step's state: its target is the current step, by meaning.
        if (st.target) CHECK(to_string(player.current_name()) == to_string(*st.target));
        if (s.question) {
            ++questions;
            // Not revealed before the answer.
            CHECK_FALSE(can_advance(s));
            CHECK_FALSE(next_step(s, player));
            // A wrong kind of answer is refused with an error, and nothing is revealed.
            CHECK_THROWS_AS(check_answer(s, "not an answer", Language::English), InputError);
            const lessons::Feedback& f =
                check_answer(s, lessons::answer_text(*s.question), Language::English);
            CHECK(f.correct);
            CHECK_FALSE(f.lines.empty());
        }
        if (k + 1 < n) {
            CHECK(can_advance(s));
            REQUIRE(next_step(s, player));
        }
    }
    CHECK_FALSE(can_advance(s));
    CHECK(questions > 0);
    // Back one step and forwards again: what was revealed stays revealed.
    REQUIRE(previous_step(s, player));
    CHECK(s.step == n - 2);
    CHECK(next_step(s, player));
    // The progress file holds every question answered right, and reopening resumes there.
    const lessons::Progress p = lessons::read_progress(progress);
    const auto& lp = p.lessons.at(s.lesson->id);
    CHECK(lp.answered.size() == questions);
    CHECK(lessons::summary(p, *s.lesson) ==
          std::to_string(questions) + "/" + std::to_string(questions));
    LessonSession again;
    Player player2;
    open_lesson(again, kLesson, player2, progress);
    CHECK(again.step == n - 1);
    std::filesystem::remove_all(dir);
}
