// The reference table of the per-step formulas (steps.h): each entry is the function the
// rasterizer's fast path inlines, so a render with this table gives the default's bits.
#include "shadelab/steps.h"

#include "shadelab/normals.h"

namespace shadelab {

glm::vec3 mean_normal(std::span<const glm::vec3> N_i) {
    NormalSum sum;
    for (glm::vec3 N : N_i) sum.add(N, 1.0f);  // every w_i = 1
    return sum.N_v();
}

const StepFunctions& reference_steps() {
    static const StepFunctions table = {
        [](glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) { return face_normal(p_1, p_2, p_3); },
        mean_normal,
        [](glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
            return lambert_diffuse(K_d, L_p, cos_theta);
        },
        reflect_about_normal,
        [](float cos_theta, float cos_alpha, float n) {
            return specular_gate(cos_theta, cos_alpha, specular_power(cos_alpha, n));
        },
        [](glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha) {
            return phong_specular(K_r, L_p, cos_n_alpha);
        },
        ambient_term,
        transmission_K_t,
        composite_transparent,
        edge_weights,
        [](float x_1, float x_2, EdgeWeights w) { return interpolate_edge(x_1, x_2, w); },
        [](glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) { return interpolate_edge(I_1, I_2, w); },
        [](float x_a, float x_b, float x_p) { return span_weights(x_a, x_b, x_p); },
        [](glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) { return interpolate_span(I_a, I_b, w); },
        phong_normal,
    };
    return table;
}

// Every entry is one function pointer; a new entry needs its line below.
static_assert(sizeof(StepFunctions) == 15 * sizeof(void (*)()), "complete_steps lists every entry");

void complete_steps(StepFunctions& t) {
    const StepFunctions& r = reference_steps();
    auto fill = [](auto& entry, auto reference) {
        if (!entry) entry = reference;
    };
    fill(t.face_normal, r.face_normal);
    fill(t.vertex_normal, r.vertex_normal);
    fill(t.diffuse, r.diffuse);
    fill(t.reflect, r.reflect);
    fill(t.cos_n_alpha, r.cos_n_alpha);
    fill(t.specular, r.specular);
    fill(t.ambient, r.ambient);
    fill(t.transmission, r.transmission);
    fill(t.composite, r.composite);
    fill(t.edge_weights, r.edge_weights);
    fill(t.edge_x, r.edge_x);
    fill(t.edge_I, r.edge_I);
    fill(t.span_weights, r.span_weights);
    fill(t.span_I, r.span_I);
    fill(t.phong_normal, r.phong_normal);
}

}  // namespace shadelab
