// Solutions the grader is tested with, one module with many variants (module.h): typical
// wrong answers for every exercise (each must lose points with the intended hint) and
// misbehaving ones (a crash, an exception, an endless loop, NaN) that must fail only the check
// they happen in. Plain formulas: the module links nothing but GLM.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "shadelab/grading/module.h"

namespace {

using namespace shadelab;

// --- face_normal ---
FaceNormal reversed_face(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    FaceNormal f;
    f.cross = glm::cross(p_3 - p_1, p_2 - p_1);  // the wrong order: the normal points inward
    f.area = glm::length(f.cross) / 2.0f;
    if (f.area > 0.0f) f.unit = f.cross / glm::length(f.cross);
    return f;
}
FaceNormal unnormalised_face(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    FaceNormal f;
    f.cross = glm::cross(p_2 - p_1, p_3 - p_1);
    f.area = glm::length(f.cross) / 2.0f;
    if (f.area > 0.0f) f.unit = f.cross;  // forgot / |cross|
    return f;
}
FaceNormal nan_face(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    FaceNormal f;
    f.cross = glm::cross(p_2 - p_1, p_3 - p_1);
    f.area = glm::length(f.cross) / 2.0f;
    f.unit = f.cross / glm::length(f.cross);  // 0/0 on a zero-area triangle
    return f;
}
// --- vertex_normal ---
glm::vec3 sum_normal(std::span<const glm::vec3> N_i) {
    glm::vec3 s(0.0f);
    for (glm::vec3 n : N_i) s += n;
    return s;
}
glm::vec3 unit_normal(std::span<const glm::vec3> N_i) {
    const glm::vec3 s = sum_normal(N_i);
    return glm::length(s) > 0.0f ? glm::normalize(s) : s;
}
// --- lambert ---
glm::vec3 unclamped_diffuse(glm::vec3 K_d, glm::vec3 L_p, float c) {
    return K_d * L_p * c;
}
glm::vec3 degrees_diffuse(glm::vec3 K_d, glm::vec3 L_p, float c) {  // "converts" to radians
    return K_d * L_p * std::max(std::cos(c * std::numbers::pi_v<float> / 180.0f), 0.0f);
}
// --- phong_specular ---
glm::vec3 glm_reflect(glm::vec3 N, glm::vec3 L) {
    return glm::reflect(L, N);  // the incident convention: −R
}
float no_theta_gate(float, float a, float n) {
    return a > 0.0f ? std::pow(a, n) : 0.0f;
}
float no_alpha_clamp(float t, float a, float n) {
    return t > 0.0f ? std::pow(a, n) : 0.0f;
}
// --- ambient ---
glm::vec3 always_fraction(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient_fraction * (L_d + L_r);
}
glm::vec3 tenth(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient == AmbientMode::Fraction ? 0.1f * (L_d + L_r) : m.ambient_constant;
}
// --- transparency ---
float swapped_K(float K_0, float K_1, float p, float c) {
    return K_1 - (K_1 - K_0) * std::pow(1.0f - c, p);
}
glm::vec3 swapped_composite(float K_t, glm::vec3 L_b, glm::vec3 L_p) {  // the slide's labels
    return (1.0f - K_t) * L_b + K_t * L_p;
}
// --- edge_x ---
EdgeWeights swapped_edge_weights(float y_1, float y_2, float y_p) {
    return {(y_1 - y_p) / (y_1 - y_2), (y_p - y_2) / (y_1 - y_2)};
}
EdgeWeights undivided_edge_weights(float y_1, float y_2, float y_p) {
    return {y_p - y_2, y_1 - y_p};
}
// --- edge_I ---
glm::vec3 mirror_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    return I_1 * w.w_2 + I_2 * w.w_1;
}
glm::vec3 first_term_edge_I(glm::vec3 I_1, glm::vec3, EdgeWeights w) {
    return I_1 * w.w_1;
}
// Misbehaving, but right everywhere else: only where the crossing is vertex 1 itself
// (w_1 = 1 exactly, which the grader's edge cases hold and its generated cases and renders
// do not), they crash, throw, loop forever, return NaN or end the process.
glm::vec3 right_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    return I_1 * w.w_1 + I_2 * w.w_2;
}
glm::vec3 crashing_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    if (w.w_1 == 1.0f) {  // a write to an unmapped page (not null: the sanitizers' null
                          // check would report it before the crash)
        volatile int* nowhere = reinterpret_cast<volatile int*>(std::uintptr_t(16));
        *nowhere = 1;
    }
    return right_edge_I(I_1, I_2, w);
}
glm::vec3 always_crashing_edge_I(glm::vec3, glm::vec3, EdgeWeights) {  // on every call
    volatile int* nowhere = reinterpret_cast<volatile int*>(std::uintptr_t(16));
    *nowhere = 1;
    return glm::vec3(0.0f);
}
glm::vec3 throwing_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    if (w.w_1 == 1.0f) throw std::runtime_error("I_a at vertex 1 is not implemented");
    return right_edge_I(I_1, I_2, w);
}
glm::vec3 looping_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    volatile bool forever = w.w_1 == 1.0f;
    while (forever) {
    }
    return right_edge_I(I_1, I_2, w);
}
glm::vec3 nan_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    if (w.w_1 == 1.0f) return glm::vec3(std::nanf(""));
    return right_edge_I(I_1, I_2, w);
}
glm::vec3 exiting_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    if (w.w_1 == 1.0f) std::exit(3);
    return right_edge_I(I_1, I_2, w);
}
// --- span_I ---
SpanWeights swapped_span_weights(float x_a, float x_b, float x_p) {
    return {(x_p - x_a) / (x_b - x_a), (x_b - x_p) / (x_b - x_a)};
}
glm::vec3 mean_span_I(glm::vec3 I_a, glm::vec3 I_b, SpanWeights) {
    return (I_a + I_b) * 0.5f;
}
// --- phong_normal ---
glm::vec3 unnormalised_N_p(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3) {
    return N_a * w.w_a + N_b * w.w_b;
}
glm::vec3 mirror_N_p(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 f) {
    const glm::vec3 N = N_a * w.w_b + N_b * w.w_a;
    return glm::length(N) > 0.0f ? glm::normalize(N) : f;
}

