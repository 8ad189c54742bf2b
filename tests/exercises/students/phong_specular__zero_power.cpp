// A plausible wrong cos^n α: gated with cos α >= 0, so that cos α = 0 with n = 0 gives
// 0^0 = 1 where the lecture gives 0. Must lose the edge cases.
#include <cmath>

#include <glm/geometric.hpp>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 reflect(glm::vec3 N, glm::vec3 L) {
    return 2.0f * glm::dot(N, L) * N - L;
}
float cos_n_alpha(float cos_theta, float cos_alpha, float n) {
    return cos_theta > 0.0f && cos_alpha >= 0.0f ? std::pow(cos_alpha, n) : 0.0f;
}
glm::vec3 specular(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha) {
    return K_r * L_p * cos_n_alpha;
}
}  // namespace student
