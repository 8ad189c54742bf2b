// 演習: 拡散反射 (ランバート, 4.3)
// Exercise: diffuse reflection (Lambert, 4.3)
//
// 各チャンネル i について / for each channel i:
//
//     L_di = K_di · L_pi · cos θ          θ: 単位法線 N と光源方向 L のなす角 / between N and L
//
// cos θ < 0 のとき面は光源に背を向けているので L_d = 0 です。
// When cos θ < 0 the surface faces away from the light: L_d = 0.
//
// 契約 / Contract: K_d (diffuse coefficient, each channel in [0, 1]), L_p (the light's
// intensity per channel) and cos_theta = N·L, already the cosine (not the angle), in [−1, 1].
// glm::vec3 multiplies channel by channel (K_d * L_p).
// Grade it:  shadelab grade lambert
#include <glm/vec3.hpp>

namespace student {

glm::vec3 diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
    // ここに式を書く / write the formula here
    (void)K_d, (void)L_p, (void)cos_theta;
    return glm::vec3(0.0f);
}

}  // namespace student
