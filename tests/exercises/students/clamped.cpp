// A plausible wrong edge_I: the lecture's formula clamped to [0, 1], which it is not (the
// clamp comes at output). Must lose points: intensities above 1 are graded.
#include <glm/common.hpp>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return glm::clamp(I_1 * w.w_1 + I_2 * w.w_2, 0.0f, 1.0f);
}
}  // namespace student
