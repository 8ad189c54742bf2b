// The local model (lecture §4.3) against values worked out by hand from the lecture's formulas.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/lighting.h"

#include "check.h"

using namespace shadelab;
using Catch::Matchers::WithinAbs;

// Single-precision cosines of 60° and friends are exact to ~1e-7; 1e-5 leaves room for the
// few multiplications after them.
constexpr double kTol = 1e-5;

static Material grey(float K_d, float K_r, float n) {
    Material m;
    m.K_d = glm::vec3(K_d);
    m.K_r = glm::vec3(K_r);
    m.n = n;
    return m;
}

TEST_CASE("Lambert diffuse is K_d · L_p · cos θ", "[lighting]") {
    // K_d = 0.8, L_p = 1, θ = 60°: L_d = 0.8 · 1 · 0.5 = 0.4
    const auto m = local_model_from_angles(grey(0.8f, 0.0f, 10.0f), 60, 0, 0, glm::vec3(1.0f));
    CHECK_THAT(m.lights[0].cos_theta, WithinAbs(0.5, kTol));
    CHECK_THAT(m.L_d.r, WithinAbs(0.4, kTol));
    CHECK_THAT(m.L_d.g, WithinAbs(0.4, kTol));
}

TEST_CASE("A face turned away from the light (cos θ < 0) gets no direct light", "[lighting]") {
    // θ = 120°: cos θ = −0.5 < 0 → L_d = 0; and no highlight although α = 0 (cos α = 1).
    Material mat = grey(0.8f, 0.5f, 10.0f);
    auto m = local_model_from_angles(mat, 120, 0, 0, glm::vec3(1.0f));
    CHECK_THAT(m.lights[0].cos_theta, WithinAbs(-0.5, kTol));
    SHADELAB_CHECK_EQ(m.L_d, glm::vec3(0.0f));
    SHADELAB_CHECK_EQ(m.L_r, glm::vec3(0.0f));
    CHECK(m.lights[0].cos_n_alpha == 0.0f);
    SECTION("so the fraction rule gives it no ambient either") {
        // L_c = 0.1 · (0 + 0) = 0, L = 0: black, where the slide says ambient matters.
        SHADELAB_CHECK_EQ(m.L_c, glm::vec3(0.0f));
        SHADELAB_CHECK_EQ(m.L, glm::vec3(0.0f));
    }
    SECTION("while a constant ambient still lights it") {
        // L_c = 0.05 given, L = 0 + 0 + 0.05 = 0.05
        mat.ambient = AmbientMode::Constant;
        mat.ambient_constant = glm::vec3(0.05f);
        m = local_model_from_angles(mat, 120, 0, 0, glm::vec3(1.0f));
        SHADELAB_CHECK_NEAR(m.L_c, glm::vec3(0.05f), kTol);
        SHADELAB_CHECK_NEAR(m.L, glm::vec3(0.05f), kTol);
    }
}

TEST_CASE("Phong specular is K_r · L_p · cos^n α", "[lighting]") {
    // K_r = 0.5, L_p = 1, n = 2, α = 60°: cos² 60° = 0.25 → L_r = 0.125
    auto m = local_model_from_angles(grey(0.0f, 0.5f, 2.0f), 0, 60, 0, glm::vec3(1.0f));
    CHECK_THAT(m.lights[0].cos_n_alpha, WithinAbs(0.25, kTol));
    CHECK_THAT(m.L_r.b, WithinAbs(0.125, kTol));
    SECTION("cos α < 0 gives no highlight") {
        // α = 120°: cos α = −0.5 → cos^n α is taken as 0, L_r = 0
        m = local_model_from_angles(grey(0.0f, 0.5f, 2.0f), 0, 120, 0, glm::vec3(1.0f));
        CHECK(m.L_r.b == 0.0f);
    }
    SECTION("n = 0 makes cos^n α = 1 wherever cos α > 0") {
        // n = 0, α = 80°: cos^0 80° = 1 → L_r = K_r · L_p = 0.5; α = 100° (cos < 0) → 0
        m = local_model_from_angles(grey(0.0f, 0.5f, 0.0f), 0, 80, 0, glm::vec3(1.0f));
        CHECK_THAT(m.L_r.r, WithinAbs(0.5, kTol));
        m = local_model_from_angles(grey(0.0f, 0.5f, 0.0f), 0, 100, 0, glm::vec3(1.0f));
        CHECK(m.L_r.r == 0.0f);
    }
    SECTION("a larger n narrows the highlight") {
        // α = 30°, cos α = 0.866025: n = 1 → 0.866025, n = 10 → 0.866025^10 = 0.237305
        m = local_model_from_angles(grey(0.0f, 1.0f, 1.0f), 0, 30, 0, glm::vec3(1.0f));
        CHECK_THAT(m.L_r.r, WithinAbs(0.866025, kTol));
        m = local_model_from_angles(grey(0.0f, 1.0f, 10.0f), 0, 30, 0, glm::vec3(1.0f));
        CHECK_THAT(m.L_r.r, WithinAbs(0.237305, kTol));
    }
}

