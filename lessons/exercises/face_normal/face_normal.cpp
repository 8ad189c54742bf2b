// 演習: 面法線 (4.4.1 代表法線, 4.4.2 の手順 1)
// Exercise: the face normal (4.4.1 the representative normal, 4.4.2 step 1)
//
// 三角形 p_1, p_2, p_3 は表から見て反時計回りに並んでいます。講義の面法線は
// The triangle p_1, p_2, p_3 winds counter-clockwise seen from its front. The face normal:
//
//     cross = (p_2 − p_1) × (p_3 − p_1)          外積 / the cross product
//     area  = |cross| / 2                        三角形の面積 / the triangle's area
//     unit  = cross / |cross|                    単位法線 N / the unit normal N
//
// 面積 0 の三角形 (3 点が一直線上、または重なっている) には法線がありません: unit は
// std::nullopt にします (0 で割って NaN にしてはいけません)。
// A zero-area triangle (collinear or coincident points) has no normal: leave `unit` as
// std::nullopt (never divide by 0 into NaN).
//
// 契約 / Contract: fill all three fields of shadelab::FaceNormal. glm::cross, glm::length,
// glm::dot are at hand (<glm/geometric.hpp>).
// Grade it:  shadelab grade face_normal
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "shadelab/geometry.h"

namespace student {

shadelab::FaceNormal face_normal(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3) {
    shadelab::FaceNormal f;
    // ここに式を書く / write the formulas here: f.cross, f.area and (when |cross| > 0) f.unit
    (void)p_1, (void)p_2, (void)p_3;
    return f;
}

}  // namespace student
