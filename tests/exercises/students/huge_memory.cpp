// No formula: takes 50 GB of memory, touched, in the check. The memory limit must stop it.
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3, glm::vec3, shadelab::EdgeWeights) {
    std::vector<char> memory(50'000'000'000ull, 'x');
    return glm::vec3(float(memory[12345]));
}
}  // namespace student
