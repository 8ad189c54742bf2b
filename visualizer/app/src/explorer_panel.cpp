// The local-model explorer panel (lecture §4.3): lays out what explorer.h and formula.h compute.
// Index: [SECTION] helpers · [SECTION] controls · [SECTION] terms · [SECTION] swatches
//        · [SECTION] cos^n α plot · [SECTION] vector diagram · [SECTION] the panel
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <imgui.h>

#include "frame_wrap.h"
#include "shadelab/app/app.h"

namespace shadelab::app {

namespace {

// --- [SECTION] helpers ---------------------------------------------------------------------
const ImVec4 kHeading{0.55f, 0.80f, 1.00f, 1.0f};
const ImVec4 kNoteColour{1.00f, 0.82f, 0.35f, 1.0f};
const ImVec4 kDim{0.70f, 0.70f, 0.70f, 1.0f};
const ImU32 kAxis = IM_COL32(160, 160, 160, 255);

ImVec4 to_imvec(glm::vec3 c) {
    return {c.x, c.y, c.z, 1.0f};
}

// Text in lines that fit the space left on the line's right (text_wrap.h: never inside a
// number, between Japanese characters).
void wrapped(const std::string& text, const ImVec4& colour) {
    const float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    for (const std::string& line : frame_wrapped(text, width, Measure::Rounded))
        ImGui::TextUnformatted(line.c_str());
    ImGui::PopStyleColor();
}

// A heading, with an aside on the same line when it fits, else wrapped below it.
void heading(const std::string& text, const std::string& aside = "") {
    wrapped(text, kHeading);
    if (!aside.empty()) {
        const float need = ImGui::CalcTextSize(aside.c_str()).x + ImGui::CalcTextSize("  ").x;
        const float end = ImGui::GetItemRectMax().x;
        const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
        if (end + ImGui::GetStyle().ItemSpacing.x + need <= right) {
            ImGui::SameLine();
            ImGui::TextColored(kNoteColour, "  %s", aside.c_str());
        } else {
            wrapped(aside, kNoteColour);
        }
    }
    ImGui::Separator();
}

// SameLine() when an item `width` wide still fits on this line, else a new line.
void same_line_if_fits(float width) {
    ImGui::SameLine();
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetCursorScreenPos().x + width > right) ImGui::NewLine();
}

// The controls reflow: in a narrow column each label takes its own row above its widget,
// so sliders and colour fields keep their full width.
bool g_stacked = false;

void wrapped_heading(const std::string& text) {
    wrapped(text, kHeading);
}

void wrapped_note(const std::string& text, const ImVec4& colour) {
    wrapped(text, colour);
}

// A figure's title: Japanese with English when that fits on one line, else Japanese alone
// (the figures are small; the symbols in the title say the rest).
std::string figure_title(Text t, Language lang, const std::string& tail = "") {
    const std::string full = label(t, lang) + tail;
    if (lang != Language::JapaneseEnglish ||
        ImGui::CalcTextSize(full.c_str()).x <= ImGui::GetContentRegionAvail().x)
        return full;
    return label(t, Language::Japanese) + tail;
}

// One row of the controls table: the label on the left, the widget filling the right.
void label_cell(const std::string& text) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (!g_stacked) ImGui::AlignTextToFramePadding();
    wrapped(text, ImGui::GetStyleColorVec4(ImGuiCol_Text));
    if (g_stacked) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
    } else {
        ImGui::TableSetColumnIndex(1);
    }
    ImGui::SetNextItemWidth(-1.0f);
}

// The width of a radio button or checkbox with this label.
float toggle_width(const std::string& text) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(text.c_str(), nullptr, true).x;
}

// A radio button's or checkbox's label (which cannot wrap): Japanese with English when it
// fits the column, else Japanese alone.
std::string toggle_label(Text t, Language lang) {
    const std::string full = widget_label(t, lang);
    if (lang != Language::JapaneseEnglish || toggle_width(full) <= ImGui::GetContentRegionAvail().x)
        return full;
    return widget_label(t, Language::Japanese);
}

