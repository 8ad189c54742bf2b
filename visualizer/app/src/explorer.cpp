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
    return {glm::vec2(0.0f, 1.0f), glm::vec2(-std::sin(t), std::cos(t)),
            glm::vec2(std::sin(t), std::cos(t)), glm::vec2(std::sin(v), std::cos(v))};
}

}  // namespace shadelab::app
