// The grading suite of exercise transparency: K_t = K_0 − (K_0 − K_1)(1 − cos β)^p and
// L_t = K_t L_b + (1 − K_t) L_p'.
#include <cmath>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("transparency", "transparency: K_t and L_t = K_t L_b + (1 − K_t) L_p'",
                  "透過: K_t と L_t = K_t L_b + (1 − K_t) L_p'", "transparency.cpp",
                  {"transmission", "composite"});

namespace {

float K_swapped(float K_0, float K_1, float p, float c) {
    return K_1 - (K_1 - K_0) * std::pow(1.0f - c, p);
}
float K_cos_not_one_minus(float K_0, float K_1, float p, float c) {
    return K_0 - (K_0 - K_1) * std::pow(c, p);
}
float K_plus(float K_0, float K_1, float p, float c) {
    return K_0 + (K_0 - K_1) * std::pow(1.0f - c, p);
}
float K_times_p(float K_0, float K_1, float p, float c) {
    return K_0 - (K_0 - K_1) * (1.0f - c) * p;
}
float (*const kKSlips[])(float, float, float, float) = {K_swapped, K_cos_not_one_minus, K_plus,
                                                        K_times_p};

glm::vec3 L_weights_swapped(float K_t, glm::vec3 L_b, glm::vec3 L_p) {
    return (1.0f - K_t) * L_b + K_t * L_p;
}
glm::vec3 L_no_one_minus(float K_t, glm::vec3 L_b, glm::vec3 L_p) {
    return K_t * L_b + L_p;
}
glm::vec3 (*const kLSlips[])(float, glm::vec3, glm::vec3) = {L_weights_swapped, L_no_one_minus};

Verdict K_verdict() {
    return Verdict(
        "K_t",
        {{"K_0 and K_1 are swapped: K_0 is K_t head-on (β = 0, cos β = 1), so K_t = K_0 − (K_0 − "
          "K_1)(1 − cos β)^p.",
          "K_0 と K_1 が入れ替わっています。K_0 は正面 (β = 0, cos β = 1) での K_t なので "
          "K_t = K_0 − (K_0 − K_1)(1 − cos β)^p です。"},
         {"You raised cos β to the power p: the lecture's term is (1 − cos β)^p, 0 head-on and 1 "
          "at the rim.",
          "cos β を p 乗しています。講義の項は (1 − cos β)^p で、正面で 0、縁で 1 です。"},
         {"The sign is wrong: K_t = K_0 − (K_0 − K_1)(1 − cos β)^p goes from K_0 head-on to K_1 at "
          "β = 90°.",
          "符号が違います。K_t = K_0 − (K_0 − K_1)(1 − cos β)^p は正面の K_0 から β = 90° の K_1 "
          "へ変わります。"},
         {"p is an exponent, not a factor: (1 − cos β)^p = std::pow(1 − cos β, p).",
          "p は係数ではなく指数です: (1 − cos β)^p = std::pow(1 − cos β, p)。"}},
        "Compare with K_t = K_0 − (K_0 − K_1)(1 − cos β)^p.",
        "K_t = K_0 − (K_0 − K_1)(1 − cos β)^p と比べてください。");
}

Verdict L_verdict() {
    return Verdict(
        "L_t",
        {{"The weights are swapped: in the formula K_t weighs the background, L_t = K_t · L_b + "
          "(1 − K_t) · L_p' (the slide's label \"1 = opaque\" disagrees with its formula; follow "
          "the formula).",
          "重みが入れ替わっています。式では K_t が背景の重みです: L_t = K_t · L_b + (1 − K_t) · "
          "L_p' "
          "(スライドの「1 = 不透明」は式と食い違います。式に従ってください)。"},
         {"The surface's own light needs its weight (1 − K_t): L_t = K_t · L_b + (1 − K_t) · L_p'.",
          "面自身の光には重み (1 − K_t) が掛かります: L_t = K_t · L_b + (1 − K_t) · L_p'。"}},
        "Compare with L_t = K_t · L_b + (1 − K_t) · L_p'.",
        "L_t = K_t · L_b + (1 − K_t) · L_p' と比べてください。");
}

struct Verdicts {
    Verdict K = K_verdict(), L = L_verdict();
    void finish() const {
        K.finish();
        L.finish();
    }
    std::string hint() const { return K.failures() > 0 ? K.hint() : L.hint(); }
};

void compare_K(Verdict& v, float K_0, float K_1, float p, float c) {
    v.compare(
        "K_0 = " + show(K_0) + ", K_1 = " + show(K_1) + ", p = " + show(p) + ", cos β = " + show(c),
        reference().transmission(K_0, K_1, p, c), candidate().transmission(K_0, K_1, p, c),
        [&](std::size_t i) { return kKSlips[i](K_0, K_1, p, c); });
}
void compare_L(Verdict& v, float K_t, glm::vec3 L_b, glm::vec3 L_p) {
    v.compare("K_t = " + show(K_t) + ", L_b = " + show(L_b) + ", L_p' = " + show(L_p),
              reference().composite(K_t, L_b, L_p), candidate().composite(K_t, L_b, L_p),
              [&](std::size_t i) { return kLSlips[i](K_t, L_b, L_p); });
}

void generated(Verdicts& v) {
    Cases c;
    for (int k = 0; k < 1000; ++k) {
        compare_K(v.K, c.uniform(0, 1), c.uniform(0, 1), c.uniform(0, 6), c.uniform(0, 1));
        compare_L(v.L, c.uniform(0, 1), c.colour(), c.colour());
    }
}

}  // namespace

