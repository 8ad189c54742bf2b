// A plausible wrong L_d: K_d · cos θ without L_p (right wherever L_p = 1, as in the lesson
// scene). Must lose points, the render with a brighter light among them.
#include <algorithm>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 diffuse(glm::vec3 K_d, glm::vec3, float cos_theta) {
    return K_d * std::max(cos_theta, 0.0f);
}
}  // namespace student