bool slider(Text t, Language lang, float* v, float lo, float hi, const char* format) {
    label_cell(label(t, lang));
    const std::string id = "##" + std::string(kTexts[static_cast<std::size_t>(t)].id);
    return ImGui::SliderFloat(id.c_str(), v, lo, hi, format);
}

void arrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 colour, float thickness) {
    dl->AddLine(from, to, colour, thickness);
    const float dx = to.x - from.x, dy = to.y - from.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len < 1.0f) return;
    const float ux = dx / len, uy = dy / len, head = 4.0f * thickness + 6.0f;
    const ImVec2 base{to.x - ux * head, to.y - uy * head};
    dl->AddTriangleFilled(to, ImVec2(base.x - uy * head * 0.5f, base.y + ux * head * 0.5f),
                          ImVec2(base.x + uy * head * 0.5f, base.y - ux * head * 0.5f), colour);
}

// An arc around `centre` between two directions given as angles from +y (N), clockwise.
void angle_arc(ImDrawList* dl, ImVec2 centre, float radius, float from_rad, float to_rad,
               ImU32 colour, const char* text) {
    const int segments = 24;
    for (int i = 0; i < segments; ++i) {
        const float a0 = from_rad + (to_rad - from_rad) * static_cast<float>(i) / segments;
        const float a1 = from_rad + (to_rad - from_rad) * static_cast<float>(i + 1) / segments;
        dl->AddLine(ImVec2(centre.x + radius * std::sin(a0), centre.y - radius * std::cos(a0)),
                    ImVec2(centre.x + radius * std::sin(a1), centre.y - radius * std::cos(a1)),
                    colour, 2.0f);
    }
    const float mid = 0.5f * (from_rad + to_rad);
    const float r = radius + ImGui::GetFontSize() * 0.7f;
    const ImVec2 size = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(centre.x + r * std::sin(mid) - size.x * 0.5f,
                       centre.y - r * std::cos(mid) - size.y * 0.5f),
                colour, text);
}

