// 演習: 透過 K_t と L_t (4.3)
// Exercise: transparency, K_t and L_t (4.3)
//
//   1. K_t = K_0 − (K_0 − K_1)(1 − cos β)^p
//      β: 入射角 (視線と法線のなす角) / the angle of incidence (between view and normal);
//      K_0 = β = 0 での K_t / K_t at β = 0, K_1 = β = 90° での K_t / K_t at β = 90°,
//      p: 透明感の強さ / the transparency-strength constant (p >= 0; maybe fractional).
//   2. L_ti = K_t · L_bi + (1 − K_t) · L_pi'
//      L_b: 背後の物体の明るさ / the brightness of what lies behind,
//      L_p': 透明な面そのものの明るさ / the transparent surface's own brightness.
//
// 式のとおりに: K_t は背景の重みです (スライドの「1 = 不透明」という説明は式と食い違います。
// ShadeLab は式に従います)。
// Literally as written: K_t is the weight of the background (the slide's label "1 = opaque"
// disagrees with its formula; ShadeLab follows the formula).
// Grade it:  shadelab grade transparency
#include <cmath>

#include <glm/vec3.hpp>

namespace student {

float transmission(float K_0, float K_1, float p, float cos_beta) {
    // ここに式を書く / write the formula here
    (void)K_0, (void)K_1, (void)p, (void)cos_beta;
    return 0.0f;
}

glm::vec3 composite(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime) {
    // ここに式を書く / write the formula here
    (void)K_t, (void)L_b, (void)L_p_prime;
    return glm::vec3(0.0f);
}

}  // namespace student
