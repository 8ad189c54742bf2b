// The formula panel (the current step's derivation) and the algorithm panel (the shading
// mode's procedure, its current line highlighted); their texts come from player_panel.cpp.
#include <algorithm>
#include <string>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/formula.h"

namespace shadelab::app::player_ui {

void draw_formula(PlayerUi& ui, Language lang, ImVec2 size, bool focus_only) {
    const Player& p = *ui.player;
    ImGui::BeginChild(focus_only ? "formula_focus" : "formula", size, true);
    if (!focus_only) heading(label(Text::FormulaPanel, lang));
    if (ui.formula_k != p.step_index() || ui.formula_generation != p.generation() ||
        ui.formula_lang != lang) {
        const course::Concealment* hide = ui.conceal ? &*ui.conceal : nullptr;
        ui.formula_text = formula_panel_text(p, lang, hide);
        ui.formula_focus = formula_focus_line(p, lang, hide);
        ui.formula_k = p.step_index();
        ui.formula_generation = p.generation();
        ui.formula_lang = lang;
        ImGui::SetScrollY(0.0f);  // a new step opens at its own line
    }
    const std::size_t focus = std::min(ui.formula_focus, ui.formula_text.size());
    const auto line = [&](std::size_t i) {
        const auto& [formula, text] = ui.formula_text[i];
        wrapped_line(text, i == 0 ? kHighlight : formula ? ImVec4(1, 1, 1, 1) : kDimText);
    };
    if (!ui.formula_text.empty() && !focus_only) line(0);  // presenting, the title says it
    // The lines before the step's own folded under one heading, closed unless opened.
    if (focus > 1 && !focus_only) {
        const std::string fold =
            label(Text::EarlierLines, lang) + " (" + std::to_string(focus - 1) + ")###earlier";
        if (ImGui::TreeNode(fold.c_str())) {
            for (std::size_t i = 1; i < focus; ++i) line(i);
            ImGui::TreePop();
        }
    }
    for (std::size_t i = std::max<std::size_t>(focus, 1); i < ui.formula_text.size(); ++i) {
        line(i);
        if (i == focus) probe_item("formula focus line");  // where the panel opens (tests)
    }
    ImGui::EndChild();
}

void draw_algorithm(PlayerUi& ui, Language lang, ImVec2 size) {
    const Player& p = *ui.player;
    ImGui::BeginChild("algorithm", size, true);
    const ShadingMode mode = current_mode(p);
    heading(label(Text::AlgorithmPanel, lang) + " · " + std::string(to_string(mode)));
    const Grain now = p.current().kind;
    const int current = algorithm_current_line(mode, now);
    const auto& lines = algorithm_lines(mode);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const AlgorithmLine& l = lines[i];
        std::string text(std::size_t(2 * l.indent), ' ');
        const std::string words = lang == Language::English ? l.en : l.ja;
        if (!words.empty()) text += words;
        if (l.formula) text += (words.empty() ? "" : "  ") + formula_text(*l.formula);
        const bool on = l.grain == now;
        // The highlight goes under the text: drawn on the lower channel after the text.
        dl->ChannelsSplit(2);
        dl->ChannelsSetCurrent(1);
        ImGui::BeginGroup();
        wrapped_line(text, on ? kHighlight : ImVec4(0.85f, 0.85f, 0.85f, 1));
        ImGui::EndGroup();
        if (on) {
            dl->ChannelsSetCurrent(0);
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            dl->AddRectFilled(
                ImVec2(a.x - 4, a.y), ImVec2(b.x + 6, b.y),
                int(i) == current ? IM_COL32(120, 90, 10, 255) : IM_COL32(70, 55, 10, 255));
        }
        dl->ChannelsMerge();
        if (int(i) == current && ui.algorithm_grain != int(now)) {  // keep the line in view
            ImGui::SetScrollHereY(0.4f);
            ui.algorithm_grain = int(now);
        }
    }
    ImGui::EndChild();
}

}  // namespace shadelab::app::player_ui
