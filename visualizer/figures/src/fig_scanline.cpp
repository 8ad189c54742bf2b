// Figure 1, scanline interpolation (§4.4.2 step 3): the triangle in screen space with its
// vertices numbered as on the chosen scanline, the scanline through P, the crossings a and b,
// every y, x and I of the formulas, the formulas with the recorded numbers (derivation.h),
// and optionally the pixel grid with the pixels written so far. Also the step sequences.
#include <algorithm>
#include <cmath>

#include "figures_internal.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"

namespace shadelab::figures {

namespace {

struct ScanlineData {
    SceneInput in;
    Traced traced;
    std::vector<std::uint32_t> parts;  // the triangle's records (clip parts) with scanlines
    std::uint32_t object = 0, triangle = 0;
    bool formulas = true, grid = false;
    // The frames: (scanline record, pixel record or kNone); one unless a step sequence.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> frames;
};

std::string num(float v, int precision) {
    return format_number(v, precision);
}

std::string rows_text(const Trace& t, const std::vector<std::uint32_t>& parts) {
    int lo = 1 << 30, hi = -1;
    for (std::uint32_t p : parts) {
        const TriangleRecord& tr = t.triangles[p];
        if (tr.scanline_count == 0) continue;
        lo = std::min(lo, int(t.scanlines[tr.first_scanline].y));
        hi = std::max(hi, int(t.scanlines[tr.first_scanline + tr.scanline_count - 1].y));
    }
    if (hi < 0) return "none";
    return std::to_string(lo) + " to " + std::to_string(hi);
}

std::optional<std::uint32_t> find_scanline(const Trace& t, const std::vector<std::uint32_t>& parts,
                                           int y) {
    for (std::uint32_t p : parts)
        if (auto s = seek_scanline(t, p, y)) return s;
    return std::nullopt;
}

// The derivation line of formula f among lines (the one the figure prints).
const DerivationLine* find_line(const std::vector<DerivationLine>& lines, Formula f) {
    for (const DerivationLine& l : lines)
        if (l.formula == f) return &l;
    return nullptr;
}

// A formula as stacked lines of markup: "I_a = symbolic", "= step", …, "= value".
// compact: only the last substitution (the weights) with the value.
std::vector<std::string> formula_markup(const DerivationLine& l, bool compact) {
    std::vector<std::string> out;
    out.push_back(math(l.name + " = " + l.symbolic));
    for (std::size_t k = compact && !l.steps.empty() ? l.steps.size() - 1 : 0; k < l.steps.size();
         ++k) {
        std::string s = "= " + l.steps[k];
        if (k + 1 == l.steps.size() && !l.value.empty()) s += " = " + l.value;
        out.push_back(math(s));
    }
    return out;
}

void draw_state(Canvas& c, const ScanlineData& d, std::uint32_t s, std::uint32_t pixel, int step,
                int frames) {
    const Trace& t = d.traced.trace;
    const ScanlineRecord& sl = t.scanlines[s];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const ShadingMode mode = ShadingMode(tri.shading);
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const float yp = y_p(sl);
    std::string caption = c.note("scene ", "シーン ") + escape(d.in.name) + " · " +
                          c.note("object ", "物体 ") + std::to_string(d.object) + ", " +
                          c.note("triangle ", "三角形 ") + std::to_string(d.triangle) + ", " +
                          c.note("row ", "行 ") + std::to_string(sl.y);
    if (pixel != kNone)
        caption += ", " + c.note("pixel ", "画素 ") + std::to_string(locate_pixel(t, pixel).x);
    caption += " · " + std::string(to_string(mode)) + " · " +
               c.note("every number is a record of the render's trace",
                      "数値はすべてレンダリングのトレースの記録");
    if (frames > 1)
        caption += " · " + c.note("step ", "ステップ ") + std::to_string(step + 1) + "/" +
                   std::to_string(frames);
    const Box box = frame(c, "Scanline interpolation: I_a, I_b and I_p",
                          "走査線補間: I_a, I_b と I_p", caption);

    // Layout: the diagram left (or top), the formulas right (or below).
    const bool wide = c.width() / c.height() > 1.5;
    Box diagram = box, formulas = box;
    if (d.formulas) {
        if (wide) {
            diagram.w = box.w * 0.56;
            formulas.x = box.x + diagram.w + 14;
            formulas.w = box.w - diagram.w - 14;
        } else {
            diagram.h = box.h * 0.64;
            formulas.y = box.y + diagram.h + 8;
            formulas.h = box.h - diagram.h - 8;
        }
    }

    // The labels attached to points of the triangle, measured first so that the scale can
    // leave room for every one of them inside the diagram.
    const VertexRecord& r1 = t.vertices[role[0]];
    const VertexRecord& r2 = t.vertices[role[1]];
    const VertexRecord& r3 = t.vertices[role[2]];
    const VertexRecord* rv[3] = {&r1, &r2, &r3};
    const bool gouraud = mode != ShadingMode::Phong;
    const std::string Iname = gouraud ? "I" : "N";
    const bool has_p = pixel != kNone;
    const float xp = has_p ? float(locate_pixel(t, pixel).x) + 0.5f : 0.0f;
    struct Label {
        double sx, sy;  // the point, screen space
        double dx, dy;  // offset, design units
        Anchor a;
        std::string markup;
        double size;
        Rgb col;
        Box m;
    };
    std::vector<Label> labels;
    const double lsize = wide ? 10 : 8.5;
    const double cx = (r1.x + r2.x + r3.x) / 3.0, cy = (r1.y + r2.y + r3.y) / 3.0;
    for (int k = 0; k < 3; ++k) {
        const VertexRecord& r = *rv[k];
        double dx = r.x - cx, dy = r.y - cy;
        const double len = std::max(1e-6, std::hypot(dx, dy));
        dx /= len, dy /= len;
        // Above or below the vertex (the room taken grows with the drawing), beside it only
        // when it lies far to one side of the centre.
        Anchor a{0.5, dy < 0 ? 1.0 : 0.0};
        double ox = 0, oy = dy < 0 ? -12 : 12;
        if (std::abs(dx) > 0.9) a = {dx < 0 ? 1.0 : 0.0, 0.5}, ox = dx < 0 ? -13 : 13, oy = 0;
        // A triple goes on a second line, so that the label stays narrow.
        const std::string value = gouraud ? rgb_text(r.I) : format_rgb(r.N, 3);
        const std::string name = (gouraud ? "I_" : "N_") + std::to_string(k + 1) + " =";
        const std::string sep = value.size() > 8 ? "\n" : " ";
        labels.push_back({r.x, r.y, ox, oy, a, math(name) + sep + math(value), lsize, kInk, {}});
    }
    const bool a_left = sl.x_a < sl.x_b;
    const double out_a = a_left ? -6 : 6, out_b = -out_a;
    // Near the top vertex the values go below the scanline (clear of I_1), else above.
    const float ytop = std::min({r1.y, r2.y, r3.y}), ybottom = std::max({r1.y, r2.y, r3.y});
    const bool below = yp - ytop < (ybottom - ytop) / 2;
    const double ab_dy = below ? 20 : -6, ab_ay = below ? 0 : 1, p_dy = below ? 50 : 23;
    labels.push_back(
        {sl.x_a,
         yp,
         out_a,
         ab_dy,
         {a_left ? (below ? 1.0 : 0.7) : (below ? 0.0 : 0.3), ab_ay},
         math(Iname + "_a =") + (rgb_text(sl.I_a).size() > 8 ? "\n" : " ") + math(rgb_text(sl.I_a)),
         lsize,
         okabe_ito::blue,
         {}});
    labels.push_back(
        {sl.x_b,
         yp,
         out_b,
         ab_dy,
         {a_left ? (below ? 0.0 : 0.3) : (below ? 1.0 : 0.7), ab_ay},
         math(Iname + "_b =") + (rgb_text(sl.I_b).size() > 8 ? "\n" : " ") + math(rgb_text(sl.I_b)),
         lsize,
         okabe_ito::blue,
         {}});
    labels.push_back({sl.x_a,
                      yp,
                      out_a,
                      3,
                      {a_left ? 1.0 : 0.0, 0},
                      "<b><i>a</i></b>",
                      12,
                      okabe_ito::blue,
                      {}});
    labels.push_back({sl.x_b,
                      yp,
                      out_b,
                      3,
                      {a_left ? 0.0 : 1.0, 0},
                      "<b><i>b</i></b>",
                      12,
                      okabe_ito::blue,
                      {}});
    if (has_p) {
        labels.push_back({xp, yp, 0, 7, {0.5, 0}, "<b><i>P</i></b>", 12, kInk, {}});
        labels.push_back({xp,
                          yp,
                          0,
                          p_dy,
                          {0.5, 0},
                          math("I_p = " + rgb_text(t.pixels[pixel].I_p)),
                          lsize,
                          kInk,
                          {}});
    }
    for (Label& l : labels) l.m = c.measure(l.markup, l.size, Face::Math);

    // Screen space → diagram: one scale, the largest at which the grid and every label fit
    // between the y axis' labels (left) and the x axis' labels (below).
    const VertexRecord* v[3] = {&t.vertices[tri.v[0]], &t.vertices[tri.v[1]],
                                &t.vertices[tri.v[2]]};
    float x0 = v[0]->x, x1 = v[0]->x, y0 = v[0]->y, y1 = v[0]->y;
    for (const VertexRecord* p : v) {
        x0 = std::min(x0, p->x), x1 = std::max(x1, p->x);
        y0 = std::min(y0, p->y), y1 = std::max(y1, p->y);
    }
    const double left_room = 70, bottom_room = 40, top_room = 4;
    const double gx0 = std::floor(x0) - 1, gx1 = std::ceil(x1) + 1;
    const double gy0 = std::floor(y0) - 1, gy1 = std::ceil(y1) + 1;
    const double avail_x = diagram.x + left_room, avail_w = diagram.w - left_room;
    const double avail_y = diagram.y + top_room, avail_h = diagram.h - top_room - bottom_room;
    auto extent = [&](double k, bool horizontal, double& lo) {
        double a = 0, b = horizontal ? k * (gx1 - gx0) : k * (gy1 - gy0);
        for (const Label& l : labels) {
            const double at = horizontal ? k * (l.sx - gx0) + l.dx - l.a.x * l.m.w
                                         : k * (l.sy - gy0) + l.dy - l.a.y * l.m.h;
            a = std::min(a, at);
            b = std::max(b, at + (horizontal ? l.m.w : l.m.h));
        }
        lo = a;
        return b - a;
    };
    double s_lo = 0, s_hi = std::max(avail_w / (gx1 - gx0), avail_h / (gy1 - gy0));
    for (int it = 0; it < 40; ++it) {
        const double k = (s_lo + s_hi) / 2;
        double lo;
        const bool fits = extent(k, true, lo) <= avail_w && extent(k, false, lo) <= avail_h;
        (fits ? s_lo : s_hi) = k;
    }
    const double scale = s_lo;
    double lo_x, lo_y;
    const double ew = extent(scale, true, lo_x), eh = extent(scale, false, lo_y);
    const double ox = avail_x - lo_x + (avail_w - ew) / 2;
    const double oy = avail_y - lo_y + (avail_h - eh) / 2;
    auto X = [&](double x) { return ox + (x - gx0) * scale; };
    auto Y = [&](double y) { return oy + (y - gy0) * scale; };

    // The pixel grid and the pixels written so far (this triangle's records up to `cut`).
    if (d.grid) {
        const std::uint32_t cut = pixel != kNone ? pixel : sl.first_pixel + sl.pixel_count - 1;
        for (std::uint32_t part : d.parts) {
            const TriangleRecord& tr = t.triangles[part];
            for (std::uint32_t k = tr.first_scanline; k < tr.first_scanline + tr.scanline_count;
                 ++k) {
                const ScanlineRecord& r = t.scanlines[k];
                for (std::uint32_t i = 0; i < r.pixel_count; ++i) {
                    const std::uint32_t pr = r.first_pixel + i;
                    if (pr > cut || !(t.pixels[pr].flags & PixelDepthPass)) continue;
                    const Rgb fill = to_colour(t.pixels[pr].I_p);
                    c.rect(X(r.first_x + i), Y(r.y), scale, scale, &fill, nullptr, 0, 0.9);
                }
            }
        }
        for (double gx = gx0; gx <= gx1 + 1e-9; gx += 1)
            c.line(X(gx), Y(gy0), X(gx), Y(gy1), kLight, 0.5);
        for (double gy = gy0; gy <= gy1 + 1e-9; gy += 1)
            c.line(X(gx0), Y(gy), X(gx1), Y(gy), kLight, 0.5);
    }

    // The triangle; edges 1–2 and 1–3 (crossed by the scanline) in the palette's blue.
    const Rgb tint{0.93, 0.95, 0.98};
    c.polygon({X(v[0]->x), Y(v[0]->y), X(v[1]->x), Y(v[1]->y), X(v[2]->x), Y(v[2]->y)},
              d.grid ? nullptr : &tint, &kInk, 1.6);
    c.line(X(r1.x), Y(r1.y), X(r2.x), Y(r2.y), okabe_ito::blue, 2.4);
    c.line(X(r1.x), Y(r1.y), X(r3.x), Y(r3.y), okabe_ito::blue, 2.4);

    // The y axis at the left: y_1, y_2, y_3 and y_p, labels spread apart.
    const double axis_x = diagram.x + left_room - 8;
    c.line(axis_x, Y(gy0), axis_x, Y(gy1), kGrey, 0.8);
    const float ys[4] = {r1.y, r2.y, r3.y, yp};
    const std::string ynames[4] = {"y_1", "y_2", "y_3", "y_p"};
    std::vector<double> yat;
    for (float y : ys) yat.push_back(Y(y));
    const std::vector<double> ylab =
        spread(yat, 13, diagram.y + 6, diagram.y + diagram.h - bottom_room);
    for (std::size_t k = 0; k < 4; ++k) {
        const Rgb col = k == 3 ? okabe_ito::vermillion : kGrey;
        if (k < 3) c.line(axis_x, yat[k], X(rv[k]->x), yat[k], kGrey, 0.6, {2, 2});
        c.line(axis_x - 3, yat[k], axis_x, yat[k], col, 1);
        if (std::abs(ylab[k] - yat[k]) > 0.5)
            c.line(axis_x - 3, yat[k], axis_x - 6, ylab[k], kGrey, 0.5);
        c.text(math(ynames[k] + " = " + num(ys[k], k == 3 ? 1 : 2)), axis_x - 7, ylab[k], {1, 0.5},
               10, k == 3 ? okabe_ito::vermillion : kInk, Face::Math);
    }

    // The scanline y = y_p across the diagram.
    c.line(X(gx0), Y(yp), X(gx1), Y(yp), okabe_ito::vermillion, 1.4, {5, 3});

    // The x axis below: x_a and x_b on one row (spread apart), x_p on a second.
    double axis_y = Y(gy1);
    for (const Label& l : labels) axis_y = std::max(axis_y, Y(l.sy) + l.dy + (1 - l.a.y) * l.m.h);
    axis_y += 6;
    c.line(X(gx0), axis_y, X(gx1), axis_y, kGrey, 0.8);
    {
        const std::string xa = math("x_a = " + num(sl.x_a, 2)),
                          xb = math("x_b = " + num(sl.x_b, 2));
        const double wa = c.measure(xa, 10, Face::Math).w, wb = c.measure(xb, 10, Face::Math).w;
        const std::vector<double> at = spread({X(sl.x_a), X(sl.x_b)}, (wa + wb) / 2 + 8,
                                              diagram.x + wa / 2, diagram.x + diagram.w - wb / 2);
        c.line(X(sl.x_a), Y(yp), X(sl.x_a), axis_y + 3, kGrey, 0.6, {2, 2});
        c.line(X(sl.x_b), Y(yp), X(sl.x_b), axis_y + 3, kGrey, 0.6, {2, 2});
        c.text(xa, at[0], axis_y + 5, {0.5, 0}, 10, kInk, Face::Math, 0, true);
        c.text(xb, at[1], axis_y + 5, {0.5, 0}, 10, kInk, Face::Math, 0, true);
        if (has_p) {
            c.line(X(xp), Y(yp), X(xp), axis_y + 17, kGrey, 0.6, {2, 2});
            c.text(math("x_p = " + num(xp, 1)), X(xp), axis_y + 19, {0.5, 0}, 10, kInk, Face::Math,
                   0, true);
        }
    }

    // The vertices with their role, the points a, b and P, and the labels placed above.
    for (int k = 0; k < 3; ++k) {
        c.circle(X(rv[k]->x), Y(rv[k]->y), 9, &kWhite, &kInk, 1.4);
        c.text("<b>" + std::to_string(k + 1) + "</b>", X(rv[k]->x), Y(rv[k]->y), {0.5, 0.5}, 10.5,
               kInk);
    }
    c.circle(X(sl.x_a), Y(yp), 4, &okabe_ito::blue, &kWhite, 1);
    c.circle(X(sl.x_b), Y(yp), 4, &okabe_ito::blue, &kWhite, 1);
    if (has_p) {
        const Rgb fill = to_colour(t.pixels[pixel].I_p);
        c.circle(X(xp), Y(yp), 5.5, &fill, &kInk, 1.4);
    }
    for (const Label& l : labels)
        c.text(l.markup, X(l.sx) + l.dx, Y(l.sy) + l.dy, l.a, l.size, l.col, Face::Math, 0, true);

    if (!d.formulas) return;
    // The formulas with the recorded numbers, as the derivations write them.
    DerivationOptions o;
    o.local_model = false;
    const std::vector<DerivationLine> lines = derive_scanline_lines(t, s, o);
    std::vector<const DerivationLine*> shown;
    if (gouraud && mode != ShadingMode::Flat) {
        shown = {find_line(lines, Formula::EdgeA), find_line(lines, Formula::EdgeB)};
    } else if (!gouraud) {
        shown = {find_line(lines, Formula::EdgeNa), find_line(lines, Formula::EdgeNb)};
    } else {
        shown = {find_line(lines, Formula::EdgeXa), find_line(lines, Formula::EdgeXb)};
    }
    std::vector<DerivationLine> pixel_lines;
    if (has_p) {
        pixel_lines = derive_pixel_lines(t, pixel, o);
        shown.push_back(find_line(pixel_lines, gouraud ? Formula::Span : Formula::NormalSpan));
    }
    double y = formulas.y + 4;
    const double size = wide ? 9.5 : 8.5;
    for (const DerivationLine* l : shown) {
        if (!l) continue;
        const std::vector<std::string> ml = formula_markup(*l, !wide);
        for (std::size_t k = 0; k < ml.size(); ++k) {
            const double indent = k == 0 ? 0 : 16;
            const Box b = c.text(ml[k], formulas.x + indent, y, {}, k == 0 ? size + 1 : size,
                                 k == 0 ? okabe_ito::blue : kInk, Face::Math, formulas.w - indent);
            y += b.h + 1;
        }
        y += 8;
    }
}

}  // namespace

Drawing prepare_scanline(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<ScanlineData>();
    d->in = in;
    d->formulas = r.formulas;
    d->grid = r.grid || r.steps.has_value();
    const Scene& scene = in.scene;
    d->object = r.selection.object.value_or(0);
    if (d->object >= scene.objects.size())
        throw InputError(ErrorCode::BadReference, in.label,
                         "no object " + std::to_string(d->object) + ": the scene has " +
                             std::to_string(scene.objects.size()) + " objects");
    const Mesh& mesh = scene.objects[d->object].mesh;
    d->triangle = r.selection.triangle.value_or(0);
    if (d->triangle >= mesh.triangles.size())
        throw InputError(ErrorCode::BadReference, in.label,
                         "no triangle " + std::to_string(d->triangle) + " in object " +
                             std::to_string(d->object) + " ('" + scene.objects[d->object].name +
                             "'): it has " + std::to_string(mesh.triangles.size()) +
                             " triangles (0 to " + std::to_string(mesh.triangles.size() - 1) + ")");
    TraceOptions to;
    to.object = d->object;
    to.triangle = d->triangle;
    RenderOptions ro;
    d->traced = render_traced(scene, ro, to);
    const Trace& t = d->traced.trace;
    for (std::uint32_t k = 0; k < t.triangles.size(); ++k) {
        const TriangleRecord& tr = t.triangles[k];
        if (tr.object == d->object && tr.triangle == d->triangle &&
            TriangleOutcome(tr.outcome) == TriangleOutcome::Drawn && tr.scanline_count > 0)
            d->parts.push_back(k);
    }
    const std::string which =
        "triangle " + std::to_string(d->triangle) + " of object " + std::to_string(d->object);
    if (d->parts.empty())
        throw InputError(ErrorCode::BadReference, in.label,
                         which +
                             " covers no pixel centre in the image (zero area, behind the "
                             "camera, off screen or hidden): it has no scanline to draw");
    // Default scanline: the middle one of the triangle's rows.
    int row;
    if (r.selection.scanline) {
        row = *r.selection.scanline;
    } else {
        const TriangleRecord& first = t.triangles[d->parts.front()];
        const TriangleRecord& last = t.triangles[d->parts.back()];
        const int lo = t.scanlines[first.first_scanline].y;
        const int hi = t.scanlines[last.first_scanline + last.scanline_count - 1].y;
        row = (lo + hi) / 2;
    }
    const auto s = find_scanline(t, d->parts, row);
    if (!s)
        throw InputError(ErrorCode::BadReference, in.label,
                         which + " has no scanline " + std::to_string(row) +
                             ": its scanlines are rows " + rows_text(t, d->parts));
    const ScanlineRecord& sl = t.scanlines[*s];
    auto pixel_of = [&](std::uint32_t scan, int x) -> std::uint32_t {
        const ScanlineRecord& q = t.scanlines[scan];
        if (x < q.first_x || x >= q.first_x + q.pixel_count) return kNone;
        return q.first_pixel + std::uint32_t(x - q.first_x);
    };
    auto span_text = [&](const ScanlineRecord& q) {
        return q.pixel_count == 0 ? std::string("no pixels")
                                  : "columns " + std::to_string(q.first_x) + " to " +
                                        std::to_string(q.first_x + q.pixel_count - 1);
    };
    if (r.steps && r.steps->pixels) {
        // The pixels of the chosen scanline, one frame each.
        if (sl.pixel_count == 0)
            throw InputError(ErrorCode::BadReference, in.label,
                             "scanline " + std::to_string(row) + " of " + which + " has no pixels");
        const int first = r.steps->first.value_or(sl.first_x);
        const int last = r.steps->last.value_or(sl.first_x + sl.pixel_count - 1);
        for (int x = first; x <= last; ++x) {
            const std::uint32_t p = pixel_of(*s, x);
            if (p == kNone)
                throw InputError(ErrorCode::BadReference, in.label,
                                 "scanline " + std::to_string(row) + " of " + which +
                                     " has no pixel " + std::to_string(x) + ": its span is " +
                                     span_text(sl));
            d->frames.push_back({*s, p});
        }
    } else if (r.steps) {
        // The scanline sweep: rows first..last, each with its span written.
        const TriangleRecord& f = t.triangles[d->parts.front()];
        const TriangleRecord& l = t.triangles[d->parts.back()];
        const int first = r.steps->first.value_or(t.scanlines[f.first_scanline].y);
        const int last =
            r.steps->last.value_or(t.scanlines[l.first_scanline + l.scanline_count - 1].y);
        for (int y = first; y <= last; ++y) {
            const auto q = find_scanline(t, d->parts, y);
            if (!q)
                throw InputError(ErrorCode::BadReference, in.label,
                                 which + " has no scanline " + std::to_string(y) +
                                     ": its scanlines are rows " + rows_text(t, d->parts));
            d->frames.push_back({*q, kNone});
        }
    } else {
        const int x = r.selection.pixel.value_or(sl.first_x + sl.pixel_count / 2);
        std::uint32_t p = pixel_of(*s, x);
        if (p == kNone && (r.selection.pixel || sl.pixel_count > 0))
            throw InputError(ErrorCode::BadReference, in.label,
                             "scanline " + std::to_string(row) + " of " + which + " has no pixel " +
                                 std::to_string(x) + ": its span is " + span_text(sl));
        d->frames.push_back({*s, p});
    }
    if (d->frames.size() > 2000)
        throw InputError(ErrorCode::LimitExceeded, "--steps",
                         std::to_string(d->frames.size()) + " steps: at most 2000");
    Drawing out;
    out.pages = int(d->frames.size());
    out.draw = [d](Canvas& c, int k) {
        const auto [scan, pix] = d->frames[std::size_t(k)];
        draw_state(c, *d, scan, pix, k, int(d->frames.size()));
    };
    return out;
}

}  // namespace shadelab::figures
