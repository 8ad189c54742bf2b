// The local illumination model, SPEC §4.3, per RGB channel, returning every term.
#include "shadelab/lighting.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "shadelab/error.h"

namespace shadelab {

std::string_view to_string(SpecularModel m) {
    return m == SpecularModel::Constant ? "constant" : "schlick";
}
std::string_view to_string(AmbientMode m) {
    return m == AmbientMode::Fraction ? "fraction" : "constant";
}

// R = 2(N·L)N − L: L mirrored about N.
glm::vec3 reflect_about_normal(glm::vec3 N, glm::vec3 L) {
    return 2.0f * glm::dot(N, L) * N - L;
}

// L_d = K_d · L_p · cos θ; a surface facing away (cos θ < 0) gets nothing.
glm::vec3 lambert_diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
    return K_d * L_p * std::max(cos_theta, 0.0f);
}

// cos^n α, and 0 when R points away from the viewer (cos α <= 0), for every n >= 0.
// A whole n up to 128 (the usual case: the lecture's 0–10) is computed by repeated squaring,
// which is exact to a few ulps and several times faster than std::pow.
float specular_power(float cos_alpha, float n) {
    if (!(cos_alpha > 0.0f)) return 0.0f;
    if (n >= 0.0f && n <= 128.0f && n == std::floor(n)) {
        auto e = unsigned(n);
        float result = 1.0f, base = cos_alpha;
        while (e) {
            if (e & 1u) result *= base;
            base *= base;
            e >>= 1;
        }
        return result;
    }
    return std::pow(cos_alpha, n);
}

// Schlick's approximation of the Fresnel factor: K_r(θ) = K_r0 + (1 − K_r0)(1 − cos θ)^5.
glm::vec3 schlick_K_r(glm::vec3 K_r0, float cos_theta) {
    const float c = 1.0f - glm::clamp(cos_theta, 0.0f, 1.0f);
    const float c5 = c * c * c * c * c;
    return K_r0 + (glm::vec3(1.0f) - K_r0) * c5;
}

glm::vec3 specular_coefficient(const Material& m, float cos_theta) {
    return m.specular == SpecularModel::Schlick ? schlick_K_r(m.K_r, cos_theta) : m.K_r;
}

// K_t = K_0 − (K_0 − K_1)(1 − cos β)^p, literally: K_t is the weight of the background.
float transmission_K_t(float K_0, float K_1, float p, float cos_beta) {
    return K_0 - (K_0 - K_1) * std::pow(1.0f - cos_beta, p);
}

void light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                 bool in_shadow, LightTerms& t) {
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
    t.L_d = lambert_diffuse(material.K_d, L_p, cos_theta);
    // No specular highlight on a face the light does not reach (cos θ <= 0).
    t.cos_n_alpha = cos_theta > 0.0f ? specular_power(cos_alpha, material.n) : 0.0f;
    t.L_r = t.K_r * L_p * t.cos_n_alpha;
}

LightTerms light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                       bool in_shadow) {
    LightTerms t;
    light_terms(material, cos_theta, cos_alpha, L_p, in_shadow, t);
    return t;
}

void finish_local_model(const Material& material, LocalModel& model) {
    model.L_d = glm::vec3(0.0f);
    model.L_r = glm::vec3(0.0f);
    for (std::size_t i = 0; i < model.light_count; ++i) {
        model.L_d += model.lights[i].L_d;
        model.L_r += model.lights[i].L_r;
    }
    model.L_c = ambient_term(material, model.L_d, model.L_r);
    model.L_surface = model.L_d + model.L_r + model.L_c;
    if (!material.transparent) {
        model.K_t = 0.0f;
        model.L_t = glm::vec3(0.0f);
        model.L = model.L_surface;
        return;
    }
    // Transparency: L_t = K_t · L_b + (1 − K_t) · L_p', with L_p' the surface's own light.
    model.K_t = transmission_K_t(material.K_0, material.K_1, material.p, model.cos_beta);
    model.L_t = model.K_t * model.L_b + (1.0f - model.K_t) * model.L_surface;
    model.L = model.L_t;
}

void evaluate_local_model(const Material& material, glm::vec3 N, glm::vec3 V,
                          std::span<const LightSample> lights, glm::vec3 L_b, LocalModel& model) {
    assert(lights.size() <= kMaxLights && "at most kMaxLights lights");
    model.N = N;
    model.V = V;
    model.L_b = L_b;
    model.light_count = std::min(lights.size(), kMaxLights);
    for (std::size_t i = 0; i < model.light_count; ++i) {
        const LightSample& s = lights[i];
        // cos θ = N·L; the perfect reflection R = 2(N·L)N − L; cos α = R·V.
        const float cos_theta = glm::dot(N, s.L);
        const glm::vec3 R = reflect_about_normal(N, s.L);
        const float cos_alpha = glm::dot(R, V);
        LightTerms& t = model.lights[i];
        light_terms(material, cos_theta, cos_alpha, s.L_p, s.in_shadow, t);
        t.L = s.L;
        t.R = R;
    }
    model.cos_beta = std::min(std::abs(glm::dot(N, V)), 1.0f);
    finish_local_model(material, model);
}

SurfaceLight evaluate_surface_light(const Material& material, glm::vec3 N, glm::vec3 V,
                                    std::span<const LightSample> lights) {
    glm::vec3 L_d(0.0f), L_r(0.0f);
    for (const LightSample& s : lights) {
        const float cos_theta = glm::dot(N, s.L);
        const float cos_alpha = glm::dot(reflect_about_normal(N, s.L), V);
        if (s.in_shadow) continue;  // adds 0 to both sums, as light_terms' zeros would
        // The steps of light_terms, without keeping its record.
        L_d += lambert_diffuse(material.K_d, s.L_p, cos_theta);
        const float cos_n_alpha = cos_theta > 0.0f ? specular_power(cos_alpha, material.n) : 0.0f;
        L_r += specular_coefficient(material, cos_theta) * s.L_p * cos_n_alpha;
    }
    SurfaceLight out;
    out.L_surface = L_d + L_r + ambient_term(material, L_d, L_r);
    if (material.transparent)
        out.K_t = transmission_K_t(material.K_0, material.K_1, material.p,
                                   std::min(std::abs(glm::dot(N, V)), 1.0f));
    return out;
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
