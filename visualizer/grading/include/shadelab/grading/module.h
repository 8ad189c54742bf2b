// The student's side of the grader: the one function a student's module (the starter and its
// exercise's bind.cpp, built by the student's CMake project as a shared module) exports. The
// grader loads the module and asks it for the exercise's step functions. It needs the step
// table's types only (step_table.h), none of the library's formulas.
#pragma once

#include "shadelab/step_table.h"

#define SHADELAB_EXERCISE_ABI 1

// Fills `table`'s entries for `exercise` (the others stay empty). `variant` chooses among
// several solutions in one module (the test suite's typical wrong answers); a student's module
// has one and ignores it. Returns 0, or non-zero when the module has no such exercise/variant.
extern "C" int shadelab_exercise_module(int abi, const char* exercise, const char* variant,
                                        shadelab::StepFunctions* table);

#include <cstring>

// A bind.cpp: SHADELAB_EXERCISE_BIND("edge_I", t) { t->edge_I = student::edge_I; }
#define SHADELAB_EXERCISE_BIND(NAME, TABLE)                                             \
    static void shadelab_exercise_bind_(shadelab::StepFunctions* TABLE);                \
    extern "C" int shadelab_exercise_module(int abi, const char* exercise, const char*, \
                                            shadelab::StepFunctions* table) {           \
        if (abi != SHADELAB_EXERCISE_ABI || std::strcmp(exercise, NAME) != 0) return 1; \
        shadelab_exercise_bind_(table);                                                 \
        return 0;                                                                       \
    }                                                                                   \
    static void shadelab_exercise_bind_(shadelab::StepFunctions* TABLE)