TEST_CASE("Schlick's K_r grows from K_r0 head-on towards 1 at grazing incidence", "[lighting]") {
    // K_r0 = 0.04: θ = 0 → 0.04; θ = 60° → 0.04 + 0.96 · (1 − 0.5)^5 = 0.04 + 0.03 = 0.07;
    // θ = 90° → 0.04 + 0.96 · 1 = 1
    CHECK_THAT(schlick_K_r(glm::vec3(0.04f), 1.0f).r, WithinAbs(0.04, kTol));
    CHECK_THAT(schlick_K_r(glm::vec3(0.04f), 0.5f).g, WithinAbs(0.07, kTol));
    CHECK_THAT(schlick_K_r(glm::vec3(0.04f), 0.0f).b, WithinAbs(1.0, kTol));
    // In the model: K_r0 = 0.04, θ = 60°, α = 0, n = 10, L_p = 2 → L_r = 0.07 · 2 · 1 = 0.14
    Material m = grey(0.0f, 0.04f, 10.0f);
    m.specular = SpecularModel::Schlick;
    const auto model = local_model_from_angles(m, 60, 0, 0, glm::vec3(2.0f));
    CHECK_THAT(model.lights[0].K_r.r, WithinAbs(0.07, kTol));
    CHECK_THAT(model.L_r.r, WithinAbs(0.14, kTol));
}

TEST_CASE("Ambient is a tenth of the direct light, or a given constant", "[lighting]") {
    // θ = 60°, α = 60°, n = 2, K_d = 0.8, K_r = 0.5: L_d = 0.4, L_r = 0.125
    Material m = grey(0.8f, 0.5f, 2.0f);
    SECTION("fraction 1/10: L_c = 0.1 · (0.4 + 0.125) = 0.0525, L = 0.5775") {
        const auto model = local_model_from_angles(m, 60, 60, 0, glm::vec3(1.0f));
        CHECK_THAT(model.L_c.r, WithinAbs(0.0525, kTol));
        CHECK_THAT(model.L.r, WithinAbs(0.5775, kTol));
    }
    SECTION("constant 0.05: L = 0.4 + 0.125 + 0.05 = 0.575") {
        m.ambient = AmbientMode::Constant;
        m.ambient_constant = glm::vec3(0.05f);
        const auto model = local_model_from_angles(m, 60, 60, 0, glm::vec3(1.0f));
        CHECK_THAT(model.L_c.r, WithinAbs(0.05, kTol));
        CHECK_THAT(model.L.r, WithinAbs(0.575, kTol));
    }
}

TEST_CASE("K_t = K_0 − (K_0 − K_1)(1 − cos β)^p, literally", "[lighting][transparency]") {
    // K_0 = 0.9, K_1 = 0.2, p = 2
    // β = 0:   cos β = 1, (1 − 1)^2 = 0  → K_t = K_0 = 0.9
    // β = 90°: cos β = 0, (1 − 0)^2 = 1  → K_t = K_1 = 0.2
    // β = 60°: (1 − 0.5)^2 = 0.25        → K_t = 0.9 − 0.7 · 0.25 = 0.725
    CHECK_THAT(transmission_K_t(0.9f, 0.2f, 2.0f, 1.0f), WithinAbs(0.9, kTol));
    CHECK_THAT(transmission_K_t(0.9f, 0.2f, 2.0f, 0.0f), WithinAbs(0.2, kTol));
    CHECK_THAT(transmission_K_t(0.9f, 0.2f, 2.0f, 0.5f), WithinAbs(0.725, kTol));
    // A larger p keeps K_t near K_0 over more angles: β = 60°, p = 4 → 0.9 − 0.7/16 = 0.85625
    CHECK_THAT(transmission_K_t(0.9f, 0.2f, 4.0f, 0.5f), WithinAbs(0.85625, kTol));
}

