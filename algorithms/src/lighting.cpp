// The local illumination model, docs/lecture.md §4.3, per RGB channel, returning every term.
#include "shadelab/lighting.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/steps.h"
#include "step_policy.h"

namespace shadelab {

std::string_view to_string(SpecularModel m) {
    return m == SpecularModel::Constant ? "constant" : "schlick";
}
std::string_view to_string(AmbientMode m) {
    return m == AmbientMode::Fraction ? "fraction" : "constant";
}

// R = 2(N·L)N − L: L mirrored about N.
glm::vec3 reflect_about_normal(glm::vec3 N, glm::vec3 L) {
    return reflect_given_cos(N, L, glm::dot(N, L));
}

glm::vec3 specular_coefficient(const Material& m, float cos_theta) {
    return m.specular == SpecularModel::Schlick ? schlick_K_r(m.K_r, cos_theta) : m.K_r;
}

// K_t = K_0 − (K_0 − K_1)(1 − cos β)^p, literally: K_t is the weight of the background.
float transmission_K_t(float K_0, float K_1, float p, float cos_beta) {
    return K_0 - (K_0 - K_1) * std::pow(1.0f - cos_beta, p);
}

// [SECTION] the model's body, once, on a step policy (step_policy.h) --------------------------

namespace detail {

template <class Steps>
void light_terms_with(const Steps& s, const Material& material, float cos_theta, float cos_alpha,
                      glm::vec3 L_p, bool in_shadow, LightTerms& t) {
    t.L_p = L_p;
    t.cos_theta = cos_theta;
    t.cos_alpha = cos_alpha;
    t.in_shadow = in_shadow;
    t.K_r = specular_coefficient(material, cos_theta);
    if (in_shadow) {  // no direct light reaches the point: L_d = L_r = 0
        t.cos_n_alpha = 0.0f;
        t.L_d = t.L_r = glm::vec3(0.0f);
        return;
    }
    t.L_d = s.diffuse(material.K_d, L_p, cos_theta);
    // No specular highlight on a face the light does not reach (cos θ <= 0).
    t.cos_n_alpha = s.cos_n_alpha(cos_theta, cos_alpha, material.n);
    t.L_r = s.specular(t.K_r, L_p, t.cos_n_alpha);
}

template <class Steps>
void finish_local_model_with(const Steps& s, const Material& material, LocalModel& model) {
    model.L_d = glm::vec3(0.0f);
    model.L_r = glm::vec3(0.0f);
    for (std::size_t i = 0; i < model.light_count; ++i) {
        model.L_d += model.lights[i].L_d;
        model.L_r += model.lights[i].L_r;
    }
    model.L_c = s.ambient(material, model.L_d, model.L_r);
    model.L_surface = model.L_d + model.L_r + model.L_c;
    if (!material.transparent) {
        model.K_t = 0.0f;
        model.L_t = glm::vec3(0.0f);
        model.L = model.L_surface;
        return;
    }
    // Transparency: L_t = K_t · L_b + (1 − K_t) · L_p', with L_p' the surface's own light.
    model.K_t = s.transmission(material.K_0, material.K_1, material.p, model.cos_beta);
    model.L_t = s.composite(model.K_t, model.L_b, model.L_surface);
    model.L = model.L_t;
}

template <class Steps>
void evaluate_local_model_with(const Steps& s, const Material& material, glm::vec3 N, glm::vec3 V,
                               std::span<const LightSample> lights, glm::vec3 L_b,
                               LocalModel& model) {
    assert(lights.size() <= kMaxLights && "at most kMaxLights lights");
    model.N = N;
    model.V = V;
    model.L_b = L_b;
    model.light_count = std::min(lights.size(), kMaxLights);
    for (std::size_t i = 0; i < model.light_count; ++i) {
        const LightSample& l = lights[i];
        // cos θ = N·L; the perfect reflection R = 2(N·L)N − L; cos α = R·V.
        const float cos_theta = glm::dot(N, l.L);
        const glm::vec3 R = s.reflect(N, l.L);
        const float cos_alpha = glm::dot(R, V);
        LightTerms& t = model.lights[i];
        light_terms_with(s, material, cos_theta, cos_alpha, l.L_p, l.in_shadow, t);
        t.L = l.L;
        t.R = R;
    }
    model.cos_beta = cos_beta_of(N, V);
    finish_local_model_with(s, material, model);
}

template <class Steps>
SurfaceLight evaluate_surface_light_with(const Steps& s, const Material& material, glm::vec3 N,
                                         glm::vec3 V, std::span<const LightSample> lights) {
    glm::vec3 L_d(0.0f), L_r(0.0f);
    for (const LightSample& l : lights) {
        const float cos_theta = glm::dot(N, l.L);
        const float cos_alpha = glm::dot(s.reflect(N, l.L), V);
        if (l.in_shadow) continue;  // adds 0 to both sums, as light_terms' zeros would
        // The steps of light_terms, without keeping its record.
        L_d += s.diffuse(material.K_d, l.L_p, cos_theta);
        const float cos_n_alpha = s.cos_n_alpha(cos_theta, cos_alpha, material.n);
        L_r += s.specular(specular_coefficient(material, cos_theta), l.L_p, cos_n_alpha);
    }
    SurfaceLight out;
    out.L_surface = L_d + L_r + s.ambient(material, L_d, L_r);
    if (material.transparent)
        out.K_t = s.transmission(material.K_0, material.K_1, material.p, cos_beta_of(N, V));
    return out;
}

template void evaluate_local_model_with(const ReferenceSteps&, const Material&, glm::vec3,
                                        glm::vec3, std::span<const LightSample>, glm::vec3,
                                        LocalModel&);
template void evaluate_local_model_with(const TableSteps&, const Material&, glm::vec3, glm::vec3,
                                        std::span<const LightSample>, glm::vec3, LocalModel&);
template SurfaceLight evaluate_surface_light_with(const ReferenceSteps&, const Material&, glm::vec3,
                                                  glm::vec3, std::span<const LightSample>);
template SurfaceLight evaluate_surface_light_with(const TableSteps&, const Material&, glm::vec3,
                                                  glm::vec3, std::span<const LightSample>);

}  // namespace detail

// [SECTION] the public entry points -----------------------------------------------------------

void light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                 bool in_shadow, LightTerms& t) {
    detail::light_terms_with(detail::ReferenceSteps{}, material, cos_theta, cos_alpha, L_p,
                             in_shadow, t);
}

