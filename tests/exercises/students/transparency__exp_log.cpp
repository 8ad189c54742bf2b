// A plausible wrong K_t: (1 − cos β)^p as exp(p log(1 − cos β)), NaN at p = 0, cos β = 1
// (0 · −∞). Must lose the edge cases.
#include <cmath>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
float transmission(float K_0, float K_1, float p, float cos_beta) {
    return K_0 - (K_0 - K_1) * std::exp(p * std::log(1.0f - cos_beta));
}
glm::vec3 composite(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime) {
    return K_t * L_b + (1.0f - K_t) * L_p_prime;
}
}  // namespace student
