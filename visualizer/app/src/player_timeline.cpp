// The timeline under the canvas: the step buttons, play and its speed, the grain, the scrub
// bar over the whole render, and jumps to a triangle, a scanline or a pixel by number. Its
// controls flow onto more rows when the panel is narrow (flow, player_widgets.cpp), so none
// is cut; the height it took is kept for the next frame's layout. The presentation mode's
// thin bar is draw_timeline_bar.
#include <algorithm>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/error.h"

namespace shadelab::app::player_ui {

namespace {

float button_w(const std::string& text) {
    return ImGui::CalcTextSize(text.c_str(), nullptr, true).x +
           2.0f * ImGui::GetStyle().FramePadding.x;
}
// A widget of `w` with its label after it.
float labelled_w(float w, const std::string& text) {
    const float l = ImGui::CalcTextSize(text.c_str(), nullptr, true).x;
    return w + (l > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + l : 0.0f);
}

// The grain and the speed, then the jumps by number: on the timeline's rows, or (compact) in
// the popup of its "…" button.
void draw_grain_speed(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& st = ImGui::GetStyle();
    // A widget with its caption after it, or (when the two do not fit on a row) the caption
    // wrapped on a row of its own above the widget.
    const auto captioned = [&](const std::string& text, const char* id, float w) {
        const std::string caption = text + "###" + id;
        if (labelled_w(w, caption) <= row_width()) {
            flow(labelled_w(w, caption));
            return caption;
        }
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopTextWrapPos();
        probe_item("caption");
        return std::string("###") + id;
    };
    // As wide as the longest grain's name, so that the shown one is never cut.
    float names_w = 0.0f;
    for (int g = 0; g < kGrainCount; ++g)
        names_w =
            std::max(names_w, ImGui::CalcTextSize(label(grain_text(Grain(g)), lang).c_str()).x);
    const float grain_w =
        std::min(std::max(9.0f * fs, names_w + ImGui::GetFrameHeight() + 2.0f * st.FramePadding.x),
                 row_width());
    const std::string grain_caption = captioned(label(Text::GrainLabel, lang), "grain", grain_w);
    ImGui::SetNextItemWidth(grain_w);
    const std::string grain = label(grain_text(ui.grain), lang);
    if (ImGui::BeginCombo(grain_caption.c_str(), grain.c_str())) {
        for (int g = 0; g < kGrainCount; ++g) {
            const std::string name = label(grain_text(Grain(g)), lang) + " (" +
                                     std::to_string(p.grain_count(Grain(g))) + ")";
            if (ImGui::Selectable(name.c_str(), int(ui.grain) == g)) ui.grain = Grain(g);
        }
        ImGui::EndCombo();
    }
    probe_item("grain");
    const float speed_min = std::min(6.0f * fs, row_width());
    const std::string speed_caption = captioned(label(Text::Speed, lang), "speed", speed_min);
    const float caption_w = labelled_w(0.0f, speed_caption);
    ImGui::SetNextItemWidth(std::max(
        speed_min, std::min(ImGui::GetContentRegionAvail().x - caption_w - st.ItemInnerSpacing.x,
                            14.0f * fs)));
    ImGui::SliderFloat(speed_caption.c_str(), &ui.speed, 0.5f, 200000.0f, "%.1f",
                       ImGuiSliderFlags_Logarithmic);
    probe_item("speed");
}

void draw_jumps(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& st = ImGui::GetStyle();
    // Jumps by number: each field with its button, kept together.
    const float field = 3.5f * fs;
    const auto jump = [&](const std::string& what) {
        try {
            seek_by_text(p, what);
            ui.message.clear();
        } catch (const InputError& e) {
            ui.message = e.what();
        }
    };
    const std::string to_tri =
        fit_caption(label(Text::JumpTriangle, lang), row_width()) + "###gotri";
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jt", &ui.jump_triangle, 0);
    probe_item("jump triangle field");
    flow(button_w(to_tri));
    if (ImGui::Button(to_tri.c_str()))
        jump("triangle " + std::to_string(ui.jump_triangle) + " of object " +
             std::to_string(p.current_name().object));
    probe_item("to triangle");
    const std::string to_scan =
        fit_caption(label(Text::JumpScanline, lang), row_width() - field - st.ItemSpacing.x) +
        "###goscan";
    flow(field + st.ItemSpacing.x + button_w(to_scan));
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jy", &ui.jump_y, 0);
    probe_item("jump scanline field");
    ImGui::SameLine();
    if (ImGui::Button(to_scan.c_str())) {
        // Row y of the current triangle when it crosses it, else the first at that row.
        const StepPlace at = p.place();
        std::optional<std::uint32_t> s;
        if (at.triangle != kNone) s = seek_scanline(p.trace(), at.triangle, ui.jump_y);
        if (s)
            p.seek(*p.step_of({RecordKind::Scanlines, *s}));
        else
            jump("scanline " + std::to_string(ui.jump_y) + " of object " +
                 std::to_string(p.current_name().object));
    }
    probe_item("to scanline");
    const std::string to_pixel =
        fit_caption(label(Text::JumpPixel, lang), row_width() - 2.0f * (field + st.ItemSpacing.x)) +
        "###gopix";
    flow(2.0f * field + 2.0f * st.ItemSpacing.x + button_w(to_pixel));
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jx", &ui.jump_x, 0);
    probe_item("jump pixel x field");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jpy", &ui.jump_py, 0);
    probe_item("jump pixel y field");
    ImGui::SameLine();
    if (ImGui::Button(to_pixel.c_str()))
        jump("pixel " + std::to_string(ui.jump_x) + "," + std::to_string(ui.jump_py));
    probe_item("to pixel");
}

}  // namespace

void draw_timeline(PlayerUi& ui, Language lang, bool compact) {
    Player& p = *ui.player;
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& st = ImGui::GetStyle();
    const auto key = [&](Shortcut k) { player_shortcut(ui, int(k)); };
    const float start_y = ImGui::GetCursorPosY();
    // The step buttons, as one group that wraps only when the panel cannot hold it.
    const std::string play =
        (ui.playing ? label(Text::Pause, lang) : label(Text::Play, lang)) + "###play";
    const float play_w = std::max(
        {7.0f * fs, button_w(label(Text::Pause, lang)), button_w(label(Text::Play, lang))});
    const struct {
        const char* text;
        Shortcut k;
    } steps[] = {{"|<", Shortcut::First},        {"<<", Shortcut::CoarserBack},
                 {" < ", Shortcut::StepBack},    {nullptr, Shortcut::PlayPause},
                 {" > ", Shortcut::StepForward}, {">>", Shortcut::CoarserForward},
                 {">|", Shortcut::Last}};
    bool first = true;
    for (const auto& b : steps) {
        const float w = b.text ? button_w(b.text) : play_w;
        if (!first) flow(w);
        first = false;
        if (b.text ? ImGui::Button(b.text) : ImGui::Button(play.c_str(), ImVec2(play_w, 0)))
            key(b.k);
        probe_item(b.text ? b.text : "play");
    }
    if (compact) {
        flow(button_w("\u2026"));
        if (ImGui::Button("\u2026###more")) ImGui::OpenPopup("###timeline_more");
        probe_item("timeline more");
        ImGui::SetNextWindowSize(
            ImVec2(std::min(ImGui::GetMainViewport()->WorkSize.x * 0.9f, 32.0f * fs), 0.0f));
        if (ImGui::BeginPopup("###timeline_more")) {
            draw_grain_speed(ui, lang);
            draw_jumps(ui, lang);
            ImGui::EndPopup();
        }
    } else {
        draw_grain_speed(ui, lang);
    }
    // The scrub bar over the whole render.
    std::uint64_t k = p.step_index();
    const std::uint64_t lo = 0, hi = p.step_count() ? p.step_count() - 1 : 0;
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderScalar("###scrub", ImGuiDataType_U64, &k, &lo, &hi,
                            (label(Text::StepLabel, lang) + " %llu").c_str()))
        p.seek(k);
    probe_item("scrub");
    if (!compact) draw_jumps(ui, lang);
    // What the rows took, for the next frame's split between the canvas and the timeline.
    ui.timeline_h = ImGui::GetCursorPosY() - start_y - st.ItemSpacing.y + 2.0f * st.WindowPadding.y;
}

// The presentation mode's timeline: the step buttons and the scrub bar on one thin row.
void draw_timeline_bar(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    const auto key = [&](Shortcut k) { player_shortcut(ui, int(k)); };
    const struct {
        const char* text;
        Shortcut k;
    } steps[] = {{"|<", Shortcut::First},
                 {" < ", Shortcut::StepBack},
                 {nullptr, Shortcut::PlayPause},
                 {" > ", Shortcut::StepForward},
                 {">|", Shortcut::Last}};
    for (const auto& b : steps) {
        const std::string text =
            b.text ? std::string(b.text)
                   : (ui.playing ? label(Text::Pause, lang) : label(Text::Play, lang)) + "###play";
        if (ImGui::Button(text.c_str())) key(b.k);
        probe_item(b.text ? b.text : "play");
        ImGui::SameLine();
    }
    std::uint64_t k = p.step_index();
    const std::uint64_t lo = 0, hi = p.step_count() ? p.step_count() - 1 : 0;
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderScalar("###scrub", ImGuiDataType_U64, &k, &lo, &hi, "%llu")) p.seek(k);
    probe_item("scrub");
}

}  // namespace shadelab::app::player_ui
