// What the readers of a lesson file share (lesson_file.cpp, read_step.cpp,
// read_question.cpp, lesson_check.cpp): the typed readers of shadelab/formats/json_reader.h
// with the lesson's ranges, the texts, the shading modes, and the steps of the read. Private
// to shadelab::course.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/course/lesson.h"
#include "shadelab/formats/json_reader.h"

namespace shadelab::course {

// Places, messages, typed readers and the parse: shadelab/formats/json_reader.h, shared with
// the scene loader. A lesson names its intervals by their two ends.
using formats::json_reader::child_pointer;
using formats::json_reader::Context;
using formats::json_reader::element;
using formats::json_reader::in_quotes;
using formats::json_reader::join;
using formats::json_reader::Node;
using formats::json_reader::ObjectView;
using formats::json_reader::Range;
using formats::json_reader::read_bool;
using formats::json_reader::read_enum;
using formats::json_reader::read_int;
using formats::json_reader::read_string;
using formats::json_reader::suggestion;

inline float read_number(const Context& ctx, const Node& n, double lo = -1e30, double hi = 1e30) {
    return formats::json_reader::read_float(ctx, n, Range{lo, hi});
}

inline glm::vec3 read_xyz(const Context& ctx, const Node& n, double lo = -1e6, double hi = 1e6) {
    return formats::json_reader::read_vec3(ctx, n, Range{lo, hi});
}

// [r, g, b] or one number (grey), each in [0, hi].
inline glm::vec3 read_rgb(const Context& ctx, const Node& n, double hi = 1.0) {
    return formats::json_reader::read_colour(ctx, n, Range{0.0, hi});
}

inline const std::vector<std::pair<std::string, ShadingMode>> kModes = {
    {"flat", ShadingMode::Flat}, {"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}};

// {"ja": …, "en": …}, both written.
Text read_text(const Context& ctx, const Node& n);

// [read_question.cpp] A step's question, checked against the scene and the step's target.
Question read_question(const Context& ctx, const Node& n, const Scene& scene,
                       const std::optional<StepName>& target);

// [read_step.cpp] A step: its texts, target, parameters, shading, show and question.
Step read_step(const Context& ctx, const Node& n, const Scene& scene);

// [lesson_check.cpp] Renders every step's state once (steps with the same state share a
// render) and resolves each target and question in it.
void check_against_trace(const Context& ctx, const Lesson& lesson);

}  // namespace shadelab::course
