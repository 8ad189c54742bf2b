// Hands the student's functions to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
float transmission(float K_0, float K_1, float p, float cos_beta);
glm::vec3 composite(float K_t, glm::vec3 L_b, glm::vec3 L_p_prime);
}  // namespace student

SHADELAB_EXERCISE_BIND("transparency", t) {
    t->transmission = student::transmission;
    t->composite = student::composite;
}
