// The lesson panel: a lesson (shadelab::lessons) walked step by step beside the player. Each
// step is applied to the player (its scene with every earlier step's parameters, its shading
// mode, its size and shadows, then a seek to the step's target through Player::seek_to); the
// step's question is posed from the real render, graded with the lessons module's feedback,
// and the next step is revealed only once it is answered. Progress goes to progress.h's file.
// The model (LessonSession and its functions) needs no window; draw_lesson is the ImGui part.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "shadelab/app/labels.h"
#include "shadelab/app/player.h"
#include "shadelab/lessons/lesson.h"
#include "shadelab/lessons/progress.h"
#include "shadelab/lessons/question.h"

namespace shadelab::app {

struct LessonSession {
    std::optional<lessons::Lesson> lesson;
    std::size_t step = 0;                               // the step shown
    std::size_t reached = 0;                            // the furthest step revealed
    std::optional<lessons::QuestionInstance> question;  // the shown step's, when it has one
    std::optional<lessons::Feedback> feedback;          // the last Check's
    bool answered = false;                // the shown step's question was answered (right or not)
    std::filesystem::path progress_path;  // empty: progress is not saved
    lessons::Progress progress;
    std::array<char, 64> answer{};
    std::string message;  // the last error
};

lessons::Lang lesson_lang(Language lang);

// Loads the lesson (throws InputError naming the file), reads the progress from
// `progress_path` (empty: none), and applies the first step to the player.
void open_lesson(LessonSession& s, const std::filesystem::path& file, Player& player,
                 const std::filesystem::path& progress_path);
// Applies step k (clamped to the steps revealed) to the player and poses its question.
void go_to_step(LessonSession& s, std::size_t k, Player& player);
// Whether the next step may be shown: there is one, and the shown step has no question or
// it was answered.
bool can_advance(const LessonSession& s);
bool next_step(LessonSession& s, Player& player);
bool previous_step(LessonSession& s, Player& player);
// Grades an answer of the shown step's question, records it in the progress (and the file)
// and reveals the next step. Throws InputError for text that is not an answer of its kind.
const lessons::Feedback& check_answer(LessonSession& s, std::string_view answer, Language lang);

// The ImGui window (with a Player tab beside it): title, narration, buttons, question.
struct AppState;
void draw_lesson(AppState& s);
// The lesson panel's share of the window's width; the player takes the rest, beside it.
inline constexpr float kLessonPanelShare = 0.34f;

}  // namespace shadelab::app
