// The text of a lesson's slides: paragraphs in one language or both, a derivation fitted to
// its box (the deepest levels left out first, named with the command that prints them), the
// slide's head with the lesson's title and the step's heading, and the caption.
#include <algorithm>

#include "fig_lesson.h"

namespace shadelab::figures::slides {

double paragraph(Canvas& c, const ls::Text& t, double x, double y, double w, double size, Rgb col,
                 const std::string& before, const std::string& after) {
    const Language l = c.language();
    const std::string& first = l == Language::English ? t.en : t.ja;
    Box b = c.text(before + mixed(first) + after, x, y, {}, size, col, Face::Text, w);
    y = b.y + b.h;
    if (l == Language::JapaneseEnglish && t.en != t.ja && !t.en.empty()) {
        b = c.text(mixed(t.en), x, y + 1, {}, size * 0.86, kGrey, Face::Text, w);
        y = b.y + b.h;
    }
    return y;
}

double paragraph_height(Canvas& c, const ls::Text& t, double w, double size) {
    const Language l = c.language();
    double h = c.measure(mixed(l == Language::English ? t.en : t.ja), size, Face::Text, w).h;
    if (l == Language::JapaneseEnglish && t.en != t.ja && !t.en.empty())
        h += 1 + c.measure(mixed(t.en), size * 0.86, Face::Text, w).h;
    return h;
}

// Derivation lines (as printed: two spaces a level, a formula's substitutions under it) in
// the box, at the largest size from 9 down to 7.5 at which they fit. When even 7.5 is too
// large, the deepest levels are left out first (a pixel's: the local model at each vertex,
// then the vertices' records), so the slide keeps the lines of the target itself; what is
// left out is named with the command that prints it (`more`). Returns the y below.
double derivation(Canvas& c, const std::vector<std::string>& lines, Box b,
                  const std::string& more) {
    struct Line {
        std::string markup;
        int depth = 0;
        bool middle = false;  // a substitution between the formula and its last one
        double indent = 0;    // spaces
        double h[3] = {};     // heights at the three sizes
    };
    const double sizes[3] = {9, 8.25, 7.5};
    std::vector<Line> items;
    int deepest = 0;
    for (const std::string& l : lines) {
        std::size_t spaces = 0;
        while (spaces < l.size() && l[spaces] == ' ') ++spaces;
        const std::string body = l.substr(spaces);
        Line item;
        item.markup = mixed(body);
        item.indent = double(spaces);
        // A substitution ("= …") belongs to the formula above it.
        const bool continues = body.rfind("= ", 0) == 0 && !items.empty();
        item.depth = continues ? items.back().depth : int(spaces / 2);
        // The substitution before this one was not the formula's last.
        if (continues && items.back().markup.rfind("= ", 0) == 0) items.back().middle = true;
        deepest = std::max(deepest, item.depth);
        for (int k = 0; k < 3; ++k) {
            const double indent = item.indent * sizes[k] * 0.3;
            item.h[k] =
                body.empty()
                    ? sizes[k] * 0.5
                    : c.measure(item.markup, sizes[k], Face::Math, b.w - indent, 2 * sizes[k]).h;
        }
        items.push_back(std::move(item));
    }
    const double note = c.measure("…", 7.5, Face::Text).h * 2.4;
    // Every line; then each formula with its last substitution only; then a level less.
    int depth = deepest, size = 2;
    bool fitted = false, compact = true;
    for (int d = deepest; d >= 0 && !fitted; --d)
        for (int shorter = 0; shorter < 2 && !fitted; ++shorter)
            for (int k = 0; k < 3 && !fitted; ++k) {
                double h = d < deepest || shorter ? note : 0;
                for (const Line& l : items)
                    if (l.depth <= d && !(shorter && l.middle)) h += l.h[k];
                if (h <= b.h) fitted = true, depth = d, size = k, compact = shorter;
            }
    if (!fitted) depth = 0, size = 2, compact = true;
    const double room = b.y + b.h - (fitted && depth == deepest && !compact ? 0 : note);
    double y = b.y;
    std::size_t hidden = 0, cut = 0;
    for (const Line& l : items) {
        if (l.depth > depth || (compact && l.middle)) {
            ++hidden;
            continue;
        }
        const double s = sizes[size];
        if (y + l.h[size] > room) {
            ++cut;
            continue;
        }
        const double indent = l.indent * s * 0.3;
        if (l.markup.empty()) {
            y += l.h[size];
            continue;
        }
        const Box t =
            c.text(l.markup, b.x + indent, y, {}, s, kInk, Face::Math, b.w - indent, false, 2 * s);
        y = t.y + t.h;
    }
    if (hidden + cut > 0) {
        const std::string n = std::to_string(hidden + cut);
        const Box m =
            c.text(escape(c.tr("… " + n + " more lines: " + more, "… 残り " + n + " 行: " + more)),
                   b.x, y + 3, {}, 7.5, kGrey, Face::Text, b.w);
        y = m.y + m.h;
    }
    return y;
}

// The slide's head: the lesson's title (small, grey), the step's heading (bold); the caption
// at the bottom. Returns the box between them.
Box head(Canvas& c, const LessonData& d, const std::string& heading_en,
         const std::string& heading_ja, const std::string& caption) {
    const double margin = 18;
    const double w = c.width() - 2 * margin;
    const ls::Text& title = d.lesson.title;
    const std::string lesson_title =
        d.lesson.section + "  " + (c.language() == Language::English ? title.en : title.ja);
    Box top = c.text(mixed(lesson_title), margin, 10, {}, 10, kGrey, Face::Text, w);
    Box h =
        c.text("<b>" + mixed(c.language() == Language::English ? heading_en : heading_ja) + "</b>",
               margin, top.y + top.h + 1, {}, 17, kInk, Face::Text, w);
    double below = h.y + h.h;
    if (c.language() == Language::JapaneseEnglish && heading_en != heading_ja) {
        const Box en = c.text(mixed(heading_en), margin, below, {}, 11.5, kGrey, Face::Text, w);
        below = en.y + en.h;
    }
    c.line(margin, below + 4, c.width() - margin, below + 4, kLight, 0.8);
    double bottom = c.height() - 8;
    if (!caption.empty()) {
        const Box cap = c.text(caption, margin, c.height() - 8, {0, 1}, 8.5, kGrey, Face::Text, w);
        bottom = cap.y - 4;
    }
    return {margin, below + 10, w, bottom - below - 10};
}

std::string step_heading(const LessonData& d, std::size_t k, bool ja) {
    const ls::Step& s = d.lesson.steps[k];
    std::string h = std::string(ja ? "ステップ " : "Step ") + std::to_string(k + 1) + "/" +
                    std::to_string(d.lesson.steps.size());
    const std::string& t = ja ? s.title.ja : s.title.en;
    if (!t.empty()) h += ja ? "　" + t : ": " + t;
    return h;
}

std::string caption_of(const Canvas& c, const LessonData& d, const StepData& s,
                       const ls::Rendered& r, bool question) {
    const ShadingMode m = mode_of(s.state);
    // A question's slide leaves out the count (a question may ask for it).
    const std::string count =
        question ? std::string()
                 : c.note(std::to_string(r.stats.lighting_evaluations) + " lighting evaluations",
                          "照明計算 " + std::to_string(r.stats.lighting_evaluations) + " 回") +
                       " · ";
    return escape(d.lesson.id) + " · " + c.note("scene ", "シーン ") +
           escape(shown_path(d.lesson.scene_label)) + " · " + std::to_string(r.image.width) + "×" +
           std::to_string(r.image.height) + ", " + mode_name(m) + " · " + count +
           c.note("every number is a record of the render's trace",
                  "数値はすべてレンダリングのトレースの記録");
}

}  // namespace shadelab::figures::slides