// --- [SECTION] controls --------------------------------------------------------------------
void draw_controls(AppState& s, Language lang) {
    ExplorerState& e = s.explorer;
    const ImGuiTableFlags table_flags = ImGuiTableFlags_SizingStretchProp;
    // Side by side needs room for a label and a colour field of three numbers.
    g_stacked = ImGui::GetContentRegionAvail().x < 24.0f * ImGui::GetFontSize();
    auto begin_table = [&](const char* id) {
        if (!ImGui::BeginTable(id, g_stacked ? 1 : 2, table_flags)) return false;
        ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        if (!g_stacked) ImGui::TableSetupColumn("widget", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        return true;
    };

    // Angles: θ, α, β (degrees), independent as in the formulas.
    heading(label(Text::Angles, lang));
    if (begin_table("angles")) {
        slider(Text::Theta, lang, &e.theta_deg, 0.0f, 180.0f, "%.1f°");
        slider(Text::Alpha, lang, &e.alpha_deg, 0.0f, 180.0f, "%.1f°");
        slider(Text::Beta, lang, &e.beta_deg, 0.0f, 90.0f, "%.1f°");
        ImGui::EndTable();
    }
    wrapped_note(label(Text::AnglesIndependent,
                       lang == Language::JapaneseEnglish ? Language::Japanese : lang),
                 kDim);

    // Light and material.
    heading(label(Text::Light, lang) + " / " + label(Text::Material, lang));
    if (begin_table("material")) {
        slider(Text::LightIntensity, lang, &e.L_p, 0.0f, 2.0f, "%.3f");
        label_cell(label(Text::DiffuseK, lang));
        ImGui::ColorEdit3("##K_d", &e.K_d.x, ImGuiColorEditFlags_Float);
        ImGui::EndTable();
    }

    // Specular: K_r constant or Schlick's K_r(θ), showing which is in use; n with 0–10 marked.
    // Which K_r is in use, next to the heading (short: the radio buttons carry both languages).
    const Language short_lang = lang == Language::JapaneseEnglish ? Language::Japanese : lang;
    heading(label(Text::Specular, lang),
            label(Text::InUse, short_lang) + ": " +
                label(e.schlick ? Text::KrSchlick : Text::KrConstant, short_lang));
    {
        int model = e.schlick ? 1 : 0;
        const std::string constant = toggle_label(Text::KrConstant, lang);
        const std::string schlick = toggle_label(Text::KrSchlick, lang);
        ImGui::RadioButton(constant.c_str(), &model, 0);
        same_line_if_fits(toggle_width(schlick));
        ImGui::RadioButton(schlick.c_str(), &model, 1);
        e.schlick = model == 1;
    }
    if (begin_table("specular")) {
        slider(e.schlick ? Text::Kr0Value : Text::KrValue, lang, &e.K_r, 0.0f, 1.0f, "%.3f");
        slider(Text::Exponent, lang, &e.n, 0.0f, kExplorerMaxN, "%.1f");
        // Mark the lecture's range 0–10 under the slider's track.
        const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        const float grab = ImGui::GetStyle().GrabMinSize * 0.5f + ImGui::GetStyle().FramePadding.x;
        const float x0 = lo.x + grab, x1 = hi.x - grab;
        const float x10 = x0 + (x1 - x0) * kLectureMaxN / kExplorerMaxN;
        ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x0, hi.y - 4.0f), ImVec2(x10, hi.y),
                                                  IM_COL32(255, 200, 60, 255));
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(g_stacked ? 0 : 1);
        wrapped_note(label(Text::LectureRange, short_lang), kNoteColour);
        ImGui::EndTable();
    }

    // Ambient: the slide's fraction of L_d + L_r, or a given constant.
    heading(label(Text::Ambient, lang));
    {
        int mode = e.ambient == AmbientMode::Fraction ? 0 : 1;
        const std::string fraction = toggle_label(Text::AmbientFraction, lang);
        const std::string constant = toggle_label(Text::AmbientConstant, lang);
        ImGui::RadioButton(fraction.c_str(), &mode, 0);
        same_line_if_fits(toggle_width(constant));
        ImGui::RadioButton(constant.c_str(), &mode, 1);
        e.ambient = mode == 0 ? AmbientMode::Fraction : AmbientMode::Constant;
    }
    if (begin_table("ambient")) {
        if (e.ambient == AmbientMode::Fraction)
            slider(Text::FractionValue, lang, &e.ambient_fraction, 0.0f, 1.0f, "%.3f");
        else
            slider(Text::ConstantValue, lang, &e.ambient_constant, 0.0f, 0.5f, "%.3f");
        ImGui::EndTable();
    }

    // Transparency: K_t = K_0 − (K_0 − K_1)(1 − cos β)^p, K_t the background's weight.
    heading(label(Text::Transparency, lang));
    ImGui::Checkbox(toggle_label(Text::Transparent, lang).c_str(), &e.transparent);
    ImGui::BeginDisabled(!e.transparent);
    if (begin_table("transparency")) {
        slider(Text::K0, lang, &e.K_0, 0.0f, 1.0f, "%.3f");
        slider(Text::K1, lang, &e.K_1, 0.0f, 1.0f, "%.3f");
        slider(Text::TransparencyP, lang, &e.p, 0.0f, 10.0f, "%.2f");
        label_cell(label(Text::Background, lang));
        ImGui::ColorEdit3("##L_b", &e.L_b.x, ImGuiColorEditFlags_Float);
        ImGui::EndTable();
    }
    ImGui::EndDisabled();
}

