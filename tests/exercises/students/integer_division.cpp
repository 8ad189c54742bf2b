// A wrong edge_I that is not the starter: an integer division makes it 0 everywhere. Its
// hint must name the integer division, not "still the starter".
#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return (I_1 * w.w_1 + I_2 * w.w_2) * float(1 / 2) * 2.0f;
}
}  // namespace student
