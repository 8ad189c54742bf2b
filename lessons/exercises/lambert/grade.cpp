// The grading suite of exercise lambert: L_d = K_d · L_p · cos θ, 0 when cos θ < 0.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("lambert", "diffuse reflection: L_d = K_d · L_p · cos θ",
                  "拡散反射: L_d = K_d · L_p · cos θ", "lambert.cpp", {"diffuse"});

namespace {

using Fn = glm::vec3 (*)(glm::vec3, glm::vec3, float);

glm::vec3 no_clamp(glm::vec3 K_d, glm::vec3 L_p, float c) {
    return K_d * L_p * c;
}
glm::vec3 absolute(glm::vec3 K_d, glm::vec3 L_p, float c) {
    return K_d * L_p * std::abs(c);
}
glm::vec3 cos_of_radians(glm::vec3 K_d, glm::vec3 L_p, float c) {
    return K_d * L_p * std::max(std::cos(c), 0.0f);
}
glm::vec3 cos_of_degrees(glm::vec3 K_d, glm::vec3 L_p, float c) {
    return K_d * L_p * std::max(std::cos(c * std::numbers::pi_v<float> / 180.0f), 0.0f);
}
glm::vec3 no_light(glm::vec3 K_d, glm::vec3, float c) {
    return K_d * std::max(c, 0.0f);
}
const Fn kSlips[] = {no_clamp, absolute, cos_of_radians, cos_of_degrees, no_light};

Verdict verdict() {
    const Slip cos_again = {
        "You took the cosine of cos θ: the argument is already the cosine N·L, not an angle (and "
        "no conversion between degrees and radians is needed). Use it as it is: "
        "K_d · L_p · max(cos θ, 0).",
        "cos θ の cos を取っています。引数はすでに余弦 N·L で角度ではありません "
        "(度とラジアンの変換も"
        "不要です)。そのまま K_d · L_p · max(cos θ, 0) に使ってください。"};
    return Verdict(
        "L_d",
        {{"Your L_d is negative where the surface faces away from the light (cos θ < 0): the "
          "lecture sets it to 0 there, L_d = K_d · L_p · max(cos θ, 0).",
          "面が光源に背を向けている所 (cos θ < 0) で L_d が負になっています。講義ではそこを 0 に"
          "します: L_d = K_d · L_p · max(cos θ, 0)。"},
         {"You took |cos θ|: a surface facing away (cos θ < 0) gets no diffuse light at all, not "
          "the light of its front side.",
          "|cos θ| を使っています。背を向けた面 (cos θ < 0) には拡散光は届きません (表側の光を"
          "受けるのではありません)。"},
         cos_again,
         cos_again,
         {"L_p is missing: the diffuse light is K_d · L_p · cos θ, the light's intensity included.",
          "L_p が抜けています。拡散反射光は光源の強さを含めて K_d · L_p · cos θ です。"}},
        "Compare with L_d = K_d · L_p · cos θ per channel, and 0 when cos θ < 0.",
        "チャンネルごとに L_d = K_d · L_p · cos θ (cos θ < 0 なら 0) と比べてください。");
}

void compare(Verdict& v, glm::vec3 K_d, glm::vec3 L_p, float c) {
    const std::string inputs =
        "K_d = " + show(K_d) + ", L_p = " + show(L_p) + ", cos θ = " + show(c);
    v.compare(inputs, reference().diffuse(K_d, L_p, c), candidate().diffuse(K_d, L_p, c),
              [&](std::size_t i) { return kSlips[i](K_d, L_p, c); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 2000; ++k) compare(v, c.colour(), c.colour() * 2.0f, c.uniform(-1, 1));
}

}  // namespace

TEST_CASE("lambert: hand-worked cases", "[lambert][points=2]") {
    Verdict v = verdict();
    // θ = 60°: cos θ = 0.5; K_d = (0.9, 0.6, 0.3), L_p = 1: L_d = (0.45, 0.3, 0.15).
    const glm::vec3 K_d(0.9f, 0.6f, 0.3f), L_p(1.0f);
    v.compare("K_d = (0.9, 0.6, 0.3), L_p = 1, cos θ = 0.5 (θ = 60°)",
              glm::vec3(0.45f, 0.3f, 0.15f), candidate().diffuse(K_d, L_p, 0.5f),
              [&](std::size_t i) { return kSlips[i](K_d, L_p, 0.5f); });
    // θ = 120°: cos θ = −0.5: the surface faces away, L_d = 0.
    v.compare("K_d = (0.9, 0.6, 0.3), L_p = 1, cos θ = −0.5 (θ = 120°)", glm::vec3(0.0f),
              candidate().diffuse(K_d, L_p, -0.5f),
              [&](std::size_t i) { return kSlips[i](K_d, L_p, -0.5f); });
    // Head-on (θ = 0) with a coloured light L_p = (0.5, 1, 2), K_d = 0.8: (0.4, 0.8, 1.6).
    const glm::vec3 K(0.8f), L(0.5f, 1.0f, 2.0f);
    v.compare("K_d = 0.8, L_p = (0.5, 1, 2), cos θ = 1", glm::vec3(0.4f, 0.8f, 1.6f),
              candidate().diffuse(K, L, 1.0f),
              [&](std::size_t i) { return kSlips[i](K, L, 1.0f); });
    v.finish();
}

TEST_CASE("lambert: edge cases", "[lambert][points=2]") {
    Verdict v = verdict();
    compare(v, glm::vec3(0.8f), glm::vec3(1.0f), 0.0f);    // grazing (θ = 90°): 0
    compare(v, glm::vec3(0.8f), glm::vec3(1.0f), -1.0f);   // from straight behind: 0
    compare(v, glm::vec3(0.8f), glm::vec3(1.0f), -1e-6f);  // just behind: 0
    compare(v, glm::vec3(0.0f), glm::vec3(1.0f), 0.7f);    // black: 0
    compare(v, glm::vec3(1.0f), glm::vec3(3.0f), 1.0f);    // a bright light: 3 (no clamp here)
    v.finish();
}

TEST_CASE("lambert: 2000 generated cases against the reference", "[lambert][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("lambert: inside the rasterizer on the coarse sphere (Gouraud)",
          "[lambert][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    if (check_render(lesson_case("coarse_sphere.json", ShadingMode::Gouraud), v.hint()))
        check_render(brighter(lesson_case("coarse_sphere.json", ShadingMode::Gouraud), 2.5f),
                     v.hint());
}
