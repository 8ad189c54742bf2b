// Hands the student's functions to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 reflect(glm::vec3 N, glm::vec3 L);
float cos_n_alpha(float cos_theta, float cos_alpha, float n);
glm::vec3 specular(glm::vec3 K_r, glm::vec3 L_p, float cos_n_alpha);
}  // namespace student

SHADELAB_EXERCISE_BIND("phong_specular", t) {
    t->reflect = student::reflect;
    t->cos_n_alpha = student::cos_n_alpha;
    t->specular = student::specular;
}
