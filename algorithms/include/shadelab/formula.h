// The local model (docs/lecture.md §4.3) as text in the lecture's notation, with the numbers
// substituted: the ONE place that turns a LocalModel into formulas. `shadelab shade`, the
// explorer panel and the tests all read these lines, so they cannot disagree.
//     L_d = K_d · L_p · cos θ = 0.800 · 1.000 · 0.866 = 0.693
// Plain UTF-8 (θ α β · −); exponents are written "^n" ("cos^n α").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadelab/language.h"
#include "shadelab/lighting.h"

namespace shadelab {

// The lecture's formulas: ONE table of their names and symbolic forms (formula_table.cpp).
// The local model's lines below, the trace's derivations (derivation.h) and through them
// `shadelab shade`, `trace show`, the player, the figures and the lessons print these, so no
// formula is typed twice.
enum class Formula {
    // The local model, docs/lecture.md §4.3.
    CosTheta,      // cos θ = N·L
    Reflection,    // R = 2(N·L)N − L
    CosAlpha,      // cos α = R·V
    CosNAlpha,     // cos^n α
    K_r_Schlick,   // K_r = K_r0 + (1 − K_r0)(1 − cos θ)^5
    L_d,           // L_d = K_d · L_p · cos θ
    L_r,           // L_r = K_r · L_p · cos^n α
    L_c_Tenth,     // L_c = (1/10)(L_d + L_r)
    L_c_Fraction,  // L_c = f · (L_d + L_r)
    CosBeta,       // cos β = |N·V|
    K_t,           // K_t = K_0 − (K_0 − K_1)(1 − cos β)^p
    L_p_prime,     // L_p' = L_d + L_r + L_c
    L_t,           // L_t = K_t · L_b + (1 − K_t) · L_p'
    L,             // L = L_d + L_r + L_c + L_t
    LocalModel,    // L = L_d + L_r + L_c + L_t (the model as a whole)
    // Interpolated shading, §4.4.
    NormalAverage,  // N_v = (Σ N_i) / m
    UnitNormal,     // N = N_v / |N_v|
    EdgeXa,         // x_a = x_1 (y_p − y_2)/(y_1 − y_2) + x_2 (y_1 − y_p)/(y_1 − y_2)
    EdgeXb,         // x_b, the same on edge 1–3
    EdgeA,          // I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
    EdgeB,          // I_b = I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (y_1 − y_p)/(y_1 − y_3)
    EdgeNa,         // N_a, as I_a with N
    EdgeNb,         // N_b
    Span,           // I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)
    NormalSpan,     // N_p, as I_p with N
    Depth,          // z_p, as I_p with z
    Composite,      // L_t = K_t · L_b + (1 − K_t) · L_p' (a transparent pixel)
};
std::string_view formula_name(Formula f);      // "I_a"
std::string_view formula_symbolic(Formula f);  // "I_1 (y_p − y_2)/(y_1 − y_2) + …"
std::string formula_text(Formula f);           // "I_a = I_1 (y_p − y_2)/(y_1 − y_2) + …"

// Which quantity a line computes. The order is the order of the lines.
enum class FormulaTerm {
    CosTheta,   // cos θ = N·L (per light)
    CosAlpha,   // cos α = R·V (per light)
    CosNAlpha,  // cos^n α as used (per light)
    K_r,        // the specular coefficient: constant or Schlick's K_r(θ) (per light)
    L_d,        // diffuse reflection, Lambert (per light, then the sum when several)
    L_r,        // specular reflection, Phong (per light, then the sum when several)
    L_c,        // ambient light
    CosBeta,    // cos β (transparent materials only)
    K_t,        // K_t = K_0 − (K_0 − K_1)(1 − cos β)^p (transparent only)
    L_p_prime,  // L_p' = L_d + L_r + L_c, the surface's own brightness (transparent only)
    L_t,        // transmitted light (0 for an opaque material)
    L,          // the total
};
std::string_view to_string(FormulaTerm t);  // "L_d", "cos^n α", "L_p'", ...

// The special case a line took, so UIs can highlight it and tests can ask for it.
enum class FormulaCase {
    Normal,
    FacesAway,         // cos θ < 0: L_d = 0
    InShadow,          // shadowed: L_d = L_r = 0
    NoSpecularBack,    // cos θ <= 0: no specular at all
    CosAlphaNegative,  // cos α <= 0: cos^n α = 0
    NZero,             // n = 0: cos^0 α = 1, a highlight with no falloff
    NoDirectAmbient,   // fraction rule with L_d + L_r = 0: zero ambient (lecture §4.3.3)
    Constant,          // a given constant (ambient, K_r)
    Opaque,            // L_t = 0 for an opaque material
    Clamped,           // the total exceeds 1 and is clamped at output
    Grazing,           // |cos θ| < 1e-6 (θ = 90° up to float rounding): L_d = 0
};

// One line: "term = symbolic = substituted = value (note)".
struct FormulaLine {
    FormulaTerm term = FormulaTerm::L;
    char channel = 0;         // 'r', 'g', 'b', or 0 when the line holds for all channels
    int light = -1;           // light index for per-light lines when there are several, else -1
    std::string name;         // "L_d" (to_string(term))
    std::string symbolic;     // "K_d · L_p · cos θ"; empty for a plain given value
    std::string substituted;  // "0.800 · 1.000 · 0.866"; empty when the value says it all
    float value = 0.0f;       // the value computed by lighting.cpp (never recomputed here)
    FormulaCase special = FormulaCase::Normal;
    std::string note;     // English note for the special case, else empty
    std::string note_ja;  // the same note in Japanese
};

struct FormulaOptions {
    int precision = 3;                 // digits after the decimal point
    bool merge_equal_channels = true;  // one line instead of r, g, b when all three agree
};

// All lines for one evaluated point, in FormulaTerm order. `material` must be the one the
// model was evaluated with (the model holds results, the material the coefficients).
std::vector<FormulaLine> format_local_model(const Material& material, const LocalModel& model,
                                            const FormulaOptions& options = {});

// "r: L_d = K_d · L_p · cos θ = 0.800 · 1.000 · 0.866 = 0.693"; with a note appended as
// " (faces away: 0)" in the chosen language. ja+en: the Japanese words, the note as
// "(Japanese / English)".
std::string to_text(const FormulaLine& line, Language lang = Language::English, int precision = 3);

// A number as the lines print it: fixed, `precision` decimals, U+2212 for a minus sign.
std::string format_number(float v, int precision = 3);
// An exponent as printed after "^": the shortest of "10", "2.5", "0.25" (at most 3 decimals).
std::string format_exponent(float v);

}  // namespace shadelab
