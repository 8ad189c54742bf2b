// The local illumination model (局所的照明モデル), docs/lecture.md §4.3, per RGB channel:
//     L = L_d + L_r + L_c + L_t
//     L_d = K_d · L_p · cos θ                       Lambert, 0 when cos θ < 0
//     L_r = K_r · L_p · cos^n α                     Phong, 0 when cos α < 0 or cos θ <= 0
//     L_c = (1/10)(L_d + L_r)   or a given constant ambient
//     L_t = K_t · L_b + (1 − K_t) · L_p'            K_t = K_0 − (K_0 − K_1)(1 − cos β)^p
// Every intermediate value is returned, so the trace, the explorer and the figures show
// the numbers that were used. All vectors are world-space; N, L, V are unit vectors. The
// material's parameters are material.h's.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "shadelab/material.h"

namespace shadelab {

std::string_view to_string(SpecularModel m);
std::string_view to_string(AmbientMode m);

// One light as seen from the shaded point.
struct LightSample {
    glm::vec3 L{0.0f, 0.0f, 1.0f};    // unit vector from the point towards the light
    glm::vec3 L_p{1.0f, 1.0f, 1.0f};  // the light's intensity per channel
    bool in_shadow = false;           // a shadowed point gets no L_d or L_r from this light
};

// Everything one light contributes at one point.
struct LightTerms {
    glm::vec3 L{0.0f};
    glm::vec3 L_p{0.0f};
    glm::vec3 R{0.0f};         // perfect reflection direction R = 2(N·L)N − L
    float cos_theta = 0.0f;    // N·L (may be negative: faces away)
    float cos_alpha = 0.0f;    // R·V (may be negative)
    float cos_n_alpha = 0.0f;  // cos^n α as used (0 when cos α <= 0 or cos θ <= 0)
    glm::vec3 K_r{0.0f};       // the specular coefficient used (constant or Schlick)
    glm::vec3 L_d{0.0f};       // K_d · L_p · max(cos θ, 0)
    glm::vec3 L_r{0.0f};       // K_r · L_p · cos^n α
    bool in_shadow = false;    // then L_d = L_r = 0 whatever the angles
};

inline constexpr std::size_t kMaxLights = 8;

// The whole local model at one point.
struct LocalModel {
    glm::vec3 N{0.0f};
    glm::vec3 V{0.0f};
    std::array<LightTerms, kMaxLights> lights{};
    std::size_t light_count = 0;
    glm::vec3 L_d{0.0f};        // Σ over lights
    glm::vec3 L_r{0.0f};        // Σ over lights
    glm::vec3 L_c{0.0f};        // ambient
    float cos_beta = 1.0f;      // |N·V|, the angle of incidence of the view ray
    float K_t = 0.0f;           // background weight (0 for an opaque material)
    glm::vec3 L_surface{0.0f};  // L_p' = L_d + L_r + L_c, the surface's own brightness
    glm::vec3 L_b{0.0f};        // brightness of what lies behind (transparent only)
    glm::vec3 L_t{0.0f};        // K_t · L_b + (1 − K_t) · L_p' (transparent only, else 0)
    glm::vec3 L{0.0f};          // total: L_surface when opaque, L_t when transparent
};

// --- The single steps: one copy of each formula --------------------------------------------
// The traced and the untraced rasterizer, the Phong lane kernel and the explorer all call
// these; the templates take a float (one channel, one lane) or a glm::vec3 (three channels)
// and do the same operations in the same order for both, so every path gets the same bits.

// The largest exponent n that cos^n α takes by repeated squaring (a whole n within it);
// beyond it, or for a fractional n, std::pow.
inline constexpr float kWholeExponentMax = 128.0f;
inline bool is_whole_exponent(float n) {
    return n >= 0.0f && n <= kWholeExponentMax && n == std::floor(n);
}

// R = 2(N·L)N − L: L mirrored about N, given cos θ = N·L already taken (the Phong lanes
// take the dot products over arrays of pixels and record R with this).
inline glm::vec3 reflect_given_cos(glm::vec3 N, glm::vec3 L, float cos_theta) {
    return 2.0f * cos_theta * N - L;
}
// R = 2(N·L)N − L: L mirrored about N.
glm::vec3 reflect_about_normal(glm::vec3 N, glm::vec3 L);

// L_d = K_d · L_p · cos θ (Lambert); a surface facing away (cos θ < 0) gets nothing. In two
// steps, so a batch clamps cos θ once per lane for all three channels.
inline float lambert_cos(float cos_theta) {  // max(cos θ, 0)
    return std::max(cos_theta, 0.0f);
}
template <class T>
inline T lambert_term(T K_d, T L_p, float clamped_cos_theta) {  // K_d · L_p · max(cos θ, 0)
    return K_d * L_p * clamped_cos_theta;
}
template <class T>
inline T lambert_diffuse(T K_d, T L_p, float cos_theta) {
    return lambert_term(K_d, L_p, lambert_cos(cos_theta));
}

// base^e by repeated squaring, for a float or a batch of lanes (anything with *=).
template <class T>
inline T whole_power(T base, unsigned e) {
    T result(1.0f);
    while (e) {
        if (e & 1u) result *= base;
        base *= base;
        e >>= 1;
    }
    return result;
}
// cos^n α, and 0 when R points away from the viewer (cos α <= 0), for every n >= 0. A whole
// n up to kWholeExponentMax (the usual case: the lecture's 0–10) by repeated squaring, which
// is exact to a few ulps and several times faster than std::pow.
inline float specular_power(float cos_alpha, float n) {
    if (!(cos_alpha > 0.0f)) return 0.0f;
    return is_whole_exponent(n) ? whole_power(cos_alpha, unsigned(n)) : std::pow(cos_alpha, n);
}
// cos^n α as the model uses it, from the power already taken: no highlight where R points
// away (cos α <= 0) or on a face the light does not reach (cos θ <= 0).
inline float specular_gate(float cos_theta, float cos_alpha, float power) {
    const float spec = cos_alpha > 0.0f ? power : 0.0f;
    return cos_theta > 0.0f ? spec : 0.0f;
}

// L_r = K_r · L_p · cos^n α (Phong).
template <class T>
inline T phong_specular(T K_r, T L_p, float cos_n_alpha) {
    return K_r * L_p * cos_n_alpha;
}

// Schlick's approximation of the Fresnel factor: K_r(θ) = K_r0 + (1 − K_r0)(1 − cos θ)^5,
// in two steps so a batch takes the fifth power once per lane for all three channels.
inline float schlick_weight(float cos_theta) {  // (1 − cos θ)^5, cos θ clamped to [0, 1]
    const float c = 1.0f - std::clamp(cos_theta, 0.0f, 1.0f);
    return c * c * c * c * c;
}
template <class T>
inline T schlick_mix(T K_r0, float weight) {  // K_r0 + (1 − K_r0) · weight
    return K_r0 + (T(1.0f) - K_r0) * weight;
}
inline glm::vec3 schlick_K_r(glm::vec3 K_r0, float cos_theta) {
    return schlick_mix(K_r0, schlick_weight(cos_theta));
}

// cos β = |N·V|, at most 1: the angle of incidence of the view ray.
inline float cos_beta_of(glm::vec3 N, glm::vec3 V) {
    return std::min(std::abs(glm::dot(N, V)), 1.0f);
}

glm::vec3 specular_coefficient(const Material& m, float cos_theta);     // constant or Schlick
float transmission_K_t(float K_0, float K_1, float p, float cos_beta);  // K_t

// Evaluates the local model at a point with unit normal N and unit view vector V
// (towards the viewer). Precondition: lights.size() <= kMaxLights and finite inputs (the
// scene loader and the rasterizer's entry check them; asserted in debug builds).
// L_b is used only by transparent materials. Never throws, never allocates.
LocalModel evaluate_local_model(const Material& material, glm::vec3 N, glm::vec3 V,
                                std::span<const LightSample> lights,
                                glm::vec3 L_b = glm::vec3(0.0f));
// The same into `out`, for the rasterizer's inner loop: every field the result depends on is
// written (lights beyond lights.size() are left as they were), so one LocalModel can be
// reused from pixel to pixel without clearing its kMaxLights entries each time.
void evaluate_local_model(const Material& material, glm::vec3 N, glm::vec3 V,
                          std::span<const LightSample> lights, glm::vec3 L_b, LocalModel& out);

// One light's terms from its cosines: the arithmetic shared by both entry points.
LightTerms light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                       bool in_shadow);
void light_terms(const Material& material, float cos_theta, float cos_alpha, glm::vec3 L_p,
                 bool in_shadow, LightTerms& out);  // the same, written in place