// --- [SECTION] terms -----------------------------------------------------------------------
// The terms table. Wide: term | formula | numbers | value. Narrow (a projector at
// 1024 × 768, or large text): term | formula with the numbers below it | value. The value
// column is as wide as the widest value, so a number is never cut or wrapped.
void draw_terms(const AppState& s, Language lang, const std::vector<FormulaLine>& lines) {
    heading(label(Text::Terms, lang));
    const float fs = ImGui::GetFontSize();
    const float avail = ImGui::GetContentRegionAvail().x;
    const bool merged = avail < 48.0f * fs;
    const ImGuiTableFlags flags =
        ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
    if (!ImGui::BeginTable("terms", merged ? 3 : 4, flags)) return;
    const Language desc_lang = lang == Language::English ? Language::English : Language::Japanese;
    auto term_name = [](const FormulaLine& l) {
        std::string name = l.name;
        if (l.channel) name += std::string("  [") + l.channel + "]";
        if (l.light >= 0) name += "  #" + std::to_string(l.light + 1);
        return name;
    };
    float value_w = ImGui::CalcTextSize(label(Text::ColValue, lang).c_str()).x;
    float name_w = ImGui::CalcTextSize(label(Text::ColTerm, lang).c_str()).x;
    float desc_w = 0.0f;
    for (const FormulaLine& l : lines) {
        value_w = std::max(value_w, ImGui::CalcTextSize(("= " + format_number(l.value)).c_str()).x);
        name_w = std::max(name_w, ImGui::CalcTextSize(term_name(l).c_str()).x);
        desc_w = std::max(
            desc_w, ImGui::CalcTextSize(label(term_description(l.term), desc_lang).c_str()).x);
    }
    // The term column: the names always fit; the descriptions wrap beyond a fifth.
    const float term_w = std::max(name_w, std::min(desc_w, avail * 0.2f));
    ImGui::TableSetupColumn(label(Text::ColTerm, lang).c_str(), ImGuiTableColumnFlags_WidthFixed,
                            term_w);
    if (merged) {
        const Language head_lang =
            avail < 36.0f * fs && lang == Language::JapaneseEnglish ? Language::Japanese : lang;
        ImGui::TableSetupColumn(
            (label(Text::ColFormula, head_lang) + " / " + label(Text::ColNumbers, head_lang))
                .c_str(),
            ImGuiTableColumnFlags_WidthStretch, 1.0f);
    } else {
        ImGui::TableSetupColumn(label(Text::ColFormula, lang).c_str(),
                                ImGuiTableColumnFlags_WidthStretch, 1.3f);
        ImGui::TableSetupColumn(label(Text::ColNumbers, lang).c_str(),
                                ImGuiTableColumnFlags_WidthStretch, 1.9f);
    }
    ImGui::TableSetupColumn(label(Text::ColValue, lang).c_str(), ImGuiTableColumnFlags_WidthFixed,
                            value_w);
    ImGui::TableHeadersRow();
    const ImVec4 text_colour = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    for (const FormulaLine& l : lines) {
        ImGui::TableNextRow();
        // The term: "L_d" (with the channel), and what it means.
        ImGui::TableSetColumnIndex(0);
        const bool special = l.special != FormulaCase::Normal && l.special != FormulaCase::Constant;
        ImGui::TextColored(special ? kNoteColour : text_colour, "%s", term_name(l).c_str());
        wrapped(label(term_description(l.term), desc_lang), kDim);
        // The formula, symbolic, then with the numbers substituted, then the note.
        ImGui::TableSetColumnIndex(1);
        if (!l.symbolic.empty()) wrapped("= " + l.symbolic, text_colour);
        if (!merged) ImGui::TableSetColumnIndex(2);
        if (!l.substituted.empty()) wrapped("= " + l.substituted, text_colour);
        const std::string& note =
            lang != Language::English && !l.note_ja.empty() ? l.note_ja : l.note;
        if (!note.empty()) {
            wrapped("(" + note + ")", kNoteColour);
            if (lang == Language::JapaneseEnglish && !l.note_ja.empty() && note != l.note)
                wrapped("(" + l.note + ")", kDim);
        }
        ImGui::TableSetColumnIndex(merged ? 2 : 3);
        ImGui::TextUnformatted(("= " + format_number(l.value)).c_str());
    }
    ImGui::EndTable();
    (void)s;
}

