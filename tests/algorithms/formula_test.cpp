// formula.h: the local model as text with the numbers substituted (lecture §4.3).
// Expected numbers are worked out by hand in the comments; values are compared within 1e-5
// (single-precision cosines of 60° are 0.5 to about 3e-8), texts exactly (3 decimals).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>

#include "shadelab/formula.h"

#include "check.h"

using namespace shadelab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

const FormulaLine& find(const std::vector<FormulaLine>& lines, FormulaTerm term, char channel = 0) {
    auto it = std::find_if(lines.begin(), lines.end(), [&](const FormulaLine& l) {
        return l.term == term && l.channel == channel;
    });
    REQUIRE(it != lines.end());
    return *it;
}

// Keeps the lines of the current test alive, so find() may return a reference into them.
const std::vector<FormulaLine>& keep(std::vector<FormulaLine> lines) {
    static std::vector<FormulaLine> kept;
    kept = std::move(lines);
    return kept;
}

std::size_t count(const std::vector<FormulaLine>& lines, FormulaTerm term) {
    return static_cast<std::size_t>(std::count_if(
        lines.begin(), lines.end(), [&](const FormulaLine& l) { return l.term == term; }));
}

// The lecture's defaults with n = 3, so that cos^3 60° = 0.125 is exact.
Material lecture_material() {
    Material m;
    m.n = 3.0f;
    return m;
}

}  // namespace

TEST_CASE("Every term of the opaque local model is printed with its numbers", "[formula]") {
    const Material m = lecture_material();
    const LocalModel model = local_model_from_angles(m, 60.0f, 60.0f, 0.0f, glm::vec3(1.0f));
    const auto lines = format_local_model(m, model);

    // L_d = K_d · L_p · cos θ = 0.8 · 1 · cos 60° = 0.8 · 0.5 = 0.4
    const FormulaLine& L_d = find(lines, FormulaTerm::L_d);
    CHECK_THAT(L_d.value, WithinAbs(0.4, 1e-5));
    CHECK(to_text(L_d) == "L_d = K_d · L_p · cos θ = 0.800 · 1.000 · 0.500 = 0.400");

    // cos^n α = 0.5^3 = 0.125; L_r = K_r · L_p · cos^n α = 0.5 · 1 · 0.125 = 0.0625.
    // 0.0625 is exact in binary, and printf rounds the exact tie to even: "0.062".
    CHECK_THAT(find(lines, FormulaTerm::CosNAlpha).value, WithinAbs(0.125, 1e-5));
    CHECK(to_text(find(lines, FormulaTerm::L_r)) ==
          "L_r = K_r · L_p · cos^n α = 0.500 · 1.000 · 0.500^3 = 0.062");

    // K_r is the constant 0.5, and the line says so.
    CHECK(to_text(find(lines, FormulaTerm::K_r)) == "K_r = 0.500 (constant)");

    // L_c = (1/10)(L_d + L_r) = 0.1 · (0.4 + 0.0625) = 0.04625
    const FormulaLine& L_c = find(lines, FormulaTerm::L_c);
    CHECK_THAT(L_c.value, WithinAbs(0.04625, 1e-5));
    CHECK(to_text(L_c) == "L_c = (1/10)(L_d + L_r) = 0.100 · (0.400 + 0.062) = 0.046");

    // Opaque: L_t = 0. Total L = 0.4 + 0.0625 + 0.04625 + 0 = 0.50875
    CHECK(find(lines, FormulaTerm::L_t).special == FormulaCase::Opaque);
    const FormulaLine& L = find(lines, FormulaTerm::L);
    CHECK_THAT(L.value, WithinAbs(0.50875, 1e-5));
    CHECK(to_text(L) == "L = L_d + L_r + L_c + L_t = 0.400 + 0.062 + 0.046 + 0.000 = 0.509");

    // Grey material, white light: one line per term, no per-channel split.
    CHECK(count(lines, FormulaTerm::L_d) == 1);
    CHECK(L_d.channel == 0);
    // cos θ shows the angle it came from.
    CHECK(to_text(find(lines, FormulaTerm::CosTheta)) == "cos θ = N·L = cos 60.0° = 0.500");
}

