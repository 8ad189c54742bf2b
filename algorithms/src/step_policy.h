// How the algorithms call the per-step formulas (steps.h): `ReferenceSteps` calls the
// reference functions directly, so the fast path inlines them; `TableSteps` calls through a
// StepFunctions table (an exercise's functions). Both have the same members, so one body of
// each algorithm, a template on the policy, serves both. Private to algorithms/src.
#pragma once

#include <span>

#include <glm/geometric.hpp>

#include "shadelab/steps.h"

namespace shadelab::detail {

struct ReferenceSteps {
    static constexpr bool kTable = false;
    static FaceNormal face_normal(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
        return shadelab::face_normal(p_1, p_2, p_3);
    }
    static glm::vec3 diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
        return lambert_diffuse(K_d, L_p, cos_theta);
    }
    static glm::vec3 reflect(glm::vec3 N, glm::vec3 L) { return reflect_about_normal(N, L); }
    static float cos_n_alpha(float cos_theta, float cos_alpha, float n) {
        return specular_gate(cos_theta, cos_alpha, specular_power(cos_alpha, n));
    }
    static glm::vec3 specular(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha) {
        return phong_specular(K_r, L_p, cos_n_alpha);
    }
    static glm::vec3 ambient(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
        return ambient_term(m, L_d, L_r);
    }
    static float transmission(float K_0, float K_1, float p, float cos_beta) {
        return transmission_K_t(K_0, K_1, p, cos_beta);
    }
    static glm::vec3 composite(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime) {
        return composite_transparent(K_t, L_b, L_p_prime);
    }
    static EdgeWeights edge_weights(float y_1, float y_2, float y_p) {
        return shadelab::edge_weights(y_1, y_2, y_p);
    }
    static float edge_x(float x_1, float x_2, EdgeWeights w) {
        return interpolate_edge(x_1, x_2, w);
    }
    static glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
        return interpolate_edge(I_1, I_2, w);
    }
    // inv_dx = 1/(x_b − x_a), taken once per scanline.
    static SpanWeights span_weights(float x_a, float x_b, float inv_dx, float x_p) {
        return shadelab::span_weights(x_a, x_b, inv_dx, x_p);
    }
    static glm::vec3 span_I(glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) {
        return interpolate_span(I_a, I_b, w);
    }
    static glm::vec3 phong_normal(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 face_N) {
        return shadelab::phong_normal(N_a, N_b, w, face_N);
    }
};

struct TableSteps {
    static constexpr bool kTable = true;
    const StepFunctions* f = nullptr;
    FaceNormal face_normal(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) const {
        return f->face_normal(p_1, p_2, p_3);
    }
    glm::vec3 vertex_normal(std::span<const glm::vec3> N_i) const { return f->vertex_normal(N_i); }
    glm::vec3 diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta) const {
        return f->diffuse(K_d, L_p, cos_theta);
    }
    glm::vec3 reflect(glm::vec3 N, glm::vec3 L) const { return f->reflect(N, L); }
    float cos_n_alpha(float cos_theta, float cos_alpha, float n) const {
        return f->cos_n_alpha(cos_theta, cos_alpha, n);
    }
    glm::vec3 specular(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha) const {
        return f->specular(K_r, L_p, cos_n_alpha);
    }
    glm::vec3 ambient(const Material& m, glm::vec3 L_d, glm::vec3 L_r) const {
        return f->ambient(m, L_d, L_r);
    }
    float transmission(float K_0, float K_1, float p, float cos_beta) const {
        return f->transmission(K_0, K_1, p, cos_beta);
    }
    glm::vec3 composite(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime) const {
        return f->composite(K_t, L_b, L_p_prime);
    }
    EdgeWeights edge_weights(float y_1, float y_2, float y_p) const {
        return f->edge_weights(y_1, y_2, y_p);
    }
    float edge_x(float x_1, float x_2, EdgeWeights w) const { return f->edge_x(x_1, x_2, w); }
    glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) const {
        return f->edge_I(I_1, I_2, w);
    }
    // The table's function takes x_p alone (the reference one gives the hoisted bits).
    SpanWeights span_weights(float x_a, float x_b, float /*inv_dx*/, float x_p) const {
        return f->span_weights(x_a, x_b, x_p);
    }
    glm::vec3 span_I(glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) const {
        return f->span_I(I_a, I_b, w);
    }
    glm::vec3 phong_normal(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 face_N) const {
        return f->phong_normal(N_a, N_b, w, face_N);
    }
};

// The local model at a point with the policy's steps (lighting.cpp instantiates both).
template <class Steps>
void evaluate_local_model_with(const Steps& steps, const Material& material, glm::vec3 N,
                               glm::vec3 V, std::span<const LightSample> lights, glm::vec3 L_b,
                               LocalModel& out);
// L_p' and K_t alone, by the same steps (the untraced path).
template <class Steps>
SurfaceLight evaluate_surface_light_with(const Steps& steps, const Material& material, glm::vec3 N,
                                         glm::vec3 V, std::span<const LightSample> lights);

}  // namespace shadelab::detail
