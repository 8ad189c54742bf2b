// The lesson panel (lesson_panel.h): the model over Player, then the ImGui window.
#include "shadelab/app/lesson_panel.h"

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <vector>

#include <imgui.h>

#include "frame_wrap.h"
#include "shadelab/app/app.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/course/step_view.h"
#include "shadelab/error.h"

namespace shadelab::app {

void open_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player,
                 const std::filesystem::path& progress_path) {
    LessonSession next;
    next.lesson = course::load_lesson(file);
    next.progress_path = progress_path;
    try {
        if (!progress_path.empty()) next.progress = course::read_progress(progress_path);
    } catch (const InputError& e) {
        next.progress_problem = std::string("progress not read: ") + e.what();
        next.progress_path.clear();  // never written over what could not be read
    }
    // Resume where the student was: every step up to the one reached is revealed.
    if (auto it = next.progress.lessons.find(next.lesson->id); it != next.progress.lessons.end())
        next.reached = std::min(it->second.step, next.lesson->steps.size() - 1);
    next.set_compare = s.set_compare;  // the view the player is in now
    s = std::move(next);
    go_to_step(s, s.reached, player);
}

void open_student_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player) {
    const std::filesystem::path progress = course::progress_file();
    open_lesson(s, file, player, progress);
    if (progress.empty()) s.progress_problem = course::progress_not_kept();
}

std::optional<StepView> step_view(const course::Step& step) {
    const course::Show show = course::show_of(step);
    // A comparison's profile runs along its row when the step gives one (else the default).
    if (show == course::Show::Comparison) return StepView{PlayerView::Compare, step.row};
    if (show == course::Show::RowProfile) return StepView{PlayerView::Compare, step.row};
    return std::nullopt;
}

namespace {

// The player on a step's state: its scene (with the question's random parameters when it
// has them), its mode, size and shadows; then its target.
void show_state(Player& player, course::StepState state, const course::Lesson& l,
                const course::Step& st) {
    player.settings().shading = state.options.shading;
    player.settings().width = state.options.width;
    player.settings().height = state.options.height;
    player.settings().shadows = state.options.shadows;
    player.open_scene(std::move(state.scene), l.scene_label);
    if (st.target) player.seek_to(*st.target);
}

// The view the step asks for; a step that asks for none leaves the comparison the lesson
// chose for the step before, so the student is not left on a view nobody asked for.
void show_view(LessonSession& s, const course::Step& st, PlayerUi& ui) {
    if (const std::optional<StepView> v = step_view(st)) {
        ui.view = v->view;
        ui.profile_row = v->row;
        ui.view_requested = true;
        s.set_compare = true;
    } else if (s.set_compare) {
        if (ui.view == PlayerView::Compare) {
            ui.view = PlayerView::Inspector;
            ui.view_requested = true;
        }
        ui.profile_row = -1;
        s.set_compare = false;
    }
}

// The shown lesson's entry merged into the file as it is now (another lesson answered on the
// command line meanwhile stays), and the progress read back with it.
void save(LessonSession& s) {
    if (s.progress_path.empty()) return;
    try {
        s.progress = course::save_progress(s.progress_path, s.progress, s.lesson->id);
        s.progress_problem.clear();
    } catch (const InputError& e) {  // the answer counts in the window all the same
        s.progress_problem = std::string("progress not saved: ") + e.what();
    }
}

// Whether a question's random parameters change the scene (not only the angles of a
// calculator question), so the player must follow them.
bool draws_scene(const course::Question& q) {
    if (!q.random) return false;
    const course::RandomSpec& r = *q.random;
    return r.n || r.K_d || r.L_p || r.light_position || r.triangle_object;
}

}  // namespace

void go_to_step(LessonSession& s, std::size_t k, PlayerUi& ui) {
    if (!s.lesson || s.lesson->steps.empty()) return;
    k = std::min({k, s.reached, s.lesson->steps.size() - 1});
    const course::Lesson& l = *s.lesson;
    const course::Step& st = l.steps[k];
    // Posed before anything changes: a question that cannot be posed leaves all as it was.
    std::optional<course::QuestionInstance> q;
    if (st.question) q = course::pose(l, k, course::attempt_of(s.progress, l, k));
    show_state(*ui.player, q ? q->state : course::state_at(l, k), l, st);
    show_view(s, st, ui);
    s.step = k;
    s.question = std::move(q);
    s.feedback.reset();
    s.answer.fill('\0');
    s.answered = false;
    s.revealed = false;
    s.answer_error.clear();
    s.message.clear();
    // A question answered right before (the progress file) need not be answered again.
    if (s.question)
        if (auto it = s.progress.lessons.find(l.id); it != s.progress.lessons.end())
            s.answered = it->second.answered.count(k) > 0;
    course::record(s.progress, l, k, false);
    save(s);
    sync_concealment(s, ui);
}

