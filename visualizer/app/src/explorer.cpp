// The local-model explorer's logic (lecture §4.3): state → Material → LocalModel → lines.
#include "shadelab/app/explorer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/common.hpp>

namespace shadelab::app {

Material explorer_material(const ExplorerState& s) {
    Material m;
    m.name = "explorer";
    m.K_d = s.K_d;
    m.specular = s.schlick ? SpecularModel::Schlick : SpecularModel::Constant;
    m.K_r = glm::vec3(s.K_r);
    m.n = s.n;
    m.ambient = s.ambient;
    m.ambient_fraction = s.ambient_fraction;
    m.ambient_constant = glm::vec3(s.ambient_constant);
    m.transparent = s.transparent;
    m.K_0 = s.K_0;
    m.K_1 = s.K_1;
    m.p = s.p;
    return m;
}

LocalModel explorer_model(const ExplorerState& s) {
    return local_model_from_angles(explorer_material(s), s.theta_deg, s.alpha_deg, s.beta_deg,
                                   glm::vec3(s.L_p), s.L_b);
}

std::vector<FormulaLine> explorer_lines(const ExplorerState& s) {
    return format_local_model(explorer_material(s), explorer_model(s));
}

bool ambient_note_applies(const ExplorerState& s, const LocalModel& m) {
    if (s.ambient != AmbientMode::Fraction) return false;
    const glm::vec3 direct = m.L_d + m.L_r;
    return direct.x == 0.0f || direct.y == 0.0f || direct.z == 0.0f;
}

std::vector<float> cos_n_curve(float n, int samples) {
    std::vector<float> out;
    if (samples < 2) return out;
    out.reserve(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) {
        const float alpha = 0.5f * std::numbers::pi_v<float> * static_cast<float>(i) /
                            static_cast<float>(samples - 1);
        out.push_back(specular_power(std::cos(alpha), n));
    }
    return out;
}

glm::vec3 display_colour(glm::vec3 L) {
    return glm::clamp(L, glm::vec3(0.0f), glm::vec3(1.0f));
}

DiagramVectors diagram_vectors(const ExplorerState& s) {
    const float to_rad = std::numbers::pi_v<float> / 180.0f;
    const float t = s.theta_deg * to_rad;
    const float v = (s.theta_deg - s.alpha_deg) * to_rad;  // V: α from R towards N
    DiagramVectors d{glm::vec2(0.0f, 1.0f), glm::vec2(-std::sin(t), std::cos(t)),
                     glm::vec2(std::sin(t), std::cos(t)), glm::vec2(std::sin(v), std::cos(v))};
    d.faces_away = std::cos(t) < -1e-6f;  // θ = 90° is grazing (cos θ ≈ −4e-8), not away
    return d;
}

PlotMark plot_mark(const LocalModel& m) {
    PlotMark p;
    const LightTerms& t = m.lights[0];
    p.value = t.cos_n_alpha;  // what the table prints for cos^n α
    if (t.in_shadow) {
        p.on_curve = false;
        p.reason = FormulaCase::InShadow;
    } else if (t.cos_theta <= 0.0f) {
        p.on_curve = false;
        p.reason = FormulaCase::NoSpecularBack;
    }
    return p;
}

ResultsLayout results_layout(float width, float height, float font_px, float swatch_w, float gap) {
    ResultsLayout r;
    const float fs = font_px;
    r.compact = width < 28.0f * fs || height < 26.0f * fs;
    const float min_w = kFigureMinWidth * fs;
    const float row_h =
        r.compact ? kFigureMinHeight * fs : std::max(height * 0.36f, kFigureMinHeight * fs);
    swatch_w = std::min(swatch_w, width);
    if (swatch_w + 2.0f * (min_w + gap) <= width) {
        // One row: the swatch, then the plot (55 %) and the diagram share the rest.
        const float rest = width - swatch_w - 2.0f * gap;
        r.swatch = {0.0f, 0.0f, swatch_w, row_h};
        r.plot = {swatch_w + gap, 0.0f, std::clamp(rest * 0.55f, min_w, rest - min_w), row_h};
        r.diagram = {r.plot.x + r.plot.w + gap, 0.0f, width - (r.plot.x + r.plot.w + gap), row_h};
        r.figures_h = row_h;
    } else if (swatch_w + gap + min_w <= width) {
        // Two rows: the swatch and the plot, then the diagram across the whole width.
        r.swatch = {0.0f, 0.0f, swatch_w, row_h};
        r.plot = {swatch_w + gap, 0.0f, width - swatch_w - gap, row_h};
        r.diagram = {0.0f, row_h + gap, width, row_h};
        r.figures_h = 2.0f * row_h + gap;
    } else {
        // One figure per row.
        r.swatch = {0.0f, 0.0f, width, row_h};
        r.plot = {0.0f, row_h + gap, width, row_h};
        r.diagram = {0.0f, 2.0f * (row_h + gap), width, row_h};
        r.figures_h = 3.0f * row_h + 2.0f * gap;
    }
    return r;
}

}  // namespace shadelab::app
