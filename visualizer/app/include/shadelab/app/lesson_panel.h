// The lesson panel: a lesson (shadelab::course) walked step by step beside the player. Each
// step is applied to the player (its scene with every earlier step's parameters, its shading
// mode, its size and shadows, then a seek to the step's target through Player::seek_to); the
// step's question is posed from the real render, graded with the lessons module's feedback,
// and the next step is revealed only once it is answered. A random question can be posed
// again with new numbers (attempt k + 1, as `shadelab lesson answer --attempt K`), the player
// following the drawn parameters. A step's show mode (comparison, row profile) selects the
// player's view. Progress goes to progress.h's file.
// The model (LessonSession and its functions) needs no window; draw_lesson is the ImGui part.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shadelab/app/labels.h"
#include "shadelab/app/player.h"
#include "shadelab/app/player_panel.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/progress.h"
#include "shadelab/course/question.h"

namespace shadelab::app {

// A lesson of the course beside the open one (the picker), read without its render checks.
struct CourseEntry {
    std::filesystem::path file;
    course::Lesson lesson;
};

struct LessonSession {
    std::optional<course::Lesson> lesson;
    std::size_t step = 0;                              // the step shown
    std::size_t reached = 0;                           // the furthest step revealed
    std::optional<course::QuestionInstance> question;  // the shown step's, when it has one
    std::optional<course::Feedback> feedback;          // the last Check's
    bool answered = false;                // the shown step's question was answered (right or not)
    std::filesystem::path progress_path;  // empty: progress is not saved
    course::Progress progress;
    std::array<char, 64> answer{};
    std::string message;  // the last error
    // Why the progress file could not be read or written (empty: it was); the lesson goes on
    // without it, and the panel says so.
    std::string progress_problem;
    bool set_compare = false;  // the shown step put the player on the comparison view
    bool revealed = false;     // "show the answer" was pressed for the shown question
    std::string answer_error;  // the last Check's refusal, beside the answer box
    // The question the player's panels hide (step, attempt), when they hide one.
    std::optional<std::pair<std::size_t, std::uint64_t>> concealed;
    std::vector<CourseEntry> course;  // the lessons in the open one's folder, by name
    bool course_read = false;         // load_course ran (the folder is read once)
};

// Loads the lesson (throws InputError naming the file), reads the progress from
// `progress_path` (empty: none), and applies the first step to the player. A progress file
// that cannot be read does not keep the lesson from opening: its problem is kept in
// `progress_problem`, and the progress is not written over it.
void open_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player,
                 const std::filesystem::path& progress_path);
// open_lesson with the student's progress file (progress.h's progress_file()), as the window
// opens a lesson; when there is none (neither XDG_DATA_HOME nor HOME set), progress_problem
// says so, as the command line does, and the lesson goes on without saving.
void open_student_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player);
// Applies step k (clamped to the steps revealed) to the player and poses its question, with
// the attempt the progress remembers for it. The player shows the question's state (its
// random parameters drawn) and its target, in the view the step's show mode asks for.
void go_to_step(LessonSession& s, std::size_t k, PlayerUi& player);
// Whether the next step may be shown: there is one, and the shown step has no question or
// it was answered.
bool can_advance(const LessonSession& s);
bool next_step(LessonSession& s, PlayerUi& player);
bool previous_step(LessonSession& s, PlayerUi& player);
// Grades an answer of the shown step's question, records it in the progress (and the file)
// and reveals the next step. Throws InputError for text that is not an answer of its kind.
const course::Feedback& check_answer(LessonSession& s, std::string_view answer, Language lang);
// While the shown step's question is open (not checked, the answer not shown), the player's
// panels hide what it asks (concealment.h); this brings the player in line with the session.
// Called by go_to_step, pose_attempt and at every frame of the lesson window.
bool question_open(const LessonSession& s);
void sync_concealment(LessonSession& s, PlayerUi& player);
// The answer box's Check (its button, or Enter in the field): the answer graded, or the
// refusal of text that is not an answer kept in answer_error, beside the field, until the
// next edit, Check or step.
void press_check(LessonSession& s, PlayerUi& player, Language lang);
// "Show the answer": the question's answer and derivation shown without a Check.
void reveal_answer(LessonSession& s, PlayerUi& player);

// New numbers: whether the shown step's question draws random parameters, and posing it
// again with the next attempt (or attempt `k`): new values from the seed, the answer computed
// from the real render, the player following the new scene. The attempt is remembered in the
// progress. Throws InputError when the question draws nothing, or when the draw fails (then
// the question and the player stay as they were).
// new_numbers skips an attempt that happens to draw the values shown (up to kNewNumbersTries).
bool can_draw_new_numbers(const LessonSession& s);
void new_numbers(LessonSession& s, PlayerUi& player);
inline constexpr int kNewNumbersTries = 8;
void pose_attempt(LessonSession& s, std::uint64_t k, PlayerUi& player);

// The course (lesson_course.cpp): the lessons in the open lesson's folder, read once (a file
// that does not read is left out); the one after the open lesson; opening another lesson
// (its progress from the same file), which keeps the course.
void load_course(LessonSession& s);
std::optional<std::filesystem::path> next_lesson(const LessonSession& s);
void switch_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player);

// The player's view a step's show mode asks for: the comparison (with its row profile at the
// step's row for `row_profile`); none for the others (the player keeps the student's view).
struct StepView {
    PlayerView view = PlayerView::Compare;
    int row = -1;  // the row profile's row; -1: the current scanline's
};
std::optional<StepView> step_view(const course::Step& step);

// Driving the panel without a hand on it (shadelab app --lesson FILE --lesson-step N
// [--attempt K] [--answer TEXT]): go to step N as a student would, one action at a time —
// each earlier question answered with its computed answer, then Next — then pose attempt K
// of step N's question and Check TEXT.
struct LessonDrive {
    std::size_t step = 0;  // 1-based; 0: no driving
    std::uint64_t attempt = 0;
    std::optional<std::string> answer;
};
// Refuses a drive the lesson cannot do, before any window: a step out of range, an answer or
// an attempt for a step without a question, an attempt for a question that draws nothing,
// text that is not an answer of the question's kind. InputError names the option.
void check_drive(const course::Lesson& lesson, const LessonDrive& d, Language lang);
// One action of the drive (answer, next, pose the attempt, check); returns false when there
// is nothing left to do. `log` (may be null) is told what was done, as lines for stdout.
// "step 3/8: x_a", the line the drive logs for each step it reaches.
std::string step_heading(const LessonSession& s, Language lang);
bool drive_step(LessonSession& s, const LessonDrive& d, PlayerUi& player, Language lang,
                std::string* log = nullptr);

// The ImGui window (with a Player tab beside it): title, narration, buttons, question.
struct AppState;
void draw_lesson(AppState& s);
// The feedback's text colours (RGB): a right answer, a wrong one.
inline constexpr std::array<float, 3> kFeedbackRight{0.5f, 0.9f, 0.5f};
inline constexpr std::array<float, 3> kFeedbackWrong{1.0f, 0.6f, 0.4f};
// The lesson panel's share of the window's width; the player takes the rest, beside it.
inline constexpr float kLessonPanelShare = 0.34f;

}  // namespace shadelab::app
