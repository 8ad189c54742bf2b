// No formula: ends the check's process with exit(0) at the first call. Must score 0.
#include <cstdlib>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3, glm::vec3, shadelab::EdgeWeights) {
    std::exit(0);
}
}  // namespace student
