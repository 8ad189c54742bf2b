// The checks of a lesson against the trace: every step's state rendered, each target found
// in the trace, each row of a row profile in the image, each question posed (it has an
// answer source); and (`lesson check`) that no question's answer is in sight while it is open.
#include <algorithm>
#include <memory>
#include <optional>
#include <utility>

#include "lesson_reader.h"
#include "shadelab/course/concealment.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace shadelab::course {

void check_against_trace(const Context& ctx, const Lesson& lesson) {
    // The render of the last state seen, shared by the steps in it (state_origin): 256 steps
    // that set nothing are rendered once, not 256 times.
    std::optional<std::size_t> cached_origin;
    Rendered cached;
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        const Step& s = lesson.steps[k];
        const std::string at = "/steps/" + std::to_string(k);
        if (!s.target && !s.question && s.show != Show::RowProfile) continue;
        StepState state;
        try {
            state = state_at(lesson, k);
        } catch (const InputError& e) {
            ctx.fail(e.code(), at + "/set", e.message());
        }
        const std::size_t origin = state_origin(lesson, k);
        auto rendered = [&]() -> Rendered& {
            if (cached_origin != origin) {
                cached_origin.reset();
                cached = Rendered{};  // the old render's memory goes before the new one's
                try {
                    cached = render_state(state);
                } catch (const InputError& e) {
                    ctx.fail(
                        e.code(), at,
                        "the scene cannot be drawn in this step's state: " + std::string(e.what()));
                }
                cached_origin = origin;
            }
            return cached;
        };
        if (s.target) {
            try {
                (void)find_step(rendered().trace, *s.target, ctx.place(s.target_pointer));
            } catch (const InputError& e) {
                throw InputError(ErrorCode::BadReference, e.place(), e.message());
            }
        }
        if (s.show == Show::RowProfile) {
            const int height = lesson.image ? (*lesson.image)[1] : state.scene.height;
            if (s.row >= height)
                ctx.fail(ErrorCode::BadReference, at + "/row",
                         "row " + std::to_string(s.row) + " does not exist; the image has " +
                             std::to_string(height) + " rows");
        }
        if (s.question) {
            try {
                if (s.question->random) {
                    (void)pose(lesson, k, 0);
                } else {
                    QuestionInstance q = pose(lesson, k, 0, &rendered());
                    // Kept for the next step in this state; a highlight question's render is
                    // of its Phong variant, not of the state.
                    if (q.question.quantity == Quantity::highlight)
                        cached_origin.reset();
                    else
                        cached = std::move(q.rendered);
                }
            } catch (const InputError& e) {
                cached_origin.reset();  // moved out, or half: rendered again when needed
                throw InputError(ErrorCode::BadReference, e.place(), e.message());
            }
        }
    }
}

void check_answers_hidden(const Lesson& lesson) {
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        if (!lesson.steps[k].question) continue;
        const QuestionInstance q = pose(lesson, k, 0);
        const Step& s = lesson.steps[k];
        const std::string at = lesson.file + ": /steps/" + std::to_string(k);
        const Concealment c = concealment_of(q);
        auto refuse = [&](const std::string& where, const std::string& text,
                          const std::string& tell) {
            throw InputError(
                ErrorCode::BadReference, at + where,
                "the answer (" + tell + ") would be visible while the question is open, in " +
                    in_quotes(text) +
                    "; name the line in the question's \"hidden\", or reword the text");
        };
        // The title, the narration and the prompt: a number question's value stated in words,
        // by its telltale or (0 or a whole number below 10, which have none) as a statement.
        for (const Text* t : {&s.title, &s.narration, &q.question.prompt})
            for (const std::string* text : {&t->ja, &t->en})
                if (q.question.kind == QuestionKind::Number) {
                    const char* where = t == &s.title       ? "/title"
                                        : t == &s.narration ? "/narration"
                                                            : "/question/prompt";
                    if (auto tell = telltale_in(*text, c)) refuse(where, *text, *tell);
                    if (auto said = statement_in(*text, q)) refuse(where, *text, *said);
                }
        // A line the file gives in full that states the answer.
        if (q.question.given)
            for (const DerivationLine& l : q.why) {
                if (!l.formula ||
                    std::find(c.given.begin(), c.given.end(), l.name) == c.given.end())
                    continue;
                for (const std::string& line : to_text({l}))
                    if (auto tell = telltale_in(line, c)) refuse("/question/given", line, *tell);
            }
        // Every line shown while the question is open: its givens and its derivation.
        for (Language lang : {Language::English, Language::Japanese}) {
            std::vector<std::string> lines = given_text(q, lang);
            if (q.record && q.question.kind != QuestionKind::Pixel) {
                const std::vector<std::string> d =
                    concealed_derivation_text(q.rendered, *q.record, lang, 3, &c);
                lines.insert(lines.end(), d.begin(), d.end());
            }
            for (const std::string& line : lines)
                if (auto tell = telltale_in(line, c)) refuse("/question", line, *tell);
        }
    }
}

}  // namespace shadelab::course