bool can_advance(const LessonSession& s) {
    if (!s.lesson || s.step + 1 >= s.lesson->steps.size()) return false;
    return !s.question || s.answered;
}

bool next_step(LessonSession& s, PlayerUi& player) {
    if (!can_advance(s)) return false;
    s.reached = std::max(s.reached, s.step + 1);
    go_to_step(s, s.step + 1, player);
    return true;
}

bool previous_step(LessonSession& s, PlayerUi& player) {
    if (!s.lesson || s.step == 0) return false;
    go_to_step(s, s.step - 1, player);
    return true;
}

const course::Feedback& check_answer(LessonSession& s, std::string_view answer, Language lang) {
    if (!s.question)
        throw InputError(ErrorCode::BadArgument, "lesson", "this step asks no question");
    s.feedback = course::grade(*s.question, answer, lang);
    s.answered = true;
    course::record(s.progress, *s.lesson, s.step, s.feedback->correct);
    save(s);
    return *s.feedback;
}

bool can_draw_new_numbers(const LessonSession& s) {
    return s.lesson && s.question && s.question->question.random.has_value();
}

void pose_attempt(LessonSession& s, std::uint64_t k, PlayerUi& ui) {
    if (!can_draw_new_numbers(s))
        throw InputError(ErrorCode::BadArgument, "lesson",
                         "this step's question draws no random parameters: no new numbers");
    const course::Lesson& l = *s.lesson;
    const course::Step& st = l.steps[s.step];
    course::QuestionInstance q = course::pose(l, s.step, k);
    if (draws_scene(q.question)) show_state(*ui.player, q.state, l, st);
    s.question = std::move(q);
    s.feedback.reset();
    s.answer.fill('\0');
    s.revealed = false;
    s.answer_error.clear();
    course::record_attempt(s.progress, l, s.step, k);
    save(s);
    sync_concealment(s, ui);
}

bool question_open(const LessonSession& s) {
    return s.question && !s.feedback && !s.revealed;
}

void sync_concealment(LessonSession& s, PlayerUi& ui) {
    std::optional<std::pair<std::size_t, std::uint64_t>> want;
    if (question_open(s)) want = std::make_pair(s.step, s.question->attempt);
    if (want == s.concealed && want.has_value() == ui.conceal.has_value()) return;
    set_concealment(ui, want ? std::optional(course::concealment_of(*s.question)) : std::nullopt);
    s.concealed = want;
}

void press_check(LessonSession& s, PlayerUi& ui, Language lang) {
    try {
        check_answer(s, s.answer.data(), lang);
        s.answer_error.clear();
    } catch (const InputError& e) {
        s.answer_error = e.message();
    }
    sync_concealment(s, ui);
}

void reveal_answer(LessonSession& s, PlayerUi& ui) {
    if (!s.question) return;
    s.revealed = true;
    s.answered = true;  // the student may go on, having seen the answer
    sync_concealment(s, ui);
}

void new_numbers(LessonSession& s, PlayerUi& ui) {
    if (!can_draw_new_numbers(s)) return pose_attempt(s, 0, ui);  // refused there
    // The next attempt whose values are not the ones shown (a range of whole degrees can
    // draw the same θ twice); the attempt number stays the command line's.
    std::uint64_t k = s.question->attempt + 1;
    for (int tries = 1; tries < kNewNumbersTries; ++tries, ++k)
        if (course::pose(*s.lesson, s.step, k).drawn != s.question->drawn) break;
    pose_attempt(s, k, ui);
}

