// The correct formula, but loading prints 1 GiB: the grade must stay bounded and end soon.
#include <unistd.h>

#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace {
const bool printed = [] {
    const std::vector<char> block(1 << 20, 'x');
    for (int i = 0; i < 1024; ++i)
        if (write(1, block.data(), block.size()) < 0) return false;
    return true;
}();
}  // namespace

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    return I_1 * w.w_1 + I_2 * w.w_2 + float(printed && !printed);
}
}  // namespace student
