// Presentation mode (P, --present): for a lecture hall, the canvas and the current step's
// own formula lines, large, in one language (Japanese when the view shows both), over a thin
// bar of step buttons and the scrub bar. No menu and no side views: the keys (Page Down /
// Page Up from a clicker, the arrows, Space, Z, Esc) and the bar reach everything shown.
#include <algorithm>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"

namespace shadelab::app::player_ui {

void draw_presentation(AppState& s, Language view_lang) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const Language lang = view_lang == Language::JapaneseEnglish ? Language::Japanese : view_lang;
    const ImGuiStyle& st = ImGui::GetStyle();
    // The step's name, with the way out at the right.
    const std::string leave = "\u00d7###leave";
    const float leave_w = ImGui::CalcTextSize("\u00d7").x + 2.0f * st.FramePadding.x;
    ImGui::PushTextWrapPos(ImGui::GetContentRegionMax().x - leave_w - st.ItemSpacing.x);
    const std::string mark = bookmark_heading(ui);
    ImGui::TextColored(
        kHighlight, "%s",
        (mark.empty() ? step_heading(p, lang) : mark + " · " + step_heading(p, lang)).c_str());
    ImGui::PopTextWrapPos();
    probe_item("presentation heading");
    ImGui::SameLine(ImGui::GetContentRegionMax().x - leave_w);
    if (ImGui::Button(leave.c_str())) s.view.present = false;
    probe_item("leave presentation");
    if (!ui.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kError);
        ImGui::TextWrapped("%s", ui.message.c_str());
        ImGui::PopStyleColor();
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float bar_h = ImGui::GetFrameHeight() + st.ItemSpacing.y;
    const float body_h = std::max(avail.y - bar_h, 8.0f);
    // Side by side on a wide screen, the formula under the canvas on a tall one.
    const bool wide = avail.x > 1.25f * body_h;
    const float image_aspect = float(p.width()) / float(std::max(p.height(), 1));
    if (wide) {
        const float canvas_w =
            std::floor(std::clamp(body_h * image_aspect, avail.x * 0.4f, avail.x * 0.5f));
        draw_canvas(ui, lang, ImVec2(canvas_w, body_h));
        probe_item("presentation canvas");
        ImGui::SameLine();
        draw_formula(ui, lang, ImVec2(0.0f, body_h), true);
        probe_item("presentation formula");
    } else {
        const float canvas_h =
            std::floor(std::clamp(avail.x / image_aspect, body_h * 0.4f, body_h * 0.6f));
        draw_canvas(ui, lang, ImVec2(0.0f, canvas_h));
        probe_item("presentation canvas");
        draw_formula(ui, lang, ImVec2(0.0f, std::max(body_h - canvas_h - st.ItemSpacing.y, 8.0f)),
                     true);
        probe_item("presentation formula");
    }
    draw_timeline_bar(ui, lang);
}

}  // namespace shadelab::app::player_ui
