// The correct formula, but loading ignores SIGPIPE and prints forever: a closed pipe only
// makes its writes fail, so the output bound itself must end it, long before the time limit.
#include <signal.h>
#include <unistd.h>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace {
const bool printed = [] {
    signal(SIGPIPE, SIG_IGN);
    const char line[] = "still printing\n";
    for (;;)
        if (write(1, line, sizeof line - 1) < 0) continue;
    return true;
}();
}  // namespace

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return I_1 * w.w_1 + I_2 * w.w_2 + float(printed && !printed);
}
}  // namespace student
