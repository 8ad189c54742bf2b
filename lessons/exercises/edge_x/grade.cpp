// The grading suite of exercise edge_x: w_1 = (y_p − y_2)/(y_1 − y_2), w_2 = (y_1 − y_p)/(y_1 −
// y_2), x_a = x_1 w_1 + x_2 w_2.
#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("edge_x", "the edge crossings x_a, x_b at y_p and their weights",
                  "走査線と辺の交点 x_a, x_b とその重み", "edge_x.cpp", {"edge_weights", "edge_x"});

namespace {

EdgeWeights W_swapped(float y_1, float y_2, float y_p) {
    return {(y_1 - y_p) / (y_1 - y_2), (y_p - y_2) / (y_1 - y_2)};
}
EdgeWeights W_denominator_reversed(float y_1, float y_2, float y_p) {
    return {(y_p - y_2) / (y_2 - y_1), (y_1 - y_p) / (y_2 - y_1)};
}
EdgeWeights W_not_divided(float y_1, float y_2, float y_p) {
    return {y_p - y_2, y_1 - y_p};
}
EdgeWeights W_pixel_row(float y_1, float y_2, float y_p) {  // y_p taken as the row, not its centre
    const float row = y_p - 0.5f;
    return {(row - y_2) / (y_1 - y_2), (y_1 - row) / (y_1 - y_2)};
}
EdgeWeights (*const kWSlips[])(float, float, float) = {W_swapped, W_denominator_reversed,
                                                       W_not_divided, W_pixel_row};

float X_mirror(float x_1, float x_2, EdgeWeights w) {
    return x_1 * w.w_2 + x_2 * w.w_1;
}
float X_mean(float x_1, float x_2, EdgeWeights) {
    return (x_1 + x_2) * 0.5f;
}
float (*const kXSlips[])(float, float, EdgeWeights) = {X_mirror, X_mean};

Verdict W_verdict() {
    return Verdict(
        "(w_1, w_2)",
        {{"Your weights are swapped: w_1, the weight of vertex 1, is (y_p − y_2)/(y_1 − y_2): it "
          "is "
          "1 at y_p = y_1. Check which of y_1 − y_p and y_p − y_2 is over y_1 − y_2 in w_1.",
          "重みが入れ替わっています。頂点 1 の重み w_1 は (y_p − y_2)/(y_1 − y_2) で、y_p = y_1 の"
          "とき 1 になります。w_1 の分子が y_1 − y_p か y_p − y_2 か確かめてください。"},
         {"Your weights have the wrong sign: both are divided by y_1 − y_2 (not y_2 − y_1), so "
          "that "
          "w_1 + w_2 = 1.",
          "重みの符号が逆です。どちらも y_1 − y_2 で割ります (y_2 − y_1 ではありません)。"
          "w_1 + w_2 = 1 になるはずです。"},
         {"The division is missing: w_1 = (y_p − y_2)/(y_1 − y_2) and w_2 = (y_1 − y_p)/(y_1 − "
          "y_2) "
          "add up to 1.",
          "割り算が抜けています。w_1 = (y_p − y_2)/(y_1 − y_2), w_2 = (y_1 − y_p)/(y_1 − y_2) "
          "の和は "
          "1 です。"},
         {"You moved y_p by half a pixel: the rasterizer already gives the pixel centre y_p = y + "
          "0.5; use it as it is.",
          "y_p を半画素ずらしています。ラスタライザは画素中心 y_p = y + 0.5 を渡しているので、その"
          "まま使ってください。"}},
        "Compare with w_1 = (y_p − y_2)/(y_1 − y_2), w_2 = (y_1 − y_p)/(y_1 − y_2).",
        "w_1 = (y_p − y_2)/(y_1 − y_2), w_2 = (y_1 − y_p)/(y_1 − y_2) と比べてください。");
}

Verdict X_verdict() {
    return Verdict(
        "x_a",
        {{"Your x_a is the mirror image: x_1 takes w.w_1 and x_2 takes w.w_2 (x_a = x_1 w_1 + x_2 "
          "w_2).",
          "x_a が鏡像になっています。x_1 には w.w_1、x_2 には w.w_2 が掛かります (x_a = x_1 w_1 + "
          "x_2 w_2)。"},
         {"You took the midpoint (x_1 + x_2)/2: the crossing moves along the edge with y_p, "
          "x_a = x_1 w_1 + x_2 w_2.",
          "中点 (x_1 + x_2)/2 になっています。交点は y_p とともに辺上を動きます: x_a = x_1 w_1 + "
          "x_2 w_2。"}},
        "Compare with x_a = x_1 w_1 + x_2 w_2.", "x_a = x_1 w_1 + x_2 w_2 と比べてください。");
}

struct Verdicts {
    Verdict W = W_verdict(), X = X_verdict();
    void finish() const {
        W.finish();
        X.finish();
    }
    std::string hint() const { return W.failures() > 0 ? W.hint() : X.hint(); }
};

void compare_W(Verdict& v, float y_1, float y_2, float y_p) {
    v.compare("y_1 = " + show(y_1) + ", y_2 = " + show(y_2) + ", y_p = " + show(y_p),
              reference().edge_weights(y_1, y_2, y_p), candidate().edge_weights(y_1, y_2, y_p),
              [&](std::size_t i) { return kWSlips[i](y_1, y_2, y_p); });
}
void compare_X(Verdict& v, float x_1, float x_2, EdgeWeights w) {
    v.compare("x_1 = " + show(x_1) + ", x_2 = " + show(x_2) + ", w = " + show(w),
              reference().edge_x(x_1, x_2, w), candidate().edge_x(x_1, x_2, w),
              [&](std::size_t i) { return kXSlips[i](x_1, x_2, w); });
}

void generated(Verdicts& v) {
    Cases c;
    for (int k = 0; k < 1000; ++k) {
        const float y_1 = c.uniform(0, 300), y_2 = y_1 + c.uniform(0.5f, 200) * (k % 2 ? 1 : -1);
        const float y_p = c.uniform(std::min(y_1, y_2), std::max(y_1, y_2));
        compare_W(v.W, y_1, y_2, y_p);
        const float w_1 = c.uniform(0, 1);
        compare_X(v.X, c.uniform(-20, 400), c.uniform(-20, 400), {w_1, 1.0f - w_1});
    }
}

}  // namespace

