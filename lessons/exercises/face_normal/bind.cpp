// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
shadelab::FaceNormal face_normal(glm::vec3 p_1, glm::vec3 p_2, glm::vec3 p_3);
}

SHADELAB_EXERCISE_BIND("face_normal", t) {
    t->face_normal = student::face_normal;
}