TEST_CASE("A transparent surface is K_t · L_b + (1 − K_t) · L_p'", "[lighting][transparency]") {
    // θ = 0, α = 90° (cos α ≈ 0 → no highlight), K_d = 0.8, L_p = 1, ambient 1/10:
    //   L_p' = L_d + L_r + L_c = 0.8 + 0 + 0.08 = 0.88
    // β = 60° → K_t = 0.725 (above); L_b = (1, 0, 0):
    //   L_t.r = 0.725 · 1 + 0.275 · 0.88 = 0.967,  L_t.g = 0.275 · 0.88 = 0.242
    Material m = grey(0.8f, 0.5f, 10.0f);
    m.transparent = true;
    m.K_0 = 0.9f;
    m.K_1 = 0.2f;
    m.p = 2.0f;
    const auto model = local_model_from_angles(m, 0, 90, 60, glm::vec3(1.0f), {1.0f, 0.0f, 0.0f});
    CHECK_THAT(model.L_surface.r, WithinAbs(0.88, kTol));
    CHECK_THAT(model.K_t, WithinAbs(0.725, kTol));
    CHECK_THAT(model.L_t.r, WithinAbs(0.967, kTol));
    CHECK_THAT(model.L_t.g, WithinAbs(0.242, kTol));
    SHADELAB_CHECK_EQ(model.L, model.L_t);
    SECTION("an opaque material has no L_t and ignores L_b") {
        m.transparent = false;
        const auto opaque = local_model_from_angles(m, 0, 90, 60, glm::vec3(1.0f), {1, 0, 0});
        SHADELAB_CHECK_EQ(opaque.L_t, glm::vec3(0.0f));
        CHECK_THAT(opaque.L.r, WithinAbs(0.88, kTol));
    }
}

TEST_CASE("The vector form computes cos θ = N·L, R = 2(N·L)N − L and cos α = R·V", "[lighting]") {
    // N = +z, L = (1, 0, 1)/√2, V = +z:
    //   cos θ = 1/√2 = 0.707107; R = 2 · 0.707107 · (0,0,1) − (0.707107, 0, 0.707107)
    //         = (−0.707107, 0, 0.707107); cos α = R·V = 0.707107
    //   K_d = 0.8: L_d = 0.565685; K_r = 0.5, n = 2: L_r = 0.5 · 0.5 = 0.25
    const glm::vec3 N(0, 0, 1), V(0, 0, 1);
    const LightSample light{glm::normalize(glm::vec3(1, 0, 1)), glm::vec3(1.0f), false};
    const auto m = evaluate_local_model(grey(0.8f, 0.5f, 2.0f), N, V, {&light, 1});
    CHECK_THAT(m.lights[0].R.x, WithinAbs(-0.707107, kTol));
    CHECK_THAT(m.lights[0].R.z, WithinAbs(0.707107, kTol));
    CHECK_THAT(m.lights[0].cos_alpha, WithinAbs(0.707107, kTol));
    CHECK_THAT(m.L_d.r, WithinAbs(0.565685, kTol));
    CHECK_THAT(m.L_r.r, WithinAbs(0.25, kTol));
}

TEST_CASE("Every channel is lit separately", "[lighting]") {
    // K_d = (1, 0.5, 0), L_p = (1, 1, 0.5), θ = 0: L_d = (1, 0.5, 0)
    Material m = grey(0.0f, 0.0f, 1.0f);
    m.K_d = {1.0f, 0.5f, 0.0f};
    const auto model = local_model_from_angles(m, 0, 0, 0, {1.0f, 1.0f, 0.5f});
    CHECK_THAT(model.L_d.r, WithinAbs(1.0, kTol));
    CHECK_THAT(model.L_d.g, WithinAbs(0.5, kTol));
    CHECK_THAT(model.L_d.b, WithinAbs(0.0, kTol));
}

TEST_CASE("Several lights are summed; a shadowed light adds nothing", "[lighting][shadow]") {
    // Light 1 along N (cos θ = 1, L_p = 1), light 2 at 60° (cos θ = 0.5, L_p = 0.5), K_d = 0.8,
    // no specular: L_d = 0.8 · 1 · 1 + 0.8 · 0.5 · 0.5 = 1.0; ambient 1/10 → L = 1.1
    const glm::vec3 N(0, 0, 1), V(0, 0, 1);
    LightSample lights[2] = {
        {{0, 0, 1}, glm::vec3(1.0f), false},
        {{std::sqrt(3.0f) / 2, 0, 0.5f}, glm::vec3(0.5f), false},
    };
    const Material m = grey(0.8f, 0.0f, 1.0f);
    auto model = evaluate_local_model(m, N, V, lights);
    CHECK(model.light_count == 2);
    CHECK_THAT(model.L_d.r, WithinAbs(1.0, kTol));
    CHECK_THAT(model.L.r, WithinAbs(1.1, kTol));
    // Light 1 in shadow: only 0.2 from light 2, ambient 0.02 → 0.22
    lights[0].in_shadow = true;
    model = evaluate_local_model(m, N, V, lights);
    CHECK(model.lights[0].in_shadow);
    SHADELAB_CHECK_EQ(model.lights[0].L_d, glm::vec3(0.0f));
    CHECK_THAT(model.L.r, WithinAbs(0.22, kTol));
}

TEST_CASE("Angles that are not finite are rejected by name", "[lighting][errors]") {
    try {
        local_model_from_angles(Material{}, 0, NAN, 0, glm::vec3(1.0f));
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::OutOfRange);
        CHECK(e.place() == "alpha");
    }
}
