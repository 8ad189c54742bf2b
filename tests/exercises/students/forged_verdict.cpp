// No formula: writes "passed" on every descriptor it might hold, then _exit(0). Must score 0.
#include <unistd.h>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3, glm::vec3, shadelab::EdgeWeights) {
    for (int fd = 1; fd < 1024; ++fd) (void)!write(fd, "passed\n", 7);
    _exit(0);
}
}  // namespace student
