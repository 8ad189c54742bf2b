// The lecture's per-step formulas (docs/lecture.md §4.3, §4.4): the reference functions of
// the step table (StepFunctions, step_table.h: the seam where another version of a step, a
// student's in an exercise, runs inside the real rasterizer). `RenderOptions::steps` left
// empty draws with these on the fast path; given a table, the render takes the plain
// per-pixel path (no Phong lanes), calls the table at every step and records what it
// returned in the trace, as usual.
#pragma once

#include <span>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "shadelab/geometry.h"
#include "shadelab/lighting.h"
#include "shadelab/step_table.h"

namespace shadelab {

// The two weights of edge 1–2 at scanline y_p (EdgeWeights, step_table.h).
inline EdgeWeights edge_weights(float y_1, float y_2, float y_p) {
    return {(y_p - y_2) / (y_1 - y_2), (y_1 - y_p) / (y_1 - y_2)};
}
// x_a = x_1 w_1 + x_2 w_2, and I_a, z_a, N_a with the same weights.
template <class T>
inline T interpolate_edge(T v_1, T v_2, EdgeWeights w) {
    return v_1 * w.w_1 + v_2 * w.w_2;
}
// The span weights at x_p (SpanWeights, step_table.h); 1/(x_b − x_a) once per scanline.
inline float span_inverse(float x_a, float x_b) {
    return 1.0f / (x_b - x_a);
}
inline SpanWeights span_weights(float x_a, float x_b, float inv_dx, float x_p) {
    return {(x_b - x_p) * inv_dx, (x_p - x_a) * inv_dx};
}
inline SpanWeights span_weights(float x_a, float x_b, float x_p) {
    return span_weights(x_a, x_b, span_inverse(x_a, x_b), x_p);
}
// I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a).
template <class T>
inline T interpolate_span(T I_a, T I_b, SpanWeights w) {
    return I_a * w.w_a + I_b * w.w_b;
}
// Phong's N_p: N_a and N_b interpolated like I_p, then normalised; where they cancel (a zero
// N_p), the face's own unit normal.
inline glm::vec3 phong_normal(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 face_N) {
    const glm::vec3 N_p = interpolate_span(N_a, N_b, w);
    const float len = glm::length(N_p);
    return len > 0.0f ? N_p * (1.0f / len) : face_N;
}

// L_t = K_t · L_b + (1 − K_t) · L_p': the background weighted by K_t, the surface by the rest.
inline glm::vec3 composite_transparent(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime) {
    return K_t * L_b + (1.0f - K_t) * L_p_prime;
}

// N_v = (Σ N_i) / m, the lecture's plain mean of the unit face normals around a vertex.
glm::vec3 mean_normal(std::span<const glm::vec3> N_i);

// The reference functions, those the fast path inlines.
const StepFunctions& reference_steps();
// Fills every empty entry of `table` with the reference function.
void complete_steps(StepFunctions& table);

// The local model with every step taken from `steps` (the rasterizer's plain path).
void evaluate_local_model(const StepFunctions& steps, const Material& material, glm::vec3 N,
                          glm::vec3 V, std::span<const LightSample> lights, glm::vec3 L_b,
                          LocalModel& out);

}  // namespace shadelab