void check_drive(const course::Lesson& l, const LessonDrive& d, Language lang) {
    const std::size_t n = l.steps.size();
    const std::string steps = "; " + l.file + " has steps 1.." + std::to_string(n);
    if (d.step < 1 || d.step > n)
        throw InputError(ErrorCode::BadArgument, "--lesson-step",
                         "step " + std::to_string(d.step) + " does not exist" + steps);
    const course::Step& st = l.steps[d.step - 1];
    if (!st.question && (d.answer || d.attempt > 0)) {
        std::string asking;
        for (std::size_t k = 0; k < n; ++k)
            if (l.steps[k].question) asking += (asking.empty() ? "" : ", ") + std::to_string(k + 1);
        throw InputError(ErrorCode::BadArgument, d.answer ? "--answer" : "--attempt",
                         "step " + std::to_string(d.step) + " of " + l.file +
                             " asks no question; the steps with one are " +
                             (asking.empty() ? std::string("none") : asking));
    }
    if (d.attempt > 0 && !st.question->random)
        throw InputError(ErrorCode::BadArgument, "--attempt",
                         "the question of step " + std::to_string(d.step) + " of " + l.file +
                             " draws no random parameters, so it has only attempt 0");
    if (!d.answer) return;
    const course::QuestionInstance q = course::pose(l, d.step - 1, d.attempt);
    try {
        (void)course::grade(q, *d.answer, lang);
    } catch (const InputError& e) {
        throw InputError(ErrorCode::BadArgument, "--answer",
                         "step " + std::to_string(d.step) + ": " + e.message());
    }
}

std::string step_heading(const LessonSession& s, Language lang) {
    if (!s.lesson) return "";
    const course::Step& st = s.lesson->steps[s.step];
    std::string line =
        "step " + std::to_string(s.step + 1) + "/" + std::to_string(s.lesson->steps.size());
    if (!st.title.en.empty()) line += ": " + course::pick(lang, st.title);
    return line;
}

bool drive_step(LessonSession& s, const LessonDrive& d, PlayerUi& ui, Language lang,
                std::string* log) {
    if (!s.lesson || d.step == 0) return false;
    const course::Lesson& l = *s.lesson;
    const auto say = [&](const std::string& line) {
        if (log) *log += line + "\n";
    };
    const std::size_t target = std::min(d.step, l.steps.size()) - 1;
    if (s.step < target) {
        if (s.question && !s.answered) {  // answered as a student who knows would
            check_answer(s, course::answer_text(*s.question), lang);
            return true;
        }
        if (!next_step(s, ui))
            throw InputError(ErrorCode::BadArgument, "--lesson-step",
                             "cannot go on from step " + std::to_string(s.step + 1));
        say(step_heading(s, lang));
        return true;
    }
    if (s.step > target) return false;
    if (s.question && s.question->attempt != d.attempt) {
        pose_attempt(s, d.attempt, ui);
        say("attempt " + std::to_string(d.attempt) + ": " + course::pick(lang, s.question->prompt));
        return true;
    }
    if (d.answer && s.question && !s.feedback) {
        std::snprintf(s.answer.data(), s.answer.size(), "%s", d.answer->c_str());  // typed
        say(course::pick(lang, s.question->prompt));
        for (const std::string& line : check_answer(s, *d.answer, lang).lines) say(line);
        return true;
    }
    return false;
}

namespace {

const char* pick(Language lang, const char* ja, const char* en) {
    return lang == Language::English ? en : ja;
}

const ImVec4 kTitle{0.55f, 0.80f, 1.00f, 1.0f};  // the player's headings' colour
const ImVec4 kDim{0.62f, 0.62f, 0.66f, 1.0f};

ImVec4 colour_of(const std::array<float, 3>& c) {
    return {c[0], c[1], c[2], 1.0f};
}

// Text wrapped to the panel (text_wrap.h: never inside a number, between Japanese
// characters), each of its lines ('\n', as ja+en gives) on its own; with `hang`, a line's
// continuation indented under its first, so a derivation keeps its shape.
void wrapped(const std::string& text, const ImVec4& colour, bool hang = false) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = std::string_view(text).substr(start, end - start);
        const std::size_t lead = std::min(line.find_first_not_of(' '), line.size());
        const std::string indent(lead, ' '), more = hang ? indent + "  " : indent;
        const float width =
            std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(more.c_str()).x,
                     4.0f * ImGui::GetFontSize());
        const std::vector<std::string>& parts =
            frame_wrapped(line.substr(lead), width, Measure::Rounded);
        if (parts.empty()) ImGui::TextUnformatted("");
        for (std::size_t i = 0; i < parts.size(); ++i)
            ImGui::TextUnformatted(((i ? more : indent) + parts[i]).c_str());
        start = end + 1;
    }
    ImGui::PopStyleColor();
}