TEST_CASE("Different channels give one line per channel", "[formula]") {
    Material m = lecture_material();
    m.K_d = {0.8f, 0.4f, 0.2f};
    const LocalModel model = local_model_from_angles(m, 60.0f, 60.0f, 0.0f, glm::vec3(1.0f));
    const auto lines = format_local_model(m, model);
    // L_d per channel = K_d · 0.5 = 0.4, 0.2, 0.1
    REQUIRE(count(lines, FormulaTerm::L_d) == 3);
    CHECK(to_text(find(lines, FormulaTerm::L_d, 'r')) ==
          "r: L_d = K_d · L_p · cos θ = 0.800 · 1.000 · 0.500 = 0.400");
    CHECK_THAT(find(lines, FormulaTerm::L_d, 'g').value, WithinAbs(0.2, 1e-5));
    CHECK_THAT(find(lines, FormulaTerm::L_d, 'b').value, WithinAbs(0.1, 1e-5));
    // K_r is the same constant in every channel: still one line.
    CHECK(count(lines, FormulaTerm::K_r) == 1);

    SECTION("merging can be switched off") {
        FormulaOptions o;
        o.merge_equal_channels = false;
        CHECK(count(format_local_model(m, model, o), FormulaTerm::K_r) == 3);
    }
}

TEST_CASE("A surface facing away gets no direct light and, by the fraction rule, no ambient",
          "[formula][edge-cases]") {
    const Material m = lecture_material();
    // θ = 120°: cos θ = −0.5 < 0.
    const LocalModel model = local_model_from_angles(m, 120.0f, 0.0f, 0.0f, glm::vec3(1.0f));
    const auto lines = format_local_model(m, model);

    const FormulaLine& L_d = find(lines, FormulaTerm::L_d);
    CHECK(L_d.special == FormulaCase::FacesAway);
    CHECK(L_d.value == 0.0f);
    CHECK(to_text(L_d) == "L_d = K_d · L_p · cos θ = 0.000 (faces away: cos θ = −0.500 < 0 → 0)");

    // No specular when cos θ <= 0, even though cos α = cos 0° = 1.
    const FormulaLine& L_r = find(lines, FormulaTerm::L_r);
    CHECK(L_r.special == FormulaCase::NoSpecularBack);
    CHECK(L_r.value == 0.0f);

    // L_c = 0.1 · (0 + 0) = 0: exactly where the slide says ambient matters (lecture §4.3.3).
    const FormulaLine& L_c = find(lines, FormulaTerm::L_c);
    CHECK(L_c.special == FormulaCase::NoDirectAmbient);
    CHECK(L_c.value == 0.0f);
    CHECK_THAT(L_c.note, Contains("no ambient"));
    CHECK_FALSE(L_c.note_ja.empty());
}

TEST_CASE("A constant ambient is printed as a given value", "[formula]") {
    Material m = lecture_material();
    m.ambient = AmbientMode::Constant;  // L_c = 0.05 in every channel
    const LocalModel model = local_model_from_angles(m, 120.0f, 0.0f, 0.0f, glm::vec3(1.0f));
    const FormulaLine& L_c = find(keep(format_local_model(m, model)), FormulaTerm::L_c);
    CHECK(to_text(L_c) == "L_c = 0.050 (constant)");
    CHECK(to_text(L_c, Language::Japanese) == "L_c = 0.050 (定数)");
}

TEST_CASE("Schlick's K_r shows its formula and the θ it used", "[formula]") {
    Material m = lecture_material();
    m.specular = SpecularModel::Schlick;
    m.K_r = glm::vec3(0.04f);
    const LocalModel model = local_model_from_angles(m, 60.0f, 60.0f, 0.0f, glm::vec3(1.0f));
    // K_r = 0.04 + (1 − 0.04)(1 − 0.5)^5 = 0.04 + 0.96 · 0.03125 = 0.07
    const FormulaLine& K_r = find(keep(format_local_model(m, model)), FormulaTerm::K_r);
    CHECK_THAT(K_r.value, WithinAbs(0.07, 1e-5));
    CHECK(to_text(K_r) ==
          "K_r = K_r0 + (1 − K_r0)(1 − cos θ)^5 (Schlick) = 0.040 + (1 − 0.040)(1 − 0.500)^5 "
          "= 0.070");
}

TEST_CASE("Transparency prints K_t, L_p' and L_t with the formula as written", "[formula]") {
    Material m = lecture_material();
    m.transparent = true;  // K_0 = 0.9, K_1 = 0.2, p = 2
    const LocalModel model =
        local_model_from_angles(m, 60.0f, 60.0f, 60.0f, glm::vec3(1.0f), glm::vec3(0.2f));
    const auto lines = format_local_model(m, model);

    // K_t = K_0 − (K_0 − K_1)(1 − cos β)^p = 0.9 − 0.7 · 0.5^2 = 0.9 − 0.175 = 0.725
    const FormulaLine& K_t = find(lines, FormulaTerm::K_t);
    CHECK_THAT(K_t.value, WithinAbs(0.725, 1e-5));
    CHECK(to_text(K_t) ==
          "K_t = K_0 − (K_0 − K_1)(1 − cos β)^p = 0.900 − (0.900 − 0.200)(1 − 0.500)^2 = 0.725");

    // L_p' = 0.4 + 0.0625 + 0.04625 = 0.50875
    CHECK_THAT(find(lines, FormulaTerm::L_p_prime).value, WithinAbs(0.50875, 1e-5));
    // L_t = 0.725 · 0.2 + (1 − 0.725) · 0.50875 = 0.145 + 0.13990625 = 0.28490625
    const FormulaLine& L_t = find(lines, FormulaTerm::L_t);
    CHECK_THAT(L_t.value, WithinAbs(0.28490625, 1e-5));
    CHECK(to_text(L_t) ==
          "L_t = K_t · L_b + (1 − K_t) · L_p' = 0.725 · 0.200 + (1 − 0.725) · 0.509 = 0.285");
    // The total is L_t, which already holds the surface's own light.
    CHECK_THAT(find(lines, FormulaTerm::L).value, WithinAbs(0.28490625, 1e-5));
}

