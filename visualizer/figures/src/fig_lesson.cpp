// A lesson's steps as slides a lecturer projects: a title page, then one slide per step with
// the lesson's title and the step number, the narration, the picture of the step's state
// (the render with the step's parameters and shading mode, the target marked: the pixel,
// the scanline with a, b and x_a, x_b, the triangle's edges, the vertex and its faces) and
// the target's derivation (lessons::derivation_text, the lines `shadelab lesson show --step N`
// prints). A step that asks a question gives two slides: the question (the prompt and the
// choices, the marks without their numbers, no derivation) and its answer (the computed
// answer, the rule, the derivation with the numbers, the typical slips).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figures_internal.h"
#include "shadelab/error.h"
#include "shadelab/lessons/lesson.h"
#include "shadelab/lessons/question.h"
#include "shadelab/path_trace.h"

namespace shadelab::figures {

namespace {

namespace ls = shadelab::lessons;

enum class SlideKind { Title, Step, Question, Answer };
struct Slide {
    SlideKind kind = SlideKind::Title;
    std::size_t step = 0;
};

struct Shaded {
    ShadingMode mode = ShadingMode::Flat;
    Image image;
    RenderStats stats;
};

struct StepData {
    ls::StepState state;
    ls::Rendered rendered;            // the picture of the step (or of its question as posed)
    std::optional<RecordRef> target;  // the step's target in rendered.trace
    ls::Show show = ls::Show::Image;
    std::vector<Shaded> comparison;          // Show::Comparison: flat, Gouraud, Phong
    Image path_traced;                       // Show::PathTrace
    int path_samples = 0;                    //   its paths per pixel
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
std::string shown_path(const std::string& path) {
    for (const char* dir : {"lessons/lessons/", "lessons/scenes/"}) {
        const std::size_t at = path.rfind(dir);
        if (at != std::string::npos && (at == 0 || path[at - 1] == '/')) return path.substr(at);
    }
    return path;
}

ls::Lang lang_of(Language l) {
    return l == Language::English    ? ls::Lang::English
           : l == Language::Japanese ? ls::Lang::Japanese
                                     : ls::Lang::JapaneseEnglish;
}

std::string mode_name(ShadingMode m) {
    return std::string(to_string(m));
}
ShadingMode mode_of(const ls::StepState& s) {
    return s.options.shading.value_or(s.scene.shading);
}

// ------------------------------------------------------------------------------------------
// Text
// ------------------------------------------------------------------------------------------

// A paragraph of a lesson text, wrapped to `w`: the chosen language; ja+en the Japanese, then
// the English under it, smaller and grey. Returns the y below it.
double paragraph(Canvas& c, const ls::Text& t, double x, double y, double w, double size,
                 Rgb col = kInk, const std::string& before = "", const std::string& after = "") {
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

// ------------------------------------------------------------------------------------------
// The picture
// ------------------------------------------------------------------------------------------

// Image pixels → the page: pixel (x, y) covers [x, x + 1) × [y, y + 1), as the screen
// positions of the trace's vertex records count them.
struct View {
    double ox = 0, oy = 0, s = 1;
    int w = 0, h = 0;  // the image, pixels
    double bottom() const { return oy + h * s; }
    double X(double x) const { return ox + x * s; }
    double Y(double y) const { return oy + y * s; }
};

View draw_image(Canvas& c, const Image& im, Box b) {
    const double s = std::min(b.w / im.width, b.h / im.height);
    View v{b.x + (b.w - im.width * s) / 2, b.y, s, im.width, im.height};
    c.image(to_rgb(im), im.width, im.height, v.ox, v.oy, im.width * v.s, im.height * v.s, true);
    c.rect(v.ox, v.oy, im.width * v.s, im.height * v.s, nullptr, &kGrey, 0.6);
    return v;
}

// A line that shows on dark and light pixels alike: white under, the colour over.
void marked_line(Canvas& c, double x0, double y0, double x1, double y1, Rgb col, double w,
                 std::vector<double> dash = {}) {
    c.line(x0, y0, x1, y1, kWhite, w + 1.6, dash);
    c.line(x0, y0, x1, y1, col, w, std::move(dash));
}

void label(Canvas& c, const std::string& markup, double x, double y, Anchor a, double size = 9.5,
           Rgb col = kInk) {
    c.text(markup, x, y, a, size, col, Face::Math, 0, true);
}

std::string vertex_id(const Trace& t, std::uint32_t v) {
    return t.vertices[v].vertex == kNone ? "c" + std::to_string(v)
                                         : "v" + std::to_string(t.vertices[v].vertex);
}

// The triangle record's edges; `crossed` (a scanline's): edges 1–2 and 1–3 in blue, the
// vertices numbered by their role (roles) or named by their mesh index.
void draw_triangle(Canvas& c, const View& v, const Trace& t, std::uint32_t tri, Rgb col, double w,
                   const ScanlineRecord* crossed, bool roles, bool names) {
    const TriangleRecord& r = t.triangles[tri];
    const VertexRecord* p[3] = {&t.vertices[r.v[0]], &t.vertices[r.v[1]], &t.vertices[r.v[2]]};
    for (int k = 0; k < 3; ++k) {
        const VertexRecord& a = *p[k];
        const VertexRecord& b = *p[(k + 1) % 3];
        marked_line(c, v.X(a.x), v.Y(a.y), v.X(b.x), v.Y(b.y), crossed ? kInk : col, w);
    }
    const double cx = (p[0]->x + p[1]->x + p[2]->x) / 3.0, cy = (p[0]->y + p[1]->y + p[2]->y) / 3.0;
    std::array<std::uint32_t, 3> role = {r.v[0], r.v[1], r.v[2]};
    if (crossed) {
        role = scanline_roles(t, *crossed);
        const VertexRecord& r1 = t.vertices[role[0]];
        for (int k = 1; k < 3; ++k) {
            const VertexRecord& o = t.vertices[role[std::size_t(k)]];
            marked_line(c, v.X(r1.x), v.Y(r1.y), v.X(o.x), v.Y(o.y), okabe_ito::blue, w + 1.2);
        }
    }
    if (!names) return;
    for (int k = 0; k < 3; ++k) {
        const VertexRecord& q = t.vertices[role[std::size_t(k)]];
        double dx = q.x - cx, dy = q.y - cy;
        const double len = std::max(1e-6, std::hypot(dx, dy));
        dx /= len, dy /= len;
        const double X = v.X(q.x), Y = v.Y(q.y);
        if (crossed && roles) {
            c.circle(X, Y, 8, &kWhite, &kInk, 1.3);
            c.text("<b>" + std::to_string(k + 1) + "</b>", X, Y, {0.5, 0.5}, 9.5, kInk);
            label(c, escape(vertex_id(t, role[std::size_t(k)])), X + dx * 13, Y + dy * 13,
                  {dx < 0 ? 1.0 : 0.0, dy < 0 ? 1.0 : 0.0}, 8.5, kGrey);
        } else {
            c.circle(X, Y, 3, &kInk, &kWhite, 1);
            label(c, "<b>" + escape(vertex_id(t, role[std::size_t(k)])) + "</b>", X + dx * 8,
                  Y + dy * 8, {dx < 0 ? 1.0 : 0.0, dy < 0 ? 1.0 : 0.0}, 10);
        }
    }
}

// The scanline across its triangle: the row y_p dashed, a and b, with x_a and x_b (numbers).
void draw_scanline(Canvas& c, const View& v, const Trace& t, const ScanlineRecord& sl,
                   bool numbers) {
    const TriangleRecord& tri = t.triangles[sl.triangle];
    float x0 = 1e30f, x1 = -1e30f;
    for (std::uint32_t k : tri.v)
        x0 = std::min(x0, t.vertices[k].x), x1 = std::max(x1, t.vertices[k].x);
    const double yp = v.Y(y_p(sl));
    marked_line(c, v.X(x0) - 10, yp, v.X(x1) + 10, yp, okabe_ito::vermillion, 1.3, {5, 3});
    const bool a_left = sl.x_a < sl.x_b;
    for (int k = 0; k < 2; ++k) {
        const double x = v.X(k == 0 ? sl.x_a : sl.x_b);
        const bool left = (k == 0) == a_left;
        c.circle(x, yp, 4, &okabe_ito::blue, &kWhite, 1);
        label(c, std::string("<b><i>") + (k == 0 ? "a" : "b") + "</i></b>", x + (left ? -6 : 6),
              yp - 3, {left ? 1.0 : 0.0, 1}, 11, okabe_ito::blue);
    }
    if (!numbers) return;
    // x_a and x_b under the picture (spread apart), y_p at its left edge.
    const std::string xa = math("x_a = " + format_number(sl.x_a, 2)),
                      xb = math("x_b = " + format_number(sl.x_b, 2));
    const double wa = c.measure(xa, 9, Face::Math).w, wb = c.measure(xb, 9, Face::Math).w;
    const std::vector<double> at =
        spread({v.X(sl.x_a), v.X(sl.x_b)}, (wa + wb) / 2 + 8, v.X(0) + wa / 2, v.X(v.w) - wb / 2);
    for (int k = 0; k < 2; ++k) {
        const double x = v.X(k == 0 ? sl.x_a : sl.x_b);
        c.line(x, yp + 4, x, v.bottom() + 2, kGrey, 0.7, {2, 2});
        c.text(k == 0 ? xa : xb, at[std::size_t(k)], v.bottom() + 3, {0.5, 0}, 9, kInk, Face::Math);
    }
    label(c, math("y_p = " + format_number(y_p(sl), 1)), v.X(0) + 3, yp - 2, {0, 1}, 9,
          okabe_ito::vermillion);
}

void draw_pixel_mark(Canvas& c, const View& v, int x, int y, const std::string& name) {
    const double X = v.X(x), Y = v.Y(y), s = std::max(v.s, 2.0);
    const double cx = X + v.s / 2, cy = Y + v.s / 2;
    c.rect(cx - s / 2 - 1, cy - s / 2 - 1, s + 2, s + 2, nullptr, &kWhite, 2.2);
    c.rect(cx - s / 2, cy - s / 2, s, s, nullptr, &okabe_ito::vermillion, 1.4);
    if (v.s < 8) c.circle(cx, cy, 7 + s / 2, nullptr, &okabe_ito::vermillion, 1.4);
    label(c, name, cx, cy + std::max(8.0, s / 2 + 9), {0.5, 0}, 9.5, kInk);
}

// The step's target on the picture. numbers: the labels carry their values (a question's
// slide shows names only); roles: a scanline's vertices numbered 1, 2, 3.
void draw_target(Canvas& c, const View& v, const Trace& t, RecordRef ref, bool numbers) {
    switch (ref.kind) {
        case RecordKind::Pixels: {
            const PixelPlace at = locate_pixel(t, ref.index);
            const ScanlineRecord& sl = t.scanlines[at.scanline];
            draw_triangle(c, v, t, sl.triangle, okabe_ito::blue, 1.0, nullptr, false, false);
            // The scanline with a and b where the triangle is large enough to tell them apart.
            const TriangleRecord& tri = t.triangles[sl.triangle];
            float x0 = 1e30f, x1 = -1e30f;
            for (std::uint32_t k : tri.v)
                x0 = std::min(x0, t.vertices[k].x), x1 = std::max(x1, t.vertices[k].x);
            if ((x1 - x0) * v.s > 90) draw_scanline(c, v, t, sl, numbers);
            draw_pixel_mark(c, v, at.x, at.y,
                            "<b><i>P</i></b> " + math("(" + std::to_string(at.x) + ", " +
                                                      std::to_string(at.y) + ")"));
            break;
        }
        case RecordKind::Scanlines: {
            const ScanlineRecord& sl = t.scanlines[ref.index];
            // A question's slide names the vertices only: the crossed edges would tell which
            // one is vertex 1.
            draw_triangle(c, v, t, sl.triangle, okabe_ito::blue, 1.2, numbers ? &sl : nullptr,
                          numbers, true);
            draw_scanline(c, v, t, sl, numbers);
            break;
        }
        case RecordKind::Triangles:
            draw_triangle(c, v, t, ref.index, okabe_ito::blue, 1.8, nullptr, false, true);
            break;
        case RecordKind::Objects: {
            const ObjectRecord& ob = t.objects[ref.index];
            const bool few = ob.triangle_count <= 4;
            for (std::uint32_t k = ob.first_triangle; k < ob.first_triangle + ob.triangle_count;
                 ++k)
                if (TriangleOutcome(t.triangles[k].outcome) == TriangleOutcome::Drawn)
                    draw_triangle(c, v, t, k, okabe_ito::blue, few ? 1.6 : 0.7, nullptr, false,
                                  few);
            break;
        }
        case RecordKind::Vertices: {
            const VertexRecord& vr = t.vertices[ref.index];
            // The faces around the vertex: the drawn triangles of its object that use it.
            for (std::uint32_t k = 0; k < t.triangles.size(); ++k) {
                const TriangleRecord& tr = t.triangles[k];
                if (tr.object != vr.object || TriangleOutcome(tr.outcome) != TriangleOutcome::Drawn)
                    continue;
                bool uses = false;
                for (std::uint32_t q : tr.v) uses = uses || t.vertices[q].vertex == vr.vertex;
                if (uses) draw_triangle(c, v, t, k, okabe_ito::blue, 1.2, nullptr, false, false);
            }
            const double X = v.X(vr.x), Y = v.Y(vr.y);
            c.circle(X, Y, 5.5, &okabe_ito::vermillion, &kWhite, 1.5);
            std::string name = "<b>" + escape(vertex_id(t, ref.index)) + "</b>";
            if (numbers && vr.lighting != kNone) name += "  " + math("I = " + rgb_text(vr.I));
            label(c, name, X, Y - 9, {0.5, 1}, 10);
            break;
        }
        default:
            break;
    }
}

// The picture of a step in box b: what the step shows (the render with its target marked,
// the three shadings, the row profile, the Monte Carlo estimate beside the local model).
// Returns the y below it.
double draw_picture(Canvas& c, const StepData& s, const ls::Rendered& r,
                    std::optional<RecordRef> mark, bool numbers, Box b, int row) {
    const double note = 9;
    if (s.show == ls::Show::Comparison && !s.comparison.empty()) {
        const double gap = 8, w = (b.w - 2 * gap) / 3;
        const double th = c.measure("Ag", note).h * 2 + 4;
        double below = b.y;
        for (std::size_t k = 0; k < s.comparison.size(); ++k) {
            const Shaded& sh = s.comparison[k];
            const Box cell{b.x + double(k) * (w + gap), b.y, w, b.h - th};
            const View v = draw_image(c, sh.image, cell);
            const std::string count =
                numbers
                    ? "\n" +
                          escape(c.tr(
                              std::to_string(sh.stats.lighting_evaluations) + " lightings",
                              "照明計算 " + std::to_string(sh.stats.lighting_evaluations) + " 回"))
                    : std::string();
            const Box t =
                c.text("<b>" + escape(mode_name(sh.mode)) + "</b>" + count, cell.x + w / 2,
                       v.bottom() + 4, {0.5, 0}, note, kInk, Face::Text, w);
            below = std::max(below, t.y + t.h);
        }
        return below;
    }
    if (s.show == ls::Show::PathTrace && s.path_samples > 0) {
        const double gap = 6, th = c.measure("Ag", note).h + 4;
        const double h = (b.h - 3 * th - gap) / 2;  // and the line naming the target
        const Image* images[2] = {&r.image, &s.path_traced};
        double below = b.y;
        const std::string names[2] = {
            c.tr("the local model", "局所照明モデル"),
            c.tr("the rendering equation (" + std::to_string(s.path_samples) + " paths/pixel)",
                 "レンダリング方程式（画素あたり " + std::to_string(s.path_samples) + " 経路）")};
        for (int k = 0; k < 2; ++k) {
            const Box cell{b.x, below + (k ? gap : 0), b.w, h};
            const View v = draw_image(c, *images[k], cell);
            if (k == 0 && mark) draw_target(c, v, r.trace, *mark, numbers);
            const Box t = c.text(escape(names[k]), cell.x + b.w / 2, v.bottom() + 2, {0.5, 0}, note,
                                 kInk, Face::Text, b.w);
            below = std::max(below, t.y + t.h);
        }
        return below;
    }
    if (s.show == ls::Show::RowProfile && row >= 0 && row < r.image.height) {
        const Box top{b.x, b.y, b.w, b.h * 0.58};
        const View v = draw_image(c, r.image, top);
        const double yr = v.Y(row + 0.5);
        marked_line(c, v.X(0), yr, v.X(r.image.width), yr, okabe_ito::vermillion, 1.2, {5, 3});
        // I_p along the row: the mean of r, g, b of the drawn pixels.
        // Under the image, column for column.
        const Box plot{v.X(0), v.bottom() + 10, v.X(r.image.width) - v.X(0),
                       b.y + b.h - v.bottom() - 30};
        c.line(plot.x, plot.y + plot.h, plot.x + plot.w, plot.y + plot.h, kGrey, 0.8);
        c.line(plot.x, plot.y, plot.x, plot.y + plot.h, kGrey, 0.8);
        c.text("1", plot.x - 4, plot.y, {1, 0.5}, 8, kGrey);
        c.text("0", plot.x - 4, plot.y + plot.h, {1, 0.5}, 8, kGrey);
        std::vector<double> xy;
        const int w = r.image.width;
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(row) * std::size_t(w) + std::size_t(x);
            if (!std::isfinite(r.image.depth[i])) continue;
            const glm::vec3 col = r.image.color[i];
            const double m = std::clamp(double(col.x + col.y + col.z) / 3.0, 0.0, 1.0);
            xy.push_back(v.X(x + 0.5));
            xy.push_back(plot.y + plot.h * (1 - m));
        }
        c.polyline(xy, okabe_ito::blue, 1.4);
        c.text(math("I_p") + " " +
                   escape(c.tr("along row y = " + std::to_string(row) + " (mean of r, g, b)",
                               "行 y = " + std::to_string(row) + " に沿って（r, g, b の平均）")),
               plot.x + plot.w, plot.y + plot.h + 3, {1, 0}, 8.5, kGrey);
        return plot.y + plot.h + 14;
    }
    // Room below for x_a and x_b, then the line naming the target.
    const double th = 2 * c.measure("Ag", note).h + 6;
    const View v = draw_image(c, r.image, {b.x, b.y, b.w, b.h - th});
    if (mark) draw_target(c, v, r.trace, *mark, numbers);
    return v.bottom() + c.measure("Ag", note).h + 4;
}

// ------------------------------------------------------------------------------------------
// The slides
// ------------------------------------------------------------------------------------------

std::string command(const LessonData& d, std::size_t k) {
    return "shadelab lesson show " + shown_path(d.label) + " --step " + std::to_string(k + 1);
}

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
        c.text(escape(to_string(*step.target)) + " · " + escape(mode_name(mode_of(s.state))),
               pic.x + pic.w / 2, below, {0.5, 0}, 8.5, kGrey, Face::Text, pic.w);

