// 演習: フォンシェーディングの法線補間 N_p (4.4.3)
// Exercise: Phong shading's normal interpolation N_p (4.4.3)
//
// 輝度の代わりに法線を補間し、正規化してから局所照明モデルで光らせます:
// Interpolate the normals instead of the intensities, then normalise, then light the pixel:
//
//     N_p = N_a · w_a + N_b · w_b,    w_a = (x_b − x_p)/(x_b − x_a),  w_b = (x_p − x_a)/(x_b − x_a)
//     N = N_p / |N_p|
//
// N_a, N_b は辺上で補間された法線 (単位とは限りません)。重み w はラスタライザが計算済みです。
// |N_p| = 0 (N_a と N_b が打ち消し合う) のときは面の単位法線 face_N を返します。
// N_a, N_b are the normals interpolated along the edges (not unit in general); the weights w
// come computed. When |N_p| = 0 (N_a and N_b cancel) return the face's unit normal face_N.
// Grade it:  shadelab grade phong_normal
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {

glm::vec3 phong_normal(glm::vec3 N_a, glm::vec3 N_b, shadelab::SpanWeights w, glm::vec3 face_N) {
    // ここに式を書く / write the formula here
    (void)N_a, (void)N_b, (void)w, (void)face_N;
    return glm::vec3(0.0f);
}

}  // namespace student