TEST_CASE("Shadow, cos α < 0, n = 0 and values above 1 are named", "[formula][edge-cases]") {
    SECTION("in shadow") {
        const Material m = lecture_material();
        const std::array<LightSample, 1> lights{LightSample{{0, 0, 1}, {1, 1, 1}, true}};
        const LocalModel model = evaluate_local_model(m, {0, 0, 1}, {0, 0, 1}, lights);
        const auto lines = format_local_model(m, model);
        CHECK(find(lines, FormulaTerm::L_d).special == FormulaCase::InShadow);
        CHECK(find(lines, FormulaTerm::L_r).special == FormulaCase::InShadow);
        CHECK(to_text(find(lines, FormulaTerm::L_d)) ==
              "L_d = K_d · L_p · cos θ = 0.000 (in shadow: 0)");
    }
    SECTION("cos α < 0") {
        const Material m = lecture_material();
        const LocalModel model = local_model_from_angles(m, 0.0f, 120.0f, 0.0f, glm::vec3(1.0f));
        const FormulaLine& L_r = find(keep(format_local_model(m, model)), FormulaTerm::L_r);
        CHECK(L_r.special == FormulaCase::CosAlphaNegative);
        CHECK(L_r.value == 0.0f);
    }
    SECTION("n = 0: cos^0 α = 1, so L_r = K_r · L_p = 0.5") {
        Material m = lecture_material();
        m.n = 0.0f;
        const LocalModel model = local_model_from_angles(m, 0.0f, 60.0f, 0.0f, glm::vec3(1.0f));
        const FormulaLine& L_r = find(keep(format_local_model(m, model)), FormulaTerm::L_r);
        CHECK(L_r.special == FormulaCase::NZero);
        CHECK_THAT(L_r.value, WithinAbs(0.5, 1e-6));
        CHECK_THAT(to_text(L_r), Contains("0.500^0"));
    }
    SECTION("above 1") {
        // θ = α = 0, L_p = 2: L_d = 1.6, L_r = 1.0, L_c = 0.26, L = 2.86 > 1
        const Material m = lecture_material();
        const LocalModel model = local_model_from_angles(m, 0.0f, 0.0f, 0.0f, glm::vec3(2.0f));
        const FormulaLine& L = find(keep(format_local_model(m, model)), FormulaTerm::L);
        CHECK_THAT(L.value, WithinAbs(2.86, 1e-5));
        CHECK(L.special == FormulaCase::Clamped);
    }
}

TEST_CASE("Several lights get per-light lines and a sum", "[formula]") {
    const Material m = lecture_material();
    // Both lights straight above: each L_d = 0.8, the sum 1.6.
    const std::array<LightSample, 2> lights{LightSample{{0, 0, 1}, {1, 1, 1}, false},
                                            LightSample{{0, 0, 1}, {1, 1, 1}, false}};
    const auto lines = format_local_model(m, evaluate_local_model(m, {0, 0, 1}, {0, 0, 1}, lights));
    CHECK(count(lines, FormulaTerm::L_d) == 3);  // light 1, light 2, Σ
    const FormulaLine& sum =
        lines[static_cast<std::size_t>(std::find_if(lines.begin(), lines.end(),
                                                    [](const FormulaLine& l) {
                                                        return l.term == FormulaTerm::L_d &&
                                                               l.light < 0;
                                                    }) -
                                       lines.begin())];
    CHECK(to_text(sum) == "L_d = Σ L_d = 0.800 + 0.800 = 1.600");
    CHECK_THAT(to_text(lines.front()), Contains("light 1: "));
}

TEST_CASE("Numbers use the minus sign and short exponents", "[formula]") {
    CHECK(format_number(-0.5f) == "−0.500");
    CHECK(format_number(-0.0001f) == "0.000");  // no "−0.000"
    CHECK(format_number(0.8660254f) == "0.866");
    CHECK(format_exponent(10.0f) == "10");
    CHECK(format_exponent(2.5f) == "2.5");
    CHECK(format_exponent(0.25f) == "0.25");
}
