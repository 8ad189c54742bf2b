// Side by side (side_by_side.h): the reference and the student's canvases stepping together
// under one timeline, and their derivations at the step with the differing lines marked.
#include <cmath>

#include "player_ui.h"

namespace shadelab::app::player_ui {

namespace {
const ImVec4 kMagenta{1.00f, 0.30f, 1.00f, 1.0f};
const ImVec4 kAgree{0.45f, 0.90f, 0.55f, 1.0f};
}  // namespace

// The status, the button and the legend, then the two canvases with their names.
void draw_pair(PlayerUi& ui, Language lang, ImVec2 size) {
    SideBySide& pair = *ui.pair;
    ImGui::BeginChild("pair", size, false, ImGuiWindowFlags_NoScrollbar);
    const bool differs = pair.first_difference().has_value() || pair.differing_pixel_count() > 0;
    // Graded, a difference is the student's to mend (magenta); compared, it is only a fact.
    const bool graded = pair.role() == PairRole::Graded;
    ImGui::PushStyleColor(ImGuiCol_Text, !differs ? kAgree : graded ? kMagenta : kHeading);
    ImGui::TextWrapped("%s", difference_summary(pair, lang).c_str());
    ImGui::PopStyleColor();
    ImGui::BeginDisabled(!pair.first_difference() ||
                         pair.first_difference()->want_record.kind == RecordKind::None);
    if (ImGui::Button((label(Text::FirstDifference, lang) + "###firstdiff").c_str()))
        player_shortcut(ui, int(Shortcut::FirstDifference));
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox((label(Text::MarkDifferences, lang) + "###mark").c_str(), &ui.mark_differences);
    // The legend: a swatch of the tint, and what it means.
    const ImVec2 sw = ImGui::GetCursorScreenPos();
    const float box = ImGui::GetTextLineHeight();
    ImGui::GetWindowDrawList()->AddRectFilled(
        ImVec2(sw.x, sw.y + 2), ImVec2(sw.x + box, sw.y + box + 2), IM_COL32(255, 0, 255, 255));
    ImGui::Dummy(ImVec2(box, box));
    ImGui::SameLine();
    ImGui::TextColored(kDimText, "%s", label(Text::DifferLegend, lang).c_str());
    const Follow how = pair.last_follow();
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float half = std::floor((ImGui::GetContentRegionAvail().x - gap) * 0.5f);
    const std::vector<std::uint8_t>* mask = ui.mark_differences ? &pair.mask() : nullptr;
    // The names above each canvas, the student's with how it follows.
    const auto name = [&](const Player& p, const ImVec4& colour, const char* note) {
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + half);
        ImGui::TextColored(colour, "%s", p.label().c_str());
        if (note) ImGui::TextColored(kError, "%s", note);
        ImGui::PopTextWrapPos();
        ImGui::EndGroup();
    };
    const std::string follow_note = how == Follow::Parent    ? label(Text::FollowParent, lang)
                                    : how == Follow::Missing ? label(Text::FollowMissing, lang)
                                                             : std::string();
    const float y0 = ImGui::GetCursorPosY();
    name(pair.reference(), kHeading, nullptr);
    ImGui::SameLine(half + gap);
    ImGui::SetCursorPosY(y0);
    name(pair.student(), kHeading, follow_note.empty() ? nullptr : follow_note.c_str());
    const float canvas_h = ImGui::GetContentRegionAvail().y;
    draw_canvas_of(ui, pair.reference(), ui.canvas, mask, "canvas", lang, ImVec2(half, canvas_h));
    ImGui::SameLine();
    draw_canvas_of(ui, pair.student(), ui.student_canvas, mask, "student_canvas", lang,
                   ImVec2(half, canvas_h));
    ImGui::EndChild();
}

// The formula panel side by side: the reference's derivation at the step and the student's,
// the lines whose numbers differ marked.
void draw_pair_formula(PlayerUi& ui, Language lang, ImVec2 size) {
    SideBySide& pair = *ui.pair;
    ImGui::BeginChild("formula", size, true);
    heading(label(Text::FormulaPanel, lang));
    if (ui.compared_k != pair.reference().step_index() ||
        ui.compared_student_k != pair.student().step_index() || ui.compared_lang != lang ||
        ui.formula_generation != pair.reference().generation()) {
        ui.compared = compare_formula_text(pair.reference(), pair.student(), lang);
        ui.compared_scroll = true;  // bring the first differing line into view
        ui.compared_k = pair.reference().step_index();
        ui.compared_student_k = pair.student().step_index();
        ui.compared_lang = lang;
        ui.formula_generation = pair.reference().generation();
    }
    wrapped_line(step_heading(pair.reference(), lang), kHighlight);
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float half = std::floor((ImGui::GetContentRegionAvail().x - gap) * 0.5f);
    const auto column = [&](const char* id, const std::vector<ComparedLine>& lines,
                            const std::string& title) {
        ImGui::BeginChild(id, ImVec2(half, 0.0f), false, ImGuiWindowFlags_HorizontalScrollbar);
        ImGui::TextColored(kHeading, "%s", title.c_str());
        ImDrawList* dl = ImGui::GetWindowDrawList();
        bool scrolled = false;
        for (const ComparedLine& l : lines) {
            if (l.differs && ui.compared_scroll && !scrolled) {
                ImGui::SetScrollHereY(0.2f);
                scrolled = true;
            }
            if (!l.differs) {
                wrapped_line(l.text, l.formula ? ImVec4(1, 1, 1, 1) : kDimText);
                continue;
            }
            // A differing line: magenta on a dark magenta band, drawn under the text.
            dl->ChannelsSplit(2);
            dl->ChannelsSetCurrent(1);
            ImGui::BeginGroup();
            wrapped_line("\u2260 " + l.text, kMagenta);
            ImGui::EndGroup();
            dl->ChannelsSetCurrent(0);
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            dl->AddRectFilled(ImVec2(a.x - 2, a.y), ImVec2(b.x + 4, b.y),
                              IM_COL32(80, 20, 80, 255));
            dl->ChannelsMerge();
        }
        ImGui::EndChild();
    };
    column("formula_reference", ui.compared.reference, pair.reference().label());
    ImGui::SameLine();
    column("formula_student", ui.compared.student,
           pair.student().label() + " · " + to_string(pair.student().current_name()));
    ui.compared_scroll = false;
    ImGui::EndChild();
}

}  // namespace shadelab::app::player_ui
