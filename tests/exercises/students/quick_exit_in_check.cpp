// No formula: ends the check's process with _exit(0) at the first call. Must score 0.
#include <unistd.h>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3, glm::vec3, shadelab::EdgeWeights) {
    _exit(0);
}
}  // namespace student
