// A typical slip: a mistake students make with one of the lecture's formulas (the two weights
// swapped, degrees taken as radians, N_v not normalised, …), in both languages, and what it
// gives. Two catalogues use it: the lessons' questions (visualizer/course/src/typical_slips.cpp)
// name the slip an answer matches and show its wrong formula with the question's numbers; the
// grading suites (lessons/exercises/*/grade.cpp) compute it with the student's function's
// signature and give a hint when the student's results match it.
#pragma once

#include <string>
#include <utility>

namespace shadelab {

struct Slip {
    // `en` and `ja` first, so that a suite writes a slip as {"hint", "ヒント"}.
    Slip(std::string en_, std::string ja_, std::string formula_ = {}, double value_ = 0.0,
         int x_ = -1, int y_ = -1)
        : en(std::move(en_)),
          ja(std::move(ja_)),
          formula(std::move(formula_)),
          value(value_),
          x(x_),
          y(y_) {}

    // What the slip is: a lesson's short name ("the two weights swapped"), or a suite's hint
    // tied to the formula ("You swapped the weights: …").
    std::string en, ja;
    std::string formula;  // a lesson's: the wrong formula with the numbers, "= 0.746 · 0.8804 + …"
    double value = 0.0;  // a lesson's: the value that formula gives
    int x = -1, y = -1;  // a lesson's pixel question: the pixel the slip points at
};

}  // namespace shadelab
