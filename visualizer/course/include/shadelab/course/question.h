// Questions of a lesson: drawn (with random parameters from the seed and the attempt
// number), answered from the real render of the step's state, graded with feedback in the
// lecture's terms: what was expected, the formula with the numbers (the derivation lines
// `shadelab trace show` prints), and, when the answer is what a typical slip gives, which
// slip (swapped weights, a missing normalisation, a degree/radian mix-up...).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/course/lesson.h"
#include "shadelab/slip.h"

namespace shadelab::course {

struct ChoiceOption {
    std::string id;  // what the student types: "v2", "K_0", "phong", "yes"
    Text label;
};

// One question as posed: its state (random parameters drawn), its render, and its answer.
struct QuestionInstance {
    std::size_t step = 0;
    std::uint64_t attempt = 0;
    Question question;
    StepState state;
    Rendered rendered;
    std::optional<RecordRef> record;  // the step's target in the trace
    Text prompt;                      // the question's prompt, then the drawn values
    std::string drawn;                // "n = 37, L_p = 0.8" (empty without random parameters)
    std::string drawn_ja;             // the same in Japanese: "n = 37、L_p = 0.8"
    // The answer.
    double expected = 0.0;              // Number
    std::vector<ChoiceOption> choices;  // Choice
    std::size_t correct_choice = 0;
    int x = 0, y = 0;                        // Pixel
    std::vector<Slip> slips;                 // Number, Pixel: typical mistakes (slip.h)
    std::vector<DerivationLine> why;         // the derivation (English words)
    std::vector<DerivationLine> why_ja;      // the same in Japanese
    Text reason;                             // Choice, Pixel: the rule in words
    std::vector<std::uint64_t> mode_counts;  // costliest_mode: flat, Gouraud, Phong's counts
};

// Poses the question of `step` (which must have one). `attempt` 0 is the question as written
// (its seed); 1, 2, … draw new random parameters. Throws InputError when the answer cannot be
// read (the step's place in the file and why).
// `same_state`, when given, is the render of the step's state (state_origin's), which a question
// without random parameters takes instead of rendering it again (it is moved into the
// instance's `rendered`; move it back to keep it).
QuestionInstance pose(const Lesson& lesson, std::size_t step, std::uint64_t attempt = 0,
                      Rendered* same_state = nullptr);

// What a step shows: the state and render of its question as posed for `attempt` (a random
// triangle, n or light drawn) when it has one, else the step's own state. The derivation, the
// image and the counts a step prints are those of the question the student answers.
struct ShownStep {
    StepState state;
    Rendered rendered;
    std::optional<QuestionInstance> question;
};
ShownStep shown_step(const Lesson& lesson, std::size_t step, std::uint64_t attempt = 0);

struct Feedback {
    bool correct = false;
    std::vector<std::string> lines;  // the verdict, the expected answer and why
    std::optional<Slip> slip;        // the slip the answer matches, if any
};

// Grades an answer typed by the student: a number ("0.42"), a choice (its id or its
// 1-based number), a pixel ("x,y"), in ASCII or as a Japanese input method types it
// (full-width "０．４２", "１２，３４", "−0.5"; spaces around it ignored). Throws
// InputError(BadArgument) for text that is not an answer of the question's kind.
Feedback grade(const QuestionInstance& q, std::string_view answer, Language lang);

// The asked quantity as the lecture names it, with its channel: "I_p (r)", "cos θ",
// "I at vertex v2 (r)" / "頂点 v2 の I (r)", "the number of lighting evaluations".
Text quantity_label(const QuestionInstance& q);

// The expected answer as the student would type it ("0.860", "v2", "25,19").
std::string answer_text(const QuestionInstance& q);

// The lines of the step's derivation (the same as `shadelab trace show`), in a language.
std::vector<std::string> derivation_text(const Rendered& r, RecordRef record, Language lang,
                                         int precision = 3);

}  // namespace shadelab::course