    double y = col.y;
    if (!answer) y = paragraph(c, step.narration, col.x, y, col.w, 12.5) + 10;
    const std::string more = command(d, k);
    if (kind == SlideKind::Step) {
        if (s.target && s.show != ls::Show::Comparison && s.show != ls::Show::RowProfile) {
            const std::vector<std::string> lines =
                ls::derivation_text(r, *s.target, lang_of(c.language()));
            derivation(c, lines, {col.x, y, col.w, col.y + col.h - y}, more);
        } else if (s.show == ls::Show::Comparison) {
            std::string list;
            for (const Shaded& sh : s.comparison)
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
    if (question) {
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
                : c.tr("a pixel x, y, within " + std::to_string(int(q.question.tolerance)) +
                           " pixels",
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
        return;
    }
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
        const ls::Slip& sl = q.slips[i];
        slips += (i ? "\n" : "") +
                 mixed(c.language() == Language::English ? sl.name.en : sl.name.ja) + ": " +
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

}  // namespace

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
        s.show = step.show.value_or(step.target ? ls::Show::Derivation : ls::Show::Image);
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
        if (s.show == ls::Show::Comparison)
            for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
                RenderOptions o = s.state.options;
                o.shading = m;
                Shaded sh;
                sh.mode = m;
                sh.stats = render(s.state.scene, o, sh.image);
                s.comparison.push_back(std::move(sh));
            }
        if (s.show == ls::Show::PathTrace) {
            PathTraceOptions o;
            o.width = s.rendered.image.width;
            o.height = s.rendered.image.height;
            o.shadows = s.state.options.shadows;
            PathTracer tracer(s.state.scene, o);
            s.path_samples = 16;
            tracer.add_samples(s.path_samples);
            s.path_traced = tracer.image();
        }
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