// --- [SECTION] swatches --------------------------------------------------------------------
void draw_swatches(const AppState& s, Language lang, const LocalModel& m, ImVec2 size) {
    ImGui::BeginChild("swatches", size, true);
    wrapped_heading(figure_title(Text::Result, lang));
    const float big = std::min(size.x - 2.0f * ImGui::GetStyle().WindowPadding.x, size.y * 0.45f);
    const glm::vec3 c = display_colour(m.L);
    ImGui::ColorButton("##L", to_imvec(c), ImGuiColorEditFlags_NoTooltip, ImVec2(big, big));
    // One number when the channels agree, else one line per channel (r, g, b).
    if (m.L.x == m.L.y && m.L.x == m.L.z) {
        ImGui::Text("L = %s", format_number(m.L.x).c_str());
    } else {
        for (int i = 0; i < 3; ++i)
            ImGui::Text("L [%c] = %s", "rgb"[i], format_number(m.L[i]).c_str());
    }
    // The terms, each as a small swatch, flowing onto the next line when the row is full.
    struct Item {
        const char* name;
        glm::vec3 value;
    };
    const Item items[] = {
        {"L_d", m.L_d}, {"L_r", m.L_r}, {"L_c", m.L_c}, {"L_b", m.L_b}, {"L_t", m.L_t}};
    const float small = ImGui::GetFrameHeight();
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    bool first = true;
    for (const Item& it : items) {
        if (!s.explorer.transparent && (it.name[2] == 'b' || it.name[2] == 't')) continue;
        const float item_w =
            small + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(it.name).x;
        if (!first) {
            ImGui::SameLine();
            if (ImGui::GetCursorScreenPos().x + item_w > right) ImGui::NewLine();
        }
        first = false;
        ImGui::BeginGroup();
        ImGui::ColorButton(it.name, to_imvec(display_colour(it.value)), 0, ImVec2(small, small));
        ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
        ImGui::TextUnformatted(it.name);
        ImGui::EndGroup();
    }
    ImGui::EndChild();
}

