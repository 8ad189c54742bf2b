// Derivations: the steps of the trace as lines in the lecture's notation with the recorded
// numbers substituted, e.g.
//     I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
//         = 0.613 · (85.5 − 90.2)/(80.1 − 90.2) + 0.402 · (80.1 − 85.5)/(80.1 − 90.2) = 0.515
// `shadelab trace show`, the visualizer's formula panel and the figures all print these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/trace.h"

namespace shadelab {

// The formula a step uses (SPEC section in the comment).
enum class Formula {
    NormalAverage,  // N_v = Σ N_i / m                              §4.4.2 step 1
    LocalModel,     // L = L_d + L_r + L_c + L_t                      §4.3
    EdgeA,          // I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (…)    §4.4.2 step 3
    EdgeB,          // I_b = I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (…)
    Span,           // I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (…)
    NormalSpan,     // N_p = N_a (…) + N_b (…), then N_p / |N_p|     §4.4.3
    Composite,      // L_t = K_t L_b + (1 − K_t) L_p'                 §4.3.5
};
// The symbolic form of a formula, as one line of UTF-8 ("I_a = I_1 (y_p − y_2)/…").
const char* formula_text(Formula f);

struct DerivationOptions {
    int precision = 3;        // decimals
    bool local_model = true;  // include every term of the local model at each lighting
};

// The whole derivation of one pixel record: its triangle and vertices, the normal
// averagings and vertex lightings behind them (as recorded), its scanline's I_a and I_b
// (or N_a, N_b), I_p (or N_p and its lighting), depth test, shadow and transparency.
std::vector<std::string> derive_pixel(const Trace& trace, std::uint32_t pixel,
                                      const DerivationOptions& options = {});
// One scanline's crossings: x_a, x_b, I_a, I_b with their terms.
std::vector<std::string> derive_scanline(const Trace& trace, std::uint32_t scanline,
                                         const DerivationOptions& options = {});
// One vertex: its normal averaging and (Gouraud) its lighting I.
std::vector<std::string> derive_vertex(const Trace& trace, std::uint32_t vertex,
                                       const DerivationOptions& options = {});
// The local model of a LightingRecord, line by line (uses formula.h).
std::vector<std::string> derive_lighting(const Trace& trace, std::uint32_t lighting,
                                         std::uint32_t material,
                                         const DerivationOptions& options = {});

// "(0.613, 0.402, 0.100)", or "0.613" when the three channels agree.
std::string format_rgb(glm::vec3 v, int precision = 3);

}  // namespace shadelab
