// Hands the student's functions to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
shadelab::SpanWeights span_weights(float x_a, float x_b, float x_p);
glm::vec3 span_I(glm::vec3 I_a, glm::vec3 I_b, shadelab::SpanWeights w);
}  // namespace student

SHADELAB_EXERCISE_BIND("span_I", t) {
    t->span_weights = student::span_weights;
    t->span_I = student::span_I;
}