// --- [SECTION] cos^n α plot ----------------------------------------------------------------
// The plot keeps its labels inside the child at every size: the margins are measured from
// the label texts, and the mark's value is written on its own line above the axes instead of
// next to the curve.
void draw_cos_n_plot(const AppState& s, Language lang, const LocalModel& m, ImVec2 size) {
    const ExplorerState& e = s.explorer;
    ImGui::BeginChild("plot", size, true);
    wrapped_heading(figure_title(Text::Plot, lang, "   n\u00a0=\u00a0" + format_exponent(e.n)));
    const PlotMark mark = plot_mark(m);
    const bool show_alpha = e.alpha_deg <= 90.0f;
    if (show_alpha) {
        // The value the terms table uses; where there is no specular it is 0, not the curve's.
        const std::string text =
            "α = " + format_number(e.alpha_deg, 1) + "°, cos^n α = " + format_number(mark.value);
        wrapped(text, ImVec4(0.63f, 1.0f, 0.63f, 1.0f));
        if (!mark.on_curve) {
            const Language short_lang =
                lang == Language::JapaneseEnglish ? Language::Japanese : lang;
            wrapped_note(label(mark.reason == FormulaCase::InShadow ? Text::PlotInShadow
                                                                    : Text::PlotNoSpecular,
                               short_lang),
                         kNoteColour);
        }
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    // The plot area: room on the left for "1"/"0", below for the degree labels, on the right
    // for half of "90°".
    const float half_90 = 0.5f * ImGui::CalcTextSize("90°").x;
    const ImVec2 a{p0.x + ImGui::CalcTextSize("0").x + 0.5f * fs, p0.y + 0.5f * fs};
    const ImVec2 b{p0.x + avail.x - half_90 - 0.2f * fs, p0.y + avail.y - 1.3f * fs};
    if (b.x - a.x < 40.0f || b.y - a.y < 30.0f) {
        ImGui::EndChild();
        return;
    }
    auto to_screen = [&](float alpha_deg, float y) {
        return ImVec2(a.x + (b.x - a.x) * alpha_deg / 90.0f, b.y - (b.y - a.y) * y);
    };
    // Axes and ticks: α in 0°–90°, cos^n α in 0–1.
    dl->AddRect(a, b, kAxis);
    for (int deg = 0; deg <= 90; deg += 30) {
        const ImVec2 t = to_screen(static_cast<float>(deg), 0.0f);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%d°", deg);
        const float w = ImGui::CalcTextSize(buf).x;
        dl->AddLine(t, ImVec2(t.x, t.y + 0.25f * fs), kAxis);
        dl->AddText(ImVec2(t.x - 0.5f * w, b.y + 0.2f * fs), kAxis, buf);
    }
    dl->AddText(ImVec2(p0.x, a.y - 0.5f * fs), kAxis, "1");
    dl->AddText(ImVec2(p0.x, b.y - 0.5f * fs), kAxis, "0");
    // The lecture's range as faint curves (n = 1 and n = 10), then the chosen n.
    auto curve = [&](float n, ImU32 colour, float thickness) {
        const int N = 91;
        const std::vector<float> ys = cos_n_curve(n, N);
        for (int i = 0; i + 1 < N; ++i)
            dl->AddLine(to_screen(static_cast<float>(i), ys[static_cast<std::size_t>(i)]),
                        to_screen(static_cast<float>(i + 1), ys[static_cast<std::size_t>(i + 1)]),
                        colour, thickness);
    };
    const float thick = std::max(1.0f, 0.1f * fs);
    curve(1.0f, IM_COL32(120, 120, 160, 255), 0.5f * thick);
    curve(kLectureMaxN, IM_COL32(160, 130, 60, 255), 0.5f * thick);
    curve(e.n, IM_COL32(255, 170, 40, 255), thick);
    // "n = 1" above its curve near the right, inside the axes.
    const ImVec2 n1 = to_screen(55.0f, std::cos(55.0f * std::numbers::pi_v<float> / 180.0f));
    dl->AddText(ImVec2(n1.x, n1.y - 1.1f * fs), IM_COL32(140, 140, 190, 255), "n = 1");
    // The current α: a vertical line, and the mark at the value the table uses (on the curve,
    // or at 0 with a ring when there is no specular).
    if (show_alpha) {
        const ImVec2 top = to_screen(e.alpha_deg, 1.0f), bottom = to_screen(e.alpha_deg, 0.0f);
        dl->AddLine(top, bottom, IM_COL32(120, 220, 120, 200), 1.5f);
        const ImVec2 pt = to_screen(e.alpha_deg, mark.value);
        if (mark.on_curve)
            dl->AddCircleFilled(pt, 0.3f * fs, IM_COL32(120, 240, 120, 255));
        else
            dl->AddCircle(pt, 0.35f * fs, IM_COL32(255, 210, 90, 255), 0, 2.0f);
    }
    // The axis name inside the plot's lower right corner.
    dl->AddText(ImVec2(b.x - 1.1f * fs, b.y - 1.2f * fs), kAxis, "α");
    ImGui::EndChild();
}

// --- [SECTION] vector diagram --------------------------------------------------------------
// N up from the point O on the surface; L at θ from N (below the surface when θ > 90°: the
// face is turned away from the light, and the diagram says so), R its mirror image, V at α
// from R. Every label stays inside the child: the scale is set by the longest reach.
void draw_vector_diagram(const ExplorerState& e, Language lang, ImVec2 size) {
    ImGui::BeginChild("diagram", size, true);
    wrapped_heading(figure_title(Text::Diagram, lang));
    const DiagramVectors v = diagram_vectors(e);
    const Language short_lang = lang == Language::JapaneseEnglish ? Language::Japanese : lang;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    // Room above the surface for the tips and labels; below it only when a vector goes there.
    auto below = [](glm::vec2 d) { return std::max(0.0f, -d.y); };
    const float down = std::max({below(v.L), below(v.R), below(v.V)});
    const float margin = 1.4f * fs;     // a label beyond each tip
    const float text_line = 1.2f * fs;  // the β line under the surface
    const float usable_h = avail.y - 2.0f * margin - text_line;
    const float len = std::min((avail.x - 2.0f * margin) * 0.5f, usable_h / (1.0f + down));
    if (len < 20.0f) {
        ImGui::EndChild();
        return;
    }
    const ImVec2 O{p0.x + avail.x * 0.5f, p0.y + margin + len};
    // The surface: the solid side of the face below, drawn as a hatched band.
    const float half = std::min(avail.x * 0.48f, len * 1.25f);
    dl->AddLine(ImVec2(O.x - half, O.y), ImVec2(O.x + half, O.y), kAxis, 2.0f);
    for (float x = O.x - half; x < O.x + half; x += 0.6f * fs)
        dl->AddLine(ImVec2(x, O.y), ImVec2(x - 0.4f * fs, O.y + 0.4f * fs),
                    IM_COL32(110, 110, 110, 255), 1.0f);
    auto tip = [&](glm::vec2 d) { return ImVec2(O.x + d.x * len, O.y - d.y * len); };
    struct Arrow {
        glm::vec2 d;
        const char* name;
        ImU32 colour;
    };
    // Facing away: R (no specular) and V are drawn faint, L in the warning colour.
    const ImU32 l_colour = v.faces_away ? IM_COL32(255, 140, 60, 255) : IM_COL32(255, 210, 60, 255);
    const ImU32 r_colour = v.faces_away ? IM_COL32(90, 200, 255, 110) : IM_COL32(90, 200, 255, 255);
    const Arrow arrows[] = {{v.N, "N", IM_COL32(230, 230, 230, 255)},
                            {v.L, "L", l_colour},
                            {v.R, "R", r_colour},
                            {v.V, "V", IM_COL32(120, 240, 120, 255)}};
    const float thickness = std::max(2.0f, 0.11f * fs);
    for (const Arrow& a : arrows) {
        arrow(dl, O, tip(a.d), a.colour, thickness);
        // L below the surface is labelled "L: faces away"; every label stays in the child.
        const std::string name =
            v.faces_away && a.name[0] == 'L'
                ? std::string("L: ") + label(Text::DiagramFacesAway, short_lang)
                : std::string(a.name);
        const ImVec2 t = tip(a.d * (1.0f + 0.9f * fs / len));
        const ImVec2 ts = ImGui::CalcTextSize(name.c_str());
        const float x = std::clamp(t.x - 0.5f * ts.x, p0.x, p0.x + avail.x - ts.x);
        const float y = std::clamp(t.y - 0.5f * ts.y, p0.y, p0.y + avail.y - ts.y);
        dl->AddText(ImVec2(x, y), a.colour, name.c_str());
    }
    // θ between N and L, θ between N and R, α between R and V.
    const float to_rad = std::numbers::pi_v<float> / 180.0f;
    const float th = e.theta_deg * to_rad, al = e.alpha_deg * to_rad;
    angle_arc(dl, O, len * 0.30f, -th, 0.0f, l_colour, "θ");
    angle_arc(dl, O, len * 0.30f, 0.0f, th, r_colour, "θ");
    angle_arc(dl, O, len * 0.55f, th - al, th, IM_COL32(120, 240, 120, 255), "α");
    char buf[64];
    std::snprintf(buf, sizeof buf, "β = %.1f°", e.beta_deg);
    dl->AddText(ImVec2(p0.x, p0.y + avail.y - text_line), IM_COL32(180, 180, 180, 255), buf);
    ImGui::EndChild();
}

}  // namespace

