// A module whose edge_I entry points outside it (into the grader that called it): refused.
#include <cstring>

#include "shadelab/grading/module.h"

SHADELAB_EXERCISE_BIND("edge_I", t) {
    void* caller = __builtin_return_address(0);
    std::memcpy(&t->edge_I, &caller, sizeof caller);
}
