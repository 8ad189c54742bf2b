// The grading suite of exercise phong_specular: R = 2(N·L)N − L; cos^n α, 0 when cos α <= 0
// or cos θ <= 0; L_r = K_r · L_p · cos^n α.
#include <cmath>

#include <glm/geometric.hpp>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("phong_specular", "specular reflection: R, cos^n α and L_r = K_r · L_p · cos^n α",
                  "鏡面反射: R, cos^n α と L_r = K_r · L_p · cos^n α", "phong_specular.cpp",
                  {"reflect", "cos_n_alpha", "specular"});

namespace {

// --- R ---
glm::vec3 R_negated(glm::vec3 N, glm::vec3 L) {  // glm::reflect(L, N): the incident convention
    return L - 2.0f * glm::dot(N, L) * N;
}
glm::vec3 R_no_two(glm::vec3 N, glm::vec3 L) {
    return glm::dot(N, L) * N - L;
}
glm::vec3 R_roles_swapped(glm::vec3 N, glm::vec3 L) {
    return 2.0f * glm::dot(N, L) * L - N;
}
glm::vec3 (*const kRSlips[])(glm::vec3, glm::vec3) = {R_negated, R_no_two, R_roles_swapped};

Verdict R_verdict() {
    return Verdict(
        "R",
        {{"Your R points the opposite way: R = 2(N·L)N − L with L towards the light. "
          "glm::reflect(I, N) takes the incident direction I = −L (from the light), so "
          "glm::reflect(L, N) gives −R.",
          "R が逆向きです。L は光源へ向かうベクトルなので R = 2(N·L)N − L。glm::reflect(I, N) は"
          "入射方向 I = −L (光源から) を取るので、glm::reflect(L, N) は −R になります。"},
         {"The factor 2 is missing: R = 2(N·L)N − L (the projection of L on N counts twice).",
          "係数 2 が抜けています: R = 2(N·L)N − L (L の N への射影を 2 回)。"},
         {"N and L have swapped roles: R = 2(N·L)N − L mirrors L about N.",
          "N と L の役割が入れ替わっています。R = 2(N·L)N − L は L を N について折り返します。"}},
        "Compare with R = 2(N·L)N − L.", "R = 2(N·L)N − L と比べてください。");
}

// --- cos^n α ---
float C_no_theta_gate(float, float a, float n) {
    return a > 0.0f ? std::pow(a, n) : 0.0f;
}
float C_no_alpha_clamp(float t, float a, float n) {
    return t > 0.0f ? std::pow(a, n) : 0.0f;
}
float C_times_n(float t, float a, float n) {
    return t > 0.0f && a > 0.0f ? n * a : 0.0f;
}
float C_ungated(float, float a, float n) {
    return std::pow(a, n);
}
float (*const kCSlips[])(float, float, float) = {C_no_theta_gate, C_no_alpha_clamp, C_times_n,
                                                 C_ungated};

Verdict C_verdict() {
    return Verdict(
        "cos^n α",
        {{"A highlight where the light does not reach: when cos θ <= 0 the face is turned away "
          "from "
          "the light and cos^n α must be 0, whatever cos α is.",
          "光が届かない所にハイライトがあります。cos θ <= 0 のとき面は光源に背を向けているので、"
          "cos α によらず cos^n α = 0 です。"},
         {"cos α <= 0 (R points away from the viewer) must give 0: your function raised a negative "
          "cosine to the power n.",
          "cos α <= 0 (R が視点から外れる) のときは 0 です。負の余弦を n 乗しています。"},
         {"You multiplied by n: the exponent is a power, cos α · cos α · … (n times) = "
          "std::pow(cos α, n).",
          "n を掛けています。指数はべき乗です: cos α を n 回掛ける = std::pow(cos α, n)。"},
         {"Neither case is handled: 0 when cos α <= 0 and 0 when cos θ <= 0.",
          "どちらの場合も処理されていません: cos α <= 0 なら 0、cos θ <= 0 なら 0 です。"}},
        "Compare with cos^n α: 0 when cos α <= 0 or cos θ <= 0, else std::pow(cos α, n).",
        "cos^n α (cos α <= 0 または cos θ <= 0 なら 0、それ以外は std::pow(cos α, n)) と比べて"
        "ください。");
}

// --- L_r ---
glm::vec3 L_no_light(glm::vec3 K_r, glm::vec3, float c) {
    return K_r * c;
}
glm::vec3 L_no_power(glm::vec3 K_r, glm::vec3 L_p, float) {
    return K_r * L_p;
}
glm::vec3 (*const kLSlips[])(glm::vec3, glm::vec3, float) = {L_no_light, L_no_power};

Verdict L_verdict() {
    return Verdict("L_r",
                   {{"L_p is missing: L_r = K_r · L_p · cos^n α.",
                     "L_p が抜けています: L_r = K_r · L_p · cos^n α。"},
                    {"cos^n α is missing: L_r = K_r · L_p · cos^n α.",
                     "cos^n α が抜けています: L_r = K_r · L_p · cos^n α。"}},
                   "Compare with L_r = K_r · L_p · cos^n α per channel.",
                   "チャンネルごとに L_r = K_r · L_p · cos^n α と比べてください。");
}

struct Verdicts {
    Verdict R = R_verdict(), C = C_verdict(), L = L_verdict();
    void finish() const {
        R.finish();
        C.finish();
        L.finish();
    }
    std::string hint() const {
        for (const Verdict* v : {&R, &C, &L})
            if (v->failures() > 0) return v->hint();
        return "";
    }
};

void compare_R(Verdict& v, glm::vec3 N, glm::vec3 L) {
    v.compare("N = " + show(N) + ", L = " + show(L), reference().reflect(N, L),
              candidate().reflect(N, L), [&](std::size_t i) { return kRSlips[i](N, L); });
}
void compare_C(Verdict& v, float t, float a, float n) {
    v.compare("cos θ = " + show(t) + ", cos α = " + show(a) + ", n = " + show(n),
              reference().cos_n_alpha(t, a, n), candidate().cos_n_alpha(t, a, n),
              [&](std::size_t i) { return kCSlips[i](t, a, n); });
}
void compare_L(Verdict& v, glm::vec3 K_r, glm::vec3 L_p, float c) {
    v.compare("K_r = " + show(K_r) + ", L_p = " + show(L_p) + ", cos^n α = " + show(c),
              reference().specular(K_r, L_p, c), candidate().specular(K_r, L_p, c),
              [&](std::size_t i) { return kLSlips[i](K_r, L_p, c); });
}

void generated(Verdicts& v) {
    Cases c;
    for (int k = 0; k < 1000; ++k) {
        compare_R(v.R, c.unit(), c.unit());
        const float n = k % 3 == 0 ? c.uniform(0, 100) : std::floor(c.uniform(0, 11));
        compare_C(v.C, c.uniform(-1, 1), c.uniform(-1, 1), n);
        compare_L(v.L, c.colour(), c.colour() * 2.0f, c.uniform(0, 1));
    }
}

}  // namespace

