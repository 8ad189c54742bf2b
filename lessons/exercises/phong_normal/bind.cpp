// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 phong_normal(glm::vec3 N_a, glm::vec3 N_b, shadelab::SpanWeights w, glm::vec3 face_N);
}

SHADELAB_EXERCISE_BIND("phong_normal", t) {
    t->phong_normal = student::phong_normal;
}
