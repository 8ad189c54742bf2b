// The exercises' contract: the lecture's per-step formulas as a table of functions
// (docs/lecture.md §4.3, §4.4), the seam where another version of a step (a student's, in an
// exercise) runs inside the real rasterizer, and the weights its interpolation steps take.
// Types only: the formulas themselves (the reference functions) are steps.h's and
// lighting.h's, which a student's module is not built against.
#pragma once

#include <span>

#include <glm/vec3.hpp>

#include "shadelab/material.h"
#include "shadelab/mesh.h"

namespace shadelab {

// The two weights of linear interpolation along edge 1–2 at scanline y_p:
//   w_1 = (y_p − y_2)/(y_1 − y_2),  w_2 = (y_1 − y_p)/(y_1 − y_2).
// Symmetric in the edge's ends (swapping 1 and 2 swaps w_1 and w_2 bit for bit), which is
// what makes a shared edge cross every scanline at the same x from both triangles.
struct EdgeWeights {
    float w_1, w_2;
};

// The span weights at x_p: (x_b − x_p)/(x_b − x_a) for I_a and (x_p − x_a)/(x_b − x_a) for
// I_b. The division by x_b − x_a is done once per scanline: `inv_dx` = 1/(x_b − x_a).
struct SpanWeights {
    float w_a, w_b;
};

// One function per step. An entry left empty takes the reference function (complete_steps),
// so a table can replace one step and keep the rest. `vertex_normal` is the lecture's plain
// mean: it is called under NormalWeighting::Mean (the default); area and angle weighting keep
// the reference averaging. A table's function may return anything, NaN included: the render
// stays defined (NaN pixels, empty spans), and the trace records what came.
struct StepFunctions {
    // §4.4.2 step 1: the face normal and the vertex normal.
    FaceNormal (*face_normal)(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3);
    glm::vec3 (*vertex_normal)(std::span<const glm::vec3> N_i);  // N_v (the plain mean)
    // §4.3: the local model's terms.
    glm::vec3 (*diffuse)(glm::vec3 K_d, glm::vec3 L_p, float cos_theta);     // L_d
    glm::vec3 (*reflect)(glm::vec3 N, glm::vec3 L);                          // R
    float (*cos_n_alpha)(float cos_theta, float cos_alpha, float n);         // cos^n α as used
    glm::vec3 (*specular)(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha);  // L_r
    glm::vec3 (*ambient)(const Material& m, glm::vec3 L_d, glm::vec3 L_r);   // L_c
    float (*transmission)(float K_0, float K_1, float p, float cos_beta);    // K_t
    glm::vec3 (*composite)(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime);   // L_t
    // §4.4.2 step 3: the scanline's crossings and the span.
    EdgeWeights (*edge_weights)(float y_1, float y_2, float y_p);
    float (*edge_x)(float x_1, float x_2, EdgeWeights w);              // x_a, x_b
    glm::vec3 (*edge_I)(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w);  // I_a, I_b; N_a, N_b
    SpanWeights (*span_weights)(float x_a, float x_b, float x_p);
    glm::vec3 (*span_I)(glm::vec3 I_a, glm::vec3 I_b, SpanWeights w);  // I_p
    // §4.4.3: Phong's normal at the pixel.
    glm::vec3 (*phong_normal)(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 face_N);
};

}  // namespace shadelab