// --- the lecture's formulas, for the entries a variant does not get wrong: the grader
// wants every entry of an exercise from the module ---
glm::vec3 right_reflect(glm::vec3 N, glm::vec3 L) {
    return 2.0f * glm::dot(N, L) * N - L;
}
float right_cos_n_alpha(float t, float a, float n) {
    return t > 0.0f && a > 0.0f ? std::pow(a, n) : 0.0f;
}
glm::vec3 right_specular(glm::vec3 K_r, glm::vec3 L_p, float c) {
    return K_r * L_p * c;
}
float right_K_t(float K_0, float K_1, float p, float c) {
    return K_0 - (K_0 - K_1) * std::pow(1.0f - c, p);
}
glm::vec3 right_composite(float K_t, glm::vec3 L_b, glm::vec3 L_p) {
    return K_t * L_b + (1.0f - K_t) * L_p;
}
EdgeWeights right_edge_weights(float y_1, float y_2, float y_p) {
    return {(y_p - y_2) / (y_1 - y_2), (y_1 - y_p) / (y_1 - y_2)};
}
float right_edge_x(float x_1, float x_2, EdgeWeights w) {
    return x_1 * w.w_1 + x_2 * w.w_2;
}
SpanWeights right_span_weights(float x_a, float x_b, float x_p) {
    const float inv = 1.0f / (x_b - x_a);
    return {(x_b - x_p) * inv, (x_p - x_a) * inv};
}
glm::vec3 right_span_I(glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) {
    return I_a * w.w_a + I_b * w.w_b;
}

