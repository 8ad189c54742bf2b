// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta);
}

SHADELAB_EXERCISE_BIND("lambert", t) {
    t->diffuse = student::diffuse;
}
