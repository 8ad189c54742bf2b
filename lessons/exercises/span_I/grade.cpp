// The grading suite of exercise span_I: w_a = (x_b − x_p)/(x_b − x_a), w_b = (x_p − x_a)/(x_b −
// x_a), I_p = I_a w_a + I_b w_b.
#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("span_I", "the pixel's intensity I_p between I_a and I_b",
                  "画素の輝度 I_p (I_a と I_b の間)", "span_I.cpp", {"span_weights", "span_I"});

namespace {

SpanWeights W_swapped(float x_a, float x_b, float x_p) {
    return {(x_p - x_a) / (x_b - x_a), (x_b - x_p) / (x_b - x_a)};
}
SpanWeights W_not_divided(float x_a, float x_b, float x_p) {
    return {x_b - x_p, x_p - x_a};
}
SpanWeights W_pixel_column(float x_a, float x_b, float x_p) {  // x_p taken as the column
    const float column = x_p - 0.5f;
    return {(x_b - column) / (x_b - x_a), (column - x_a) / (x_b - x_a)};
}
SpanWeights (*const kWSlips[])(float, float, float) = {W_swapped, W_not_divided, W_pixel_column};

glm::vec3 I_mirror(glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) {
    return I_a * w.w_b + I_b * w.w_a;
}
glm::vec3 I_mean(glm::vec3 I_a, glm::vec3 I_b, SpanWeights) {
    return (I_a + I_b) * 0.5f;
}
glm::vec3 (*const kISlips[])(glm::vec3, glm::vec3, SpanWeights) = {I_mirror, I_mean};

Verdict W_verdict() {
    return Verdict(
        "(w_a, w_b)",
        {{"Your weights are swapped: I_a's weight is (x_b − x_p)/(x_b − x_a), which is 1 at x_p = "
          "x_a (the pixel at a takes a's intensity).",
          "重みが入れ替わっています。I_a の重みは (x_b − x_p)/(x_b − x_a) で、x_p = x_a のとき 1 に"
          "なります (a にある画素は a の輝度)。"},
         {"The division by x_b − x_a is missing: the two weights add up to 1.",
          "x_b − x_a での割り算が抜けています。2 つの重みの和は 1 です。"},
         {"You moved x_p by half a pixel: the rasterizer gives the pixel centre x_p = x + 0.5 "
          "already.",
          "x_p を半画素ずらしています。ラスタライザはすでに画素中心 x_p = x + 0.5 "
          "を渡しています。"}},
        "Compare with w_a = (x_b − x_p)/(x_b − x_a), w_b = (x_p − x_a)/(x_b − x_a).",
        "w_a = (x_b − x_p)/(x_b − x_a), w_b = (x_p − x_a)/(x_b − x_a) と比べてください。");
}

Verdict I_verdict() {
    return Verdict(
        "I_p",
        {{"Your I_p is the mirror image: I_a takes w.w_a = (x_b − x_p)/(x_b − x_a) and I_b takes "
          "w.w_b = (x_p − x_a)/(x_b − x_a).",
          "I_p が鏡像になっています。I_a には w.w_a = (x_b − x_p)/(x_b − x_a)、I_b には w.w_b = "
          "(x_p − x_a)/(x_b − x_a) が掛かります。"},
         {"You took the mean (I_a + I_b)/2: I_p changes along the span, I_p = I_a w_a + I_b w_b.",
          "平均 (I_a + I_b)/2 になっています。I_p はスパンに沿って変わります: I_p = I_a w_a + "
          "I_b w_b。"}},
        "Compare with I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a).",
        "I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a) と比べてください。");
}

struct Verdicts {
    Verdict W = W_verdict(), I = I_verdict();
    void finish() const {
        W.finish();
        I.finish();
    }
    std::string hint() const { return W.failures() > 0 ? W.hint() : I.hint(); }
};

void compare_W(Verdict& v, float x_a, float x_b, float x_p) {
    v.compare("x_a = " + show(x_a) + ", x_b = " + show(x_b) + ", x_p = " + show(x_p),
              reference().span_weights(x_a, x_b, x_p), candidate().span_weights(x_a, x_b, x_p),
              [&](std::size_t i) { return kWSlips[i](x_a, x_b, x_p); });
}
void compare_I(Verdict& v, glm::vec3 I_a, glm::vec3 I_b, SpanWeights w) {
    v.compare("I_a = " + show(I_a) + ", I_b = " + show(I_b) + ", w = " + show(w),
              reference().span_I(I_a, I_b, w), candidate().span_I(I_a, I_b, w),
              [&](std::size_t i) { return kISlips[i](I_a, I_b, w); });
}

void generated(Verdicts& v) {
    Cases c;
    for (int k = 0; k < 1000; ++k) {
        const float x_a = c.uniform(0, 300), x_b = x_a + c.uniform(0.5f, 200) * (k % 2 ? 1 : -1);
        compare_W(v.W, x_a, x_b, c.uniform(std::min(x_a, x_b), std::max(x_a, x_b)));
        const float w_a = c.uniform(0, 1);
        const float scale = k % 2 ? 3.0f : 1.0f;  // intensities above 1 too: no clamp
        compare_I(v.I, c.colour() * scale, c.colour() * scale, {w_a, 1.0f - w_a});
    }
}

}  // namespace

