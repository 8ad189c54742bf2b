// A wrong edge_I that equals the mirrored slip only near vertex 1 (a few failing cases) and
// is 10 % too bright elsewhere: the mirror's hint explains too few cases to be given.
#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    if (w.w_1 > 0.99f) return I_1 * w.w_2 + I_2 * w.w_1;
    return (I_1 * w.w_1 + I_2 * w.w_2) * 1.1f;
}
}  // namespace student
