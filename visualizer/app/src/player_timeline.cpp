// The timeline under the canvas: the step buttons, play and its speed, the grain, the scrub
// bar over the whole render, and jumps to a triangle, a scanline or a pixel by number.
#include <algorithm>

#include "player_ui.h"
#include "shadelab/error.h"

namespace shadelab::app::player_ui {

void draw_timeline(PlayerUi& ui, Language lang) {
    Player& p = *ui.player;
    const auto key = [&](Shortcut k) { player_shortcut(ui, int(k)); };
    if (ImGui::Button("|<")) key(Shortcut::First);
    ImGui::SameLine();
    if (ImGui::Button("<<")) key(Shortcut::CoarserBack);
    ImGui::SameLine();
    if (ImGui::Button(" < ")) key(Shortcut::StepBack);
    ImGui::SameLine();
    const std::string play =
        (ui.playing ? label(Text::Pause, lang) : label(Text::Play, lang)) + "###play";
    if (ImGui::Button(play.c_str(), ImVec2(7.0f * ImGui::GetFontSize(), 0)))
        key(Shortcut::PlayPause);
    ImGui::SameLine();
    if (ImGui::Button(" > ")) key(Shortcut::StepForward);
    ImGui::SameLine();
    if (ImGui::Button(">>")) key(Shortcut::CoarserForward);
    ImGui::SameLine();
    if (ImGui::Button(">|")) key(Shortcut::Last);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(9.0f * ImGui::GetFontSize());
    const std::string grain = label(grain_text(ui.grain), lang);
    if (ImGui::BeginCombo((label(Text::GrainLabel, lang) + "###grain").c_str(), grain.c_str())) {
        for (int g = 0; g < kGrainCount; ++g) {
            const std::string name = label(grain_text(Grain(g)), lang) + " (" +
                                     std::to_string(p.grain_count(Grain(g))) + ")";
            if (ImGui::Selectable(name.c_str(), int(ui.grain) == g)) ui.grain = Grain(g);
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(
        std::max(6.0f * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x * 0.5f));
    ImGui::SliderFloat((label(Text::Speed, lang) + "###speed").c_str(), &ui.speed, 0.5f, 200000.0f,
                       "%.1f", ImGuiSliderFlags_Logarithmic);
    // The scrub bar over the whole render.
    std::uint64_t k = p.step_index();
    const std::uint64_t lo = 0, hi = p.step_count() ? p.step_count() - 1 : 0;
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderScalar("###scrub", ImGuiDataType_U64, &k, &lo, &hi,
                            (label(Text::StepLabel, lang) + " %llu").c_str()))
        p.seek(k);
    // Jumps by number.
    const float field = 3.5f * ImGui::GetFontSize();
    const auto jump = [&](const std::string& what) {
        try {
            seek_by_text(p, what);
            ui.message.clear();
        } catch (const InputError& e) {
            ui.message = e.what();
        }
    };
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jt", &ui.jump_triangle, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpTriangle, lang) + "###gotri").c_str()))
        jump("triangle " + std::to_string(ui.jump_triangle) + " of object " +
             std::to_string(p.current_name().object));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jy", &ui.jump_y, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpScanline, lang) + "###goscan").c_str())) {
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
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jx", &ui.jump_x, 0);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::InputInt("###jpy", &ui.jump_py, 0);
    ImGui::SameLine();
    if (ImGui::Button((label(Text::JumpPixel, lang) + "###gopix").c_str()))
        jump("pixel " + std::to_string(ui.jump_x) + "," + std::to_string(ui.jump_py));
}

}  // namespace shadelab::app::player_ui
