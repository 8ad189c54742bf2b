// The lesson panel (lesson_panel.h): the model over Player, then the ImGui window.
#include "shadelab/app/lesson_panel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "shadelab/app/app.h"
#include "shadelab/error.h"

namespace shadelab::app {

lessons::Lang lesson_lang(Language lang) {
    switch (lang) {
        case Language::English:
            return lessons::Lang::English;
        case Language::Japanese:
            return lessons::Lang::Japanese;
        case Language::JapaneseEnglish:
            break;
    }
    return lessons::Lang::JapaneseEnglish;
}

void open_lesson(LessonSession& s, const std::filesystem::path& file, Player& player,
                 const std::filesystem::path& progress_path) {
    LessonSession next;
    next.lesson = lessons::load_lesson(file);
    next.progress_path = progress_path;
    if (!progress_path.empty()) next.progress = lessons::read_progress(progress_path);
    // Resume where the student was: every step up to the one reached is revealed.
    if (auto it = next.progress.lessons.find(next.lesson->id); it != next.progress.lessons.end())
        next.reached = std::min(it->second.step, next.lesson->steps.size() - 1);
    s = std::move(next);
    go_to_step(s, s.reached, player);
}

void go_to_step(LessonSession& s, std::size_t k, Player& player) {
    if (!s.lesson || s.lesson->steps.empty()) return;
    k = std::min({k, s.reached, s.lesson->steps.size() - 1});
    const lessons::Lesson& l = *s.lesson;
    const lessons::Step& st = l.steps[k];
    lessons::StepState state = lessons::state_at(l, k);
    player.settings().shading = state.options.shading;
    player.settings().width = state.options.width;
    player.settings().height = state.options.height;
    player.settings().shadows = state.options.shadows;
    player.open_scene(std::move(state.scene), l.scene_label);
    if (st.target) player.seek_to(*st.target);
    s.step = k;
    s.question.reset();
    s.feedback.reset();
    s.answer.fill('\0');
    s.answered = false;
    if (st.question) {
        s.question = lessons::pose(l, k);
        // A question answered right before (the progress file) need not be answered again.
        if (auto it = s.progress.lessons.find(l.id); it != s.progress.lessons.end())
            s.answered = it->second.answered.count(k) > 0;
    }
    lessons::record(s.progress, l, k, false);
    if (!s.progress_path.empty()) lessons::write_progress(s.progress_path, s.progress);
}

bool can_advance(const LessonSession& s) {
    if (!s.lesson || s.step + 1 >= s.lesson->steps.size()) return false;
    return !s.question || s.answered;
}

bool next_step(LessonSession& s, Player& player) {
    if (!can_advance(s)) return false;
    s.reached = std::max(s.reached, s.step + 1);
    go_to_step(s, s.step + 1, player);
    return true;
}

bool previous_step(LessonSession& s, Player& player) {
    if (!s.lesson || s.step == 0) return false;
    go_to_step(s, s.step - 1, player);
    return true;
}

const lessons::Feedback& check_answer(LessonSession& s, std::string_view answer, Language lang) {
    if (!s.question)
        throw InputError(ErrorCode::BadArgument, "lesson", "this step asks no question");
    s.feedback = lessons::grade(*s.question, answer, lesson_lang(lang));
    s.answered = true;
    lessons::record(s.progress, *s.lesson, s.step, s.feedback->correct);
    if (!s.progress_path.empty()) lessons::write_progress(s.progress_path, s.progress);
    return *s.feedback;
}

namespace {

const char* pick(Language lang, const char* ja, const char* en) {
    return lang == Language::English ? en : ja;
}

}  // namespace

void draw_lesson(AppState& a) {
    LessonSession& s = a.lesson;
    Player& player = *a.player.player;
    const Language lang = effective_language(a);
    const lessons::Lang ll = lesson_lang(lang);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x * kLessonPanelShare, vp->WorkSize.y),
                             ImGuiCond_Always);
    ImGui::Begin("##lesson", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoTitleBar);
    const auto guard = [&](auto&& f) {
        try {
            f();
        } catch (const std::exception& e) {
            s.message = e.what();
            std::fprintf(stderr, "shadelab app: %s\n", e.what());
        }
    };
    if (!s.lesson) {
        ImGui::TextWrapped("%s",
                           pick(lang, "レッスンが開かれていません (shadelab app --lesson FILE)",
                                "No lesson is open (shadelab app --lesson FILE)"));
        ImGui::End();
        return;
    }
    const lessons::Lesson& l = *s.lesson;
    const lessons::Step& st = l.steps[s.step];
    ImGui::TextWrapped("%s", lessons::in_language(l.title, ll).c_str());
    ImGui::Text("%s %zu / %zu", pick(lang, "ステップ", "Step"), s.step + 1, l.steps.size());
    ImGui::Separator();
    if (!st.title.en.empty()) ImGui::TextWrapped("%s", lessons::in_language(st.title, ll).c_str());
    ImGui::TextWrapped("%s", lessons::in_language(st.narration, ll).c_str());
    ImGui::Separator();

    if (s.question) {
        const lessons::QuestionInstance& q = *s.question;
        ImGui::TextWrapped("%s", lessons::in_language(q.prompt, ll).c_str());
        if (q.question.kind == lessons::QuestionKind::Choice) {
            for (std::size_t i = 0; i < q.choices.size(); ++i) {
                const std::string text = lessons::in_language(q.choices[i].label, ll);
                if (ImGui::RadioButton((text + "##c" + std::to_string(i)).c_str(),
                                       std::string_view(s.answer.data()) == q.choices[i].id))
                    std::snprintf(s.answer.data(), s.answer.size(), "%s", q.choices[i].id.c_str());
            }
        } else {
            if (q.question.kind == lessons::QuestionKind::Pixel) {
                ImGui::TextWrapped(
                    "%s",
                    pick(lang, "x,y を入力するか、プレイヤーで画素を調べてから「調べた画素」",
                         "Type x,y, or inspect a pixel in the player, then \"Inspected pixel\""));
                if (a.player.inspect_x >= 0 &&
                    ImGui::Button(pick(lang, "調べた画素", "Inspected pixel")))
                    std::snprintf(s.answer.data(), s.answer.size(), "%d,%d", a.player.inspect_x,
                                  a.player.inspect_y);
            }
            ImGui::InputText("##answer", s.answer.data(), s.answer.size());
        }
        if (ImGui::Button(pick(lang, "答え合わせ", "Check")))
            guard([&] { check_answer(s, s.answer.data(), lang); });
        if (s.feedback) {
            const ImVec4 colour = s.feedback->correct ? ImVec4(0.5f, 0.9f, 0.5f, 1.0f)
                                                      : ImVec4(1.0f, 0.6f, 0.4f, 1.0f);
            ImGui::PushStyleColor(ImGuiCol_Text, colour);
            for (const std::string& line : s.feedback->lines)
                ImGui::TextWrapped("%s", line.c_str());
            ImGui::PopStyleColor();
        }
        ImGui::Separator();
    }

    ImGui::BeginDisabled(s.step == 0);
    if (ImGui::Button(pick(lang, "\u2190 前へ", "\u2190 Previous")) ||
        (s.step > 0 && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp), false)))
        guard([&] { previous_step(s, player); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!can_advance(s));
    if (ImGui::Button(pick(lang, "次へ \u2192", "Next \u2192")) ||
        (can_advance(s) && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown), false)))
        guard([&] { next_step(s, player); });
    ImGui::EndDisabled();
    if (s.question && !s.answered)
        ImGui::TextWrapped(
            "%s", pick(lang, "答えると次のステップに進めます", "Answer the question to go on"));
    ImGui::Text("%s %s", pick(lang, "正解:", "Answered right:"),
                lessons::summary(s.progress, l).c_str());
    if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
    ImGui::End();
}

}  // namespace shadelab::app