// The ambient, transparency and total of a LocalModel whose lights are filled in.
void finish_local_model(const Material& material, LocalModel& model);

// L_c: the slide's fraction of the direct light at the point, or a given constant.
inline glm::vec3 ambient_term(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient == AmbientMode::Fraction ? m.ambient_fraction * (L_d + L_r)
                                              : m.ambient_constant;
}

// The surface's own brightness L_p' = L_d + L_r + L_c and K_t (0 when opaque), by the same
// steps in the same order as evaluate_local_model, keeping none of the terms: the path of
// the untraced rasterizer, which needs only these two values per pixel.
struct SurfaceLight {
    glm::vec3 L_surface{0.0f};
    float K_t = 0.0f;
};
SurfaceLight evaluate_surface_light(const Material& material, glm::vec3 N, glm::vec3 V,
                                    std::span<const LightSample> lights);

// The classroom calculator and the explorer: one light given by its angles instead of
// vectors. θ: between N and L; α: between V and R; β: between V and N (degrees). The three
// are independent inputs, as the formulas use them: cos α is cos(α) as given, not R·V.
// The result's N = +z, L at θ in the xz-plane, R its mirror image, V at β opposite L.
// Throws InputError(OutOfRange) for a non-finite angle.
LocalModel local_model_from_angles(const Material& material, float theta_deg, float alpha_deg,
                                   float beta_deg, glm::vec3 L_p, glm::vec3 L_b = glm::vec3(0.0f));

}  // namespace shadelab
