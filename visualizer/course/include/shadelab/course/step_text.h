// What `shadelab lesson show FILE --step N` prints of one step, as lines: its heading and
// narration, the render's size and counts, the derivation of its target, the comparison,
// row profile or Monte Carlo estimate it shows, and its question with its givens. While the
// question is open (no `answers`) what it asks is hidden (concealment.h); with `answers` the
// answer and the whole derivation are shown. Tests read the same lines the command prints.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/course/lesson.h"
#include "shadelab/course/step_view.h"

namespace shadelab::course {

struct StepTextOptions {
    Language language = Language::English;
    int precision = 3;
    std::uint64_t attempt = 0;  // the question's attempt
    bool answers = false;       // the answer and all that gives it away
    bool detail = true;         // false: the heading and the narration only
};

struct StepText {
    std::vector<std::string> lines;
    Image image;                              // the step's render (detail only)
    std::optional<PathTraceView> path_trace;  // Show::PathTrace
};

StepText step_text(const Lesson& lesson, std::size_t k, const StepTextOptions& o);

}  // namespace shadelab::course
