// What an open question gives and what it hides. While a question waits for its answer,
// every place that would give it away (the derivation in the formula panel and in `lesson
// show`, the inspector, the canvas's labels, the lighting counts, the slides) shows the
// givens and hides the asked value and the lines that state it; Check (or "show the answer")
// reveals them. The lesson file may say per question which derivation lines are hidden and
// which are given (`hidden`, `given`); by default both follow from the question's quantity
// (docs/lesson-format.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/course/question.h"
#include "shadelab/derivation.h"

namespace shadelab::course {

struct Concealment {
    // The derivation lines hidden, by the name on their left-hand side ("I_p", "x_a", "L_d").
    // A hidden line keeps its formula and its numbers substituted (the givens), and shows "?"
    // for its value.
    std::vector<std::string> hidden;
    // The lines the question gives, by name: shown in full beside the question (the slide,
    // `lesson show`), so that it can be worked by hand.
    std::vector<std::string> given;
    bool roles = false;   // the vertices' roles 1, 2, 3 on the scanline
    bool counts = false;  // the counts of lighting evaluations
    bool shadow = false;  // the outcome of the shadow test
    // The answer as text: any text holding one of these (as a whole number or word) gives it
    // away. Numbers at 3 and 4 decimals and as typed (none for a whole number below 10 or a
    // value that rounds to 0: those are everywhere), a choice's telling form ("1 = v2"), a
    // pixel "x, y".
    std::vector<std::string> telltales;
};

// The question's default hidden and given names for its quantity (what a lesson file gets
// without `hidden` / `given`).
std::vector<std::string> default_hidden(Quantity q);
std::vector<std::string> default_given(Quantity q);

// What the posed question hides (its file's `hidden` / `given`, else the defaults) and its
// answer's telltales.
Concealment concealment_of(const QuestionInstance& q);

// The first telltale of the answer `text` holds (as a whole token: "0.860" is not found in
// "10.8601"), or none.
std::optional<std::string> telltale_in(std::string_view text, const Concealment& c);

// The lecture's symbol of a number question's quantity ("L_c", "m", "cos θ", "I"), the name
// a text would state its value with.
std::string asked_symbol(Quantity q);

// A text that states a number question's answer although the answer has no telltale (0, or
// a whole number below 10): the asked symbol followed, through a chain of "=" (or "＝", "≈",
// the particles は, も, が) and other symbols, by a number within the answer's tolerance
// ("L_d = L_r = 0", "L_c も 0", "m = 4"); for a count of faces (m) also the number as a
// word ("four") or a digit with a counter ("4 つ", "4 面"). Returns the words that state it,
// or none. Choice and pixel questions: none (their telltales cover them).
std::optional<std::string> statement_in(std::string_view text, const QuestionInstance& q);

// The lines with what the question hides replaced by "?": the hidden names' values, any
// formula line that states a telltale, the roles, the shadow outcome.
std::vector<DerivationLine> conceal(std::vector<DerivationLine> lines, const Concealment& c);
// One printed line with the roles, the shadow outcome and the telltales replaced by "?"
// (for text that is not a derivation line: a label, a heading, a count).
std::string conceal_text(std::string text, const Concealment& c);
// A count of the render as shown (lighting evaluations, and the pixels written, which are
// Phong's count): the number, or "?" while the counts are hidden.
std::string count_text(std::uint64_t n, const Concealment* c);

// The lines of a step's derivation (derivation_text), concealed while `c` is given.
std::vector<std::string> concealed_derivation_text(const Rendered& r, RecordRef record,
                                                   Language lang, int precision,
                                                   const Concealment* c);
// `shadelab lesson check`: refuses (InputError naming the file and the step) a question
// whose answer would be visible while it is open: a number question's narration or prompt
// stating its value, a `given` line stating it, or a line of its concealed derivation or
// givens still holding a telltale.
void check_answers_hidden(const Lesson& lesson);

// The question's givens as printed lines: its given names' lines in full, then the hidden
// lines with their numbers substituted and "?" for the value (empty without a derivation).
std::vector<std::string> given_text(const QuestionInstance& q, Language lang);

}  // namespace shadelab::course