LightTerms light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                       bool in_shadow) {
    LightTerms t;
    light_terms(material, cos_theta, cos_alpha, L_p, in_shadow, t);
    return t;
}

void finish_local_model(const Material& material, LocalModel& model) {
    detail::finish_local_model_with(detail::ReferenceSteps{}, material, model);
}

void evaluate_local_model(const Material& material, glm::vec3 N, glm::vec3 V,
                          std::span<const LightSample> lights, glm::vec3 L_b, LocalModel& model) {
    detail::evaluate_local_model_with(detail::ReferenceSteps{}, material, N, V, lights, L_b, model);
}

void evaluate_local_model(const StepFunctions& steps, const Material& material, glm::vec3 N,
                          glm::vec3 V, std::span<const LightSample> lights, glm::vec3 L_b,
                          LocalModel& model) {
    detail::evaluate_local_model_with(detail::TableSteps{&steps}, material, N, V, lights, L_b,
                                      model);
}

SurfaceLight evaluate_surface_light(const Material& material, glm::vec3 N, glm::vec3 V,
                                    std::span<const LightSample> lights) {
    return detail::evaluate_surface_light_with(detail::ReferenceSteps{}, material, N, V, lights);
}

LocalModel evaluate_local_model(const Material& material, glm::vec3 N, glm::vec3 V,
                                std::span<const LightSample> lights, glm::vec3 L_b) {
    LocalModel model;
    evaluate_local_model(material, N, V, lights, L_b, model);
    return model;
}

LocalModel local_model_from_angles(const Material& material, float theta_deg, float alpha_deg,
                                   float beta_deg, glm::vec3 L_p, glm::vec3 L_b) {
    const char* names[] = {"theta", "alpha", "beta"};
    const float values[] = {theta_deg, alpha_deg, beta_deg};
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(values[i]))
            throw InputError(ErrorCode::OutOfRange, names[i], "expected a finite angle in degrees");
    }
    const float to_rad = std::numbers::pi_v<float> / 180.0f;
    const float theta = theta_deg * to_rad, alpha = alpha_deg * to_rad, beta = beta_deg * to_rad;
    LocalModel model;
    model.N = glm::vec3(0.0f, 0.0f, 1.0f);
    model.V = glm::vec3(-std::sin(beta), 0.0f, std::cos(beta));
    model.L_b = L_b;
    model.light_count = 1;
    LightTerms& t = model.lights[0];
    t = light_terms(material, std::cos(theta), std::cos(alpha), L_p, false);
    t.L = glm::vec3(std::sin(theta), 0.0f, std::cos(theta));
    t.R = reflect_about_normal(model.N, t.L);
    model.cos_beta = std::cos(beta);
    finish_local_model(material, model);
    return model;
}

}  // namespace shadelab
