// 演習: 画素の輝度 I_p (グーローシェーディング, 4.4.2 の手順 3)
// Exercise: the pixel's intensity I_p (Gouraud shading, 4.4.2 step 3)
//
// 走査線上の点 a (x_a) と b (x_b) の間の画素 x_p では / at pixel x_p between a and b:
//
//   1. 重み / the weights:   w_a = (x_b − x_p)/(x_b − x_a),   w_b = (x_p − x_a)/(x_b − x_a)
//   2. I_p = I_a · w_a + I_b · w_b
//      = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)
//
// x_p は画素中心 (x + 0.5) です。ラスタライザは x_a ≠ x_b のときだけ呼びます。
// x_p is the pixel centre (x + 0.5), given as it is; the rasterizer calls these only with
// x_a ≠ x_b. Phong shading uses the same weights for N_p.
// Grade it:  shadelab grade span_I
#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {

shadelab::SpanWeights span_weights(float x_a, float x_b, float x_p) {
    // ここに式を書く / write the formulas here
    (void)x_a, (void)x_b, (void)x_p;
    return {0.0f, 0.0f};
}

glm::vec3 span_I(glm::vec3 I_a, glm::vec3 I_b, shadelab::SpanWeights w) {
    // ここに式を書く / write the formula here
    (void)I_a, (void)I_b, (void)w;
    return glm::vec3(0.0f);
}

}  // namespace student
