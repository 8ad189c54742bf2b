// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w);
}

SHADELAB_EXERCISE_BIND("edge_I", t) {
    t->edge_I = student::edge_I;
}