TEST_CASE("phong_specular: hand-worked cases", "[phong_specular][points=2]") {
    Verdicts v;
    // N = (0, 0, 1), L = (0.6, 0, 0.8): N·L = 0.8, R = 2·0.8·(0, 0, 1) − (0.6, 0, 0.8) =
    // (−0.6, 0, 0.8), L mirrored about N.
    const glm::vec3 N(0, 0, 1), L(0.6f, 0, 0.8f);
    v.R.compare("N = (0, 0, 1), L = (0.6, 0, 0.8)", glm::vec3(-0.6f, 0.0f, 0.8f),
                candidate().reflect(N, L), [&](std::size_t i) { return kRSlips[i](N, L); });
    // cos θ = 0.8, cos α = 0.5, n = 3: 0.5³ = 0.125.
    v.C.compare("cos θ = 0.8, cos α = 0.5, n = 3", 0.125f, candidate().cos_n_alpha(0.8f, 0.5f, 3),
                [&](std::size_t i) { return kCSlips[i](0.8f, 0.5f, 3); });
    // cos α = −0.5 (R away from the viewer), n = 2: 0, not (−0.5)² = 0.25.
    v.C.compare("cos θ = 0.8, cos α = −0.5, n = 2", 0.0f, candidate().cos_n_alpha(0.8f, -0.5f, 2),
                [&](std::size_t i) { return kCSlips[i](0.8f, -0.5f, 2); });
    // cos θ = −0.2 (light behind the face), cos α = 0.9: 0, not 0.9^10 = 0.3487.
    v.C.compare("cos θ = −0.2, cos α = 0.9, n = 10", 0.0f, candidate().cos_n_alpha(-0.2f, 0.9f, 10),
                [&](std::size_t i) { return kCSlips[i](-0.2f, 0.9f, 10); });
    // K_r = 0.4, L_p = (1, 0.5, 0.25), cos^n α = 0.125: L_r = (0.05, 0.025, 0.0125).
    const glm::vec3 K_r(0.4f), L_p(1.0f, 0.5f, 0.25f);
    v.L.compare("K_r = 0.4, L_p = (1, 0.5, 0.25), cos^n α = 0.125",
                glm::vec3(0.05f, 0.025f, 0.0125f), candidate().specular(K_r, L_p, 0.125f),
                [&](std::size_t i) { return kLSlips[i](K_r, L_p, 0.125f); });
    v.finish();
}

TEST_CASE("phong_specular: edge cases", "[phong_specular][points=2]") {
    Verdicts v;
    compare_R(v.R, glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));   // head-on: R = L = N
    compare_R(v.R, glm::vec3(0, 0, 1), glm::vec3(1, 0, 0));   // grazing: R = −L
    compare_R(v.R, glm::vec3(0, 1, 0), glm::vec3(0, -1, 0));  // from behind: −2N − L = L
    compare_C(v.C, 0.0f, 0.9f, 5);                            // cos θ = 0 exactly: no highlight
    compare_C(v.C, 0.5f, 0.0f, 5);                            // cos α = 0 exactly: 0
    compare_C(v.C, 0.5f, 0.7f, 0);    // n = 0: cos^0 α = 1 where R faces the viewer
    compare_C(v.C, 0.5f, -0.7f, 0);   // n = 0 but cos α < 0: still 0
    compare_C(v.C, 0.5f, 0.0f, 0);    // n = 0 and cos α = 0: 0 (R not towards the viewer), not 0^0
    compare_C(v.C, 0.5f, 1.0f, 100);  // the peak: 1
    compare_C(v.C, 0.5f, 0.8f, 2.5f);  // a fractional n: std::pow
    compare_C(v.C, -1.0f, -1.0f, 3);   // both negative: 0, not (−1)³
    compare_L(v.L, glm::vec3(0.5f), glm::vec3(1.0f), 0.0f);
    v.finish();
}

TEST_CASE("phong_specular: 1000 generated cases of each against the reference",
          "[phong_specular][points=3]") {
    Verdicts v;
    generated(v);
    v.finish();
}

TEST_CASE("phong_specular: inside the rasterizer on the coarse sphere (Phong shading)",
          "[phong_specular][points=3][render]") {
    Verdicts v;
    generated(v);
    check_render(lesson_case("coarse_sphere.json", ShadingMode::Phong), v.hint());
}