TEST_CASE("transparency: hand-worked cases", "[transparency][points=2]") {
    Verdicts v;
    // K_0 = 0.9, K_1 = 0.2, p = 2, β = 60° (cos β = 0.5): (1 − 0.5)² = 0.25,
    // K_t = 0.9 − 0.7 · 0.25 = 0.725.
    v.K.compare("K_0 = 0.9, K_1 = 0.2, p = 2, cos β = 0.5", 0.725f,
                candidate().transmission(0.9f, 0.2f, 2, 0.5f),
                [&](std::size_t i) { return kKSlips[i](0.9f, 0.2f, 2, 0.5f); });
    // Head-on (cos β = 1): K_t = K_0 = 0.9; at the rim (cos β = 0): K_t = K_1 = 0.2.
    v.K.compare("K_0 = 0.9, K_1 = 0.2, p = 2, cos β = 1", 0.9f,
                candidate().transmission(0.9f, 0.2f, 2, 1.0f),
                [&](std::size_t i) { return kKSlips[i](0.9f, 0.2f, 2, 1.0f); });
    v.K.compare("K_0 = 0.9, K_1 = 0.2, p = 2, cos β = 0", 0.2f,
                candidate().transmission(0.9f, 0.2f, 2, 0.0f),
                [&](std::size_t i) { return kKSlips[i](0.9f, 0.2f, 2, 0.0f); });
    // K_t = 0.725, L_b = (0, 0, 1), L_p' = (1, 0.5, 0): L_t = (0.275, 0.1375, 0.725).
    const glm::vec3 L_b(0, 0, 1), L_p(1.0f, 0.5f, 0.0f);
    v.L.compare("K_t = 0.725, L_b = (0, 0, 1), L_p' = (1, 0.5, 0)",
                glm::vec3(0.275f, 0.1375f, 0.725f), candidate().composite(0.725f, L_b, L_p),
                [&](std::size_t i) { return kLSlips[i](0.725f, L_b, L_p); });
    v.finish();
}

TEST_CASE("transparency: edge cases", "[transparency][points=2]") {
    Verdicts v;
    compare_K(v.K, 0.9f, 0.2f, 0.0f, 0.3f);  // p = 0: (1 − cos β)^0 = 1, K_t = K_1 everywhere
    compare_K(v.K, 0.9f, 0.2f, 0.0f, 1.0f);  // p = 0 head-on: 0^0 = 1 still, K_t = K_1, no NaN
    compare_K(v.K, 0.5f, 0.5f, 3.0f, 0.3f);  // K_0 = K_1: constant
    compare_K(v.K, 0.2f, 0.9f, 1.5f, 0.6f);  // K_0 < K_1 (glass clearer at the rim)
    compare_L(v.L, 0.0f, glm::vec3(1.0f), glm::vec3(0.3f));  // K_t = 0: the surface alone
    compare_L(v.L, 1.0f, glm::vec3(1.0f), glm::vec3(0.3f));  // K_t = 1: the background alone
    v.finish();
}

TEST_CASE("transparency: 1000 generated cases of each against the reference",
          "[transparency][points=3]") {
    Verdicts v;
    generated(v);
    v.finish();
}

TEST_CASE("transparency: inside the rasterizer, the coarse sphere made of glass",
          "[transparency][points=3][render]") {
    Verdicts v;
    generated(v);
    RenderCase c = lesson_case("coarse_sphere.json", ShadingMode::Gouraud);
    c.change = [](Scene& s) {
        for (Material& m : s.materials)
            m.transparent = true, m.K_0 = 0.9f, m.K_1 = 0.2f, m.p = 2.0f;
        s.background = glm::vec3(0.1f, 0.3f, 0.6f);
    };
    c.change_en = "its material made transparent (K_0 0.9, K_1 0.2, p 2) over a blue background";
    c.change_ja = "材質を透明 (K_0 0.9, K_1 0.2, p 2) にし、青い背景の前に置いたもの";
    check_render(c, v.hint());
}
