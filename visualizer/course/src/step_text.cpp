// The lines `shadelab lesson show --step N` prints (shadelab/course/step_text.h).
#include "shadelab/course/step_text.h"

#include <algorithm>
#include <cstdio>

#include "shadelab/course/concealment.h"
#include "shadelab/course/question.h"
#include "shadelab/course/step_view.h"
#include "shadelab/formula.h"

namespace shadelab::course {

namespace {

// Words of the command's own, as the command line picks them (ja+en: "日本語 (English)").
std::string say(Language l, const std::string& en, const std::string& ja) {
    return shadelab::pick(l, en, ja);
}

// A text of several lines ('\n'), each indented.
void add(std::vector<std::string>& out, const std::string& text, const std::string& indent) {
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = text.find('\n', start);
        out.push_back(indent + text.substr(start, end == std::string::npos ? std::string::npos
                                                                           : end - start));
        if (end == std::string::npos) break;
        start = end + 1;
    }
}

// A shading mode's name in the interface's language (one language: a name, not a pair).
std::string mode_name(ShadingMode m, Language l) {
    const char* en = m == ShadingMode::Flat      ? "flat"
                     : m == ShadingMode::Gouraud ? "Gouraud"
                                                 : "Phong";
    return shadelab::pick(l, en, mode_name_ja(m));
}
std::string mode_name(const StepState& s, Language l) {
    return mode_name(s.options.shading.value_or(s.scene.shading), l);
}

void question_lines(std::vector<std::string>& out, const QuestionInstance& q, Language l,
                    bool answers) {
    out.push_back("");
    out.push_back(say(l, "Question:", "問題:"));
    add(out, pick(l, q.prompt), "  ");
    if (q.question.kind == QuestionKind::Choice)
        for (std::size_t i = 0; i < q.choices.size(); ++i)
            out.push_back("  " + std::to_string(i + 1) + ") " + q.choices[i].id + "  " +
                          pick(first_language(l), q.choices[i].label));
    const std::string tol = format_number(q.question.tolerance, 4);
    const std::string pixels = std::to_string(int(q.question.tolerance));
    const std::string how =
        q.question.kind == QuestionKind::Number
            ? say(l, "a number, within ± " + tol, "数値（許容誤差 ± " + tol + "）")
        : q.question.kind == QuestionKind::Choice
            ? say(l, "the id or number of a choice", "選択肢の id か番号")
            : say(l, "a pixel x,y, within " + pixels + " pixels",
                  "画素 x,y（" + pixels + " 画素以内）");
    out.push_back("  (" + say(l, "answer with", "答え方") +
                  ": shadelab lesson answer FILE --step " + std::to_string(q.step + 1) + " ANSWER" +
                  (q.attempt ? " --attempt " + std::to_string(q.attempt) : "") + ")");
    out.push_back("  " + how);
    const std::vector<std::string> given = given_text(q, l);
    if (!given.empty()) {
        out.push_back("  " + say(l, "given:", "与えられた値:"));
        for (const std::string& line : given) out.push_back("    " + line);
    }
    if (answers) {
        out.push_back("  " + say(l, "answer: ", "答え: ") + answer_text(q));
        if (!q.reason.en.empty()) add(out, say(l, "why: ", "理由: ") + pick(l, q.reason), "  ");
    } else
        out.push_back("  " + say(l, "(--answers shows the answer and the whole derivation)",
                                 "（--answers で答えと導出の全体を表示）"));
}

void row_profile_lines(std::vector<std::string>& out, const RowProfile& profile, Language l) {
    const std::string row = std::to_string(profile.y);
    out.push_back("");
    out.push_back(
        say(l, "row profile y = " + row + " (x: r g b)", "行 y = " + row + " の明るさ (x: r g b)"));
    std::vector<RowSample> drawn;
    for (const RowSample& c : profile.columns)
        if (c.drawn) drawn.push_back(c);
    if (drawn.empty()) {
        out.push_back("  " +
                      say(l, "(nothing drawn on this row)", "（この行には何も描かれていない）"));
        return;
    }
    const std::size_t stride = std::max<std::size_t>(1, (drawn.size() + 23) / 24);
    for (std::size_t i = 0; i < drawn.size(); i += stride) {
        const glm::vec3 c = drawn[i].I_p;
        char x[16];
        std::snprintf(x, sizeof x, "  %4d: ", drawn[i].x);
        out.push_back(x + format_number(c.x) + " " + format_number(c.y) + " " + format_number(c.z));
    }
}

void comparison_lines(std::vector<std::string>& out, const std::vector<ModeRender>& modes,
                      Language l, const Concealment* c) {
    out.push_back("");
    out.push_back(
        say(l, "the three shading modes on this scene:", "この場面での 3 つのシェーディング:"));
    for (const ModeRender& m : modes) {
        const RenderStats& st = m.stats;
        out.push_back("  " + mode_name(m.mode, first_language(l)) + "  " +
                      say(l,
                          count_text(st.lighting_evaluations, c) + " lighting evaluations, " +
                              count_text(st.pixels_written, c) + " pixels written",
                          "照明計算 " + count_text(st.lighting_evaluations, c) +
                              " 回, 画素書き込み " + count_text(st.pixels_written, c)));
    }
}

// One row of every mode's image, on one table: the brightness (r + g + b)/3 at up to 24 columns
// where something is drawn, one column of numbers per mode.
void mode_row_lines(std::vector<std::string>& out, const std::vector<ModeRender>& modes, int row,
                    Language l) {
    std::vector<RowProfile> rows;
    for (const ModeRender& m : modes) rows.push_back(row_profile(m.image, row));
    if (rows.empty() || rows[0].columns.empty()) return;
    out.push_back("");
    out.push_back(say(l, "row y = ", "行 y = ") + std::to_string(row) +
                  say(l, ", brightness (r + g + b)/3:", " の明るさ (r + g + b)/3:"));
    std::string head = "     x";
    for (const ModeRender& m : modes) {
        char cell[64];
        std::snprintf(cell, sizeof cell, " %9s", mode_name(m.mode, first_language(l)).c_str());
        head += cell;
    }
    out.push_back(head);
    std::vector<int> drawn;
    for (const RowSample& c : rows.back().columns)
        if (c.drawn) drawn.push_back(c.x);
    const std::size_t stride = std::max<std::size_t>(1, (drawn.size() + 23) / 24);
    for (std::size_t i = 0; i < drawn.size(); i += stride) {
        char cell[64];
        std::snprintf(cell, sizeof cell, "  %4d", drawn[i]);
        std::string line = cell;
        for (const RowProfile& r : rows) {
            const glm::vec3 c = r.columns[std::size_t(drawn[i])].I_p;
            std::snprintf(cell, sizeof cell, " %9s",
                          format_number((c.x + c.y + c.z) / 3.0f).c_str());
            line += cell;
        }
        out.push_back(line);
    }
}

void path_trace_lines(std::vector<std::string>& out, const PathTraceView& pt, Language l) {
    const std::string n = std::to_string(pt.samples);
    out.push_back("");
    out.push_back(say(l,
                      "the rendering equation by Monte Carlo (" + n +
                          " paths per pixel, 3 diffuse bounces) against the local model:",
                      "レンダリング方程式のモンテカルロ推定（画素あたり " + n +
                          " 経路、拡散反射 3 回）と局所照明モデル:"));
    if (pt.around) {
        const glm::vec3 c = pt.around->local, g = pt.around->estimate;
        const std::string at =
            "(" + std::to_string(pt.around->x) + ", " + std::to_string(pt.around->y) + ")";
        out.push_back("  " + say(l,
                                 "around pixel " + at + " (5×5 mean): local model " +
                                     format_rgb(c) + ", rendering equation " + format_rgb(g),
                                 "画素 " + at + " の周り（5×5 の平均）: 局所モデル " +
                                     format_rgb(c) + ", レンダリング方程式 " + format_rgb(g)));
    }
    out.push_back("  " + say(l, std::to_string(pt.rays) + " rays",
                             "光線 " + std::to_string(pt.rays) + " 本"));
}

}  // namespace