TEST_CASE("span_I: hand-worked cases", "[span_I][points=2]") {
    Verdicts v;
    // The one-triangle lesson, pixel (20, 14): x_a = 33.067, x_b = 18.793, x_p = 20.5:
    // w_a = (18.793 − 20.5)/(18.793 − 33.067) = −1.707/−14.274 = 0.11959,
    // w_b = (20.5 − 33.067)/(18.793 − 33.067) = −12.567/−14.274 = 0.88041.
    v.W.compare("x_a = 33.067, x_b = 18.793, x_p = 20.5", SpanWeights{0.119588f, 0.880412f},
                candidate().span_weights(33.067f, 18.793f, 20.5f),
                [&](std::size_t i) { return kWSlips[i](33.067f, 18.793f, 20.5f); });
    // I_a = (0.746, 0.499, 0.253), I_b = (0.875, 0.586, 0.297) with those weights:
    // I_p = (0.746·0.11959 + 0.875·0.88041, …) = (0.85957, 0.57560, 0.29174).
    const glm::vec3 I_a(0.746f, 0.499f, 0.253f), I_b(0.875f, 0.586f, 0.297f);
    const SpanWeights w{0.119588f, 0.880412f};
    v.I.compare("I_a = (0.746, 0.499, 0.253), I_b = (0.875, 0.586, 0.297), w = {0.11959, 0.88041}",
                glm::vec3(0.859573f, 0.575596f, 0.291738f), candidate().span_I(I_a, I_b, w),
                [&](std::size_t i) { return kISlips[i](I_a, I_b, w); });
    v.finish();
}

TEST_CASE("span_I: edge cases", "[span_I][points=2]") {
    Verdicts v;
    compare_W(v.W, 10.0f, 20.0f, 10.0f);  // at a: (1, 0)
    compare_W(v.W, 10.0f, 20.0f, 20.0f);  // at b: (0, 1)
    compare_W(v.W, 20.0f, 10.0f, 12.5f);  // a right of b: the same formulas hold
    compare_W(v.W, 5.2f, 5.8f, 5.5f);     // a span shorter than a pixel
    compare_I(v.I, glm::vec3(0.3f), glm::vec3(0.3f), {0.25f, 0.75f});  // equal ends
    compare_I(v.I, glm::vec3(1.4f, -0.1f, 0.0f), glm::vec3(0.2f, 0.6f, 2.0f), {0.5f, 0.5f});
    // A light brighter than 1: I_p = (2.2, 1.3, 0.55) is above 1, and stays so (no clamp).
    compare_I(v.I, glm::vec3(2.0f, 1.0f, 0.4f), glm::vec3(2.8f, 2.2f, 1.0f), {0.75f, 0.25f});
    v.finish();
}

TEST_CASE("span_I: 1000 generated cases of each against the reference", "[span_I][points=3]") {
    Verdicts v;
    generated(v);
    v.finish();
}

TEST_CASE("span_I: inside the rasterizer on the one-triangle lesson",
          "[span_I][points=3][render]") {
    Verdicts v;
    generated(v);
    if (check_render(lesson_case("single_triangle.json", ShadingMode::Gouraud), v.hint()))
        check_render(brighter(lesson_case("single_triangle.json", ShadingMode::Gouraud), 2.5f),
                     v.hint());
}