// The lesson picker: every lesson of the course with its progress ("2/4 answered").
template <class Guard>
void draw_picker(LessonSession& s, PlayerUi& player, Language lang, const Guard& guard) {
    if (s.course.empty()) return;
    const auto name = [&](const CourseEntry& e) {
        return e.file.stem().string().substr(0, 2) + "  " + course::pick(lang, e.lesson.title) +
               "  (" + course::summary(s.progress, e.lesson) + ")";
    };
    std::string current;
    for (const CourseEntry& e : s.course)
        if (e.lesson.id == s.lesson->id) current = name(e);
    ImGui::SetNextItemWidth(-1.0f);
    std::optional<std::filesystem::path> chosen;
    if (ImGui::BeginCombo("##lessons", current.c_str())) {
        for (const CourseEntry& e : s.course) {
            const bool open = e.lesson.id == s.lesson->id;
            if (ImGui::Selectable(name(e).c_str(), open) && !open) chosen = e.file;
        }
        ImGui::EndCombo();
    }
    if (chosen) guard([&] { switch_lesson(s, *chosen, player); });
}

// "Show the answer": the expected answer and the derivation, as a Check would give them.
std::vector<std::string> revealed_lines(const course::QuestionInstance& q, Language lang) {
    std::vector<std::string> out;
    out.push_back(pick(lang, "答え: ", "the answer: ") + course::answer_text(q));
    for (const std::string& line : course::grade(q, course::answer_text(q), lang).lines)
        out.push_back(line);
    return out;
}

}  // namespace

