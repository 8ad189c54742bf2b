// Hands the student's functions to the grader (module.h). Not to be edited.
#include "shadelab/grading/module.h"

namespace student {
shadelab::EdgeWeights edge_weights(float y_1, float y_2, float y_p);
float edge_x(float x_1, float x_2, shadelab::EdgeWeights w);
}  // namespace student

SHADELAB_EXERCISE_BIND("edge_x", t) {
    t->edge_weights = student::edge_weights;
    t->edge_x = student::edge_x;
}