TEST_CASE("edge_x: hand-worked cases", "[edge_x][points=2]") {
    Verdicts v;
    // The one-triangle lesson, row 14 (y_p = 14.5), upper half: 1 = v2 (25.8, 3.6), 2 = v1
    // (40.2, 25.2): w_1 = (14.5 − 25.2)/(3.6 − 25.2) = −10.7/−21.6 = 0.49537,
    // w_2 = (3.6 − 14.5)/(3.6 − 25.2) = −10.9/−21.6 = 0.50463; x_a = 25.8 · 0.49537 +
    // 40.2 · 0.50463 = 12.7806 + 20.2861 = 33.0667.
    v.W.compare("y_1 = 3.6, y_2 = 25.2, y_p = 14.5", EdgeWeights{0.49537037f, 0.50462963f},
                candidate().edge_weights(3.6f, 25.2f, 14.5f),
                [&](std::size_t i) { return kWSlips[i](3.6f, 25.2f, 14.5f); });
    const EdgeWeights w{0.49537037f, 0.50462963f};
    v.X.compare("x_1 = 25.8, x_2 = 40.2, w = {0.49537, 0.50463}", 33.066667f,
                candidate().edge_x(25.8f, 40.2f, w),
                [&](std::size_t i) { return kXSlips[i](25.8f, 40.2f, w); });
    // y_1 = 10, y_2 = 30, y_p = 15: w = (0.75, 0.25); x_1 = 4, x_2 = 44: x_a = 3 + 11 = 14.
    v.W.compare("y_1 = 10, y_2 = 30, y_p = 15", EdgeWeights{0.75f, 0.25f},
                candidate().edge_weights(10, 30, 15),
                [&](std::size_t i) { return kWSlips[i](10, 30, 15); });
    v.X.compare("x_1 = 4, x_2 = 44, w = {0.75, 0.25}", 14.0f,
                candidate().edge_x(4, 44, {0.75f, 0.25f}), [&](std::size_t i) {
                    return kXSlips[i](4, 44, {0.75f, 0.25f});
                });
    v.finish();
}

TEST_CASE("edge_x: edge cases", "[edge_x][points=2]") {
    Verdicts v;
    compare_W(v.W, 2.5f, 20.5f, 2.5f);           // at vertex 1: (1, 0)
    compare_W(v.W, 2.5f, 20.5f, 20.5f);          // at vertex 2: (0, 1)
    compare_W(v.W, 30.5f, 10.5f, 20.5f);         // the lower half: vertex 1 below vertex 2, halfway
    compare_W(v.W, 7.0f, 8.0f, 7.5f);            // a one-pixel edge
    compare_X(v.X, 10.0f, 10.0f, {0.3f, 0.7f});  // a vertical edge: x_a = 10 at every y_p
    compare_X(v.X, -5.0f, 60.0f, {1.0f, 0.0f});  // at vertex 1, off screen
    v.finish();
}

TEST_CASE("edge_x: 1000 generated cases of each against the reference", "[edge_x][points=3]") {
    Verdicts v;
    generated(v);
    v.finish();
}

TEST_CASE("edge_x: inside the rasterizer on the one-triangle lesson",
          "[edge_x][points=3][render]") {
    Verdicts v;
    generated(v);
    check_render(lesson_case("single_triangle.json", ShadingMode::Gouraud), v.hint());
}
