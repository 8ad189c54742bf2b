// The slides of a lesson: the title page (the section, the title, the summary, the list of
// the steps drawn) and a step's slide (its heading, its picture, its narration, then the
// derivation of its target or the counts of the three shadings; a question's and an
// answer's slides go on in fig_lesson_question.cpp).
#include "fig_lesson.h"
#include "shadelab/step_name_text.h"

namespace shadelab::figures::slides {

void draw_title(Canvas& c, const LessonData& d) {
    const ls::Lesson& L = d.lesson;
    const double margin = 36, w = c.width() - 2 * margin;
    double y = c.height() * 0.16;
    Box b = c.text(escape("§" + L.section), margin, y, {}, 13, kGrey);
    y = b.y + b.h + 4;
    ls::Text title = L.title;
    y = paragraph(c, title, margin, y, w, 25, kInk, "<b>", "</b>") + 14;
    if (!L.summary.en.empty()) y = paragraph(c, L.summary, margin, y, w, 13.5) + 16;
    c.line(margin, y, margin + w, y, kLight, 0.8);
    y += 10;
    for (int k = d.range[0]; k <= d.range[1]; ++k) {
        const ls::Step& s = L.steps[std::size_t(k - 1)];
        const std::string no = std::to_string(k) + ".";
        c.text(escape(no), margin + 18, y, {1, 0}, 11, kGrey);
        const ls::Text& t = s.title;
        const std::string q = s.question ? "  <span foreground=\"#0072b2\">" +
                                               escape(c.tr("(question)", "（問題）")) + "</span>"
                                         : "";
        const Box line = c.text(mixed(c.language() == Language::English ? t.en : t.ja) + q,
                                margin + 24, y, {}, 11, kInk, Face::Text, w - 24);
        y = line.y + line.h + 2;
        if (y > c.height() - 40) break;
    }
    const std::string caption = escape(shown_path(d.label)) + " · " + c.note("scene ", "シーン ") +
                                escape(shown_path(L.scene_label)) + " · " +
                                escape(c.note(std::to_string(L.steps.size()) + " steps",
                                              "ステップ " + std::to_string(L.steps.size()))) +
                                " · shadelab figure lesson " + escape(shown_path(d.label));
    c.text(caption, 18, c.height() - 8, {0, 1}, 8.5, kGrey, Face::Text, c.width() - 36);
}

void draw_step(Canvas& c, const LessonData& d, std::size_t k, SlideKind kind) {
    const StepData& s = *d.steps[k];
    const ls::Step& step = d.lesson.steps[k];
    const bool question = kind == SlideKind::Question, answer = kind == SlideKind::Answer;
    const ls::Rendered& r = answer ? s.qa->rendered : s.rendered;
    std::string en = step_heading(d, k, false), ja = step_heading(d, k, true);
    if (question) en += " · question", ja += "　問題";
    if (answer) en += " · answer", ja += "　答え";
    const Box box = head(c, d, en, ja, caption_of(c, d, s, r, question));
    const bool wide = c.width() / c.height() > 1.5;
    const double pic_w = box.w * (wide ? (question ? 0.47 : 0.42) : 0.5);
    // The three shadings take the slide's width, the text goes under them; else the
    // picture is left of the text.
    const bool across = s.show == ls::Show::Comparison && !s.comparison.empty();
    const Box pic =
        across ? Box{box.x, box.y, box.w, box.h * 0.52} : Box{box.x, box.y, pic_w, box.h};
    Box col{box.x + pic_w + 16, box.y, box.w - pic_w - 16, box.h};
    const double below =
        draw_picture(c, s, r, answer ? s.answer_mark : s.target, !question, pic, step.row);
    if (across) col = {box.x, below + 10, box.w, box.y + box.h - below - 10};
    // Under the picture: what is marked.
    if (step.target && s.show != ls::Show::Comparison && s.show != ls::Show::RowProfile)
        c.text(escape(to_string(*step.target, first_language(c.language())) + " · " +
                      local_mode_name(c, mode_of(s.state))),
               pic.x + pic.w / 2, below, {0.5, 0}, 8.5, kGrey, Face::Text, pic.w);

    double y = col.y;
    if (!answer) y = paragraph(c, step.narration, col.x, y, col.w, 12.5) + 10;
    const std::string more = command(d, k);
    if (kind == SlideKind::Step) {
        if (s.target && s.show != ls::Show::Comparison && s.show != ls::Show::RowProfile) {
            const std::vector<std::string> lines = ls::derivation_text(r, *s.target, c.language());
            derivation(c, lines, {col.x, y, col.w, col.y + col.h - y}, more);
        } else if (s.show == ls::Show::Comparison) {
            std::string list;
            for (const ls::ModeRender& sh : s.comparison)
                list +=
                    mode_name(sh.mode) + ": " +
                    c.tr(std::to_string(sh.stats.lighting_evaluations) + " lighting evaluations, " +
                             std::to_string(sh.stats.pixels_written) + " pixels written",
                         "照明計算 " + std::to_string(sh.stats.lighting_evaluations) +
                             " 回, 画素書き込み " + std::to_string(sh.stats.pixels_written)) +
                    "\n";
            c.text(escape(list), col.x, y, {}, 10, kInk, Face::Text, col.w);
        }
        return;
    }
    const ls::QuestionInstance& q = *s.qa;
    if (question)
        draw_question(c, q, col, y);
    else
        draw_answer(c, d, k, q, col, y);
}

}  // namespace shadelab::figures::slides
