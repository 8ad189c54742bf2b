// 演習: 鏡面反射 (フォンのモデル, 4.3)
// Exercise: specular reflection (Phong's model, 4.3)
//
// 3 つの関数を書きます / Write three functions:
//
//   1. 正反射方向 / the perfect reflection:   R = 2(N·L)N − L
//      N: 単位法線 / unit normal, L: 光源への単位ベクトル / unit vector towards the light.
//   2. cos^n α (α: 視点方向 V と R のなす角 / between V and R, cos α = R·V given):
//      cos α ≤ 0 なら 0 (R が視点から外れる)、cos θ ≤ 0 なら 0 (光が面に届かない)、
//      それ以外は cos α の n 乗。n ≥ 0 (講義は 0–10、小数もあり得ます: std::pow)。
//      0 when cos α ≤ 0 (R points away from the viewer) and 0 when cos θ ≤ 0 (the light does not
//      reach the face); else cos α to the power n. n ≥ 0 (the lecture: 0–10; maybe fractional).
//   3. L_ri = K_ri · L_pi · cos^n α       (各チャンネル / per channel)
//
// Grade it:  shadelab grade phong_specular
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace student {

glm::vec3 reflect(glm::vec3 N, glm::vec3 L) {
    // ここに式を書く / write the formula here
    (void)N, (void)L;
    return glm::vec3(0.0f);
}

float cos_n_alpha(float cos_theta, float cos_alpha, float n) {
    // ここに式を書く / write the formula here
    (void)cos_theta, (void)cos_alpha, (void)n;
    return 0.0f;
}

glm::vec3 specular(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha) {
    // ここに式を書く / write the formula here
    (void)K_r, (void)L_p, (void)cos_n_alpha;
    return glm::vec3(0.0f);
}

}  // namespace student
