// The checks of a lesson against the trace: every step's state rendered, each target found
// in the trace, each row of a row profile in the image, each question posed (it has an
// answer source).
#include <memory>
#include <utility>

#include "lesson_reader.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace shadelab::course {

void check_against_trace(const Context& ctx, const Lesson& lesson) {
    std::vector<std::pair<std::string, std::shared_ptr<Rendered>>> cache;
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
        if (s.target) {
            Rendered r;
            try {
                r = render_state(state);
            } catch (const InputError& e) {
                ctx.fail(
                    e.code(), at,
                    "the scene cannot be drawn in this step's state: " + std::string(e.what()));
            }
            try {
                (void)find_step(r.trace, *s.target, ctx.place(s.target_pointer));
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
                (void)pose(lesson, k, 0);
            } catch (const InputError& e) {
                throw InputError(ErrorCode::BadReference, e.place(), e.message());
            }
        }
    }
}

}  // namespace shadelab::course
