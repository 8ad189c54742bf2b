// Hands the student's function to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
glm::vec3 vertex_normal(std::span<const glm::vec3> N_i);
}

SHADELAB_EXERCISE_BIND("vertex_normal", t) {
    t->vertex_normal = student::vertex_normal;
}