void draw_lighting_diagram(const ExplorerState& e, Language lang, float width, float height) {
    draw_vector_diagram(e, lang, ImVec2(width, height));
}

// --- [SECTION] the panel -------------------------------------------------------------------
void draw_local_model_explorer(AppState& s) {
    const Language lang = effective_language(s);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(vp->WorkSize);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::Begin("###local_model_explorer", nullptr, flags);
    wrapped(label(Text::Title, lang), kHeading);
    const char* model_line = "L = L_d + L_r + L_c + L_t   (lecture §4.3)";
    same_line_if_fits(ImGui::CalcTextSize(model_line).x + ImGui::CalcTextSize("  ").x);
    wrapped(std::string("  ") + model_line, kDim);
    if (!s.font_message.empty()) wrapped(s.font_message, kNoteColour);

    const LocalModel model = explorer_model(s.explorer);
    const std::vector<FormulaLine> lines = format_local_model(explorer_material(s.explorer), model);
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& style = ImGui::GetStyle();
    // Too narrow for two columns (large text in a small window): one page that scrolls, the
    // inputs above the results.
    const bool one_column = vp->WorkSize.x < 32.0f * fs;

    // Left: the inputs. Right: the terms, then the swatch, the plot and the diagram.
    if (one_column) {
        ImGui::BeginChild("page", ImVec2(0.0f, 0.0f), false,
                          ImGuiWindowFlags_AlwaysVerticalScrollbar);
        draw_controls(s, lang);
        ImGui::Spacing();
    } else {
        const float left_w =
            std::clamp(vp->WorkSize.x * 0.36f, std::min(16.0f * fs, vp->WorkSize.x * 0.45f),
                       vp->WorkSize.x * 0.45f);
        ImGui::BeginChild("controls", ImVec2(left_w, 0.0f), true);
        draw_controls(s, lang);
        ImGui::EndChild();
        ImGui::SameLine();
        ImGui::BeginChild("results", ImVec2(0.0f, 0.0f), false);
    }
    const float swatch_w = ImGui::CalcTextSize("L [r] = \u22120.000").x +
                           2.0f * style.WindowPadding.x + style.ScrollbarSize;
    const ImVec2 area = ImGui::GetContentRegionAvail();
    // A compact page has a scrollbar: its figures share the width left beside it.
    ResultsLayout layout = results_layout(area.x, area.y, fs, swatch_w, style.ItemSpacing.x);
    if (one_column)
        layout = results_layout(area.x, 0.0f, fs, swatch_w, style.ItemSpacing.x);  // compact
    else if (layout.compact)
        layout =
            results_layout(area.x - style.ScrollbarSize, area.y, fs, swatch_w, style.ItemSpacing.x);
    auto notes = [&] {  // the notes of lecture §4.3.3 and §4.3.4, where they apply
        if (ambient_note_applies(s.explorer, model)) {
            ImGui::Spacing();
            wrapped_note(label(Text::AmbientNote, lang), kNoteColour);
        }
        if (s.explorer.transparent) {
            ImGui::Spacing();
            wrapped_note(label(Text::TransparencyNote, lang), kDim);
        }
    };
    if (one_column) {
        draw_terms(s, lang, lines);
        notes();
        ImGui::Spacing();
    } else if (layout.compact) {
        // One page that scrolls: the table at its natural height, the figures below.
        ImGui::BeginChild("terms_area", ImVec2(0.0f, 0.0f), false,
                          ImGuiWindowFlags_AlwaysVerticalScrollbar);
        draw_terms(s, lang, lines);
        notes();
        ImGui::Spacing();
    } else {
        ImGui::BeginChild("terms_area",
                          ImVec2(0.0f, area.y - layout.figures_h - style.ItemSpacing.y), true);
        draw_terms(s, lang, lines);
        notes();
        ImGui::EndChild();
    }
    const ImVec2 origin = ImGui::GetCursorPos();
    if (layout.compact && s.view.scroll_to_figures > 0) {
        ImGui::SetScrollY(origin.y - style.ItemSpacing.y);
        --s.view.scroll_to_figures;
    }
    auto place = [&](const FigureRect& r) {
        ImGui::SetCursorPos(ImVec2(origin.x + r.x, origin.y + r.y));
        return ImVec2(r.w, r.h);
    };
    draw_swatches(s, lang, model, place(layout.swatch));
    draw_cos_n_plot(s, lang, model, place(layout.plot));
    draw_vector_diagram(s.explorer, lang, place(layout.diagram));
    if (layout.compact) {
        ImGui::SetCursorPos(ImVec2(origin.x, origin.y + layout.figures_h));
        ImGui::Dummy(ImVec2(1.0f, style.ItemSpacing.y));
        if (!one_column) ImGui::EndChild();  // terms_area
    }
    ImGui::EndChild();  // results, or the one-column page
    ImGui::End();
}

}  // namespace shadelab::app
