// The grading suite of exercise face_normal: cross = (p_2 − p_1) × (p_3 − p_1), area =
// |cross|/2, unit = cross/|cross| (none for a zero area).
#include <glm/geometric.hpp>

#include "shadelab/grading/grader.h"

using namespace shadelab;
using namespace shadelab::exercises;

SHADELAB_EXERCISE("face_normal", "the face normal: cross product, area, unit normal",
                  "面法線: 外積・面積・単位法線", "face_normal.cpp", {"face_normal"});

namespace {

using Fn = FaceNormal (*)(glm::vec3, glm::vec3, glm::vec3);

FaceNormal from_cross(glm::vec3 cross, float area, bool normalise) {
    FaceNormal f;
    f.cross = cross;
    f.area = area;
    const float l = glm::length(cross);
    if (l > 0.0f) f.unit = normalise ? cross / l : cross;
    return f;
}
FaceNormal reversed(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    const glm::vec3 c = glm::cross(p_3 - p_1, p_2 - p_1);
    return from_cross(c, glm::length(c) / 2.0f, true);
}
FaceNormal not_normalised(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    const glm::vec3 c = glm::cross(p_2 - p_1, p_3 - p_1);
    return from_cross(c, glm::length(c) / 2.0f, false);
}
FaceNormal area_not_halved(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    const glm::vec3 c = glm::cross(p_2 - p_1, p_3 - p_1);
    return from_cross(c, glm::length(c), true);
}
FaceNormal from_positions(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {  // p_1 × p_2
    const glm::vec3 c = glm::cross(p_1, p_2);
    (void)p_3;
    return from_cross(c, glm::length(c) / 2.0f, true);
}
const Fn kSlips[] = {reversed, not_normalised, area_not_halved, from_positions};

Verdict verdict() {
    return Verdict(
        "face normal",
        {{"Your normal points the other way: the vertices wind counter-clockwise seen from the "
          "front, so cross = (p_2 − p_1) × (p_3 − p_1), in this order (a × b = −(b × a)).",
          "法線が逆向きです。頂点は表から見て反時計回りなので cross = (p_2 − p_1) × (p_3 − p_1) の"
          "順に計算します (a × b = −(b × a))。"},
         {"Your unit normal is not of length 1: divide the cross product by its length |cross| "
          "(glm::length).",
          "単位法線の長さが 1 ではありません。外積をその長さ |cross| (glm::length) で割って"
          "ください。"},
         {"Your area is twice the triangle's: |cross| is the area of the parallelogram, the "
          "triangle has half of it.",
          "面積が三角形の 2 倍です。|cross| は平行四辺形の面積で、三角形はその半分です。"},
         {"You crossed the positions themselves: the face normal is the cross product of two "
          "edges, (p_2 − p_1) × (p_3 − p_1).",
          "位置ベクトルそのものの外積になっています。面法線は 2 辺の外積 (p_2 − p_1) × (p_3 − p_1) "
          "です。"}},
        "Compare with cross = (p_2 − p_1) × (p_3 − p_1), area = |cross|/2, unit = cross/|cross|.",
        "cross = (p_2 − p_1) × (p_3 − p_1), area = |cross|/2, unit = cross/|cross| と比べて"
        "ください。");
}

void compare(Verdict& v, glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    const std::string inputs =
        "p_1 = " + show(p_1) + ", p_2 = " + show(p_2) + ", p_3 = " + show(p_3);
    v.compare(inputs, reference().face_normal(p_1, p_2, p_3),
              candidate().face_normal(p_1, p_2, p_3),
              [&](std::size_t i) { return kSlips[i](p_1, p_2, p_3); });
}

void generated(Verdict& v) {
    Cases c;
    for (int k = 0; k < 2000; ++k) {
        const glm::vec3 p_1(c.uniform(-5, 5), c.uniform(-5, 5), c.uniform(-5, 5));
        compare(v, p_1, p_1 + c.unit() * c.uniform(0.1f, 3), p_1 + c.unit() * c.uniform(0.1f, 3));
    }
}

}  // namespace

TEST_CASE("face_normal: hand-worked cases", "[face_normal][points=2]") {
    Verdict v = verdict();
    // p_1 = (0,0,0), p_2 = (2,0,0), p_3 = (0,2,0): (2,0,0) × (0,2,0) = (0·0 − 0·2, 0·0 − 2·0,
    // 2·2 − 0·0) = (0, 0, 4); area = 4/2 = 2; unit = (0, 0, 1) (counter-clockwise seen from +z).
    FaceNormal want;
    want.cross = glm::vec3(0, 0, 4), want.area = 2.0f, want.unit = glm::vec3(0, 0, 1);
    const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
    v.compare("p_1 = (0, 0, 0), p_2 = (2, 0, 0), p_3 = (0, 2, 0)", want,
              candidate().face_normal(a, b, c), [&](std::size_t i) { return kSlips[i](a, b, c); });
    // p_1 = (1,0,0), p_2 = (0,1,0), p_3 = (0,0,1): (−1,1,0) × (−1,0,1) = (1·1 − 0·0, 0·(−1) −
    // (−1)·1, (−1)·0 − 1·(−1)) = (1, 1, 1); |cross| = √3 = 1.7320508: area 0.8660254, unit
    // (0.5773503, 0.5773503, 0.5773503).
    FaceNormal want2;
    want2.cross = glm::vec3(1), want2.area = 0.8660254f, want2.unit = glm::vec3(0.5773503f);
    const glm::vec3 d(1, 0, 0), e(0, 1, 0), f(0, 0, 1);
    v.compare("p_1 = (1, 0, 0), p_2 = (0, 1, 0), p_3 = (0, 0, 1)", want2,
              candidate().face_normal(d, e, f), [&](std::size_t i) { return kSlips[i](d, e, f); });
    v.finish();
}

TEST_CASE("face_normal: edge cases", "[face_normal][points=2]") {
    Verdict v = verdict();
    // Zero area: collinear points and one point three times: no unit normal (std::nullopt).
    compare(v, glm::vec3(0, 0, 0), glm::vec3(1, 1, 1), glm::vec3(2, 2, 2));
    compare(v, glm::vec3(3, -1, 2), glm::vec3(3, -1, 2), glm::vec3(3, -1, 2));
    // Seen from behind (clockwise from +z): the normal points to −z.
    compare(v, glm::vec3(0, 0, 0), glm::vec3(0, 2, 0), glm::vec3(2, 0, 0));
    // Tiny and huge triangles, far from the origin.
    compare(v, glm::vec3(1000, 1000, 1000), glm::vec3(1000.01f, 1000, 1000),
            glm::vec3(1000, 1000.01f, 1000));
    compare(v, glm::vec3(0), glm::vec3(400, 0, 30), glm::vec3(0, 300, -50));
    v.finish();
}

TEST_CASE("face_normal: 2000 generated cases against the reference", "[face_normal][points=3]") {
    Verdict v = verdict();
    generated(v);
    v.finish();
}

TEST_CASE("face_normal: inside the rasterizer on the coarse sphere (flat shading)",
          "[face_normal][points=3][render]") {
    Verdict v = verdict();
    generated(v);
    check_render(lesson_case("coarse_sphere.json", ShadingMode::Flat), v.hint());
}
