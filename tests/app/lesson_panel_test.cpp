// The lesson panel's model without a window: shipped lessons walked step by step through a
// player, each question answered with the answer the lessons module computes from the render;
// the drive of `shadelab app --lesson-step` and its refusals; a wrong answer's feedback; new
// numbers for a random question; the view a step's show mode selects. In ImGui's frames
// without a window (support/headless.h), as `shadelab app --lesson-step` runs them: every
// shipped lesson driven to its last step through the lesson panel and the player, and an
// answer's feedback drawn in its colour. End to end under Xvfb: a wrong answer's feedback
// drawn in the real window in its colour.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "app/support/headless.h"
#include "app/support/scratch.h"
#include "shadelab/app/app.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/app/screenshot.h"
#include "shadelab/error.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;

namespace {
const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;
const std::filesystem::path kLessons = kSource / "lessons/lessons";
const std::filesystem::path kLesson = kLessons / "01_what_is_shading.json";
const std::filesystem::path kGouraud = kLessons / "10_gouraud_triangle.json";

std::filesystem::path fresh_dir(const std::string& name) {
    const auto dir = testing::scratch_dir() / name;
    std::filesystem::remove_all(dir);
    return dir;
}

// Drives the session as `shadelab app --lesson-step` does, one action at a time; the log.
std::string drive(LessonSession& s, PlayerUi& ui, const LessonDrive& d, Language lang) {
    check_drive(*s.lesson, d, lang);
    std::string log = step_heading(s, lang) + "\n";
    for (int i = 0; i < 1000 && drive_step(s, d, ui, lang, &log); ++i) {
    }
    return log;
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

}  // namespace

TEST_CASE("lesson panel: every step of lesson 01 applied to a Player, answered, to the end") {
    const auto dir = fresh_dir("shadelab_lesson_panel_test");
    const auto progress = dir / "progress.json";
    PlayerUi ui;
    Player& player = *ui.player;
    LessonSession s;
    open_lesson(s, kLesson, ui, progress);
    REQUIRE(s.lesson);
    const std::size_t n = s.lesson->steps.size();
    REQUIRE(n >= 2);
    std::size_t questions = 0;
    for (std::size_t k = 0; k < n; ++k) {
        REQUIRE(s.step == k);
        const course::Step& st = s.lesson->steps[k];
        // The player shows the step's state: its target is the current step, by meaning.
        if (st.target) CHECK(to_string(player.current_name()) == to_string(*st.target));
        if (s.question) {
            ++questions;
            // Not revealed before the answer.
            CHECK_FALSE(can_advance(s));
            CHECK_FALSE(next_step(s, ui));
            // A wrong kind of answer is refused with an error, and nothing is revealed.
            CHECK_THROWS_AS(check_answer(s, "not an answer", Language::English), InputError);
            const course::Feedback& f =
                check_answer(s, course::answer_text(*s.question), Language::English);
            CHECK(f.correct);
            CHECK_FALSE(f.lines.empty());
        }
        if (k + 1 < n) {
            CHECK(can_advance(s));
            REQUIRE(next_step(s, ui));
        }
    }
    CHECK_FALSE(can_advance(s));
    CHECK(questions > 0);
    // Back one step and forwards again: what was revealed stays revealed.
    REQUIRE(previous_step(s, ui));
    CHECK(s.step == n - 2);
    CHECK(next_step(s, ui));
    // The progress file holds every question answered right, and reopening resumes there.
    const course::Progress p = course::read_progress(progress);
    const auto& lp = p.lessons.at(s.lesson->id);
    CHECK(lp.answered.size() == questions);
    CHECK(course::summary(p, *s.lesson) ==
          std::to_string(questions) + "/" + std::to_string(questions));
    LessonSession again;
    PlayerUi ui2;
    open_lesson(again, kLesson, ui2, progress);
    CHECK(again.step == n - 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("lesson panel: a save keeps what `shadelab lesson answer` recorded meanwhile",
          "[lessons][progress]") {
    const auto dir = fresh_dir("shadelab_lesson_panel_merge");
    const auto progress = dir / "shadelab/lessons-progress.json";
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLesson, ui, progress);  // the window, open on lesson 01, holds its copy
    REQUIRE(s.lesson);
    std::size_t q = 0;
    while (q < s.lesson->steps.size() && !s.lesson->steps[q].question) ++q;
    REQUIRE(q < s.lesson->steps.size());
    // Meanwhile the command line answers lesson 10's step 5, and lesson 01's first question.
    const std::string cli =
        "XDG_DATA_HOME='" + dir.string() + "' '" SHADELAB_CLI "' lesson answer ";
    REQUIRE(std::system((cli + "'" + kGouraud.string() + "' --step 5 0.860 > /dev/null").c_str()) ==
            0);
    const std::string answer = course::answer_text(course::pose(*s.lesson, q, 0));
    REQUIRE(std::system((cli + "'" + kLesson.string() + "' --step " + std::to_string(q + 1) + " '" +
                         answer + "' > /dev/null")
                            .c_str()) == 0);
    // The window saves (its step shown again): both answers stay, and it now knows its own.
    go_to_step(s, 0, ui);
    const course::Progress p = course::read_progress(progress);
    REQUIRE(p.lessons.count("10_gouraud_triangle") == 1);
    CHECK(p.lessons.at("10_gouraud_triangle").answered.count(4) == 1);
    CHECK(p.lessons.at(s.lesson->id).answered.count(q) == 1);
    CHECK(s.progress.lessons.at(s.lesson->id).answered.count(q) == 1);
    CHECK(s.progress.lessons.count("10_gouraud_triangle") == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("lesson panel: every shipped lesson driven to its last step as a student would",
          "[lessons][drive]") {
    const auto files = course::list_lessons(kLessons);
    REQUIRE(files.size() == 15);
    for (const auto& file : files) {
        INFO(file.string());
        PlayerUi ui;
        LessonSession s;
        open_lesson(s, file, ui, {});
        const std::size_t n = s.lesson->steps.size();
        std::size_t questions = 0;
        for (const auto& st : s.lesson->steps) questions += st.question.has_value();
        const std::string log = drive(s, ui, {n, 0, std::nullopt}, Language::English);
        CHECK(s.step == n - 1);
        // One heading per step, the last one last; every question before it answered right.
        const auto lines = split_lines(log);
        REQUIRE(lines.size() == n);
        CHECK(lines.back().rfind("step " + std::to_string(n) + "/" + std::to_string(n), 0) == 0);
        const bool last_asks = s.lesson->steps[n - 1].question.has_value();
        CHECK(course::summary(s.progress, *s.lesson) ==
              std::to_string(questions - (last_asks ? 1 : 0)) + "/" + std::to_string(questions));
        const course::Step& last = s.lesson->steps[n - 1];
        if (last.target) CHECK(to_string(ui.player->current_name()) == to_string(*last.target));
    }
}

TEST_CASE("lesson panel: a wrong answer's feedback is the lessons module's, with the slip",
          "[lessons][drive]") {
    // Lesson 10, step 5: I_p (r) at pixel (20, 14) of the one triangle. Worked out by hand in
    // tests/CMakeLists.txt: I_a = 0.746, I_b = 0.875, weights (x_b − x_p)/(x_b − x_a) = 0.1196
    // and (x_p − x_a)/(x_b − x_a) = 0.8804, so I_p = 0.746 · 0.1196 + 0.875 · 0.8804 = 0.860;
    // with the two weights swapped 0.746 · 0.8804 + 0.875 · 0.1196 = 0.761.
    for (const Language lang : {Language::English, Language::Japanese}) {
        PlayerUi ui;
        LessonSession s;
        open_lesson(s, kGouraud, ui, {});
        const std::string log = drive(s, ui, {5, 0, std::string("0.761")}, lang);
        REQUIRE(s.step == 4);
        REQUIRE(s.feedback);
        CHECK_FALSE(s.feedback->correct);
        // The same lines as the lessons module grades the same question with (and as
        // `shadelab lesson answer --step 5 0.761` prints).
        const course::QuestionInstance q = course::pose(*s.lesson, 4, 0);
        const course::Feedback module = course::grade(q, "0.761", lang);
        CHECK(s.feedback->lines == module.lines);
        REQUIRE(s.feedback->slip);
        CHECK(std::abs(s.feedback->slip->value - 0.761) < 0.001);
        CHECK(std::abs(s.question->expected - 0.860) < 0.0005);
        if (lang == Language::English) {
            CHECK(s.feedback->lines[0] ==
                  "not yet: you answered 0.761; expected I_p (r) = 0.8600 (± 0.0050)");
            CHECK_THAT(s.feedback->lines[1],
                       Contains("your answer is what you get with the two weights swapped"));
        } else {
            CHECK_THAT(s.feedback->lines[0],
                       Contains("不正解: 答え 0.761; 正しくは I_p (r) = 0.8600"));
        }
        // The log (what the app prints): the headings of steps 2..5, the prompt, the lines.
        const auto lines = split_lines(log);
        REQUIRE(lines.size() == 5 + 1 + module.lines.size());
        CHECK(lines[4].rfind("step 5/6", 0) == 0);
        CHECK(lines[5] == course::pick(lang, q.prompt));
        CHECK(std::vector<std::string>(lines.begin() + 6, lines.end()) == module.lines);
        // Steps 1 to 4 were answered right on the way; the wrong answer counts nothing.
        CHECK(course::summary(s.progress, *s.lesson) == "4/6");
    }
}

TEST_CASE("lesson panel: a drive the lesson cannot take is refused, naming the option",
          "[lessons][drive][errors]") {
    const course::Lesson gouraud = course::load_lesson(kGouraud);
    const course::Lesson shading = course::load_lesson(kLesson);
    const auto refused = [](const course::Lesson& l, const LessonDrive& d,
                            const std::string& says) {
        INFO(says);
        CHECK_THROWS_WITH(check_drive(l, d, Language::English), Contains(says));
    };
    refused(gouraud, {7, 0, std::nullopt},
            "--lesson-step: step 7 does not exist; " + gouraud.file + " has steps 1..6");
    refused(gouraud, {0, 0, std::nullopt}, "step 0 does not exist");
    // Lesson 01, step 2 asks nothing; its questions are on steps 1, 3 and 4.
    refused(shading, {2, 0, std::string("yes")},
            "--answer: step 2 of " + shading.file +
                " asks no question; the steps with one are 1, 3, 4");
    refused(shading, {2, 1, std::nullopt}, "--attempt: step 2");
    // Step 5's question (I_p at (20, 14)) draws nothing: it has only attempt 0.
    refused(gouraud, {5, 2, std::nullopt}, "draws no random parameters");
    refused(gouraud, {5, 0, std::string("abc")},
            "--answer: step 5: expected a number, got \"abc\"");
    refused(gouraud, {5, 0, std::string("")}, "expected a number");
    refused(gouraud, {2, 0, std::string("v9")}, "expected one of v");
    const course::Lesson phong = course::load_lesson(kLessons / "05_phong_specular.json");
    refused(phong, {4, 0, std::string("12")}, "expected a pixel x,y");
    // What can be driven is not refused.
    CHECK_NOTHROW(check_drive(gouraud, {6, 3, std::string("0.5")}, Language::English));
    CHECK_NOTHROW(check_drive(gouraud, {2, 0, std::string("2")}, Language::English));
}

TEST_CASE("lesson panel: new numbers pose the next attempt, and the player follows them",
          "[lessons][new-numbers]") {
    const auto dir = fresh_dir("shadelab_lesson_new_numbers");
    const auto progress = dir / "progress.json";
    AppState a;
    a.tab = Tab::Player;
    open_lesson(a.lesson, kGouraud, a.player, progress);
    LessonSession& s = a.lesson;
    (void)drive(s, a.player, {6, 0, std::nullopt}, Language::English);
    REQUIRE(s.step == 5);  // step 6: I_p (r) at pixel (24, 18) of a random triangle
    REQUIRE(can_draw_new_numbers(s));
    const course::QuestionInstance first = *s.question;
    CHECK(first.attempt == 0);
    const Player& player = *a.player.player;
    // The player shows the drawn triangle, not the lesson's own: the answer read from the
    // player's own render at (24, 18) is the question's.
    const auto player_I_p = [&] {
        REQUIRE(player.rendered());
        const Image& img = *player.rendered();
        return double(img.color[std::size_t(18) * std::size_t(img.width) + 24].r);
    };
    CHECK(std::abs(player_I_p() - first.expected) < 1e-5);

    // The button: attempt 1, as `shadelab lesson answer --step 6 --attempt 1` poses it.
    new_numbers(s, a.player);
    REQUIRE(s.question);
    CHECK(s.question->attempt == 1);
    const course::QuestionInstance module = course::pose(*s.lesson, 5, 1);
    CHECK(s.question->drawn == module.drawn);
    CHECK(s.question->drawn != first.drawn);
    CHECK(s.question->expected == module.expected);
    CHECK(std::abs(s.question->expected - first.expected) > 0.005);  // a different answer
    CHECK(course::answer_text(*s.question) == course::answer_text(module));
    CHECK(std::abs(player_I_p() - module.expected) < 1e-5);
    CHECK(to_string(player.current_name()) == to_string(*s.lesson->steps[5].target));
    // The old answer is no longer right; the new one is.
    CHECK_FALSE(check_answer(s, course::answer_text(first), Language::English).correct);
    CHECK(check_answer(s, course::answer_text(module), Language::English).correct);

    // The key N: attempt 2; remembered in the progress file, and reopening poses attempt 2.
    apply_shortcut(a, Shortcut::NewNumbers);
    CHECK(s.question->attempt == 2);
    CHECK(s.question->expected == course::pose(*s.lesson, 5, 2).expected);
    CHECK(course::attempt_of(course::read_progress(progress), *s.lesson, 5) == 2);
    AppState b;
    open_lesson(b.lesson, kGouraud, b.player, progress);
    CHECK(b.lesson.step == 5);
    REQUIRE(b.lesson.question);
    CHECK(b.lesson.question->attempt == 2);
    CHECK(b.lesson.question->drawn == s.question->drawn);

    // On the explorer tab, or on a question that draws nothing, N does nothing.
    a.tab = Tab::Explorer;
    apply_shortcut(a, Shortcut::NewNumbers);
    CHECK(s.question->attempt == 2);
    a.tab = Tab::Player;
    REQUIRE(previous_step(s, a.player));
    CHECK_FALSE(can_draw_new_numbers(s));
    apply_shortcut(a, Shortcut::NewNumbers);
    CHECK(s.question->attempt == 0);
    CHECK_THROWS_WITH(new_numbers(s, a.player), Contains("draws no random parameters"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("lesson panel: a calculator question's new numbers leave the player's render alone",
          "[lessons][new-numbers]") {
    // Lesson 04, step 4: L_d from a random θ (degrees); no scene parameter is drawn.
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLessons / "04_lambert.json", ui, {});
    (void)drive(s, ui, {4, 0, std::nullopt}, Language::English);
    const std::uint64_t generation = ui.player->generation();
    const double before = s.question->expected;
    // Attempts 0 and 1 of seed 7 both draw θ = 43° (`shadelab lesson show
    // lessons/lessons/04_lambert.json --step 4 --attempt 1`): the button skips to attempt 2.
    CHECK_THAT(course::pick(Language::English, s.question->prompt), Contains("(θ = 43°)"));
    REQUIRE(course::pose(*s.lesson, 3, 1).drawn == s.question->drawn);
    new_numbers(s, ui);
    CHECK(s.question->attempt == 2);
    CHECK(s.question->drawn == "θ = 35°");
    CHECK(ui.player->generation() == generation);
    // L_d = K_d · L_p · cos θ with K_d = 0.8 (r), L_p = 1: 0.8 · cos 35° = 0.8 · 0.81915 = 0.6553.
    const float theta = s.question->question.theta;
    CHECK(theta == 35.0f);
    const double pi = 3.14159265358979323846;
    CHECK(std::abs(s.question->expected - 0.8 * std::cos(double(theta) * pi / 180.0)) < 1e-4);
    CHECK(std::abs(s.question->expected - 0.6553) < 1e-4);
    CHECK(s.question->expected != before);
}

TEST_CASE("lesson panel: a step's show mode selects the player's comparison and row profile",
          "[lessons][view]") {
    // Lesson 08: step 2 shows the row profile at row 110, step 3 asks a question (no show),
    // step 4 shows the row profile again.
    PlayerUi ui;
    LessonSession s;
    open_lesson(s, kLessons / "08_flat_mach_bands.json", ui, {});
    REQUIRE(s.lesson->steps[1].show == course::Show::RowProfile);
    CHECK(ui.view == PlayerView::Inspector);
    REQUIRE(next_step(s, ui));
    CHECK(ui.view == PlayerView::Compare);
    CHECK(ui.view_requested);
    CHECK(ui.profile_row == s.lesson->steps[1].row);
    CHECK(ui.profile_row == 110);
    // A step that asks for no view leaves the comparison the lesson chose.
    ui.view_requested = false;
    REQUIRE(next_step(s, ui));
    CHECK(ui.view == PlayerView::Inspector);
    CHECK(ui.view_requested);
    CHECK(ui.profile_row == -1);
    check_answer(s, course::answer_text(*s.question), Language::English);
    REQUIRE(next_step(s, ui));  // step 4: the row profile again
    CHECK(ui.view == PlayerView::Compare);
    CHECK(ui.profile_row == 110);
    REQUIRE(previous_step(s, ui));
    CHECK(ui.view == PlayerView::Inspector);
    REQUIRE(previous_step(s, ui));  // step 2: the row profile, whatever the student had
    CHECK(ui.view == PlayerView::Compare);
    ui.view = PlayerView::Lighting;  // ...who then picks another tab
    REQUIRE(previous_step(s, ui));   // step 1 asks for nothing: the student's tab stays
    CHECK(ui.view == PlayerView::Lighting);

    // Lesson 01, step 4: the comparison, with the row of the current scanline (-1).
    PlayerUi ui1;
    LessonSession s1;
    open_lesson(s1, kLesson, ui1, {});
    ui1.view = PlayerView::Normals;  // the student's choice, kept by steps 2 and 3
    (void)drive(s1, ui1, {3, 0, std::nullopt}, Language::English);
    CHECK(ui1.view == PlayerView::Normals);
    (void)drive(s1, ui1, {4, 0, std::nullopt}, Language::English);
    REQUIRE(s1.step == 3);
    CHECK(ui1.view == PlayerView::Compare);
    CHECK(ui1.profile_row == -1);
    // The mapping itself.
    course::Step st;
    CHECK_FALSE(step_view(st));
    st.show = course::Show::Image;
    CHECK_FALSE(step_view(st));
    st.show = course::Show::RowProfile;
    st.row = 42;
    REQUIRE(step_view(st));
    CHECK(step_view(st)->view == PlayerView::Compare);
    CHECK(step_view(st)->row == 42);
    // A comparison with a row (lesson 15's steps): its profile along that row; without one,
    // the default (-1: the current scanline, else the middle row).
    st.show = course::Show::Comparison;
    REQUIRE(step_view(st));
    CHECK(step_view(st)->view == PlayerView::Compare);
    CHECK(step_view(st)->row == 42);
    st.row = -1;
    CHECK(step_view(st)->row == -1);
}

// --- in ImGui's frames, without a window -------------------------------------------------
namespace {

// `shadelab app --lesson FILE --lesson-step N ... --lang L --frames 3` as run_app runs it, in
// headless frames: the lesson opened and the drive checked before any frame, then one action
// of the drive a frame, then 3 frames more (the screenshot's). Returns what it prints.
std::string drive_in_frames(AppState& s, const std::filesystem::path& file, const LessonDrive& d,
                            Language lang) {
    s.view.language = lang;
    open_lesson(s.lesson, file, s.player, {});
    check_drive(*s.lesson.lesson, d, lang);
    std::string log = step_heading(s.lesson, lang) + "\n";
    s.tab = Tab::Player;
    bool driven = false;
    int settled = 0;
    for (int frame = 0; frame < 1000 && settled < 3; ++frame) {
        if (!driven) driven = !drive_step(s.lesson, d, s.player, lang, &log);
        settled += driven ? 1 : 0;
        testing::headless_frame(s);
    }
    return log;
}

ImU32 packed(const std::array<float, 3>& c) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], 1.0f));
}

}  // namespace

TEST_CASE("lesson panel in headless frames: every shipped lesson stepped to its end",
          "[app][lessons][imgui]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    const auto files = course::list_lessons(kLessons);
    REQUIRE(files.size() == 15);
    for (const auto& file : files) {
        INFO(file.string());
        const course::Lesson l = course::load_lesson(file, false);
        const std::size_t n = l.steps.size();
        const std::string of_n = std::to_string(n) + "/" + std::to_string(n);
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;  // the default font has no Japanese glyphs
        s.player.gpu = &gpu;
        const std::string out = drive_in_frames(s, file, {n, 0, std::nullopt}, Language::English);
        INFO(out);
        // What it prints: one heading per step, the last one "step N/N"; nothing went wrong
        // (an error would be in the window and on stderr, "shadelab app: ...").
        CHECK_THAT(out, Contains("step " + of_n));
        const auto lines = split_lines(out);
        CHECK(lines.size() == n);
        CHECK(s.lesson.step == n - 1);
        CHECK(s.lesson.message.empty());
        CHECK(s.player.message.empty());
        CHECK_FALSE(s.lesson.feedback);
        // The frame: the lesson panel at its last step beside the player, which drew its
        // image (the canvas, or the three modes compared), in many colours.
        CHECK(testing::vertices_of_colour(ImGui::GetColorU32(ImGuiCol_Text)) > 0);
        const std::set<TextureId> drawn = testing::textures_drawn();
        CHECK(std::count_if(drawn.begin(), drawn.end(), [](TextureId t) { return t != 0; }) > 0);
        // (Lesson 09's last image, a grey fan of 64 × 64, has 25 colours of its own; the
        // panels' colours come on top.)
        CHECK(testing::distinct_colours(gpu) > 35);
    }
}

TEST_CASE("lesson panel in headless frames: an answer's feedback, drawn in its colour",
          "[app][lessons][imgui]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    const course::Lesson l = course::load_lesson(kGouraud);
    const course::QuestionInstance q = course::pose(l, 4, 0);
    for (const bool right : {true, false}) {
        const std::string answer = right ? "0.860" : "0.761";
        INFO(answer);
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        const std::string out = drive_in_frames(s, kGouraud, {5, 0, answer}, Language::English);
        INFO(out);
        // What it prints after the prompt is the lessons module's feedback.
        const course::Feedback f = course::grade(q, answer, Language::English);
        std::string expected = q.prompt.en + "\n";
        for (const std::string& line : f.lines) expected += line + "\n";
        const std::size_t at = out.find(q.prompt.en + "\n");
        REQUIRE(at != std::string::npos);
        CHECK(out.substr(at) == expected);
        CHECK(f.correct == right);
        if (right) CHECK_THAT(out, Contains("correct: I_p (r) = 0.8600"));
        // Drawn in the answer's colour, none in the other's.
        const ImU32 mine = packed(right ? kFeedbackRight : kFeedbackWrong);
        const ImU32 other = packed(right ? kFeedbackWrong : kFeedbackRight);
        CHECK(testing::vertices_of_colour(mine) > 0);
        CHECK(testing::vertices_of_colour(other) == 0);
    }
}

TEST_CASE("lesson panel in headless frames: Enter in the answer field checks, as Check does",
          "[app][lessons][imgui]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.japanese_font = false;
    s.player.gpu = &gpu;
    drive_in_frames(s, kGouraud, {5, 0, std::nullopt}, Language::English);  // asks I_p (r)
    REQUIRE(question_open(s.lesson));
    ImGuiIO& io = ImGui::GetIO();
    const auto frame = [&] { testing::headless_frame(s); };
    // A click in the field (found where the panel laid it out), the keys, then Return.
    const auto answer_with_return = [&](const char* typed) {
        layout_probe().enabled = true;
        layout_probe().clear();
        frame();
        layout_probe().enabled = false;
        const auto& controls = layout_probe().controls;
        const auto field = std::find_if(controls.begin(), controls.end(),
                                        [](const ProbedControl& c) { return c.id == "answer"; });
        REQUIRE(field != controls.end());
        io.MousePos =
            ImVec2((field->rect.x0 + field->rect.x1) / 2, (field->rect.y0 + field->rect.y1) / 2);
        io.MouseDown[0] = true;
        frame();
        io.MouseDown[0] = false;
        frame();
        io.AddInputCharactersUTF8(typed);
        frame();
        testing::press_return(s);
    };
    // Not a number: refused beside the field, nothing graded, the question still open.
    answer_with_return("abc");
    CHECK_FALSE(s.lesson.answer_error.empty());
    CHECK_FALSE(s.lesson.feedback);
    CHECK(question_open(s.lesson));
    // The right value, typed after the refused text is cleared: graded right on Return alone.
    std::snprintf(s.lesson.answer.data(), s.lesson.answer.size(), "%s", "");
    answer_with_return("0.860");
    REQUIRE(s.lesson.feedback);
    CHECK(s.lesson.feedback->correct);
    CHECK(s.lesson.answered);
}

// --- end to end, under Xvfb ---------------------------------------------------------------
namespace {

struct Run {
    int code = 0;
    std::string out, err;
};

// Runs `shadelab app ARGS` (under xvfb-run when `window`), capturing stdout and stderr.
Run run_cli(const std::string& args, bool window) {
    const std::string exe = SHADELAB_CLI;
    REQUIRE(std::filesystem::exists(exe));
    if (window && std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
        std::printf("SKIPPED: xvfb-run is not installed (Debian packages xvfb and xauth)\n");
        std::fflush(stdout);
        std::exit(SHADELAB_SKIP_CODE);
    }
    // Files of this process's own: ctest runs the test cases as processes side by side.
    const auto dir = testing::scratch_dir();
    const std::string stem = "shadelab_e2e_lesson_" + std::to_string(getpid());
    const std::string out = (dir / (stem + ".stdout")).string();
    const std::string err = (dir / (stem + ".stderr")).string();
    const std::string prefix =
        window ? "xvfb-run -a -s \"-screen 0 1280x800x24\" " : "env -u DISPLAY -u WAYLAND_DISPLAY ";
    const std::string cmd =
        prefix + "\"" + exe + "\" app " + args + " > \"" + out + "\" 2> \"" + err + "\"";
    Run r;
    r.code = std::system(cmd.c_str());
    const auto slurp = [](const std::string& f) {
        std::ifstream in(f);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string window_args(const std::string& png) {
    return " --width 1280 --height 800 --frames 3 --screenshot \"" + png + "\"";
}

// Pixels of exactly this colour (the feedback's text colour, at the glyphs' cores).
int pixels_of(const std::string& png, const std::array<float, 3>& c) {
    int w = 0, h = 0, n = 0;
    stbi_uc* img = stbi_load(png.c_str(), &w, &h, &n, 3);
    REQUIRE(img != nullptr);
    int rgb[3];
    for (int i = 0; i < 3; ++i) rgb[i] = int(c[std::size_t(i)] * 255.0f + 0.5f);
    int count = 0;
    for (int i = 0; i < w * h; ++i)
        if (img[3 * i] == rgb[0] && img[3 * i + 1] == rgb[1] && img[3 * i + 2] == rgb[2]) ++count;
    stbi_image_free(img);
    return count;
}

}  // namespace

TEST_CASE("shadelab app --answer under Xvfb: a wrong answer's feedback in its colour",
          "[app][e2e][lessons]") {
    const auto dir = testing::scratch_dir();
    const std::string wrong_png = (dir / "shadelab_e2e_lesson_wrong.png").string();
    const std::string lesson = "--lesson \"" + kGouraud.string() + "\" --lesson-step 5 --lang en";
    const Run wrong = run_cli(lesson + " --answer 0.761" + window_args(wrong_png), true);
    INFO(wrong.out << wrong.err);
    REQUIRE(wrong.code == 0);
    // What the window shows is what the lessons module says (and `shadelab lesson answer`).
    const course::Lesson l = course::load_lesson(kGouraud);
    const course::QuestionInstance q = course::pose(l, 4, 0);
    const course::Feedback f = course::grade(q, "0.761", Language::English);
    std::string expected = q.prompt.en + "\n";
    for (const std::string& line : f.lines) expected += line + "\n";
    expected += "wrote " + wrong_png + "\n";
    const std::size_t at = wrong.out.find(q.prompt.en + "\n");
    REQUIRE(at != std::string::npos);
    CHECK(wrong.out.substr(at) == expected);
    CHECK_THAT(wrong.out, Contains("the two weights swapped"));
    // Drawn in the wrong answer's colour, none in the right one's; the right answer the other
    // way round.
    CHECK(pixels_of(wrong_png, kFeedbackWrong) > 200);
    CHECK(pixels_of(wrong_png, kFeedbackRight) == 0);
    // The screenshot is the lesson beside the player, as the headless frames draw it.
    CHECK(read_png_stats(wrong_png).ok);
    CHECK(read_png_stats(wrong_png).distinct_colours > 50);
}

TEST_CASE("shadelab app --lesson-step refuses what the lesson cannot do, with exit 1",
          "[app][lessons][errors]") {
    // Checked before any window: no display is needed to be told.
    const std::string lesson = "--lesson \"" + kGouraud.string() + "\"";
    const struct {
        std::string args, says;
    } cases[] = {
        {lesson + " --lesson-step 9", "--lesson-step: step 9 does not exist;"},
        {lesson + " --lesson-step 5 --answer abc",
         "--answer: step 5: expected a number, got \"abc\""},
        {lesson + " --lesson-step 5 --attempt 1", "draws no random parameters"},
        {"--lesson \"" + kLesson.string() + "\" --lesson-step 2 --answer yes",
         "asks no question; the steps with one are 1, 3, 4"},
        {lesson + " --lesson-step 0", "--lesson-step"},
        {"--lesson-step 2", "--lesson"},  // needs a lesson
        {"--lesson \"" + (kSource / "tests/course/data/bad_reference.json").string() +
             "\" --lesson-step 1",
         "bad_reference.json: /steps/1/triangle: triangle 40 does not exist"},
    };
    for (const auto& c : cases) {
        INFO(c.args);
        const Run r = run_cli(c.args + " --lang en --screenshot /nonexistent/never.png", false);
        INFO(r.out << r.err);
        CHECK(r.code != 0);
        CHECK_THAT(r.err, Contains(c.says));
        CHECK(r.err.find("no display") == std::string::npos);
    }
}
