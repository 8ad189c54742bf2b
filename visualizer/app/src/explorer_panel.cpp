// The local-model explorer panel (lecture §4.3): lays out what explorer.h and formula.h compute.
// Index: [SECTION] helpers · [SECTION] controls · [SECTION] terms · [SECTION] swatches
//        · [SECTION] cos^n α plot · [SECTION] vector diagram · [SECTION] the panel
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <imgui.h>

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

void heading(const std::string& text, const std::string& aside = "") {
    ImGui::TextColored(kHeading, "%s", text.c_str());
    if (!aside.empty()) {
        ImGui::SameLine();
        ImGui::TextColored(kNoteColour, "  %s", aside.c_str());
    }
    ImGui::Separator();
}

void wrapped_heading(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, kHeading);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

void wrapped_note(const std::string& text, const ImVec4& colour) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

// One row of the controls table: the label on the left, the widget filling the right.
void label_cell(const std::string& text) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::AlignTextToFramePadding();
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::TableSetColumnIndex(1);
    ImGui::SetNextItemWidth(-1.0f);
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
    auto begin_table = [&](const char* id) {
        if (!ImGui::BeginTable(id, 2, table_flags)) return false;
        ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        ImGui::TableSetupColumn("widget", ImGuiTableColumnFlags_WidthStretch, 0.85f);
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
        ImGui::RadioButton(widget_label(Text::KrConstant, lang).c_str(), &model, 0);
        ImGui::SameLine();
        ImGui::RadioButton(widget_label(Text::KrSchlick, lang).c_str(), &model, 1);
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
        ImGui::TableSetColumnIndex(1);
        wrapped_note(label(Text::LectureRange, short_lang), kNoteColour);
        ImGui::EndTable();
    }

    // Ambient: the slide's fraction of L_d + L_r, or a given constant.
    heading(label(Text::Ambient, lang));
    {
        int mode = e.ambient == AmbientMode::Fraction ? 0 : 1;
        ImGui::RadioButton(widget_label(Text::AmbientFraction, lang).c_str(), &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton(widget_label(Text::AmbientConstant, lang).c_str(), &mode, 1);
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
    ImGui::Checkbox(widget_label(Text::Transparent, lang).c_str(), &e.transparent);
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
void draw_terms(const AppState& s, Language lang, const std::vector<FormulaLine>& lines) {
    heading(label(Text::Terms, lang));
    const ImGuiTableFlags flags =
        ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
    if (!ImGui::BeginTable("terms", 4, flags)) return;
    const float value_w = std::max(ImGui::CalcTextSize("= \u22120.000").x,
                                   ImGui::CalcTextSize(label(Text::ColValue, lang).c_str()).x);
    const Language desc_lang = lang == Language::English ? Language::English : Language::Japanese;
    float term_w = ImGui::CalcTextSize(label(Text::ColTerm, lang).c_str()).x;
    for (const FormulaLine& l : lines)
        term_w = std::max(
            term_w, ImGui::CalcTextSize(label(term_description(l.term), desc_lang).c_str()).x);
    term_w = std::min(term_w, ImGui::GetContentRegionAvail().x * 0.18f);
    ImGui::TableSetupColumn(label(Text::ColTerm, lang).c_str(), ImGuiTableColumnFlags_WidthFixed,
                            term_w);
    ImGui::TableSetupColumn(label(Text::ColFormula, lang).c_str(),
                            ImGuiTableColumnFlags_WidthStretch, 1.3f);
    ImGui::TableSetupColumn(label(Text::ColNumbers, lang).c_str(),
                            ImGuiTableColumnFlags_WidthStretch, 1.9f);
    ImGui::TableSetupColumn(label(Text::ColValue, lang).c_str(), ImGuiTableColumnFlags_WidthFixed,
                            value_w);
    ImGui::TableHeadersRow();
    const FormulaLanguage flang = formula_language(lang);
    for (const FormulaLine& l : lines) {
        ImGui::TableNextRow();
        // The term: "L_d" (with the channel), and what it means.
        ImGui::TableSetColumnIndex(0);
        std::string name = l.name;
        if (l.channel) name += std::string("  [") + l.channel + "]";
        if (l.light >= 0) name += "  #" + std::to_string(l.light + 1);
        const bool special = l.special != FormulaCase::Normal && l.special != FormulaCase::Constant;
        if (special)
            ImGui::TextColored(kNoteColour, "%s", name.c_str());
        else
            ImGui::TextUnformatted(name.c_str());
        ImGui::PushStyleColor(ImGuiCol_Text, kDim);
        ImGui::TextWrapped("%s", label(term_description(l.term), desc_lang).c_str());
        ImGui::PopStyleColor();
        // The formula, symbolic, then with the numbers substituted.
        ImGui::TableSetColumnIndex(1);
        ImGui::TextWrapped("%s", l.symbolic.empty() ? "" : ("= " + l.symbolic).c_str());
        ImGui::TableSetColumnIndex(2);
        if (!l.substituted.empty()) ImGui::TextWrapped("= %s", l.substituted.c_str());
        const std::string& note =
            flang == FormulaLanguage::Japanese && !l.note_ja.empty() ? l.note_ja : l.note;
        if (!note.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, kNoteColour);
            ImGui::TextWrapped("(%s)", note.c_str());
            ImGui::PopStyleColor();
            if (lang == Language::JapaneseEnglish && !l.note_ja.empty() && note != l.note) {
                ImGui::PushStyleColor(ImGuiCol_Text, kDim);
                ImGui::TextWrapped("(%s)", l.note.c_str());
                ImGui::PopStyleColor();
            }
        }
        ImGui::TableSetColumnIndex(3);
        ImGui::Text("= %s", format_number(l.value).c_str());
    }
    ImGui::EndTable();
    (void)s;
}

// --- [SECTION] swatches --------------------------------------------------------------------
void draw_swatches(const AppState& s, Language lang, const LocalModel& m, ImVec2 size) {
    ImGui::BeginChild("swatches", size, true);
    wrapped_heading(label(Text::Result, lang));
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
void draw_cos_n_plot(const AppState& s, Language lang, ImVec2 size) {
    const ExplorerState& e = s.explorer;
    ImGui::BeginChild("plot", size, true);
    wrapped_heading(label(Text::Plot, lang) + "   n = " + format_exponent(e.n));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    // The plot area, leaving room for the axis labels.
    const ImVec2 a{p0.x + 1.6f * fs, p0.y + 0.3f * fs};
    const ImVec2 b{p0.x + avail.x - 0.6f * fs, p0.y + avail.y - 1.4f * fs};
    if (b.x - a.x < 20.0f || b.y - a.y < 20.0f) {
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
        dl->AddLine(t, ImVec2(t.x, t.y + 4.0f), kAxis);
        dl->AddText(ImVec2(t.x - 0.6f * fs, b.y + 0.15f * fs), kAxis, buf);
    }
    dl->AddText(ImVec2(p0.x, a.y), kAxis, "1");
    dl->AddText(ImVec2(p0.x, b.y - fs), kAxis, "0");
    dl->AddText(ImVec2(b.x - fs, b.y - 1.2f * fs), kAxis, "α");
    // The lecture's range as faint curves (n = 1 and n = 10), then the chosen n.
    auto curve = [&](float n, ImU32 colour, float thickness) {
        const int N = 91;
        const std::vector<float> ys = cos_n_curve(n, N);
        for (int i = 0; i + 1 < N; ++i)
            dl->AddLine(to_screen(static_cast<float>(i), ys[static_cast<std::size_t>(i)]),
                        to_screen(static_cast<float>(i + 1), ys[static_cast<std::size_t>(i + 1)]),
                        colour, thickness);
    };
    curve(1.0f, IM_COL32(120, 120, 160, 255), 1.0f);
    curve(kLectureMaxN, IM_COL32(160, 130, 60, 255), 1.0f);
    curve(e.n, IM_COL32(255, 170, 40, 255), 3.0f);
    dl->AddText(to_screen(62.0f, std::cos(62.0f * std::numbers::pi_v<float> / 180.0f) + 0.02f),
                IM_COL32(140, 140, 190, 255), "n = 1");
    // The current α, marked on the curve.
    if (e.alpha_deg <= 90.0f) {
        const float y =
            specular_power(std::cos(e.alpha_deg * std::numbers::pi_v<float> / 180.0f), e.n);
        const ImVec2 top = to_screen(e.alpha_deg, 1.0f), bottom = to_screen(e.alpha_deg, 0.0f);
        dl->AddLine(top, bottom, IM_COL32(120, 220, 120, 200), 1.5f);
        const ImVec2 pt = to_screen(e.alpha_deg, y);
        dl->AddCircleFilled(pt, 0.3f * fs, IM_COL32(120, 240, 120, 255));
        char buf[64];
        std::snprintf(buf, sizeof buf, "α = %.1f°, cos^n α = %.3f", e.alpha_deg, y);
        const float tx = std::min(pt.x + 0.5f * fs, b.x - ImGui::CalcTextSize(buf).x);
        dl->AddText(ImVec2(tx, std::max(a.y, pt.y - 1.3f * fs)), IM_COL32(160, 255, 160, 255), buf);
    }
    ImGui::EndChild();
}

// --- [SECTION] vector diagram --------------------------------------------------------------
void draw_vector_diagram(const AppState& s, Language lang, ImVec2 size) {
    const ExplorerState& e = s.explorer;
    ImGui::BeginChild("diagram", size, true);
    wrapped_heading(label(Text::Diagram, lang));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float fs = ImGui::GetFontSize();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 O{p0.x + avail.x * 0.5f, p0.y + avail.y - 1.2f * fs};
    const float len = std::min(avail.x * 0.40f, avail.y - 2.6f * fs);
    if (len < 20.0f) {
        ImGui::EndChild();
        return;
    }
    // The surface, then the vectors from the point O.
    dl->AddLine(ImVec2(O.x - avail.x * 0.45f, O.y), ImVec2(O.x + avail.x * 0.45f, O.y), kAxis,
                2.0f);
    const DiagramVectors v = diagram_vectors(e);
    auto tip = [&](glm::vec2 d) { return ImVec2(O.x + d.x * len, O.y - d.y * len); };
    struct Arrow {
        glm::vec2 d;
        const char* name;
        ImU32 colour;
    };
    const Arrow arrows[] = {{v.N, "N", IM_COL32(230, 230, 230, 255)},
                            {v.L, "L", IM_COL32(255, 210, 60, 255)},
                            {v.R, "R", IM_COL32(90, 200, 255, 255)},
                            {v.V, "V", IM_COL32(120, 240, 120, 255)}};
    for (const Arrow& a : arrows) {
        arrow(dl, O, tip(a.d), a.colour, 2.5f);
        const ImVec2 t = tip(a.d * 1.08f);
        dl->AddText(ImVec2(t.x - 0.3f * fs, t.y - 0.6f * fs), a.colour, a.name);
    }
    // θ between N and L, θ between N and R, α between R and V.
    const float to_rad = std::numbers::pi_v<float> / 180.0f;
    const float th = e.theta_deg * to_rad, al = e.alpha_deg * to_rad;
    angle_arc(dl, O, len * 0.30f, -th, 0.0f, IM_COL32(255, 210, 60, 255), "θ");
    angle_arc(dl, O, len * 0.30f, 0.0f, th, IM_COL32(90, 200, 255, 255), "θ");
    angle_arc(dl, O, len * 0.55f, th - al, th, IM_COL32(120, 240, 120, 255), "α");
    char buf[64];
    std::snprintf(buf, sizeof buf, "β = %.1f°", e.beta_deg);
    dl->AddText(ImVec2(p0.x, O.y + 0.1f * fs), IM_COL32(180, 180, 180, 255), buf);
    ImGui::EndChild();
}

}  // namespace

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
    ImGui::TextColored(kHeading, "%s", label(Text::Title, lang).c_str());
    ImGui::SameLine();
    ImGui::TextColored(kDim, "  L = L_d + L_r + L_c + L_t   (lecture §4.3)");
    if (!s.font_message.empty()) ImGui::TextColored(kNoteColour, "%s", s.font_message.c_str());

    const LocalModel model = explorer_model(s.explorer);
    const std::vector<FormulaLine> lines = format_local_model(explorer_material(s.explorer), model);

    // Left: the inputs. Right: the terms, then the swatch, the plot and the diagram.
    const float left_w = std::max(vp->WorkSize.x * 0.40f, 300.0f);
    ImGui::BeginChild("controls", ImVec2(left_w, 0.0f), true);
    draw_controls(s, lang);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("results", ImVec2(0.0f, 0.0f), false);
    const float figures_h =
        std::max(ImGui::GetContentRegionAvail().y * 0.31f, 9.0f * ImGui::GetFontSize());
    ImGui::BeginChild("terms_area", ImVec2(0.0f, ImGui::GetContentRegionAvail().y - figures_h),
                      true);
    draw_terms(s, lang, lines);
    // The notes of lecture §4.3.3 and §4.3.4, where they apply.
    if (ambient_note_applies(s.explorer, model)) {
        ImGui::Spacing();
        wrapped_note(label(Text::AmbientNote, lang), kNoteColour);
    }
    if (s.explorer.transparent) {
        ImGui::Spacing();
        wrapped_note(label(Text::TransparencyNote, lang), kDim);
    }
    ImGui::EndChild();
    const float w = ImGui::GetContentRegionAvail().x;
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float h = ImGui::GetContentRegionAvail().y;
    draw_swatches(s, lang, model, ImVec2(w * 0.20f, h));
    ImGui::SameLine();
    draw_cos_n_plot(s, lang, ImVec2(w * 0.43f - gap, h));
    ImGui::SameLine();
    draw_vector_diagram(s, lang, ImVec2(0.0f, h));
    ImGui::EndChild();
    ImGui::End();
}

}  // namespace shadelab::app