int variant_of(const std::string& e, const std::string& v, StepFunctions* t) {
    if (e == "face_normal" && v == "reversed") return t->face_normal = reversed_face, 0;
    if (e == "face_normal" && v == "unnormalised") return t->face_normal = unnormalised_face, 0;
    if (e == "face_normal" && v == "nan") return t->face_normal = nan_face, 0;
    if (e == "vertex_normal" && v == "sum") return t->vertex_normal = sum_normal, 0;
    if (e == "vertex_normal" && v == "normalised") return t->vertex_normal = unit_normal, 0;
    if (e == "lambert" && v == "no_clamp") return t->diffuse = unclamped_diffuse, 0;
    if (e == "lambert" && v == "degrees") return t->diffuse = degrees_diffuse, 0;
    if (e == "phong_specular" && v == "glm_reflect") return t->reflect = glm_reflect, 0;
    if (e == "phong_specular" && v == "no_theta_gate") return t->cos_n_alpha = no_theta_gate, 0;
    if (e == "phong_specular" && v == "no_alpha_clamp") return t->cos_n_alpha = no_alpha_clamp, 0;
    if (e == "ambient" && v == "always_fraction") return t->ambient = always_fraction, 0;
    if (e == "ambient" && v == "tenth") return t->ambient = tenth, 0;
    if (e == "transparency" && v == "swapped_K") return t->transmission = swapped_K, 0;
    if (e == "transparency" && v == "swapped_weights") return t->composite = swapped_composite, 0;
    if (e == "edge_x" && v == "swapped_weights") return t->edge_weights = swapped_edge_weights, 0;
    if (e == "edge_x" && v == "no_division") return t->edge_weights = undivided_edge_weights, 0;
    if (e == "edge_I" && v == "mirror") return t->edge_I = mirror_edge_I, 0;
    if (e == "edge_I" && v == "first_term") return t->edge_I = first_term_edge_I, 0;
    if (e == "edge_I" && v == "crash") return t->edge_I = crashing_edge_I, 0;
    if (e == "edge_I" && v == "crash_always") return t->edge_I = always_crashing_edge_I, 0;
    if (e == "edge_I" && v == "throw") return t->edge_I = throwing_edge_I, 0;
    if (e == "edge_I" && v == "loop") return t->edge_I = looping_edge_I, 0;
    if (e == "edge_I" && v == "nan") return t->edge_I = nan_edge_I, 0;
    if (e == "edge_I" && v == "exit") return t->edge_I = exiting_edge_I, 0;
    if (e == "span_I" && v == "swapped_weights") return t->span_weights = swapped_span_weights, 0;
    if (e == "span_I" && v == "mean") return t->span_I = mean_span_I, 0;
    if (e == "phong_normal" && v == "unnormalised") return t->phong_normal = unnormalised_N_p, 0;
    if (e == "phong_normal" && v == "mirror") return t->phong_normal = mirror_N_p, 0;
    return 1;  // no such variant
}

// The exercise's other entries, right.
template <class F>
void fill(F& entry, F right) {
    if (!entry) entry = right;
}
void complete(const std::string& e, StepFunctions* t) {
    if (e == "phong_specular") {
        fill(t->reflect, right_reflect);
        fill(t->cos_n_alpha, right_cos_n_alpha);
        fill(t->specular, right_specular);
    } else if (e == "transparency") {
        fill(t->transmission, right_K_t);
        fill(t->composite, right_composite);
    } else if (e == "edge_x") {
        fill(t->edge_weights, right_edge_weights);
        fill(t->edge_x, right_edge_x);
    } else if (e == "span_I") {
        fill(t->span_weights, right_span_weights);
        fill(t->span_I, right_span_I);
    }
}

}  // namespace

extern "C" int shadelab_exercise_module(int abi, const char* exercise, const char* variant,
                                        StepFunctions* t) {
    if (abi != SHADELAB_EXERCISE_ABI) return 1;
    const int found = variant_of(exercise, variant, t);
    if (found == 0) complete(exercise, t);
    return found;
}
