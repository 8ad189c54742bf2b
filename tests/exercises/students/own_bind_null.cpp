// A module that binds no function for edge_I (its entry left empty): every check an error.
#include "shadelab/grading/module.h"

SHADELAB_EXERCISE_BIND("edge_I", t) {
    t->edge_I = nullptr;
}
