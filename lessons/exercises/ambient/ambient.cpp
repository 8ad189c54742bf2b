// 演習: 環境光 L_c (4.3)
// Exercise: the ambient light L_c (4.3)
//
// 講義の例は「直接光の 1/10」です。一般には与えられた定数です。両方を扱います:
// The lecture's example is "1/10 of the direct light"; in general it is a given constant.
// Handle both, as the material says (m.ambient):
//
//   AmbientMode::Fraction:  L_c = m.ambient_fraction · (L_d + L_r)     (講義の例では 1/10)
//   AmbientMode::Constant:  L_c = m.ambient_constant                    (与えられた定数)
//
// L_d, L_r はこの点での拡散反射光と鏡面反射光 (全光源の和) です。
// L_d and L_r are the diffuse and specular light at this point (summed over the lights).
// Note: the fraction rule gives 0 where no direct light arrives (both are 0 there).
// Grade it:  shadelab grade ambient
#include <glm/vec3.hpp>

#include "shadelab/lighting.h"

namespace student {

glm::vec3 ambient(const shadelab::Material& m, glm::vec3 L_d, glm::vec3 L_r) {
    // ここに式を書く / write the formula here
    (void)m, (void)L_d, (void)L_r;
    return glm::vec3(0.0f);
}

}  // namespace student
