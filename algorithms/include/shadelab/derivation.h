// Derivations: the steps of the trace as lines in the lecture's notation with the recorded
// numbers substituted, e.g.
//     I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
//         = 0.613 · (85.5 − 90.2)/(80.1 − 90.2) + 0.402 · (80.1 − 85.5)/(80.1 − 90.2) = 0.515
// `shadelab trace show`, the visualizer's formula panel and the figures all read these.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/formula.h"
#include "shadelab/trace.h"

namespace shadelab {

// One line of a derivation, as data: the formula it evaluates (from the one table in
// formula.h), its symbolic form, the forms with the numbers substituted, the value, and the
// record behind them. The player's formula panel, the figures and the lessons read these;
// `trace show` prints them with to_text.
//   stacked:    I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
//                   = 0.613 · (85.5 − 90.2)/(80.1 − 90.2) + 0.402 · (80.1 − 85.5)/(…)
//                   = 0.613 · 0.4653 + 0.402 · 0.5347 = 0.515
//   one line:   N = N_v / |N_v| = (0.000, 0.707, 0.707)
//   statement:  the vertices, numbered as on this scanline (upper half):
struct DerivationLine {
    int depth = 0;                   // nesting; printed as two spaces each
    std::optional<Formula> formula;  // none: a statement (a heading, a fact, a note)
    std::string label;               // printed before the name ("transparent: ")
    std::string name;                // the left-hand side ("I_a"); empty for a statement
    std::string symbolic;            // its symbolic form (formula_symbolic)
    std::vector<std::string> steps;  // the right-hand sides with numbers, in order
    std::string value;               // the result as printed; may be empty
    std::string text;                // a statement, or a one-line form as printed
    RecordRef record;                // the record the numbers came from
};
// The printed lines of a derivation (a stacked line takes one per step).
std::vector<std::string> to_text(const std::vector<DerivationLine>& lines);

struct DerivationOptions {
    int precision = 3;        // decimals
    bool local_model = true;  // include every term of the local model at each lighting
    // The words of the lines (the formulas and numbers are the same in every language);
    // ja+en: Japanese followed by the English in parentheses (`--lang ja+en`).
    Language language = Language::English;
};

// The whole derivation of one pixel record: its triangle and vertices, the normal
// averagings and vertex lightings behind them (as recorded), its scanline's I_a and I_b
// (or N_a, N_b), I_p (or N_p and its lighting), depth test, shadow and transparency.
std::vector<DerivationLine> derive_pixel_lines(const Trace& trace, std::uint32_t pixel,
                                               const DerivationOptions& options = {});
// One scanline's crossings: x_a, x_b, I_a, I_b with their terms.
std::vector<DerivationLine> derive_scanline_lines(const Trace& trace, std::uint32_t scanline,
                                                  const DerivationOptions& options = {});
// One vertex: its normal averaging and (Gouraud) its lighting I.
std::vector<DerivationLine> derive_vertex_lines(const Trace& trace, std::uint32_t vertex,
                                                const DerivationOptions& options = {});
// The local model of a LightingRecord, line by line (format_local_model's lines).
std::vector<DerivationLine> derive_lighting_lines(const Trace& trace, std::uint32_t lighting,
                                                  std::uint32_t material,
                                                  const DerivationOptions& options = {});

// The same, printed (to_text of the lines).
std::vector<std::string> derive_pixel(const Trace& trace, std::uint32_t pixel,
                                      const DerivationOptions& options = {});
std::vector<std::string> derive_scanline(const Trace& trace, std::uint32_t scanline,
                                         const DerivationOptions& options = {});
std::vector<std::string> derive_vertex(const Trace& trace, std::uint32_t vertex,
                                       const DerivationOptions& options = {});
std::vector<std::string> derive_lighting(const Trace& trace, std::uint32_t lighting,
                                         std::uint32_t material,
                                         const DerivationOptions& options = {});

// "(0.613, 0.402, 0.100)", or "0.613" when the three channels agree.
std::string format_rgb(glm::vec3 v, int precision = 3);

}  // namespace shadelab
