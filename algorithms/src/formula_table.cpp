// The one table of the lecture's formulas (formula.h): each formula's name and symbolic
// form, in the lecture's notation, as plain UTF-8 (θ α β · − Σ).
#include <array>

#include "shadelab/formula.h"

namespace shadelab {

namespace {

struct FormulaText {
    Formula formula;
    const char* name;
    const char* symbolic;
};

// In the order of the enum (checked at compile time below).
constexpr std::array kFormulas = {
    FormulaText{Formula::CosTheta, "cos θ", "N·L"},
    FormulaText{Formula::Reflection, "R", "2(N·L)N − L"},
    FormulaText{Formula::CosAlpha, "cos α", "R·V"},
    FormulaText{Formula::CosNAlpha, "cos^n α", "cos^n α"},
    FormulaText{Formula::K_r_Schlick, "K_r", "K_r0 + (1 − K_r0)(1 − cos θ)^5 (Schlick)"},
    FormulaText{Formula::L_d, "L_d", "K_d · L_p · cos θ"},
    FormulaText{Formula::L_r, "L_r", "K_r · L_p · cos^n α"},
    FormulaText{Formula::L_c_Tenth, "L_c", "(1/10)(L_d + L_r)"},
    FormulaText{Formula::L_c_Fraction, "L_c", "f · (L_d + L_r)"},
    FormulaText{Formula::CosBeta, "cos β", "|N·V|"},
    FormulaText{Formula::K_t, "K_t", "K_0 − (K_0 − K_1)(1 − cos β)^p"},
    FormulaText{Formula::L_p_prime, "L_p'", "L_d + L_r + L_c"},
    FormulaText{Formula::L_t, "L_t", "K_t · L_b + (1 − K_t) · L_p'"},
    FormulaText{Formula::L, "L", "L_d + L_r + L_c + L_t"},
    FormulaText{Formula::LocalModel, "L", "L_d + L_r + L_c + L_t"},
    FormulaText{Formula::NormalAverage, "N_v", "(Σ_{i=1..m} N_i) / m"},
    FormulaText{Formula::UnitNormal, "N", "N_v / |N_v|"},
    FormulaText{Formula::EdgeXa, "x_a",
                "x_1 (y_p − y_2)/(y_1 − y_2) + x_2 (y_1 − y_p)/(y_1 − y_2)"},
    FormulaText{Formula::EdgeXb, "x_b",
                "x_1 (y_p − y_3)/(y_1 − y_3) + x_3 (y_1 − y_p)/(y_1 − y_3)"},
    FormulaText{Formula::EdgeA, "I_a", "I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)"},
    FormulaText{Formula::EdgeB, "I_b", "I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (y_1 − y_p)/(y_1 − y_3)"},
    FormulaText{Formula::EdgeNa, "N_a",
                "N_1 (y_p − y_2)/(y_1 − y_2) + N_2 (y_1 − y_p)/(y_1 − y_2)"},
    FormulaText{Formula::EdgeNb, "N_b",
                "N_1 (y_p − y_3)/(y_1 − y_3) + N_3 (y_1 − y_p)/(y_1 − y_3)"},
    FormulaText{Formula::Span, "I_p", "I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)"},
    FormulaText{Formula::NormalSpan, "N_p",
                "N_a (x_b − x_p)/(x_b − x_a) + N_b (x_p − x_a)/(x_b − x_a)"},
    FormulaText{Formula::Depth, "z_p", "z_a (x_b − x_p)/(x_b − x_a) + z_b (x_p − x_a)/(x_b − x_a)"},
    FormulaText{Formula::Composite, "L_t", "K_t · L_b + (1 − K_t) · L_p'"},
};

static_assert(
    [] {
        for (std::size_t i = 0; i < kFormulas.size(); ++i)
            if (std::size_t(kFormulas[i].formula) != i) return false;
        return true;
    }(),
    "kFormulas must list the formulas in the order of the enum");

}  // namespace

std::string_view formula_name(Formula f) {
    return kFormulas[std::size_t(f)].name;
}
std::string_view formula_symbolic(Formula f) {
    return kFormulas[std::size_t(f)].symbolic;
}
std::string formula_text(Formula f) {
    return std::string(formula_name(f)) + " = " + std::string(formula_symbolic(f));
}

}  // namespace shadelab
