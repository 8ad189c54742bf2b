// A lesson's steps as slides a lecturer projects: a title page, then one slide per step with
// the lesson's title and the step number, the narration, the picture of the step's state
// (the render with the step's parameters and shading mode, the target marked: the pixel,
// the scanline with a, b and x_a, x_b, the triangle's edges, the vertex and its faces) and
// the target's derivation (course::derivation_text, the lines `shadelab lesson show --step N`
// prints). A step that asks a question gives two slides: the question (the prompt and the
// choices, the marks without their numbers, no derivation) and its answer (the computed
// answer, the rule, the derivation with the numbers, the typical slips).
//
// This file prepares the slides (loads the lesson, poses its questions, renders each step's
// state); fig_lesson_text.cpp, fig_lesson_picture.cpp, fig_lesson_shows.cpp,
// fig_lesson_slides.cpp and fig_lesson_question.cpp draw them.
#include "fig_lesson.h"
#include "shadelab/error.h"

namespace shadelab::figures {

namespace slides {

std::string shown_path(const std::string& path) {
    for (const char* dir : {"lessons/lessons/", "lessons/scenes/"}) {
        const std::size_t at = path.rfind(dir);
        if (at != std::string::npos && (at == 0 || path[at - 1] == '/')) return path.substr(at);
    }
    return path;
}

std::string command(const LessonData& d, std::size_t k) {
    return "shadelab lesson show " + shown_path(d.label) + " --step " + std::to_string(k + 1);
}

}  // namespace slides

using namespace slides;

std::array<int, 2> parse_step_range(std::string_view text) {
    auto bad = [&]() -> std::array<int, 2> {
        throw InputError(ErrorCode::BadArgument, "--steps",
                         "'" + std::string(text) +
                             "': expected a step or a range of the lesson's steps, e.g. 3 or "
                             "2-5 (1-based)");
    };
    auto number = [&](std::string_view s) -> int {
        if (s.empty() || s.size() > 5) bad();
        int v = 0;
        for (char ch : s) {
            if (ch < '0' || ch > '9') bad();
            v = v * 10 + (ch - '0');
        }
        return v;
    };
    const std::size_t dash = text.find('-');
    if (dash == std::string_view::npos) {
        const int v = number(text);
        return {v, v};
    }
    return {number(text.substr(0, dash)), number(text.substr(dash + 1))};
}

Drawing prepare_lesson(const Request& r) {
    if (r.lesson.empty())
        throw InputError(ErrorCode::BadArgument, "figure lesson",
                         "no lesson file given (shadelab figure lesson FILE --out slides.pdf)");
    auto d = std::make_shared<LessonData>();
    d->label = r.lesson.string();
    d->lesson = ls::load_lesson(r.lesson);
    const ls::Lesson& L = d->lesson;
    const int n = int(L.steps.size());
    if (n == 0)
        throw InputError(ErrorCode::BadArgument, d->label, "the lesson has no steps to draw");
    d->range = r.lesson_steps.value_or(std::array<int, 2>{1, n});
    const auto [first, last] = d->range;
    const std::string range =
        std::to_string(first) + (first == last ? "" : "-" + std::to_string(last));
    if (first < 1 || last > n)
        throw InputError(ErrorCode::OutOfRange, "--steps",
                         "steps " + range + " do not exist: " + d->label + " has steps 1 to " +
                             std::to_string(n));
    if (last < first)
        throw InputError(ErrorCode::BadArgument, "--steps",
                         "steps " + range + " run backwards: give the first step first (" +
                             std::to_string(last) + "-" + std::to_string(first) + ")");
    d->steps.resize(L.steps.size());
    d->slides.push_back({SlideKind::Title, 0});
    for (int k1 = first; k1 <= last; ++k1) {
        const std::size_t k = std::size_t(k1 - 1);
        const ls::Step& step = L.steps[k];
        const std::string place = d->label + ": /steps/" + std::to_string(k);
        StepData s;
        s.state = ls::state_at(L, k);
        s.show = ls::show_of(step);
        if (step.question) {
            s.qa = ls::pose(L, k, 0);
            // A question's picture is the question's state as posed (its random parameters
            // drawn), but a pixel question's render of the answer (Phong for "where is the
            // highlight") would give it away: its question slide shows the step's own render.
            s.state = s.qa->state;
            s.rendered = s.qa->question.kind == ls::QuestionKind::Pixel
                             ? ls::render_state(s.qa->state)
                             : s.qa->rendered;
            s.answer_mark = s.qa->record;
        } else {
            s.rendered = ls::render_state(s.state);
        }
        if (step.target) {
            s.target = find_step(s.rendered.trace, *step.target, place);
            if (!s.answer_mark) s.answer_mark = s.target;
        }
        if (s.show == ls::Show::Comparison) s.comparison = ls::step_comparison(s.state);
        if (s.show == ls::Show::PathTrace)
            s.path_trace = ls::step_path_trace(step, s.state, s.rendered);
        d->steps[k] = std::move(s);
        if (step.question) {
            d->slides.push_back({SlideKind::Question, k});
            d->slides.push_back({SlideKind::Answer, k});
        } else {
            d->slides.push_back({SlideKind::Step, k});
        }
    }
    Drawing out;
    out.pages = int(d->slides.size());
    out.draw = [d](Canvas& c, int page) {
        const Slide& s = d->slides[std::size_t(page)];
        if (s.kind == SlideKind::Title)
            draw_title(c, *d);
        else
            draw_step(c, *d, s.step, s.kind);
    };
    return out;
}

}  // namespace shadelab::figures
