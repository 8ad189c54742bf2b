// What the files of a question share (random_parameters.cpp, answer_sources.cpp,
// typical_slips.cpp, pose.cpp, grade.cpp): the number format, the channel of a question, the
// answer sources' error, and the steps of posing one question. Private to shadelab::course.
#pragma once

#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "shadelab/course/question.h"
#include "shadelab/formula.h"

namespace shadelab::course {

// A number as the feedback prints it.
inline std::string num(double v, int precision = 3) {
    return format_number(float(v), precision);
}

// "(x, y, z)" with 2 decimals.
inline std::string vec_text(glm::vec3 v) {
    return "(" + num(v.x, 2) + ", " + num(v.y, 2) + ", " + num(v.z, 2) + ")";
}

// The component a question asks for: r g b (colours) or x y z (N_v) -> 0, 1, 2.
inline int channel_index(char c) {
    switch (c) {
        case 'g':
        case 'y':
            return 1;
        case 'b':
        case 'z':
            return 2;
        default:
            return 0;
    }
}

// An answer that cannot be read from the render: InputError(BadReference) at `place`.
[[noreturn]] void no_source(const std::string& place, const std::string& message);

// The material of an object of the trace (0 when the object is not in it).
std::uint32_t material_of(const Trace& t, std::uint32_t object);
// The lighting record that decided a pixel: a Phong pixel's own, or a flat face's; else no
// answer source (the local model ran at the vertices).
std::uint32_t pixel_lighting(const Trace& t, std::uint32_t pixel, const std::string& place);
// The material a question without a target reads: that of its "object" (default 0).
Material question_material(const QuestionInstance& q);
// The value a quantity of the local model from angles (model_L_d, …, model_L) reads.
double model_value(const LocalModel& lm, Quantity quantity, int c);
// The derivation of a record (pixel, scanline, vertex) into q.why and q.why_ja.
void derive_why(QuestionInstance& q, RecordRef at);

// [random_parameters.cpp] Draws the question's random parameters into q.state and
// q.question (the angles), and says them in q.drawn.
void draw_random(QuestionInstance& q, const Lesson& lesson, const std::string& place);

// [answer_sources.cpp] A number question's answer (q.expected), its slips and derivation.
void number_at_pixel(QuestionInstance& q, const std::string& place);
void number_at_scanline(QuestionInstance& q, const std::string& place);
void number_at_vertex(QuestionInstance& q, const std::string& place);
void number_from_angles(QuestionInstance& q);
void number_of_evaluations(QuestionInstance& q);

// [typical_slips.cpp] The catalogue of typical slips: each adds to q.slips what a typical
// mistake gives, recomputed from the same records, after q.expected is set. A slip that
// gives the right answer (within the tolerance) is left out: it tells nothing.
void add_slip(QuestionInstance& q, Text name, std::string formula, double value);
// I_p of a flat or Gouraud pixel, interpolated along its span at x_p.
void span_slips(QuestionInstance& q, const ScanlineRecord& sl, float x_p, int c);
// I_p of a Phong pixel: the local model with the interpolated N_p not normalised.
void phong_normal_slips(QuestionInstance& q, const Trace& t, std::uint32_t lighting,
                        const Material& material, const ScanlineRecord& sl, float x_p, int c);
// L_t of a transparent pixel: K_t and (1 − K_t) swapped.
void composite_slips(QuestionInstance& q, const CompositeRecord& cr, float L_p, int c);
// A term of the local model at lighting record k (cos θ, cos α, cos^n α, L_d, L_r, L_c, K_t).
void lighting_slips(QuestionInstance& q, const Trace& t, std::uint32_t k, const Material& material,
                    int c);
// x_a, x_b, I_a or I_b of a scanline: `sym` "x" or "I", between vertex 1 and vertex `k`
// ("2" or "3") with the weights w_1, w_k, at_1 and at_k the values at the two vertices.
void scanline_slips(QuestionInstance& q, const std::string& sym, const std::string& k, float at_1,
                    float at_k, float w_1, float w_k, float y_p, float y_1, float y_k);
// I, m or N_v of a vertex (nr: its normal averaging).
void vertex_slips(QuestionInstance& q, const Trace& t, const VertexRecord& v,
                  const NormalRecord& nr, std::uint32_t material, int c);
// A quantity of the local model from angles (degrees), `model` its value.
void angle_slips(QuestionInstance& q, const Material& m, glm::vec3 L_p, const LocalModel& model,
                 int c);
// The count of local-model evaluations.
void evaluation_slips(QuestionInstance& q);
// A pixel question's answer: the pixel where the diffuse term is largest.
void diffuse_pixel_slip(QuestionInstance& q, const Trace& t, std::uint32_t best_diffuse);

// [pose.cpp] A choice question's choices and answer; a pixel question's pixel.
void pose_choice(QuestionInstance& q, const std::string& place);
void pose_pixel(QuestionInstance& q, const std::string& place);

}  // namespace shadelab::course
