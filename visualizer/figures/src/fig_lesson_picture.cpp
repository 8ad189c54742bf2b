// The picture of a lesson's step: the render with the step's target marked (the pixel, the
// scanline with a, b and x_a, x_b, the triangle's edges, the vertex and its faces).
#include <algorithm>
#include <cmath>

#include "fig_lesson.h"

namespace shadelab::figures::slides {

View draw_image(Canvas& c, const Image& im, Box b) {
    const double s = std::min(b.w / im.width, b.h / im.height);
    View v{b.x + (b.w - im.width * s) / 2, b.y, s, im.width, im.height};
    c.image(to_rgb(im), im.width, im.height, v.ox, v.oy, im.width * v.s, im.height * v.s, true);
    c.rect(v.ox, v.oy, im.width * v.s, im.height * v.s, nullptr, &kGrey, 0.6);
    return v;
}

// A line that shows on dark and light pixels alike: white under, the colour over.
void marked_line(Canvas& c, double x0, double y0, double x1, double y1, Rgb col, double w,
                 std::vector<double> dash) {
    c.line(x0, y0, x1, y1, kWhite, w + 1.6, dash);
    c.line(x0, y0, x1, y1, col, w, std::move(dash));
}

namespace {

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

}  // namespace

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

double draw_marked_image(Canvas& c, const ls::Rendered& r, std::optional<RecordRef> mark,
                         bool numbers, Box b) {
    const double note = 9;
    // Room below for x_a and x_b, then the line naming the target.
    const double th = 2 * c.measure("Ag", note).h + 6;
    const View v = draw_image(c, r.image, {b.x, b.y, b.w, b.h - th});
    if (mark) draw_target(c, v, r.trace, *mark, numbers);
    return v.bottom() + c.measure("Ag", note).h + 4;
}

}  // namespace shadelab::figures::slides
