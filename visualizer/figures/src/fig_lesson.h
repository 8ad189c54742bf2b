// What the files of a lesson's slides share (fig_lesson.cpp and fig_lesson_*.cpp): the
// lesson as prepared (each drawn step's state, render, target, question and what it shows),
// the slides' text, the picture of a step, and the slides themselves.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "figures_internal.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
#include "shadelab/course/step_view.h"

namespace shadelab::figures::slides {

namespace ls = shadelab::course;

enum class SlideKind { Title, Step, Question, Answer };
struct Slide {
    SlideKind kind = SlideKind::Title;
    std::size_t step = 0;
};

struct StepData {
    ls::StepState state;
    ls::Rendered rendered;            // the picture of the step (or of its question as posed)
    std::optional<RecordRef> target;  // the step's target in rendered.trace
    ls::Show show = ls::Show::Image;
    std::vector<ls::ModeRender> comparison;  // Show::Comparison: flat, Gouraud, Phong
    ls::PathTraceView path_trace;            // Show::PathTrace
    std::optional<ls::QuestionInstance> qa;  // the question, posed (attempt 0)
    std::optional<RecordRef> answer_mark;    // the answer slide's mark
};

struct LessonData {
    ls::Lesson lesson;
    std::string label;                           // the file as given
    std::vector<std::optional<StepData>> steps;  // the steps drawn
    std::vector<Slide> slides;
    std::array<int, 2> range{1, 1};
};

// A path as a slide shows it: from the source tree's lessons/ on ("lessons/lessons/x.json"),
// so a slide made from an absolute path names no directory of the machine it was made on.
std::string shown_path(const std::string& path);
inline std::string mode_name(ShadingMode m) {
    return std::string(to_string(m));
}
// The mode's name as a slide's label gives it: English for en, Japanese for ja and ja+en.
inline std::string local_mode_name(const Canvas& c, ShadingMode m) {
    return c.language() == Language::English ? mode_name(m) : ls::mode_name_ja(m);
}
inline ShadingMode mode_of(const ls::StepState& s) {
    return s.options.shading.value_or(s.scene.shading);
}
// The command that prints step k with its derivation: "shadelab lesson show FILE --step N".
std::string command(const LessonData& d, std::size_t k);

// [fig_lesson_text.cpp] A paragraph of a lesson text, wrapped to `w`: the chosen language;
// ja+en the Japanese, then the English under it, smaller and grey. Returns the y below it.
double paragraph(Canvas& c, const ls::Text& t, double x, double y, double w, double size,
                 Rgb col = kInk, const std::string& before = "", const std::string& after = "");
double paragraph_height(Canvas& c, const ls::Text& t, double w, double size);
// Derivation lines (as printed: two spaces a level, a formula's substitutions under it) in
// the box, at the largest size from 9 down to 7.5 at which they fit. When even 7.5 is too
// large, the deepest levels are left out first (a pixel's: the local model at each vertex,
// then the vertices' records), so the slide keeps the lines of the target itself; what is
// left out is named with the command that prints it (`more`). Returns the y below.
double derivation(Canvas& c, const std::vector<std::string>& lines, Box b, const std::string& more);
// The slide's head: the lesson's title (small, grey), the step's heading (bold); the caption
// at the bottom. Returns the box between them.
Box head(Canvas& c, const LessonData& d, const std::string& heading_en,
         const std::string& heading_ja, const std::string& caption);
// "Step 3/9: title" (ja: "ステップ 3/9　title").
std::string step_heading(const LessonData& d, std::size_t k, bool ja);
// The caption of a step's slide: the lesson, the scene, the render's size and mode, the
// count of lighting evaluations (left out on a question's slide: a question may ask for it).
std::string caption_of(const Canvas& c, const LessonData& d, const StepData& s,
                       const ls::Rendered& r, bool question);

// [fig_lesson_picture.cpp] Image pixels → the page: pixel (x, y) covers [x, x + 1) ×
// [y, y + 1), as the screen positions of the trace's vertex records count them.
struct View {
    double ox = 0, oy = 0, s = 1;
    int w = 0, h = 0;  // the image, pixels
    double bottom() const { return oy + h * s; }
    double X(double x) const { return ox + x * s; }
    double Y(double y) const { return oy + y * s; }
};
// The image, as large as fits the box, centred across it, framed.
View draw_image(Canvas& c, const Image& im, Box b);
// A line that shows on dark and light pixels alike: white under, the colour over.
void marked_line(Canvas& c, double x0, double y0, double x1, double y1, Rgb col, double w,
                 std::vector<double> dash = {});
// The step's target on the picture. numbers: the labels carry their values (a question's
// slide shows names only); roles: a scanline's vertices numbered 1, 2, 3.
void draw_target(Canvas& c, const View& v, const Trace& t, RecordRef ref, bool numbers);
// The render with its target marked, room below for x_a and x_b. Returns the y below it.
double draw_marked_image(Canvas& c, const ls::Rendered& r, std::optional<RecordRef> mark,
                         bool numbers, Box b);

// [fig_lesson_shows.cpp] The picture of a step in box b: what the step shows (the render with
// its target marked, the three shadings, the row profile, the Monte Carlo estimate beside
// the local model). Returns the y below it.
double draw_picture(Canvas& c, const StepData& s, const ls::Rendered& r,
                    std::optional<RecordRef> mark, bool numbers, Box b, int row);

// [fig_lesson_slides.cpp] The title page, and a step's slide (kind Step, Question or Answer).
void draw_title(Canvas& c, const LessonData& d);
void draw_step(Canvas& c, const LessonData& d, std::size_t k, SlideKind kind);

// [fig_lesson_question.cpp] A question's box (the prompt, the choices, how to answer) at y in
// the column; the answer (the value, the rule, the derivation, the typical slips) of step k.
void draw_question(Canvas& c, const ls::QuestionInstance& q, Box col, double y);
void draw_answer(Canvas& c, const LessonData& d, std::size_t k, const ls::QuestionInstance& q,
                 Box col, double y);

}  // namespace shadelab::figures::slides
