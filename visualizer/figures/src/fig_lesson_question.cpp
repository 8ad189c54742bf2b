// A question's slide and its answer's: the question in a box (the prompt, the choices, how
// to answer; no numbers that give it away) with its givens under it, then the computed answer as
// the lecture writes it, the rule, the derivation with the numbers and the typical slips.
#include "fig_lesson.h"
#include "shadelab/course/concealment.h"

namespace shadelab::figures::slides {

namespace {

// The answer as the lecture writes it: "I_b (r) = 0.8750 (± 0.005)", "v2", "(25, 19)".
std::string answer_markup(const Canvas& c, const ls::QuestionInstance& q) {
    using Q = ls::Quantity;
    const ls::Question& qu = q.question;
    if (qu.kind == ls::QuestionKind::Choice) {
        const ls::ChoiceOption& o = q.choices[q.correct_choice];
        return "<b>" + escape(o.id) + "</b>  " +
               mixed(c.language() == Language::English ? o.label.en : o.label.ja);
    }
    if (qu.kind == ls::QuestionKind::Pixel)
        return math("(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ")") + "  " +
               escape(c.tr("within " + std::to_string(int(qu.tolerance)) + " pixels",
                           std::to_string(int(qu.tolerance)) + " 画素以内"));
    std::string name;
    bool colour = true;
    switch (qu.quantity) {
        case Q::cos_theta:
            name = "cos θ", colour = false;
            break;
        case Q::cos_alpha:
            name = "cos α", colour = false;
            break;
        case Q::cos_n_alpha:
            name = "cos^n α", colour = false;
            break;
        case Q::K_t:
        case Q::model_K_t:
            name = "K_t", colour = false;
            break;
        case Q::x_a:
            name = "x_a", colour = false;
            break;
        case Q::x_b:
            name = "x_b", colour = false;
            break;
        case Q::m:
            name = "m", colour = false;
            break;
        case Q::lighting_evaluations:
            name = c.tr("lighting evaluations", "照明計算の回数"), colour = false;
            break;
        case Q::I_vertex:
            name = "I";
            break;
        case Q::N_v:
            name = "N_v";
            break;
        case Q::model_L_d:
            name = "L_d";
            break;
        case Q::model_L_r:
            name = "L_r";
            break;
        case Q::model_L_c:
            name = "L_c";
            break;
        case Q::model_L:
            name = "L";
            break;
        default:
            name = std::string(to_string(qu.quantity));
            break;
    }
    std::string text = qu.quantity == Q::lighting_evaluations ? escape(name) : math(name);
    if (colour) text += " (" + std::string(1, qu.channel) + ")";
    const int decimals = qu.quantity == Q::m || qu.quantity == Q::lighting_evaluations ? 0 : 4;
    return "<b>" + text + " = " + math(format_number(float(q.expected), decimals)) + "</b>" +
           (decimals ? "  " + math("(± " + format_number(qu.tolerance, 4) + ")") : "");
}

}  // namespace

void draw_question(Canvas& c, const ls::QuestionInstance& q, Box col, double y) {
    // The question in a box: the prompt, the choices, how to answer.
    const double pad = 8, iw = col.w - 2 * pad;
    std::string choices;
    if (q.question.kind == ls::QuestionKind::Choice)
        for (std::size_t i = 0; i < q.choices.size(); ++i)
            choices += (i ? "\n" : "") + std::to_string(i + 1) + ")  <b>" +
                       escape(q.choices[i].id) + "</b>  " +
                       mixed(c.language() == Language::English ? q.choices[i].label.en
                                                               : q.choices[i].label.ja);
    const std::string how =
        q.question.kind == ls::QuestionKind::Number
            ? c.tr("a number, within ± " + format_number(q.question.tolerance, 4),
                   "数値（許容誤差 ± " + format_number(q.question.tolerance, 4) + "）")
        : q.question.kind == ls::QuestionKind::Choice
            ? c.tr("one of the choices", "選択肢から 1 つ")
            : c.tr("a pixel x, y, within " + std::to_string(int(q.question.tolerance)) + " pixels",
                   "画素 x, y（" + std::to_string(int(q.question.tolerance)) + " 画素以内）");
    const std::string heading = "<b>" + escape(c.tr("Question", "問題")) + "</b>";
    const double hh = c.measure(heading, 12).h;
    const double ph = paragraph_height(c, q.prompt, iw, 14.5);
    const double ch = choices.empty() ? 0 : c.measure(choices, 11.5, Face::Text, iw).h + 6;
    const double wh = c.measure(escape(how), 9).h;
    const double total = pad + hh + 3 + ph + 6 + ch + wh + pad;
    const Rgb fill{0.92, 0.96, 0.99};
    c.rect(col.x, y, col.w, total, &fill, &okabe_ito::blue, 1.2);
    double qy = y + pad;
    c.text(heading, col.x + pad, qy, {}, 12, okabe_ito::blue);
    qy += hh + 3;
    qy = paragraph(c, q.prompt, col.x + pad, qy, iw, 14.5) + 6;
    if (!choices.empty()) {
        const Box cb = c.text(choices, col.x + pad + 6, qy, {}, 11.5, kInk, Face::Text, iw - 6);
        qy = cb.y + cb.h + 6;
    }
    c.text(escape(how), col.x + pad, qy, {}, 9, kGrey);
    // Under the box, the givens to work it by hand: the given lines in full, the asked one
    // with its numbers substituted and "?" for its value (concealment.h).
    const std::vector<std::string> given = ls::given_text(
        q, c.language() == Language::English ? Language::English : Language::Japanese);
    const double gy = y + total + 10, bottom = col.y + col.h;
    if (given.empty() || gy + 40 > bottom) return;
    const std::string title = "<b>" + escape(c.tr("Given", "与えられた値")) + "</b>";
    const Box t = c.text(title, col.x, gy, {}, 11, okabe_ito::blue);
    derivation(c, given, {col.x, t.y + t.h + 4, col.w, bottom - (t.y + t.h + 4)}, "");
}

void draw_answer(Canvas& c, const LessonData& d, std::size_t k, const ls::QuestionInstance& q,
                 Box col, double y) {
    // The answer: the value, the rule, the derivation with the numbers, the typical slips.
    y = paragraph(c, q.prompt, col.x, y, col.w, 11, kGrey) + 6;
    const Box a = c.text(answer_markup(c, q), col.x, y, {}, 15, okabe_ito::blue, Face::Math, col.w);
    y = a.y + a.h + 6;
    if (!q.reason.en.empty()) y = paragraph(c, q.reason, col.x, y, col.w, 10) + 6;
    std::vector<std::string> lines = to_text(c.language() == Language::English ? q.why : q.why_ja);
    if (!q.question.explanation.en.empty())
        lines.push_back(c.language() == Language::English ? q.question.explanation.en
                                                          : q.question.explanation.ja);
    // The typical slips at the bottom, measured first so that the derivation leaves them room.
    std::string slips;
    for (std::size_t i = 0; i < q.slips.size() && i < 3; ++i) {
        const Slip& sl = q.slips[i];
        slips += (i ? "\n" : "") + mixed(c.language() == Language::English ? sl.en : sl.ja) + ": " +
                 (q.question.kind == ls::QuestionKind::Pixel
                      ? math(sl.formula)
                      : math("→ " + format_number(float(sl.value), 4)));
    }
    double bottom = col.y + col.h;
    if (!slips.empty()) {
        slips = "<b>" + escape(c.tr("typical slips", "よくある間違い")) + "</b>\n" + slips;
        const double sh = c.measure(slips, 8.5, Face::Text, col.w).h;
        c.text(slips, col.x, bottom - sh, {}, 8.5, kGrey, Face::Text, col.w);
        bottom -= sh + 6;
    }
    derivation(
        c, lines, {col.x, y, col.w, bottom - y},
        "shadelab lesson answer " + shown_path(d.label) + " --step " + std::to_string(k + 1));
}

}  // namespace shadelab::figures::slides
