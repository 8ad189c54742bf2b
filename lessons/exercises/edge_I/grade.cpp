// The grading suite of exercise edge_I: I_a = I_1 w_1 + I_2 w_2 (and I_b the same on edge 1–3).
#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("edge_I", "I_a and I_b: the intensities at the edge crossings",
                  "I_a と I_b: 走査線と辺の交点の輝度", "edge_I.cpp", {"edge_I"});

namespace {

using Fn = glm::vec3 (*)(glm::vec3, glm::vec3, EdgeWeights);

// Typical slips, each with the hint that points at the formula.
glm::vec3 mirror(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    return I_1 * w.w_2 + I_2 * w.w_1;
}
glm::vec3 first_term_only(glm::vec3 I_1, glm::vec3, EdgeWeights w) {
    return I_1 * w.w_1;
}
glm::vec3 plain_mean(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights) {
    return (I_1 + I_2) * 0.5f;
}
const Fn kSlips[] = {mirror, first_term_only, plain_mean};

Verdict verdict() {
    return Verdict(
        "I_a",
        {{"Your I_a is the mirror image: I_1 must be multiplied by (y_p − y_2)/(y_1 − y_2) = w.w_1 "
          "and I_2 by (y_1 − y_p)/(y_1 − y_2) = w.w_2. Check which of y_1 − y_2 and y_p − y_2 "
          "multiplies I_1.",
          "I_a が鏡像になっています。I_1 に掛かるのは (y_p − y_2)/(y_1 − y_2) = w.w_1、I_2 "
          "に掛かるのは "
          "(y_1 − y_p)/(y_1 − y_2) = w.w_2 です。I_1 に y_1 − y_2 と y_p − y_2 "
          "のどちらが掛かるか確かめて"
          "ください。"},
         {"Only I_1 w_1 came: the second term, I_2 (y_1 − y_p)/(y_1 − y_2), is missing.",
          "I_1 w_1 しかありません。第 2 項 I_2 (y_1 − y_p)/(y_1 − y_2) が抜けています。"},
         {"You took the plain mean (I_1 + I_2)/2: the lecture weighs I_1 and I_2 by how near y_p "
          "is "
          "to each end, w.w_1 and w.w_2.",
          "単純平均 (I_1 + I_2)/2 になっています。講義の式では y_p が両端にどれだけ近いかで重み "
          "w.w_1, w.w_2 を掛けます。"}},
        "Compare with I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2), channel by "
        "channel.",
        "I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2) "
        "とチャンネルごとに比べてください。");
}

void compare(Verdict& v, glm::vec3 I_1, glm::vec3 I_2, float y_1, float y_2, float y_p) {
    const EdgeWeights w = edge_weights(y_1, y_2, y_p);
    const std::string inputs = "I_1 = " + show(I_1) + ", I_2 = " + show(I_2) +
                               ", y_1 = " + show(y_1) + ", y_2 = " + show(y_2) +
                               ", y_p = " + show(y_p) + " (w.w_1 = " + show(w.w_1) +
                               ", w.w_2 = " + show(w.w_2) + ")";
    v.compare(inputs, reference().edge_I(I_1, I_2, w), candidate().edge_I(I_1, I_2, w),
              [&](std::size_t i) { return kSlips[i](I_1, I_2, w); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 2000; ++k) {
        const float y_1 = c.uniform(0, 200), y_2 = y_1 + c.uniform(1, 150);
        // Every other case with intensities up to 3 (a light brighter than 1): I_a is not
        // clamped, the clamp comes at output.
        const float scale = k % 2 ? 3.0f : 1.0f;
        compare(v, c.colour() * scale, c.colour() * scale, y_1, y_2, c.uniform(y_1, y_2));
    }
}

}  // namespace

TEST_CASE("edge_I: hand-worked cases", "[edge_I][points=2]") {
    Verdict v = verdict();
    // y_1 = 10, y_2 = 30, y_p = 15: w_1 = (15 − 30)/(10 − 30) = 0.75, w_2 = (10 − 15)/(10 − 30)
    // = 0.25. I_1 = (0.8, 0.6, 0.2), I_2 = (0.2, 0.4, 1.0):
    // I_a = (0.8·0.75 + 0.2·0.25, 0.6·0.75 + 0.4·0.25, 0.2·0.75 + 1.0·0.25) = (0.65, 0.55, 0.4).
    const glm::vec3 I_1(0.8f, 0.6f, 0.2f), I_2(0.2f, 0.4f, 1.0f);
    v.compare("I_1 = (0.8, 0.6, 0.2), I_2 = (0.2, 0.4, 1), y_1 = 10, y_2 = 30, y_p = 15",
              glm::vec3(0.65f, 0.55f, 0.4f), candidate().edge_I(I_1, I_2, {0.75f, 0.25f}),
              [&](std::size_t i) {
                  return kSlips[i](I_1, I_2, {0.75f, 0.25f});
              });
    // The lecture's one-triangle scene, pixel row 14 (y_p = 14.5), upper half: 1 = v2 at
    // y 3.6, 2 = v1 at y 25.2: w_1 = (14.5 − 25.2)/(3.6 − 25.2) = 0.49537, w_2 = 0.50463;
    // I_1 = (0.941, 0.632, 0.322), I_2 = (0.554, 0.369, 0.185) →
    // I_a = (0.941·0.49537 + 0.554·0.50463, …) = (0.74571, 0.49928, 0.25286).
    const glm::vec3 J_1(0.941f, 0.632f, 0.322f), J_2(0.554f, 0.369f, 0.185f);
    const EdgeWeights w{0.49537037f, 0.50462963f};
    v.compare(
        "I_1 = (0.941, 0.632, 0.322), I_2 = (0.554, 0.369, 0.185), y_1 = 3.6, y_2 = 25.2, "
        "y_p = 14.5",
        glm::vec3(0.74571f, 0.49928f, 0.25286f), candidate().edge_I(J_1, J_2, w),
        [&](std::size_t i) { return kSlips[i](J_1, J_2, w); });
    v.finish();
}

TEST_CASE("edge_I: edge cases", "[edge_I][points=2]") {
    Verdict v = verdict();
    // At y_p = y_1 the crossing is vertex 1 itself: I_a = I_1; at y_p = y_2, I_a = I_2.
    compare(v, glm::vec3(0.9f, 0.5f, 0.1f), glm::vec3(0.1f, 0.3f, 0.7f), 10.5f, 40.5f, 10.5f);
    compare(v, glm::vec3(0.9f, 0.5f, 0.1f), glm::vec3(0.1f, 0.3f, 0.7f), 10.5f, 40.5f, 40.5f);
    // Equal ends: every y_p gives the same I. Negative and > 1 intensities are interpolated
    // as they are (the clamp comes at output), and so are normals (Phong's N_a).
    compare(v, glm::vec3(0.4f), glm::vec3(0.4f), 0.5f, 7.5f, 3.0f);
    compare(v, glm::vec3(1.6f, -0.2f, 0.0f), glm::vec3(-0.4f, 2.0f, 0.5f), 2.5f, 3.5f, 3.0f);
    compare(v, glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.6f, 0.0f, 0.8f), 100.5f, 90.5f, 95.0f);
    // A light brighter than 1: w_1 = (2.5 − 4.5)/(0.5 − 4.5) = 0.5, I_a = (2.4, 1.35, 0.6), above
    // 1 and not clamped.
    compare(v, glm::vec3(2.8f, 1.5f, 0.2f), glm::vec3(2.0f, 1.2f, 1.0f), 0.5f, 4.5f, 2.5f);
    v.finish();
}

TEST_CASE("edge_I: 2000 generated cases against the reference", "[edge_I][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("edge_I: inside the rasterizer on the one-triangle lesson",
          "[edge_I][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    if (check_render(lesson_case("single_triangle.json", ShadingMode::Gouraud), v.hint()))
        check_render(brighter(lesson_case("single_triangle.json", ShadingMode::Gouraud), 2.5f),
                     v.hint());
}
