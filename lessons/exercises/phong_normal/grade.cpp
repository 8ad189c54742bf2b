// The grading suite of exercise phong_normal: N_p = N_a w_a + N_b w_b, normalised; the face's
// normal where N_p = 0.
#include <glm/geometric.hpp>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("phong_normal", "Phong shading's normal N_p, interpolated and normalised",
                  "フォンシェーディングの法線 N_p (補間して正規化)", "phong_normal.cpp",
                  {"phong_normal"});

namespace {

using Fn = glm::vec3 (*)(glm::vec3, glm::vec3, SpanWeights, glm::vec3);

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
    const float l = glm::length(v);
    return l > 0.0f ? v / l : fallback;
}
glm::vec3 not_normalised(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3) {
    return N_a * w.w_a + N_b * w.w_b;
}
glm::vec3 mirror(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 f) {
    return unit_or(N_a * w.w_b + N_b * w.w_a, f);
}
glm::vec3 unweighted(glm::vec3 N_a, glm::vec3 N_b, SpanWeights, glm::vec3 f) {
    return unit_or(N_a + N_b, f);
}
glm::vec3 face_always(glm::vec3, glm::vec3, SpanWeights, glm::vec3 f) {
    return f;
}
const Fn kSlips[] = {not_normalised, mirror, unweighted, face_always};

Verdict verdict() {
    return Verdict(
        "N_p",
        {{"Your N_p is not a unit vector: divide it by its length |N_p| (glm::normalize) before "
          "it is used for lighting; blending two unit normals gives a shorter vector.",
          "N_p が単位ベクトルではありません。照明に使う前に長さ |N_p| で割ってください "
          "(glm::normalize)。2 つの単位法線を混ぜると短いベクトルになります。"},
         {"Your N_p is the mirror image: N_a takes w.w_a = (x_b − x_p)/(x_b − x_a) and N_b takes "
          "w.w_b.",
          "N_p が鏡像になっています。N_a には w.w_a = (x_b − x_p)/(x_b − x_a)、N_b には w.w_b "
          "が掛かり"
          "ます。"},
         {"The weights are missing: N_p = N_a w_a + N_b w_b changes along the span.",
          "重みが抜けています。N_p = N_a w_a + N_b w_b はスパンに沿って変わります。"},
         {"You returned the face's normal everywhere: that is flat shading. face_N is only the "
          "fallback where N_p = 0.",
          "どこでも面の法線を返しています。それはフラットシェーディングです。face_N は N_p = 0 の"
          "ときの代わりだけです。"}},
        "Compare with N = (N_a w_a + N_b w_b) / |N_a w_a + N_b w_b|, face_N when that length is 0.",
        "N = (N_a w_a + N_b w_b) / |N_a w_a + N_b w_b| (長さ 0 なら face_N) と比べてください。");
}

void compare(Verdict& v, glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3 f) {
    v.compare("N_a = " + show(N_a) + ", N_b = " + show(N_b) + ", w = " + show(w) +
                  ", face_N = " + show(f),
              reference().phong_normal(N_a, N_b, w, f), candidate().phong_normal(N_a, N_b, w, f),
              [&](std::size_t i) { return kSlips[i](N_a, N_b, w, f); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 2000; ++k) {
        const float w_a = c.uniform(0, 1);
        compare(v, c.unit() * c.uniform(0.5f, 1), c.unit() * c.uniform(0.5f, 1), {w_a, 1.0f - w_a},
                c.unit());
    }
}

}  // namespace

TEST_CASE("phong_normal: hand-worked cases", "[phong_normal][points=2]") {
    Verdict v = verdict();
    // N_a = (0, 0, 1), N_b = (1, 0, 0), halfway (w = 0.5, 0.5): N_p = (0.5, 0, 0.5), |N_p| =
    // 0.7071068, N = (0.7071068, 0, 0.7071068).
    const glm::vec3 a(0, 0, 1), b(1, 0, 0), f(0, 1, 0);
    v.compare("N_a = (0, 0, 1), N_b = (1, 0, 0), w = {0.5, 0.5}",
              glm::vec3(0.7071068f, 0, 0.7071068f), candidate().phong_normal(a, b, {0.5f, 0.5f}, f),
              [&](std::size_t i) {
                  return kSlips[i](a, b, {0.5f, 0.5f}, f);
              });
    // A quarter of the way: w = (0.75, 0.25): N_p = (0.25, 0, 0.75), |N_p| = √0.625 = 0.7905694,
    // N = (0.3162278, 0, 0.9486833).
    v.compare("N_a = (0, 0, 1), N_b = (1, 0, 0), w = {0.75, 0.25}",
              glm::vec3(0.3162278f, 0, 0.9486833f),
              candidate().phong_normal(a, b, {0.75f, 0.25f}, f), [&](std::size_t i) {
                  return kSlips[i](a, b, {0.75f, 0.25f}, f);
              });
    v.finish();
}

TEST_CASE("phong_normal: edge cases", "[phong_normal][points=2]") {
    Verdict v = verdict();
    // Opposite normals halfway: N_p = 0, so the face's normal (no NaN).
    compare(v, glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), {0.5f, 0.5f}, glm::vec3(0, 1, 0));
    compare(v, glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), {0.3f, 0.7f}, glm::vec3(1, 0, 0));  // equal
    compare(v, glm::vec3(0, 0, 2), glm::vec3(0, 0.5f, 0), {1.0f, 0.0f},
            glm::vec3(1, 0, 0));  // at a
    compare(v, glm::vec3(0.3f, 0, 0), glm::vec3(0, 0.4f, 0), {0.5f, 0.5f}, glm::vec3(0, 0, 1));
    v.finish();
}

TEST_CASE("phong_normal: 2000 generated cases against the reference", "[phong_normal][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("phong_normal: inside the rasterizer on the coarse sphere (Phong shading)",
          "[phong_normal][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    check_render(lesson_case("coarse_sphere.json", ShadingMode::Phong), v.hint());
}
