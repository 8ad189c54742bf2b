// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 ambient(const shadelab::Material& m, glm::vec3 L_d, glm::vec3 L_r);
}

SHADELAB_EXERCISE_BIND("ambient", t) {
    t->ambient = student::ambient;
}
