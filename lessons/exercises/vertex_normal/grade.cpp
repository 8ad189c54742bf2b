// The grading suite of exercise vertex_normal: N_v = (Σ N_i) / m.
#include <glm/geometric.hpp>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("vertex_normal", "the vertex normal: N_v = (Σ N_i) / m",
                  "頂点法線: N_v = (Σ N_i) / m", "vertex_normal.cpp", {"vertex_normal"});

namespace {

using Normals = std::vector<glm::vec3>;

glm::vec3 sum_only(const Normals& N) {
    glm::vec3 s(0.0f);
    for (glm::vec3 n : N) s += n;
    return s;
}
glm::vec3 normalised(const Normals& N) {
    const glm::vec3 s = sum_only(N);
    const float l = glm::length(s);
    return l > 0.0f ? s / l : s;
}
glm::vec3 first_only(const Normals& N) {
    return N.empty() ? glm::vec3(0.0f) : N[0];
}
glm::vec3 by_m_minus_1(const Normals& N) {
    return N.size() < 2 ? sum_only(N) : sum_only(N) / float(N.size() - 1);
}
glm::vec3 (*const kSlips[])(const Normals&) = {sum_only, normalised, first_only, by_m_minus_1};

Verdict verdict() {
    return Verdict(
        "N_v",
        {{"You returned the sum Σ N_i: the lecture's N_v divides it by m, the number of faces.",
          "和 Σ N_i を返しています。講義の N_v はそれを面の数 m で割ります。"},
         {"You normalised N_v: return the mean (Σ N_i)/m as it is; the rasterizer makes it a unit "
          "vector afterwards (and the trace shows both).",
          "N_v を正規化しています。平均 (Σ N_i)/m をそのまま返してください。単位ベクトルにするのは"
          "ラスタライザです (トレースには両方が残ります)。"},
         {"Only N_1 came back: sum every N_i of the span, i = 1 … m.",
          "N_1 しか返っていません。i = 1 … m のすべての N_i を足してください。"},
         {"You divided by m − 1: there are m normals, N_i.size().",
          "m − 1 で割っています。法線は m = N_i.size() 個です。"}},
        "Compare with N_v = (Σ_{i=1..m} N_i) / m, with m = N_i.size().",
        "N_v = (Σ_{i=1..m} N_i) / m (m = N_i.size()) と比べてください。");
}

std::string list(const Normals& N) {
    std::string s = "m = " + std::to_string(N.size()) + ", N_i = {";
    for (std::size_t i = 0; i < N.size(); ++i) s += (i ? ", " : "") + show(N[i]);
    return s + "}";
}

void compare(Verdict& v, const Normals& N) {
    v.compare(list(N), reference().vertex_normal(N), candidate().vertex_normal(N),
              [&](std::size_t i) { return kSlips[i](N); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 1000; ++k) {
        Normals N(std::size_t(c.uniform(1, 9)));
        for (glm::vec3& n : N) n = c.unit();
        compare(v, N);
    }
}

}  // namespace

TEST_CASE("vertex_normal: hand-worked cases", "[vertex_normal][points=2]") {
    Verdict v = verdict();
    // Two faces: N_1 = (0, 0, 1), N_2 = (1, 0, 0): Σ = (1, 0, 1), m = 2, N_v = (0.5, 0, 0.5).
    const Normals two = {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)};
    v.compare(list(two), glm::vec3(0.5f, 0.0f, 0.5f), candidate().vertex_normal(two),
              [&](std::size_t i) { return kSlips[i](two); });
    // The cube's corner: three faces (1,0,0), (0,1,0), (0,0,1): N_v = (1/3, 1/3, 1/3).
    const Normals three = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
    v.compare(list(three), glm::vec3(1.0f / 3.0f), candidate().vertex_normal(three),
              [&](std::size_t i) { return kSlips[i](three); });
    v.finish();
}

TEST_CASE("vertex_normal: edge cases", "[vertex_normal][points=2]") {
    Verdict v = verdict();
    compare(v, {glm::vec3(0.6f, 0.0f, 0.8f)});              // m = 1: N_v = N_1
    compare(v, {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)});  // opposite: they cancel to 0
    compare(v, Normals(12, glm::vec3(0.0f, 0.0f, 1.0f)));   // a pole: 12 equal normals
    compare(v, {});                                         // m = 0: (0, 0, 0), no 0/0
    v.finish();
}

TEST_CASE("vertex_normal: 1000 generated cases against the reference",
          "[vertex_normal][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("vertex_normal: inside the rasterizer on the coarse sphere (Gouraud)",
          "[vertex_normal][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    check_render(lesson_case("coarse_sphere.json", ShadingMode::Gouraud), v.hint());
}
