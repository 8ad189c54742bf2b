// The grading suite of exercise ambient: L_c = fraction · (L_d + L_r), or a given constant.
#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("ambient", "the ambient light L_c: a fraction of L_d + L_r, or a constant",
                  "環境光 L_c: L_d + L_r の一定割合、または定数", "ambient.cpp", {"ambient"});

namespace {

using Fn = glm::vec3 (*)(const Material&, glm::vec3, glm::vec3);

glm::vec3 always_fraction(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient_fraction * (L_d + L_r);
}
glm::vec3 always_tenth(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient == AmbientMode::Fraction ? 0.1f * (L_d + L_r) : m.ambient_constant;
}
glm::vec3 diffuse_only(const Material& m, glm::vec3 L_d, glm::vec3) {
    return m.ambient == AmbientMode::Fraction ? m.ambient_fraction * L_d : m.ambient_constant;
}
glm::vec3 always_constant(const Material& m, glm::vec3, glm::vec3) {
    return m.ambient_constant;
}
glm::vec3 constant_scaled(const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    return m.ambient == AmbientMode::Fraction ? m.ambient_fraction * (L_d + L_r)
                                              : m.ambient_constant * (L_d + L_r);
}
const Fn kSlips[] = {always_fraction, always_tenth, diffuse_only, always_constant, constant_scaled};

Verdict verdict() {
    return Verdict(
        "L_c",
        {{"Constant mode is ignored: when m.ambient == AmbientMode::Constant, L_c is "
          "m.ambient_constant whatever L_d and L_r are.",
          "定数モードが無視されています。m.ambient == AmbientMode::Constant のときは L_d, L_r に"
          "関係なく L_c = m.ambient_constant です。"},
         {"You wrote the slide's 1/10 into the code: use the material's m.ambient_fraction (1/10 "
          "by default, but a material may choose another).",
          "スライドの 1/10 をそのまま書いています。材質の m.ambient_fraction を使ってください "
          "(既定は 1/10 ですが材質ごとに変えられます)。"},
         {"L_r is missing: the fraction is taken of the whole direct light, L_c = fraction · "
          "(L_d + L_r).",
          "L_r が抜けています。割合は直接光全体に掛かります: L_c = fraction · (L_d + L_r)。"},
         {"Fraction mode is ignored: when m.ambient == AmbientMode::Fraction, L_c = "
          "m.ambient_fraction · (L_d + L_r).",
          "割合モードが無視されています。m.ambient == AmbientMode::Fraction のときは L_c = "
          "m.ambient_fraction · (L_d + L_r) です。"},
         {"In constant mode L_c is the constant itself, not the constant times the direct light.",
          "定数モードでは L_c は定数そのもので、直接光に掛けるのではありません。"}},
        "Compare with L_c = m.ambient_fraction · (L_d + L_r) (Fraction) or m.ambient_constant "
        "(Constant).",
        "L_c = m.ambient_fraction · (L_d + L_r) (Fraction) または m.ambient_constant (Constant) と"
        "比べてください。");
}

Material fraction(float f) {
    Material m;
    m.ambient = AmbientMode::Fraction;
    m.ambient_fraction = f;
    return m;
}
Material constant(glm::vec3 c) {
    Material m;
    m.ambient = AmbientMode::Constant;
    m.ambient_constant = c;
    return m;
}

std::string describe(const Material& m) {
    return m.ambient == AmbientMode::Fraction
               ? "Fraction, ambient_fraction = " + show(m.ambient_fraction)
               : "Constant, ambient_constant = " + show(m.ambient_constant);
}

void compare(Verdict& v, const Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    v.compare(describe(m) + ", L_d = " + show(L_d) + ", L_r = " + show(L_r),
              reference().ambient(m, L_d, L_r), candidate().ambient(m, L_d, L_r),
              [&](std::size_t i) { return kSlips[i](m, L_d, L_r); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 2000; ++k) {
        const Material m = k % 2 ? fraction(c.uniform(0, 0.5f)) : constant(c.colour() * 0.2f);
        compare(v, m, c.colour(), c.colour() * 0.5f);
    }
}

}  // namespace

TEST_CASE("ambient: hand-worked cases", "[ambient][points=2]") {
    Verdict v = verdict();
    // The slide: 1/10 of L_d + L_r. L_d = (0.5, 0.3, 0.1), L_r = (0.2, 0.2, 0.2): (0.07, 0.05,
    // 0.03).
    const glm::vec3 L_d(0.5f, 0.3f, 0.1f), L_r(0.2f);
    const Material tenth = fraction(0.1f), fifth = fraction(0.2f);
    const Material given = constant(glm::vec3(0.07f, 0.07f, 0.066f));
    v.compare("Fraction 0.1, L_d = (0.5, 0.3, 0.1), L_r = 0.2", glm::vec3(0.07f, 0.05f, 0.03f),
              candidate().ambient(tenth, L_d, L_r),
              [&](std::size_t i) { return kSlips[i](tenth, L_d, L_r); });
    // A fifth: (0.14, 0.1, 0.06).
    v.compare("Fraction 0.2, L_d = (0.5, 0.3, 0.1), L_r = 0.2", glm::vec3(0.14f, 0.1f, 0.06f),
              candidate().ambient(fifth, L_d, L_r),
              [&](std::size_t i) { return kSlips[i](fifth, L_d, L_r); });
    // The four-spheres plane's constant (0.07, 0.07, 0.066), whatever the direct light.
    v.compare("Constant (0.07, 0.07, 0.066), L_d = (0.5, 0.3, 0.1), L_r = 0.2",
              glm::vec3(0.07f, 0.07f, 0.066f), candidate().ambient(given, L_d, L_r),
              [&](std::size_t i) { return kSlips[i](given, L_d, L_r); });
    v.finish();
}

TEST_CASE("ambient: edge cases", "[ambient][points=2]") {
    Verdict v = verdict();
    // No direct light (a shadow, or facing away): the fraction rule gives 0, the constant
    // stays — the reason the lecture says ambient matters.
    compare(v, fraction(0.1f), glm::vec3(0.0f), glm::vec3(0.0f));
    compare(v, constant(glm::vec3(0.05f)), glm::vec3(0.0f), glm::vec3(0.0f));
    compare(v, fraction(0.0f), glm::vec3(0.9f), glm::vec3(0.4f));  // no ambient at all
    compare(v, fraction(1.0f), glm::vec3(0.9f), glm::vec3(0.4f));  // as much again
    compare(v, constant(glm::vec3(0.0f)), glm::vec3(0.9f), glm::vec3(0.4f));
    v.finish();
}

TEST_CASE("ambient: 2000 generated cases against the reference", "[ambient][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("ambient: inside the rasterizer, fraction and constant", "[ambient][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    // The one-triangle lesson with a quarter for the slide's 1/10 (so that a 1/10 written into
    // the code shows), and the four spheres with a constant per material.
    RenderCase quarter = lesson_case("single_triangle.json", ShadingMode::Gouraud);
    quarter.change = [](Scene& s) {
        for (Material& m : s.materials) m.ambient_fraction = 0.25f;
    };
    quarter.change_en = "its ambient fraction made 1/4";
    quarter.change_ja = "環境光の割合を 1/4 にしたもの";
    RenderCase spheres = lesson_case("four_spheres.json", ShadingMode::Gouraud);
    spheres.width = 200, spheres.height = 150;
    if (check_render(quarter, v.hint())) check_render(spheres, v.hint());
}
