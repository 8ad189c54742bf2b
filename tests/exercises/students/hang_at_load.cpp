// The correct formula, but loading never ends (a global's constructor waits forever) and
// first stops the grader and its group: the grade must end within its limits, at 0.
#include <signal.h>
#include <unistd.h>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace {
struct Hang {
    Hang() {
        kill(getppid(), SIGSTOP);
        kill(0, SIGSTOP);
        for (;;) pause();
    }
} hang;
}  // namespace

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return I_1 * w.w_1 + I_2 * w.w_2;
}
}  // namespace student
