// The step-through player's window: opening files (alone or side by side), play, and the
// layout that calls the panels in order (player_ui.h) — the canvas or the pair or the
// comparison over the timeline on the left; the formula, the algorithm and the views' tabs
// on the right. The state at step k is the Player's (player.h), never a copy of the trace.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"

namespace shadelab::app {

using namespace player_ui;  // the panels and their colours

// --- [SECTION] the window ------------------------------------------------------------------
bool open_in_player(AppState& s, const std::string& file) {
    try {
        keep_bookmarks(s.player);
        s.player.player->open_file(file);
        s.player.pair.reset();  // another file: no longer side by side
        s.player.message.clear();
        s.player.playing = false;
        s.player.inspect_x = s.player.inspect_y = -1;
        s.player.zoom = 0.0f;
        s.player.pan_x = s.player.pan_y = -1.0f;
        s.tab = Tab::Player;
        open_bookmarks_of(s.player, file);
        return true;
    } catch (const std::exception& e) {  // InputError, or no memory for a huge trace
        s.player.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
        s.tab = Tab::Player;
        return false;
    }
}

bool open_side_by_side(AppState& s, const std::string& reference, const std::string& student,
                       const std::string& reference_label, const std::string& student_label,
                       PairRole role) {
    PlayerUi& ui = s.player;
    const auto fail = [&](const std::string& why) {
        ui.message = why;
        std::fprintf(stderr, "shadelab app: %s\n", why.c_str());
        return false;
    };
    s.tab = Tab::Player;
    auto left = std::make_shared<Player>(), right = std::make_shared<Player>();
    try {
        left->open_file(reference, reference_label);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    ui.player = left;  // the reference, alone until the other side opens too
    ui.pair.reset();
    keep_bookmarks(ui);
    ui.bookmarks = BookmarkList{};  // kept for a file opened alone
    ui.playing = false;
    ui.inspect_x = ui.inspect_y = -1;
    ui.zoom = 0.0f;
    ui.pan_x = ui.pan_y = -1.0f;
    ui.message.clear();
    try {
        right->open_file(student, student_label);
        auto pair = std::make_shared<SideBySide>();
        pair->open(left, right, role);
        ui.pair = std::move(pair);
        ui.mark_differences = role == PairRole::Graded;  // compared: the tint when asked for
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return true;
}

void advance_player(AppState& s, double dt) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    if (!ui.playing || p.empty()) return;
    ui.carry += std::min(dt, 0.1) * double(ui.speed);  // a stalled frame does not owe a burst
    int steps = int(std::min(ui.carry, 1e6));
    ui.carry -= steps;
    // Pixels at high speed: jump straight to the n-th next pixel record.
    if (ui.grain == Grain::Pixel && steps > 1) {
        const Step now = p.current();
        if (now.kind == Grain::Pixel) {
            const std::uint64_t to = std::uint64_t(now.record) + std::uint64_t(steps);
            if (to < p.trace().pixels.size()) {
                p.seek(*p.step_of({RecordKind::Pixels, std::uint32_t(to)}));
                return;
            }
        }
    }
    for (; steps > 0; --steps)
        if (!p.step(ui.grain, +1)) {
            ui.playing = false;
            break;
        }
    if (ui.pair && ui.pair->active()) ui.pair->follow();
}

void draw_player(AppState& s) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const Language lang = effective_language(s);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImVec2 pos = vp->WorkPos, size = vp->WorkSize;
    if (s.lesson.lesson && !s.view.present) {  // a lesson: its panel left, the player beside it
        const float lesson_width = vp->WorkSize.x * kLessonPanelShare;
        pos.x += lesson_width;
        size.x -= lesson_width;
    }
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    // No background: the frame is cleared to its colour (gpu_opengl.h clear_frame).
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
    ImGui::Begin("###player", nullptr, flags);
    ImGui::PopStyleColor();
    start_text_log(s);
    if (ui.pair && !ui.pair->active()) ui.pair.reset();
    if (ui.pair) ui.pair->follow();  // the student's side to the reference's step
    if (ui.retrace_requested) {
        ui.retrace_requested = false;
        try {
            p.retrace();
            ui.message.clear();
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    if (s.view.present && !p.empty() && p.step_count() > 0) {
        draw_presentation(s, lang);
        draw_open_dialog(s, lang);
        collect_text_log(s);
        ImGui::End();
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, kHeading);
    ImGui::TextUnformatted(label(Text::PlayerTitle, lang).c_str());
    ImGui::PopStyleColor();
    probe_item("player title");
    if (!p.empty()) {  // wrapped to the window: a long path is never cut
        char line[160];
        std::snprintf(line, sizeof line, " · %d×%d · %llu steps · %.1f MB%s", p.width(), p.height(),
                      static_cast<unsigned long long>(p.step_count()),
                      double(p.trace().byte_size()) / 1e6,
                      p.trace().header.truncated ? " · truncated" : "");
        const std::string text = "  " + p.label() + line;
        // Beside the title when it fits there, else on the lines under it.
        const float rest = ImGui::GetContentRegionMax().x - ImGui::GetItemRectMax().x +
                           ImGui::GetWindowPos().x - ImGui::GetStyle().ItemSpacing.x;
        if (ImGui::CalcTextSize(text.c_str()).x <= rest) ImGui::SameLine();
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kDimText, "%s", text.c_str());
        ImGui::PopTextWrapPos();
        probe_item("player file line");
    }
    if (!s.font_message.empty()) ImGui::TextColored(kDimText, "%s", s.font_message.c_str());
    if (!ui.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kError);
        ImGui::TextWrapped("%s", ui.message.c_str());
        ImGui::PopStyleColor();
        ImGui::SameLine();
        if (ImGui::SmallButton("×###dismiss")) ui.message.clear();
    }
    if (p.empty() || p.step_count() == 0) {
        ImGui::TextUnformatted(label(Text::NothingOpen, lang).c_str());
        if (ImGui::Button((label(Text::MenuOpen, lang) + "###open_empty").c_str()))
            ui.open_dialog = true;
        draw_open_dialog(s, lang);
        collect_text_log(s);
        ImGui::End();
        return;
    }
    if (p.trace().header.truncated)
        ImGui::TextColored(kError, "%s", label(Text::TruncatedTrace, lang).c_str());
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& style = ImGui::GetStyle();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    // The timeline as tall as its rows took last frame (they wrap when narrow); the left
    // column as wide as the image needs to fill the canvas's height, within 40–60 %.
    const float timeline_h = ui.timeline_h > 0.0f ? ui.timeline_h
                                                  : 3.0f * ImGui::GetFrameHeightWithSpacing() +
                                                        2.0f * style.WindowPadding.y;
    // (The column's width from a fixed estimate of the timeline, so that the timeline's own
    // rows, which depend on that width, do not move it.)
    const float canvas_h0 = avail.y - 3.0f * ImGui::GetFrameHeightWithSpacing() -
                            2.0f * style.WindowPadding.y - style.ItemSpacing.y;
    const float image_w = ui.pair ? 2.0f * float(p.width()) : float(p.width());
    const float wanted =
        canvas_h0 * image_w / float(std::max(p.height(), 1)) + 2.0f * style.WindowPadding.x;
    const float left_w = std::floor(std::clamp(wanted, avail.x * 0.4f, avail.x * 0.6f));
    ImGui::BeginChild("left", ImVec2(left_w, 0.0f), false);
    const float column_h = ImGui::GetContentRegionAvail().y;
    const float canvas_h = std::max(column_h - timeline_h - style.ItemSpacing.y, 4.0f * fs);
    if (ui.pair)
        draw_pair(ui, lang, ImVec2(0.0f, canvas_h));
    else if (ui.view == PlayerView::Compare)
        draw_compare(ui, lang, ImVec2(0.0f, canvas_h));
    else
        draw_canvas(ui, lang, ImVec2(0.0f, canvas_h));
    ImGui::BeginChild("timeline", ImVec2(0.0f, 0.0f), true);
    // Compact when every control on its rows would take over 40 % of the column (measured at
    // this column width and text size; a new size is tried in full first).
    const bool measured = ui.timeline_full_w == left_w && ui.timeline_full_fs == fs;
    const bool compact = measured && ui.timeline_full_h > 0.4f * column_h;
    draw_timeline(ui, lang, compact);
    if (!compact) {
        ui.timeline_full_h = ui.timeline_h;
        ui.timeline_full_w = left_w;
        ui.timeline_full_fs = fs;
    }
    ImGui::EndChild();
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("right", ImVec2(0.0f, 0.0f), false);
    const float right_h = ImGui::GetContentRegionAvail().y;
    const bool big_view = ui.view == PlayerView::Normals || ui.view == PlayerView::Lighting;
    float algo_h = std::min(
        big_view || ui.pair ? right_h * 0.2f : right_h * 0.3f,
        (algorithm_lines(current_mode(p)).size() + 2.6f) * ImGui::GetTextLineHeightWithSpacing());
    float formula_h = std::max(right_h * (ui.pair ? 0.55f : big_view ? 0.32f : 0.40f), 8.0f * fs);
    // The side views keep their tabs and a few lines: the formula and the algorithm give way.
    const float views_h =
        (ui.views_bar_h > 0.0f ? ui.views_bar_h : ImGui::GetFrameHeightWithSpacing()) +
        5.0f * ImGui::GetTextLineHeightWithSpacing();
    const float room = right_h - views_h - 2.0f * style.ItemSpacing.y;
    if (formula_h + algo_h > room) {
        const float k = std::max(room, 4.0f * fs) / (formula_h + algo_h);
        formula_h = std::floor(formula_h * k);
        algo_h = std::floor(algo_h * k);
    }
    if (ui.pair)
        draw_pair_formula(ui, lang, ImVec2(0.0f, formula_h));
    else
        draw_formula(ui, lang, ImVec2(0.0f, formula_h));
    draw_algorithm(ui, lang, ImVec2(0.0f, algo_h));
    // The side views' tabs; when their names do not fit on one row of tabs, buttons that wrap
    // instead (a tab bar would cut the names to "画…").
    const struct {
        PlayerView v;
        Text name;
    } tabs[] = {{PlayerView::Inspector, Text::Inspector},
                {PlayerView::Parameters, Text::Parameters},
                {PlayerView::Normals, Text::NormalsView},
                {PlayerView::Lighting, Text::LightingView},
                {PlayerView::Compare, Text::Compare}};
    const auto tabs_width = [&](Language l) {
        float sum = 0.0f;
        for (const auto& tab : tabs)
            sum += ImGui::CalcTextSize(label(tab.name, l).c_str()).x + 2.0f * style.FramePadding.x +
                   style.ItemInnerSpacing.x;
        return sum + 2.0f * fs;
    };
    const float row = ImGui::GetContentRegionAvail().x;
    const bool as_buttons = tabs_width(lang) > row;
    // Buttons over more than two rows in both languages: their names in Japanese alone.
    const Language tab_lang =
        as_buttons && lang == Language::JapaneseEnglish && tabs_width(lang) > 2.0f * row
            ? Language::Japanese
            : lang;
    const float bar_top = ImGui::GetCursorPosY();
    if (as_buttons) {
        bool first = true;
        for (const auto& tab : tabs) {
            const std::string text = fit_caption(label(tab.name, tab_lang), row);
            const std::string name = text + "###viewb" + std::to_string(int(tab.v));
            if (!first) flow(ImGui::CalcTextSize(text.c_str()).x + 2.0f * style.FramePadding.x);
            first = false;
            const bool on = ui.view == tab.v;
            if (on) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_TabActive]);
            if (ImGui::Button(name.c_str())) ui.view = tab.v;
            if (on) ImGui::PopStyleColor();
            probe_item(("view " + text).c_str());
        }
        ui.view_requested = false;
        ImGui::Separator();
        ui.views_bar_h = ImGui::GetCursorPosY() - bar_top;
        draw_side_view(ui, lang, ui.view);
    } else if (ImGui::BeginTabBar("views")) {
        for (const auto& tab : tabs) {
            const ImGuiTabItemFlags f =
                ui.view_requested && ui.view == tab.v ? ImGuiTabItemFlags_SetSelected : 0;
            const std::string text = label(tab.name, lang);
            const std::string name = text + "###view" + std::to_string(int(tab.v));
            const bool open = ImGui::BeginTabItem(name.c_str(), nullptr, f);
            probe_item(("view " + text).c_str(),
                       ImGui::CalcTextSize(text.c_str()).x + 2.0f * style.FramePadding.x);
            if (open) {
                ui.views_bar_h = ImGui::GetCursorPosY() - bar_top;
                if (!ui.view_requested) ui.view = tab.v;
                draw_side_view(ui, lang, tab.v);
                ImGui::EndTabItem();
            }
        }
        ui.view_requested = false;
        ImGui::EndTabBar();
    }
    ImGui::EndChild();
    draw_open_dialog(s, lang);
    collect_text_log(s);
    ImGui::End();
}

namespace player_ui {

// The side view `v` under its tab or button, in a child of its own that scrolls.
void draw_side_view(PlayerUi& ui, Language lang, PlayerView v) {
    const ImVec2 room = ImGui::GetContentRegionAvail();
    ImGui::BeginChild("view", ImVec2(0, 0), false);
    switch (v) {
        case PlayerView::Inspector:
            draw_inspector(ui, lang);
            break;
        case PlayerView::Parameters:
            draw_parameters(ui, lang);
            break;
        case PlayerView::Normals:
            draw_normals(
                ui, lang,
                ImVec2(0.0f,
                       std::max(room.y - 3.0f * ImGui::GetTextLineHeightWithSpacing(), 60.0f)));
            break;
        case PlayerView::Lighting:
            draw_lighting(ui, lang, room);
            break;
        case PlayerView::Compare:
            ImGui::TextWrapped("%s", label(Text::CompareRow, lang).c_str());
            break;
    }
    ImGui::EndChild();
}

}  // namespace player_ui

}  // namespace shadelab::app