void draw_lesson(AppState& a) {
    LessonSession& s = a.lesson;
    PlayerUi& player = a.player;
    const Language lang = effective_language(a);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x * kLessonPanelShare, vp->WorkSize.y),
                             ImGuiCond_Always);
    ImGui::Begin("##lesson", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar);
    start_text_log(a);
    const ImVec4 text_colour = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    const auto guard = [&](auto&& f) {
        try {
            f();
        } catch (const std::exception& e) {
            s.message = e.what();
            std::fprintf(stderr, "shadelab app: %s\n", e.what());
        }
    };
    if (!s.lesson) {
        wrapped(pick(lang, "レッスンが開かれていません (shadelab app --lesson FILE)",
                     "No lesson is open (shadelab app --lesson FILE)"),
                text_colour);
        collect_text_log(a);
        ImGui::End();
        return;
    }
    sync_concealment(s, player);
    if (!s.course_read) load_course(s);
    draw_picker(s, player, lang, guard);
    const course::Lesson& l = *s.lesson;
    const course::Step& st = l.steps[s.step];
    wrapped(course::pick(lang, l.title), kTitle);
    ImGui::Text("%s %zu / %zu", pick(lang, "ステップ", "Step"), s.step + 1, l.steps.size());
    ImGui::Separator();
    if (!st.title.en.empty()) wrapped(course::pick(lang, st.title), kTitle);
    wrapped(course::pick(lang, st.narration), text_colour);
    ImGui::Separator();

    // The footer (Previous / Next, the count) stays in view below a long feedback, which
    // scrolls on its own.
    const ImGuiStyle& style = ImGui::GetStyle();
    const bool hint = s.question && !s.answered;
    const float footer_h = ImGui::GetFrameHeightWithSpacing() +
                           ImGui::GetTextLineHeightWithSpacing() *
                               (1.0f + (hint ? 1.0f : 0.0f) + (s.message.empty() ? 0 : 2)) +
                           style.ItemSpacing.y + 2.0f;
    if (s.question) {
        const course::QuestionInstance& q = *s.question;
        bool check = false;
        wrapped(course::pick(lang, q.prompt), text_colour);
        if (q.question.kind == course::QuestionKind::Choice) {
            for (std::size_t i = 0; i < q.choices.size(); ++i) {
                const std::string text = course::pick(lang, q.choices[i].label);
                if (ImGui::RadioButton((text + "##c" + std::to_string(i)).c_str(),
                                       std::string_view(s.answer.data()) == q.choices[i].id))
                    std::snprintf(s.answer.data(), s.answer.size(), "%s", q.choices[i].id.c_str());
            }
        } else {
            if (q.question.kind == course::QuestionKind::Pixel) {
                wrapped(
                    pick(lang, "x,y を入力するか、プレイヤーで画素を調べてから「調べた画素」",
                         "Type x,y, or inspect a pixel in the player, then \"Inspected pixel\""),
                    kDim);
                if (a.player.inspect_x >= 0 &&
                    ImGui::Button(pick(lang, "調べた画素", "Inspected pixel")))
                    std::snprintf(s.answer.data(), s.answer.size(), "%d,%d", a.player.inspect_x,
                                  a.player.inspect_y);
            }
            // Enter checks, as the button does; an edit clears the last refusal.
            if (ImGui::InputText("##answer", s.answer.data(), s.answer.size(),
                                 ImGuiInputTextFlags_EnterReturnsTrue))
                check = true;
            probe_item("answer");
            if (ImGui::IsItemEdited()) s.answer_error.clear();
            if (!s.answer_error.empty()) {
                ImGui::SameLine();
                ImGui::TextColored(colour_of(kFeedbackWrong), "%s", s.answer_error.c_str());
            }
        }
        if (ImGui::Button(pick(lang, "答え合わせ", "Check"))) check = true;
        if (check) press_check(s, player, lang);
        if (question_open(s)) {
            ImGui::SameLine();
            if (ImGui::Button(pick(lang, "答えを見る", "Show the answer")))
                reveal_answer(s, player);
        }
        if (can_draw_new_numbers(s)) {
            // Practise: attempt k + 1, new values from the seed (the N key does the same).
            ImGui::SameLine();
            if (ImGui::Button(pick(lang, "新しい数値 (N)", "New numbers (N)")))
                guard([&] { new_numbers(s, player); });
            ImGui::SameLine();
            ImGui::TextDisabled("%s %llu", pick(lang, "試行", "attempt"),
                                static_cast<unsigned long long>(s.question->attempt));
        }
        if (s.revealed && !s.feedback) {
            ImGui::BeginChild("feedback", ImVec2(0.0f, -footer_h), false);
            for (const std::string& line : revealed_lines(q, lang))
                wrapped(line, text_colour, true);
            ImGui::EndChild();
        }
        if (s.feedback) {
            // The verdict and the slip in the answer's colour; the expected value's
            // derivation after them in the text's.
            const ImVec4 verdict = colour_of(s.feedback->correct ? kFeedbackRight : kFeedbackWrong);
            const std::size_t coloured = 1 + (s.feedback->slip ? 1 : 0);
            ImGui::BeginChild("feedback", ImVec2(0.0f, -footer_h), false);
            for (std::size_t i = 0; i < s.feedback->lines.size(); ++i)
                wrapped(s.feedback->lines[i], i < coloured ? verdict : text_colour, true);
            ImGui::EndChild();
        }
        ImGui::Separator();
    }

    ImGui::BeginDisabled(s.step == 0);
    if (ImGui::Button(pick(lang, "\u2190 前へ", "\u2190 Previous")) ||
        (s.step > 0 && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp), false)))
        guard([&] { previous_step(s, player); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    const std::optional<std::filesystem::path> after = next_lesson(s);
    const bool last = s.step + 1 >= l.steps.size();
    if (last && after) {
        // At the end of a lesson, Next opens the next one of the course.
        const bool done = !s.question || s.answered;
        ImGui::BeginDisabled(!done);
        if (ImGui::Button(pick(lang, "次のレッスンへ \u2192", "Next lesson \u2192")) ||
            (done && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown), false)))
            guard([&] { switch_lesson(s, *after, player); });
        ImGui::EndDisabled();
    } else {
        ImGui::BeginDisabled(!can_advance(s));
        if (ImGui::Button(pick(lang, "次へ \u2192", "Next \u2192")) ||
            (can_advance(s) && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown), false)))
            guard([&] { next_step(s, player); });
        ImGui::EndDisabled();
    }
    if (!s.lesson) {
        collect_text_log(a);
        ImGui::End();
        return;
    }
    if (hint)
        wrapped(pick(lang, "答えると次のステップに進めます", "Answer the question to go on"), kDim);
    ImGui::Text("%s %s", pick(lang, "正解:", "Answered right:"),
                course::summary(s.progress, *s.lesson).c_str());
    if (!s.progress_problem.empty()) wrapped(s.progress_problem, colour_of(kFeedbackWrong));
    if (!s.message.empty()) wrapped(s.message, colour_of(kFeedbackWrong));
    collect_text_log(a);
    ImGui::End();
}

}  // namespace shadelab::app