StepText step_text(const Lesson& lesson, std::size_t k, const StepTextOptions& o) {
    const Language l = o.language;
    const Step& s = lesson.steps.at(k);
    StepText out;
    // A question is posed first: its state (random parameters drawn) is the one shown, and
    // while it is open what it asks is hidden.
    std::optional<QuestionInstance> q;
    if (o.detail && s.question) q = pose(lesson, k, o.attempt);
    const StepState state = q ? q->state : state_at(lesson, k);
    std::optional<Concealment> hide;
    if (q && !o.answers) hide = concealment_of(*q);
    const Concealment* c = hide ? &*hide : nullptr;
    std::string head = say(l, "step ", "ステップ ") + std::to_string(k + 1) + "/" +
                       std::to_string(lesson.steps.size());
    if (!s.title.en.empty()) head += ": " + pick(first_language(l), s.title);
    head += "  [" + mode_name(state, first_language(l)) +
            say(first_language(l), " shading", "シェーディング") +
            (s.target ? ", " + target_name(*s.target, first_language(l)) : std::string()) + "]";
    out.lines.push_back(head);
    add(out.lines, pick(l, s.narration), "  ");
    if (!o.detail) return out;
    // A pixel question's render is its own (Phong, for the highlight): the step's is shown.
    const bool own = q && q->question.kind != QuestionKind::Pixel;
    const Rendered r = own ? q->rendered : render_state(state);
    out.image = r.image;
    const Show show = show_of(s);
    const std::string size = std::to_string(r.image.width) + "×" + std::to_string(r.image.height);
    const std::string count = count_text(r.stats.lighting_evaluations, c);
    out.lines.push_back("");
    out.lines.push_back(say(l,
                            size + ", " + mode_name(state, Language::English) + " shading, " +
                                count + " lighting evaluations",
                            size + ", " + mode_name(state, Language::Japanese) +
                                "シェーディング, 照明計算 " + count + " 回"));
    if (s.target && show != Show::Comparison && show != Show::RowProfile) {
        const RecordRef ref =
            own && q->record ? *q->record : find_step(r.trace, *s.target, lesson.file);
        out.lines.push_back("");
        for (std::string& line : concealed_derivation_text(r, ref, l, o.precision, c))
            out.lines.push_back(std::move(line));
    }
    if (show == Show::Comparison) {
        const std::vector<ModeRender> modes = step_comparison(state);
        comparison_lines(out.lines, modes, l, c);
        if (s.row >= 0) mode_row_lines(out.lines, modes, s.row, l);
    }
    if (show == Show::RowProfile) row_profile_lines(out.lines, step_row_profile(s, r), l);
    if (show == Show::PathTrace) {
        out.path_trace = step_path_trace(s, state, r);
        path_trace_lines(out.lines, *out.path_trace, l);
    }
    if (q) question_lines(out.lines, *q, l, o.answers);
    return out;
}

}  // namespace shadelab::course
