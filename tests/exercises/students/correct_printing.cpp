// A correct edge_I that prints a line from a global initialiser: it must score 10.
#include <cstdio>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace {
const int printed = std::printf("hello from a global initialiser\n");
}

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return I_1 * w.w_1 + I_2 * w.w_2 + float(printed - printed);
}
}  // namespace student
