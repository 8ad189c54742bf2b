// Geometry conformance, the way rasterizer conformance suites test it: the fill rule on
// vertices exactly on pixel centres and 1/16 px around them, shared diagonals, fans of thin
// triangles, rotated grids and screen-covering quads, and a property test over random meshes
// (degenerate, needles, slivers, huge coordinates, off screen, across the near plane, both
// windings). Coverage is counted from a full trace: every pixel record is one hit, whether
// its depth test passed or not.
//
// The expected coverage comes from an oracle of its own, in double precision: edge functions
// with the top-left tie rule, evaluated on the screen positions the trace records for the
// vertices. The rasterizer computes its scanline crossings in single precision, so where a
// pixel centre lies within `tol` of the footprint's outline the two may rightly disagree;
// those centres are excluded from the inside/outside comparison and counted as ambiguous
// (they must still be hit at most once). Only cases whose float arithmetic is exact (checked
// by construction, see each case) use tol = 0, where every tie must follow the rule exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "shadelab/error.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

#include "scenes.h"

using namespace shadelab;
using namespace shadelab::test;

namespace {

constexpr double kPi = std::numbers::pi;

// --- counting ---------------------------------------------------------------------------------

// One render with a full trace: the hits per pixel (row-major) and the mesh triangle of
// each hit's scanline.
struct Run {
    Trace trace;
    Image image;
    RenderStats stats;
    std::vector<int> hits;
};

void count_hits(Run& r) {
    const int W = r.image.width, H = r.image.height;
    r.hits.assign(std::size_t(W) * std::size_t(H), 0);
    for (const ScanlineRecord& s : r.trace.scanlines)
        for (int k = 0; k < s.pixel_count; ++k)
            ++r.hits[std::size_t(s.y) * std::size_t(W) + std::size_t(s.first_x + k)];
}

Run run(const Scene& s, const RenderOptions& o = {}) {
    Run r;
    TraceRecorder rec(r.trace);
    r.stats = render(s, o, r.image, rec);
    count_hits(r);
    return r;
}

// Hits per pixel of the mesh triangle `t` only (all its clip parts).
std::vector<int> hits_of_triangle(const Run& r, std::uint32_t t) {
    const int W = r.image.width;
    std::vector<int> h(r.hits.size(), 0);
    for (const ScanlineRecord& s : r.trace.scanlines) {
        if (r.trace.triangles[s.triangle].triangle != t) continue;
        for (int k = 0; k < s.pixel_count; ++k)
            ++h[std::size_t(s.y) * std::size_t(W) + std::size_t(s.first_x + k)];
    }
    return h;
}

// --- no NaN, no inf ----------------------------------------------------------------------------

bool fin(float v) {
    return std::isfinite(v);
}
bool fin(glm::vec3 v) {
    return fin(v.x) && fin(v.y) && fin(v.z);
}

// The first non-finite number in the image's colours or the trace's pixels, scanlines,
// vertices, lightings and light terms, or "" when there is none.
std::string first_non_finite(const Run& r) {
    std::ostringstream out;
    for (std::size_t i = 0; i < r.image.color.size(); ++i)
        if (!fin(r.image.color[i])) return (out << "image colour " << i, out.str());
    for (std::size_t i = 0; i < r.trace.pixels.size(); ++i) {
        const PixelRecord& p = r.trace.pixels[i];
        if (!fin(p.z_p) || !fin(p.I_p)) return (out << "pixel record " << i, out.str());
    }
    for (std::size_t i = 0; i < r.trace.scanlines.size(); ++i) {
        const ScanlineRecord& s = r.trace.scanlines[i];
        const float f[] = {s.w_a1, s.w_a2, s.w_b1, s.w_b3,  s.x_a,
                           s.x_b,  s.z_a,  s.z_b,  s.K_t_a, s.K_t_b};
        bool ok = fin(s.I_a) && fin(s.I_b);
        for (float v : f) ok = ok && fin(v);
        if (!ok) return (out << "scanline record " << i << ": " << to_string(s), out.str());
    }
    for (std::size_t i = 0; i < r.trace.vertices.size(); ++i) {
        const VertexRecord& v = r.trace.vertices[i];
        if (!fin(v.P) || !fin(v.N) || !fin(v.x) || !fin(v.y) || !fin(v.z) || !fin(v.I) ||
            !fin(v.K_t) || !fin(v.clip_t))
            return (out << "vertex record " << i, out.str());
    }
    for (std::size_t i = 0; i < r.trace.lightings.size(); ++i) {
        const LightingRecord& l = r.trace.lightings[i];
        if (!fin(l.P) || !fin(l.N) || !fin(l.V) || !fin(l.L_d) || !fin(l.L_r) || !fin(l.L_c) ||
            !fin(l.L_surface) || !fin(l.cos_beta) || !fin(l.K_t))
            return (out << "lighting record " << i, out.str());
    }
    for (std::size_t i = 0; i < r.trace.light_terms.size(); ++i) {
        const LightTermRecord& t = r.trace.light_terms[i];
        if (!fin(t.L) || !fin(t.R) || !fin(t.cos_theta) || !fin(t.cos_alpha) ||
            !fin(t.cos_n_alpha) || !fin(t.K_r) || !fin(t.L_d) || !fin(t.L_r))
            return (out << "light term record " << i, out.str());
    }
    return "";
}

// --- the oracle --------------------------------------------------------------------------------

using P2 = glm::dvec2;

// A convex polygon (either orientation) in screen pixels, y down.
using Polygon = std::vector<P2>;

double signed_area2(const Polygon& p) {
    double a = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const P2 u = p[i], v = p[(i + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return a;
}

enum class Side { Out, In, Near };

// Where the centre q lies against the convex polygon. The signed distance to each edge is
// taken from the edge's end nearer to q (so an edge reaching 1e30 px still gives an accurate
// distance on screen). tol > 0: within tol of an edge (and inside all others) is Near.
// tol == 0: exact, and a centre exactly on an edge is inside when the edge is a top or left
// one: when moving the centre by (ε, ε²), ε → 0⁺, takes it inside — the top-left rule.
Side classify(const Polygon& poly, double area2, P2 q, double tol) {
    if (area2 == 0.0 || poly.size() < 3) return Side::Out;
    const double s = area2 > 0.0 ? 1.0 : -1.0;
    bool near = false;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const P2 a = poly[i], b = poly[(i + 1) % poly.size()];
        if (a == b) continue;
        const P2 d = b - a;
        // e(q) = s · (d × (q − a)); the same line from b: s · (d × (q − b)).
        const bool from_a = glm::length(q - a) <= glm::length(q - b);
        const P2 o = from_a ? a : b;
        const double e = s * (d.x * (q.y - o.y) - d.y * (q.x - o.x));
        if (tol > 0.0) {
            const double dist = e / glm::length(d);
            if (dist < -tol) return Side::Out;
            if (dist <= tol) near = true;
        } else {
            if (e < 0.0) return Side::Out;
            if (e == 0.0) {
                const double de_dx = -s * d.y, de_dy = s * d.x;
                if (!(de_dx > 0.0 || (de_dx == 0.0 && de_dy > 0.0))) return Side::Out;
            }
        }
    }
    return near ? Side::Near : Side::In;
}

struct Tally {
    long checked = 0;    // pixels compared with the oracle (inside or outside)
    long ambiguous = 0;  // centres within tol of the outline: excluded
};

// Compares the hits with the footprint: 1 inside, 0 outside, at most 1 where ambiguous.
// Returns "" or the first mismatch, with the pixel and the expected and found counts.
std::string compare(const std::vector<int>& hits, int W, int H, const Polygon& footprint,
                    double tol, Tally& tally) {
    const double area2 = signed_area2(footprint);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const int got = hits[std::size_t(y) * std::size_t(W) + std::size_t(x)];
            const Side side = classify(footprint, area2, {x + 0.5, y + 0.5}, tol);
            if (side == Side::Near) {
                ++tally.ambiguous;
                if (got <= 1) continue;
            } else {
                ++tally.checked;
                if (got == (side == Side::In ? 1 : 0)) continue;
            }
            std::ostringstream out;
            out << "pixel (" << x << ", " << y << "): expected "
                << (side == Side::In    ? "1"
                    : side == Side::Out ? "0"
                                        : "0 or 1")
                << " hit, got " << got;
            return out.str();
        }
    }
    return "";
}

// The screen positions of mesh vertices as the trace records them (orthographic scenes,
// every vertex in front of the camera).
Polygon screen_of(const Run& r, const std::vector<std::uint32_t>& mesh_vertices) {
    Polygon p;
    for (std::uint32_t v : mesh_vertices) {
        for (const VertexRecord& rec : r.trace.vertices)
            if (rec.vertex == v) p.push_back({rec.x, rec.y});
    }
    return p;
}

// The tolerance for centres near the outline. The rasterizer's crossings
// x_a = x_1 w_1 + x_2 w_2 carry a few float roundings of the coordinates' size (about
// 5 · 2⁻²⁴ · |x|), the guard band's new vertices are rounded to float at up to 16 448 px, and
// perspective projection and the near-plane cut add a few roundings of the clip
// coordinates; coordinates beyond the guard band never reach the scanlines. So: 1e-4 px,
// plus 2e-6 (orthographic) or 1e-5 (perspective) of the largest coordinate, capped at the
// guard band's extent.
double tolerance(const Polygon& p, double per_px) {
    double m = 0.0;
    for (const P2& v : p) m = std::max({m, std::abs(v.x), std::abs(v.y)});
    return 1e-4 + per_px * std::min(m, 16384.0 + 128.0);
}

// --- shapes -----------------------------------------------------------------------------------

// A fan from vertex 0 over the rim 1..n (a closed polygon), in screen coordinates of an
// orthographic scene.
Object fan_object(const Scene& s, P2 centre, const Polygon& rim, bool flip = false) {
    std::vector<glm::vec3> p = {world(s, float(centre.x), float(centre.y))};
    std::vector<Triangle> tris;
    for (const P2& r : rim) p.push_back(world(s, float(r.x), float(r.y)));
    const auto n = std::uint32_t(rim.size());
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % n;
        tris.push_back(flip ? Triangle{0, b, a} : Triangle{0, a, b});
    }
    return triangles_object(p, tris);
}

std::vector<std::uint32_t> iota_from(std::uint32_t first, std::uint32_t count) {
    std::vector<std::uint32_t> v(count);
    for (std::uint32_t i = 0; i < count; ++i) v[i] = first + i;
    return v;
}

// An n × n grid of quads (two triangles each, alternating diagonals) over the square of
// side `side` centred at c, rotated by `angle`; its footprint is the rotated square, whose
// corners are the vertices 0, n, (n + 1)² − 1 and n (n + 1).
Object grid_object(const Scene& s, P2 c, double side, double angle, int n) {
    std::vector<glm::vec3> p;
    const double ca = std::cos(angle), sa = std::sin(angle);
    auto at = [&](double u, double v) {  // u, v in [−1/2, 1/2]
        const double x = c.x + side * (u * ca - v * sa), y = c.y + side * (u * sa + v * ca);
        return P2(x, y);
    };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const P2 q = at(double(i) / n - 0.5, double(j) / n - 0.5);
            p.push_back(world(s, float(q.x), float(q.y)));
        }
    std::vector<Triangle> tris;
    const auto N = std::uint32_t(n + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(n); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
            const std::uint32_t a = j * N + i, b = a + 1, d = a + N, e = d + 1;
            if ((i + j) % 2 == 0) {
                tris.push_back({a, b, e});
                tris.push_back({a, e, d});
            } else {
                tris.push_back({a, b, d});
                tris.push_back({b, e, d});
            }
        }
    return triangles_object(p, tris);
}

}  // namespace

// --- 1. the fill rule ---------------------------------------------------------------------------

TEST_CASE("Conformance: a square on pixel centres split by either diagonal, shifted 0 and ±1/16 px",
          "[raster][conformance]") {
    // The square's corners are (20.5, 20.5) and (36.5, 36.5) plus (dx, dy). Every edge spans
    // 0 or 16 px in y, so each weight (y_p − y_2)/(y_1 − y_2) is k/256 exactly, and products
    // and sums of numbers with at most 15 significant bits are exact in float: the
    // rasterizer's crossings are exact, and every tie (centres on the diagonal, on the top
    // and left edges, on the corners) must follow the top-left rule: tol = 0. The 64 × 64
    // orthographic view maps world to screen by halvings and additions, also exact.
    Scene s = ortho_scene(64, 64);
    const double d16 = 1.0 / 16.0;
    Tally tally;
    for (double dx : {-d16, 0.0, d16}) {
        for (double dy : {-d16, 0.0, d16}) {
            for (int diagonal = 0; diagonal < 2; ++diagonal) {
                const P2 tl(20.5 + dx, 20.5 + dy), tr(36.5 + dx, 20.5 + dy),
                    br(36.5 + dx, 36.5 + dy), bl(20.5 + dx, 36.5 + dy);
                const P2 v[4] = {tl, tr, br, bl};
                std::vector<glm::vec3> p;
                for (const P2& q : v) p.push_back(world(s, float(q.x), float(q.y)));
                // diagonal 0: TL–BR, triangles (TL, BL, BR) and (TL, TR, BR);
                // diagonal 1: TR–BL, triangles (TL, TR, BL) and (TR, BR, BL).
                const std::vector<Triangle> tris =
                    diagonal == 0 ? std::vector<Triangle>{{0, 3, 2}, {0, 1, 2}}
                                  : std::vector<Triangle>{{0, 1, 3}, {1, 2, 3}};
                s.objects = {triangles_object(p, tris)};
                const Run r = run(s);
                INFO("dx " << dx << ", dy " << dy << ", diagonal " << diagonal);
                for (const VertexRecord& rec : r.trace.vertices) {  // the exactness premise
                    REQUIRE(double(rec.x) == v[rec.vertex].x);
                    REQUIRE(double(rec.y) == v[rec.vertex].y);
                }
                const std::string bad = compare(r.hits, 64, 64, {tl, tr, br, bl}, 0.0, tally);
                CHECK(bad == "");
                for (std::uint32_t t = 0; t < 2; ++t) {
                    const Triangle& tri = tris[t];
                    const Polygon one = {v[tri[0]], v[tri[1]], v[tri[2]]};
                    CHECK(compare(hits_of_triangle(r, t), 64, 64, one, 0.0, tally) == "");
                }
                // 16 × 16 centres in every shift: columns 20..35, or 21..36 when shifted
                // right by 1/16 (centre 20.5 < 20.5625 is outside, 36.5 < 36.5625 inside).
                const int x0 = dx > 0 ? 21 : 20, y0 = dy > 0 ? 21 : 20;
                int total = 0;
                for (int y = 0; y < 64; ++y)
                    for (int x = 0; x < 64; ++x) {
                        const int h = r.hits[std::size_t(y * 64 + x)];
                        total += h;
                        const bool in = x >= x0 && x < x0 + 16 && y >= y0 && y < y0 + 16;
                        if (h != (in ? 1 : 0)) FAIL("pixel (" << x << ", " << y << ") hit " << h);
                    }
                CHECK(total == 256);
                if (dx == 0.0 && dy == 0.0) {
                    // Unshifted, the diagonal runs through 16 centres. TL–BR: the diagonal is
                    // the left edge of (TL, TR, BR) and the right edge of (TL, BL, BR), so row
                    // y (20..35) gives the lower triangle x = 20..y−1 (y − 20 pixels, 120 in
                    // all) and the upper one x = y..35 (36 − y, 136). TR–BL (x + y = 57): it
                    // is the right edge of (TL, TR, BL), which gets x = 20..55 − y in row y
                    // (36 − y, 136), and the left edge of (TR, BR, BL) (120).
                    int n0 = 0, n1 = 0;
                    for (int h : hits_of_triangle(r, 0)) n0 += h;
                    for (int h : hits_of_triangle(r, 1)) n1 += h;
                    CHECK(n0 == (diagonal == 0 ? 120 : 136));
                    CHECK(n1 == (diagonal == 0 ? 136 : 120));
                }
            }
        }
    }
    CHECK(tally.checked == 18 * 3 * 64 * 64);
    CHECK(tally.ambiguous == 0);
}

TEST_CASE("Conformance: fans round a vertex on a pixel centre and 1/16 px or one ulp beside it",
          "[raster][conformance]") {
    // A convex 16-gon with its vertices on pixel centres, round (32.5, 32.5), drawn as a fan;
    // the spokes from the centre pass through many pixel centres exactly. Their ties are
    // decided in float, but both triangles of a spoke compute its crossings with the same
    // bits, so each such centre must be hit exactly once. The outline uses the oracle with
    // tolerance (its edges' crossings are not all exact).
    Scene s = ortho_scene(64, 64);
    const Polygon rim = {{52.5, 32.5}, {50.5, 40.5}, {45.5, 47.5}, {38.5, 51.5},
                         {32.5, 52.5}, {24.5, 50.5}, {17.5, 45.5}, {13.5, 38.5},
                         {12.5, 32.5}, {14.5, 24.5}, {19.5, 17.5}, {26.5, 13.5},
                         {32.5, 12.5}, {40.5, 14.5}, {47.5, 19.5}, {51.5, 26.5}};
    const double d16 = 1.0 / 16.0;
    const double ulp = double(std::nextafter(32.5f, 33.0f)) - 32.5;
    Tally tally;
    int cases = 0;
    for (double dx : {-d16, -ulp, 0.0, ulp, d16}) {
        for (double dy : {-d16, -ulp, 0.0, ulp, d16}) {
            for (bool flip : {false, true}) {
                s.objects = {fan_object(s, {32.5 + dx, 32.5 + dy}, rim, flip)};
                const Run r = run(s);
                const Polygon outline = screen_of(r, iota_from(1, std::uint32_t(rim.size())));
                INFO("centre (32.5 + " << dx << ", 32.5 + " << dy << "), flipped " << flip);
                CHECK(compare(r.hits, 64, 64, outline, tolerance(outline, 2e-6), tally) == "");
                ++cases;
            }
        }
    }
    CHECK(cases == 50);
    CHECK(tally.checked > 50 * 1000);
}

TEST_CASE("Conformance: a fan of thin triangles round a non-integer centre",
          "[raster][conformance]") {
    // 96 spokes from (31.37, 32.81) to a circle of radius 27: each triangle is 1.8 px wide at
    // the rim and a needle near the centre, where all 96 crossings of a scanline are packed
    // into a few pixels.
    Scene s = ortho_scene(64, 64);
    Tally tally;
    for (double phase : {0.0, 0.013, 0.5}) {
        Polygon rim;
        for (int i = 0; i < 96; ++i) {
            const double a = 2.0 * kPi * (i + phase) / 96.0;
            rim.push_back({31.37 + 27.0 * std::cos(a), 32.81 + 27.0 * std::sin(a)});
        }
        for (bool flip : {false, true}) {
            s.objects = {fan_object(s, {31.37, 32.81}, rim, flip)};
            const Run r = run(s);
            const Polygon outline = screen_of(r, iota_from(1, 96));
            INFO("phase " << phase << ", flipped " << flip);
            CHECK(compare(r.hits, 64, 64, outline, tolerance(outline, 2e-6), tally) == "");
        }
    }
    CHECK(tally.checked > 6 * 4000);
}

// --- 2. rotated grids ---------------------------------------------------------------------------

TEST_CASE("Conformance: a grid of quads at 91 rotations from 0° to 90°", "[raster][conformance]") {
    // A 5 × 5 grid (50 triangles) of side 40 px round a non-integer centre, turned by whole
    // degrees: its inside pixels are hit once, its outside ones never.
    Scene s = ortho_scene(64, 64);
    Tally tally;
    for (int deg = 0; deg <= 90; ++deg) {
        const P2 c(32.0 + 0.37 + 0.01 * deg, 31.81 - 0.007 * deg);
        s.objects = {grid_object(s, c, 40.0, deg * kPi / 180.0, 5)};
        const Run r = run(s);
        const Polygon outline = screen_of(r, {0, 5, 35, 30});
        INFO("rotation " << deg << "°, centre (" << c.x << ", " << c.y << ")");
        CHECK(compare(r.hits, 64, 64, outline, tolerance(outline, 2e-6), tally) == "");
    }
    CHECK(tally.checked > 91 * 4000);
}

// --- 3. the screen-covering quad
// ------------------------------------------------------------------

TEST_CASE("Conformance: a screen-covering quad turned 15 ways hits every pixel once",
          "[raster][conformance]") {
    // Two triangles; the quad's half side is 60 px (corners beyond the image, inside the
    // guard band) or 1e5 px (cut by the guard band) in turn.
    Scene s = ortho_scene(64, 64);
    for (int k = 0; k < 15; ++k) {
        const double angle = (1.3 + 6.0 * k) * kPi / 180.0, half = k % 2 ? 1e5 : 60.0;
        const P2 c(32.21, 31.93);
        std::vector<glm::vec3> p;
        for (int i = 0; i < 4; ++i) {
            const double a = angle + kPi / 4 + i * kPi / 2, r = half * std::sqrt(2.0);
            p.push_back(world(s, float(c.x + r * std::cos(a)), float(c.y + r * std::sin(a))));
        }
        s.objects = {triangles_object(p, {{0, 1, 2}, {0, 2, 3}})};
        const Run r = run(s);
        INFO("angle " << angle * 180.0 / kPi << "°, half side " << half);
        int bad = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                if (r.hits[std::size_t(y * 64 + x)] != 1 && bad++ == 0)
                    FAIL_CHECK("pixel (" << x << ", " << y << ") hit "
                                         << r.hits[std::size_t(y * 64 + x)] << " times");
        CHECK(bad == 0);
    }
}

// --- 4. random meshes
// ------------------------------------------------------------------------------

namespace {

// The convex hull (monotone chain), counter-clockwise in (x, y), collinear points dropped.
Polygon convex_hull(Polygon pts) {
    std::sort(pts.begin(), pts.end(),
              [](P2 a, P2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    auto cross = [](P2 o, P2 a, P2 b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    Polygon h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

// The 3D polygon's part with z <= −near (the camera at the origin looking down −z), as the
// perspective view of `fov` degrees maps it to a W × W screen, in double.
Polygon perspective_footprint(const std::vector<glm::dvec3>& poly, double near, double fov, int W) {
    std::vector<glm::dvec3> kept;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec3 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double da = -near - a.z, db = -near - b.z;  // >= 0: in front
        if (da >= 0.0) kept.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (da / (da - db)) * (b - a));
    }
    const double f = 1.0 / std::tan(fov * kPi / 360.0);
    Polygon out;
    for (const glm::dvec3& p : kept)
        out.push_back({(p.x * f / -p.z + 1.0) * 0.5 * W, (1.0 - p.y * f / -p.z) * 0.5 * W});
    return out;
}

// One random scene and what it must give.
struct RandomCase {
    Scene scene;
    std::string what;
    bool reject = false;          // must throw InputError
    bool nothing = false;         // only zero-area triangles: no pixel may be hit
    bool have_footprint = false;  // compare with `footprint` (screen polygon)
    bool from_trace = false;      // the footprint is these mesh vertices as recorded
    std::vector<std::uint32_t> outline;
    Polygon footprint;
    double per_px = 2e-6;    // tolerance's growth with the coordinates (see tolerance())
    double far = 0.0;        // huge fans: the rim's radius in pixels
    bool straddles = false;  // perspective: vertices on both sides of the near plane
};

using Rng = std::mt19937_64;

double uni(Rng& g, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(g);
}
int uni_int(Rng& g, int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(g);
}
double log_uni(Rng& g, double lo, double hi) {
    return std::exp(uni(g, std::log(lo), std::log(hi)));
}

// Rounds a screen point as the generator asks: not at all, to 1/16 px, to a pixel centre, or
// to a pixel centre ± 1/16.
P2 snap(Rng& g, P2 p, int mode) {
    auto r16 = [](double v) { return std::round(v * 16.0) / 16.0; };
    auto centre = [](double v) { return std::floor(v) + 0.5; };
    switch (mode) {
        case 1:
            return {r16(p.x), r16(p.y)};
        case 2:
            return {centre(p.x), centre(p.y)};
        case 3:
            return {centre(p.x) + uni_int(g, -1, 1) / 16.0, centre(p.y) + uni_int(g, -1, 1) / 16.0};
        default:
            return p;
    }
}

void random_look(Rng& g, Scene& s) {
    const ShadingMode modes[3] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    s.shading = modes[uni_int(g, 0, 2)];
    s.materials[0].n = float(uni(g, 1.0, 40.0));
    if (uni_int(g, 0, 4) == 0) {
        s.materials[0].transparent = true;
        s.materials[0].K_0 = 0.9f;
        s.materials[0].K_1 = 0.2f;
    }
    if (uni_int(g, 0, 1) == 0) {  // a point light well away from every vertex
        Light l;
        l.position = {float(uni(g, -30, 30)), float(uni(g, -30, 30)), float(uni(g, 25, 60))};
        l.shadows = false;
        s.lights.push_back(l);
    }
}

// Appends zero-area triangles over existing vertices (repeated indices) to a mesh.
void add_degenerates(Rng& g, Mesh& m) {
    const int count = uni_int(g, 1, 3);
    const auto n = std::uint32_t(m.positions.size());
    for (int k = 0; k < count; ++k) {
        const auto a = std::uint32_t(uni_int(g, 0, int(n) - 1)),
                   b = std::uint32_t(uni_int(g, 0, int(n) - 1));
        m.triangles.push_back(k % 2 ? Triangle{a, b, a} : Triangle{a, a, b});
    }
}

// An orthographic fan over a random convex polygon: `kind` 0 ordinary, 1 needles and slivers,
// 2 huge (a rim 1e4, 1e6 or 1e30 px away), 3 huge (1e7 to 1e30 px, log-uniform).
RandomCase random_fan(Rng& g, int kind) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    const int snapping = kind >= 2 ? 0 : uni_int(g, 0, 3);
    double radius = log_uni(g, 0.2, 60.0), aspect = log_uni(g, 1.0, 4.0);
    const double huge[3] = {1e4, 1e6, 1e30};
    if (kind == 1) aspect = log_uni(g, 30.0, 3000.0), radius = log_uni(g, 3.0, 80.0);
    if (kind == 2) radius = huge[uni_int(g, 0, 2)];
    if (kind == 3) radius = log_uni(g, 1e7, 1e30);
    c.far = kind >= 2 ? radius : 0.0;
    const P2 centre =
        kind >= 2 ? P2(uni(g, 5, 59), uni(g, 5, 59)) : P2(uni(g, -20, 84), uni(g, -20, 84));
    const double turn = uni(g, 0, kPi);
    Polygon pts;
    const int n = uni_int(g, 3, 16);
    for (int i = 0; i < n; ++i) {
        const double a = uni(g, 0, 2 * kPi);
        // Huge rims mix in some points at a screen-sized radius, so edges from 1e30 px reach
        // the screen.
        const double r = kind >= 2 && uni_int(g, 0, 3) == 0 ? log_uni(g, 40.0, 200.0) : radius;
        const double u = r * std::cos(a), v = r / aspect * std::sin(a);
        const P2 p = centre + P2(u * std::cos(turn) - v * std::sin(turn),
                                 u * std::sin(turn) + v * std::cos(turn));
        const P2 q = snap(g, p, snapping);
        pts.push_back({double(float(q.x)), double(float(q.y))});
    }
    const Polygon rim = convex_hull(pts);
    std::ostringstream what;
    what << "fan kind " << kind << ", snapping " << snapping << ", rim";
    for (const P2& p : rim) what << " (" << p.x << ", " << p.y << ")";
    if (rim.size() < 3) {
        // Everything collapsed onto a line (in double, from the generator's points): draw
        // them as one triangle. Its screen area need not be exactly 0 after the float
        // projection, so only "at most one hit" and the other winding are checked.
        std::vector<glm::vec3> p;
        for (const P2& q : pts) p.push_back(world(s, float(q.x), float(q.y)));
        c.scene.objects = {triangles_object(p, {{0, 1, 2}})};
        c.what = what.str() + " (collapsed)";
        return c;
    }
    // The fan's centre: a convex combination of the rim, kept well inside (1e-3 px from
    // every edge in the generator's coordinates).
    P2 inner(0.0);
    for (int attempt = 0; attempt < 8; ++attempt) {
        double total = 0.0;
        inner = P2(0.0);
        for (const P2& p : rim) {
            const double w = uni(g, 0.05, 1.0);
            inner += w * p;
            total += w;
        }
        inner /= total;
        if (attempt < 4) inner = snap(g, inner, snapping);
        inner = {double(float(inner.x)), double(float(inner.y))};
        if (classify(rim, signed_area2(rim), inner, 1e-3) == Side::In) break;
    }
    what << ", centre (" << inner.x << ", " << inner.y << ")";
    c.scene.objects = {fan_object(s, inner, rim, uni_int(g, 0, 1) == 1)};
    c.have_footprint = classify(rim, signed_area2(rim), inner, 1e-3) == Side::In;
    c.from_trace = true;
    c.outline = iota_from(1, std::uint32_t(rim.size()));
    c.what = what.str();
    return c;
}

// An orthographic grid of quads over a rotated rectangle, its inner vertices jittered by up
// to 0.2 of a cell along each side: every quad stays convex (a corner would have to move 0.5
// of a cell's diagonal to reach the line through its two neighbours), so either diagonal
// splits it into two triangles that do not overlap. (At 0.3 a quad can fold: the first
// version of this test found its own triple hits that way, not the rasterizer's.)
RandomCase random_grid(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    const int nx = uni_int(g, 1, 6), ny = uni_int(g, 1, 6);
    const double w = log_uni(g, 1.0, 90.0), h = log_uni(g, 0.5, 90.0), turn = uni(g, 0, kPi);
    const P2 centre(uni(g, -10, 74), uni(g, -10, 74));
    const P2 ex(std::cos(turn), std::sin(turn)), ey(-std::sin(turn), std::cos(turn));
    std::vector<glm::vec3> p;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            double u = double(i) / nx - 0.5, v = double(j) / ny - 0.5;
            if (i > 0 && i < nx) u += uni(g, -0.2, 0.2) / nx;
            if (j > 0 && j < ny) v += uni(g, -0.2, 0.2) / ny;
            const P2 q = centre + (u * w) * ex + (v * h) * ey;
            p.push_back(world(s, float(q.x), float(q.y)));
        }
    std::vector<Triangle> tris;
    const auto N = std::uint32_t(nx + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(ny); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(nx); ++i) {
            const std::uint32_t a = j * N + i, b = a + 1, d = a + N, e = d + 1;
            if (uni_int(g, 0, 1)) {
                tris.push_back({a, b, e});
                tris.push_back({a, e, d});
            } else {
                tris.push_back({a, b, d});
                tris.push_back({b, e, d});
            }
        }
    c.scene.objects = {triangles_object(p, tris)};
    // The rectangle's sides are straight only up to the float rounding of the vertices
    // along them (1e-5 px here), well inside the tolerance.
    c.have_footprint = true;
    c.from_trace = true;
    c.outline = {0, N - 1, N * std::uint32_t(ny + 1) - 1, N * std::uint32_t(ny)};
    std::ostringstream what;
    what << "grid " << nx << " x " << ny << ", " << w << " x " << h << " px, turned " << turn
         << ", centre (" << centre.x << ", " << centre.y << ")";
    c.what = what.str();
    return c;
}

// A perspective fan over a planar convex polygon that may cross the near plane.
RandomCase random_perspective(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    Camera& cam = c.scene.camera;
    cam.projection = Projection::Perspective;
    cam.eye = {0, 0, 0};
    cam.target = {0, 0, -1};
    cam.up = {0, 1, 0};
    cam.fov_y_degrees = float(uni(g, 40, 100));
    cam.near = float(log_uni(g, 0.05, 1.0));
    cam.far = 100;
    const double radius = log_uni(g, 0.3, 8.0), aspect = log_uni(g, 1.0, 20.0);
    // Anywhere from behind the eye to 6 in front, or (half the time) centred on the near
    // plane, so that most such polygons cross it.
    const double z =
        uni_int(g, 0, 1) ? uni(g, -6, 1) : -double(cam.near) + uni(g, -0.5, 0.5) * radius;
    const glm::dvec3 centre(uni(g, -2, 2), uni(g, -2, 2), z);
    glm::dvec3 nrm = glm::normalize(glm::dvec3(uni(g, -1, 1), uni(g, -1, 1), uni(g, -1, 1)));
    const glm::dvec3 e1 = glm::normalize(glm::cross(nrm, glm::dvec3(0.31, 0.77, -0.55)));
    const glm::dvec3 e2 = glm::cross(nrm, e1);
    const int n = uni_int(g, 3, 12);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(uni(g, 0, 2 * kPi));
    std::sort(angles.begin(), angles.end());
    // A convex polygon: points of an ellipse in increasing angle (the largest gap may exceed
    // π; the fan's centre is then the vertices' mean, still inside).
    std::vector<glm::dvec3> rim;
    for (double a : angles) {
        const glm::dvec3 q =
            centre + radius * std::cos(a) * e1 + radius / aspect * std::sin(a) * e2;
        rim.push_back(glm::dvec3(glm::vec3(q)));  // as the mesh holds it, in float
    }
    glm::dvec3 inner(0.0);
    for (const glm::dvec3& q : rim) inner += q;
    inner = glm::dvec3(glm::vec3(inner / double(n)));
    std::vector<glm::vec3> p = {glm::vec3(inner)};
    for (const glm::dvec3& q : rim) p.push_back(glm::vec3(q));
    std::vector<Triangle> tris;
    const bool flip = uni_int(g, 0, 1) == 1;
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % std::uint32_t(n);
        tris.push_back(flip ? Triangle{0, b, a} : Triangle{0, a, b});
    }
    c.scene.objects = {triangles_object(p, tris)};
    int behind = 0;
    for (const glm::vec3& q : p) behind += q.z > -cam.near ? 1 : 0;
    c.straddles = behind > 0 && behind < int(p.size());
    // Three or more distinct angles make a proper polygon; the ellipse may still be seen
    // edge on, which the footprint then is too (zero area: nothing drawn but ties).
    c.footprint = perspective_footprint(rim, double(cam.near), double(cam.fov_y_degrees), 64);
    c.have_footprint = std::abs(signed_area2(c.footprint)) > 1e-3;
    c.per_px = 1e-5;
    std::ostringstream what;
    what << "perspective fan, fov " << cam.fov_y_degrees << ", near " << cam.near << ", centre ("
         << centre.x << ", " << centre.y << ", " << centre.z << "), normal (" << nrm.x << ", "
         << nrm.y << ", " << nrm.z << "), radius " << radius << ", aspect " << aspect << ", " << n
         << " sides";
    c.what = what.str();
    return c;
}

// Zero-area triangles only: coincident points and points on one line, all on the 1/16 px
// grid so that their screen positions and area are exact (area 0, nothing drawn).
RandomCase random_degenerate(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    std::vector<glm::vec3> p;
    std::vector<Triangle> tris;
    const int count = uni_int(g, 1, 6);
    for (int k = 0; k < count; ++k) {
        const P2 a(uni_int(g, -160, 1184) / 16.0, uni_int(g, -160, 1184) / 16.0);
        const P2 d(uni_int(g, -64, 64) / 16.0, uni_int(g, -64, 64) / 16.0);
        const int form = uni_int(g, 0, 2);
        const P2 b = form == 0 ? a : a + double(uni_int(g, 1, 7)) * d;
        const P2 e = form == 1 ? b : a + double(uni_int(g, -7, 7)) * d;
        const auto base = std::uint32_t(p.size());
        for (const P2& q : {a, b, e}) p.push_back(world(s, float(q.x), float(q.y)));
        tris.push_back({base, base + 1, base + 2});
    }
    c.scene.objects = {triangles_object(p, tris)};
    c.nothing = true;
    c.what = "degenerate triangles";
    return c;
}

// A scene the checks must refuse with InputError.
RandomCase random_invalid(Rng& g) {
    RandomCase c = random_fan(g, 0);
    Mesh& m = c.scene.objects[0].mesh;
    const float bad[3] = {std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()};
    const int form = uni_int(g, 0, 5);
    const std::size_t v = std::size_t(uni_int(g, 0, int(m.positions.size()) - 1));
    if (form == 0) m.positions[v][uni_int(g, 0, 2)] = bad[uni_int(g, 0, 2)];
    if (form == 1) m.triangles.back()[uni_int(g, 0, 2)] = std::uint32_t(m.positions.size());
    if (form == 2) m.normals.assign(m.positions.size() + 1, glm::vec3(0, 0, 1));
    if (form == 3) {
        m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
        m.normals[v] = glm::vec3(0.0f);
    }
    if (form == 4) c.scene.objects[0].material = 5;
    if (form == 5) {  // finite, but x · cot(fov/2) = 3e38 · 2.7 overflows: projects to inf
        c.scene.camera.projection = Projection::Perspective;
        c.scene.camera.fov_y_degrees = 40;
        m.positions[v] = {3.0e38f, 0.0f, 0.0f};
    }
    c.reject = true;
    c.what = "invalid form " + std::to_string(form) + " (" + c.what + ")";
    return c;
}

RandomCase random_case(Rng& g, int i) {
    RandomCase c;
    switch (i % 10) {
        case 0:
        case 1:
            c = random_fan(g, 0);
            break;
        case 2:
        case 3:
            c = random_fan(g, 1);
            break;
        case 4:
            c = random_fan(g, 2);
            break;
        case 5:
        case 6:
            c = random_grid(g);
            break;
        case 7:
        case 8:
            c = random_perspective(g);
            break;
        default:
            c = i % 20 == 9 ? random_degenerate(g) : random_invalid(g);
            break;
    }
    random_look(g, c.scene);
    if (!c.reject && !c.nothing && uni_int(g, 0, 3) == 0) {
        add_degenerates(g, c.scene.objects[0].mesh);
        c.what += ", with zero-area triangles";
    }
    return c;
}

Scene flipped(Scene s) {
    for (Object& o : s.objects)
        for (Triangle& t : o.mesh.triangles) std::swap(t[1], t[2]);
    return s;
}

std::uint64_t seed_of_run() {
    if (const char* env = std::getenv("SHADELAB_SEED")) return std::strtoull(env, nullptr, 0);
    return 20261216;
}

// Renders one random case (and, drawn, its other winding) and checks it. `coverage`: also
// the footprint and the winding. Returns whether it was rendered; counts into `tally`.
bool check_random_case(const RandomCase& c, bool coverage, Tally& tally, int& compared,
                       int& clipped) {
    if (c.reject) {
        Image img;
        CHECK_THROWS_AS(render(c.scene, {}, img), InputError);
        return false;
    }
    Run r;
    try {
        r = run(c.scene);
    } catch (const InputError& e) {
        FAIL_CHECK("refused: " << e.what());
        return false;
    }
    CHECK(first_non_finite(r) == "");
    CHECK_NOTHROW(validate_trace(r.trace, "random"));
    clipped += r.stats.clipped > 0 ? 1 : 0;
    if (c.nothing) {
        CHECK(r.trace.pixels.empty());
        for (const TriangleRecord& t : r.trace.triangles)
            CHECK(TriangleOutcome(t.outcome) == TriangleOutcome::ZeroArea);
        return true;
    }
    const Run f = run(flipped(c.scene));
    CHECK(first_non_finite(f) == "");
    if (!coverage) return true;
    // Every mesh here is a tiling: no pixel may be hit twice, whatever the oracle says.
    for (std::size_t k = 0; k < r.hits.size(); ++k) {
        if (r.hits[k] > 1) {
            FAIL_CHECK("pixel (" << k % 64 << ", " << k / 64 << ") hit " << r.hits[k] << " times");
            break;
        }
    }
    if (c.have_footprint) {
        const Polygon fp = c.from_trace ? screen_of(r, c.outline) : c.footprint;
        CHECK(compare(r.hits, 64, 64, fp, tolerance(fp, c.per_px), tally) == "");
        ++compared;
    }
    // The other winding draws the same pixels.
    for (std::size_t k = 0; k < r.hits.size(); ++k) {
        if (f.hits[k] != r.hits[k]) {
            FAIL_CHECK("flipped winding: pixel (" << k % 64 << ", " << k / 64 << ") hit "
                                                  << f.hits[k] << ", not " << r.hits[k]);
            break;
        }
    }
    return true;
}

}  // namespace

TEST_CASE("Random meshes: no crash, no NaN, exact-once coverage in either winding",
          "[raster][random]") {
    const std::uint64_t seed = seed_of_run();
    WARN("random meshes: seed " << seed << " (set SHADELAB_SEED to change it)");
    constexpr int kMeshes = 2400;
    Tally tally;
    int rendered = 0, rejected = 0, compared = 0, far = 0, clipped = 0, straddling = 0;
    for (int i = 0; i < kMeshes; ++i) {
        Rng g(seed + 0x9E3779B97F4A7C15ull * std::uint64_t(i + 1));
        const RandomCase c = random_case(g, i);
        INFO("SHADELAB_SEED=" << seed << ", mesh " << i << ": " << c.what);
        // Fans reaching 1e30 px get every check too, since the guard band cuts from the end
        // nearer its line (see the cases below).
        const bool coverage = true;
        far += c.far < 1e12 ? 0 : 1;
        straddling += c.straddles ? 1 : 0;
        if (check_random_case(c, coverage, tally, compared, clipped))
            ++rendered;
        else
            ++rejected;
    }
    WARN("random meshes: " << kMeshes << " (" << rendered << " rendered in both windings, "
                           << rejected << " refused, " << clipped
                           << " cut by the near plane or the guard band, " << straddling
                           << " across the near plane, " << far << " reaching 1e12 to 1e30 px), "
                           << compared << " compared with the oracle: " << tally.checked
                           << " pixels checked, " << tally.ambiguous
                           << " ambiguous centres excluded");
    CHECK(compared > 1400);
    CHECK(straddling > 200);
}

TEST_CASE("Random meshes render the same bits on one thread and on 2, 3 and 8",
          "[raster][random][threads]") {
    // 64 × 64 images are bands of 8 rows (a quarter of a thread's share, at least 8), taken
    // by the threads as they finish the last: 8 bands for 2 or 3 threads or 8.
    const std::uint64_t seed = seed_of_run();
    int drawn = 0, refused = 0;
    for (int i = 0; i < 200; ++i) {
        Rng g(seed + 0x2545F4914F6CDD1Dull * std::uint64_t(i + 1));
        const RandomCase c = random_case(g, i);
        INFO("SHADELAB_SEED=" << seed << ", mesh " << i << ": " << c.what);
        RenderOptions options;
        options.threads = 1;  // (0 would be one per core)
        // A refused scene: the same error, word for word, on every number of threads (the
        // shared geometry meets its errors in one thread's order).
        auto refusal = [&](int threads) {
            options.threads = threads;
            Image img;
            try {
                render(c.scene, options, img);
            } catch (const InputError& e) {
                return std::string(e.place()) + " | " + e.message();
            }
            return std::string("(rendered)");
        };
        if (c.reject) {
            const std::string first = refusal(1);
            CHECK(first != "(rendered)");
            for (int threads : {2, 3, 8}) CHECK(refusal(threads) == first);
            ++refused;
            continue;
        }
        Image one;
        const RenderStats s1 = render(c.scene, options, one);
        for (int threads : {2, 3, 8}) {
            options.threads = threads;
            Image many;
            const RenderStats sn = render(c.scene, options, many);
            CHECK(same_colours(one, many));
            CHECK(std::memcmp(one.depth.data(), many.depth.data(),
                              one.depth.size() * sizeof(float)) == 0);
            CHECK(sn.triangles_in == s1.triangles_in);
            CHECK(sn.triangles_drawn == s1.triangles_drawn);
            CHECK(sn.triangles_skipped == s1.triangles_skipped);
            CHECK(sn.clipped == s1.clipped);  // near plane and guard band
            CHECK(sn.scanlines == s1.scanlines);
            CHECK(sn.pixels_tested == s1.pixels_tested);
            CHECK(sn.pixels_written == s1.pixels_written);
            CHECK(sn.lighting_evaluations == s1.lighting_evaluations);
        }
        drawn += s1.pixels_written > 0 ? 1 : 0;
    }
    CHECK(drawn > 100);
    CHECK(refused > 5);
    // A mesh with more triangles than a quarter of the pixels is drawn by one thread: the
    // sphere of 2 · 48 · 23 = 2208 triangles in 64 × 64 = 4096 pixels (under 4 a triangle).
    Scene s = ortho_scene(64, 64);
    s.camera.ortho_height = 4;
    s.objects = {triangles_object({}, {})};
    s.objects[0].mesh = make_uv_sphere({0, 0, 0}, 1.5f, 24, 48);
    RenderOptions options;
    options.threads = 2;
    Image a, b;
    CHECK(render(s, options, a).threads == 1);
    s.objects[0].mesh = make_uv_sphere({0, 0, 0}, 1.5f, 8, 16);  // 224 triangles: 2 threads
    CHECK(render(s, options, b).threads == 2);
}

// --- bugs found, kept as cases
// ---------------------------------------------------------------------

// A bug found by the random meshes (seed 20261216, mesh 994), fixed: the guard band cut an
// edge from its canonical first end (the lower vertex index), in double: s = (limit − a)/(b −
// a), then a + s (b − a). When that end lay ~1e29 px away and the other on screen, s rounded
// to 1 and a + s (b − a) lost the near end's coordinates: the cut vertex landed far from the
// edge (here (16448, 0) for edge 0–2, whose true crossing of x = 16448 is near y = 1.1e5,
// and (−16384, 0) for edge 1–2, truly near y = 3.3e4). Both triangles on the edge got the
// same wrong vertex, but their clipped polygons no longer tiled: triangle 0 (0, 1, 2) covered
// the whole wedge below its fake edges, overlapping triangle 1 (0, 2, 3). Now each edge is cut
// from its end nearer the line, where s <= 1/2 keeps the precision. The numbers are those
// floats exactly.
TEST_CASE("A fan with vertices 1e29 px away keeps its footprint (guard band precision)",
          "[raster][conformance]") {
    Scene s = ortho_scene(64, 64);
    // World coordinates; screen = (x + 32, 32 − y). Vertex 2 is on screen at
    // (43.591423, 45.66679); vertex 0 (the fan's centre) and the rim vertices 1 and 3 are
    // 4e29 to 9e29 px away, below it.
    s.objects = {triangles_object({{5.76589425e+28f, -4.02006143e+29f, 0},
                                   {-4.35622176e+29f, -8.72255015e+29f, 0},
                                   {11.591423f, -13.66679f, 0},
                                   {3.28030196e+29f, -7.35994946e+29f, 0}},
                                  {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}})};
    const Run r = run(s);
    // The footprint is the triangle 1, 2, 3 (vertex 0 inside it). At vertex 2 it spans the
    // directions from 2 towards 3, (0.407, 0.913) (66° below the x axis, y down) to 2
    // towards 1, (−0.447, 0.894) (117°). Row 46 (y_p = 46.5, 0.833 below vertex 2) meets the
    // edge 2–3 at x = 43.5914 + 0.833 · 0.407/0.913 = 43.963: centre 43.5 is inside, 44.5
    // (pixel (44, 46), at 42°) outside. Cut from the far ends, the render hit it twice.
    CHECK(r.hits[46 * 64 + 43] == 1);
    CHECK(r.hits[46 * 64 + 44] == 0);
    int doubled = 0;
    for (int h : r.hits) doubled += h > 1 ? 1 : 0;
    CHECK(doubled == 0);
    Tally tally;
    const Polygon outline = screen_of(r, {1, 2, 3});
    CHECK(compare(r.hits, 64, 64, outline, tolerance(outline, 2e-6), tally) == "");
}

// The same property over random fans whose rims lie 1e7 to 1e30 px away (log-uniform), with
// every check of the random meshes. Cut from the canonical end, about 5 % of them failed, the
// nearest failing rims lying 1e18 to 1e19 px away (seeds 20261216, 31..38), where a double's
// rounding of the far end (2⁻⁵³ · 1e18 ≈ 100 px) exceeds a pixel.
TEST_CASE("Random fans reaching 1e7 to 1e30 px keep exact-once coverage", "[raster][random]") {
    const std::uint64_t seed = seed_of_run();
    constexpr int kMeshes = 300;
    int failed = 0;
    double smallest = 0.0;
    std::string first;
    for (int i = 0; i < kMeshes; ++i) {
        Rng g(seed + 0x51ED2701ull * std::uint64_t(i + 1));
        RandomCase c = random_fan(g, 3);
        random_look(g, c.scene);
        Run r;
        try {
            r = run(c.scene);
        } catch (const InputError& e) {
            FAIL_CHECK("mesh " << i << " refused: " << e.what());
            continue;
        }
        std::string bad = first_non_finite(r);
        for (std::size_t k = 0; k < r.hits.size() && bad == ""; ++k)
            if (r.hits[k] > 1) bad = "pixel hit " + std::to_string(r.hits[k]) + " times";
        Tally tally;
        if (bad == "" && c.have_footprint) {
            const Polygon fp = screen_of(r, c.outline);
            bad = compare(r.hits, 64, 64, fp, tolerance(fp, c.per_px), tally);
        }
        if (bad == "" && run(flipped(c.scene)).hits != r.hits) bad = "the other winding differs";
        if (bad == "") continue;
        if (failed++ == 0 || c.far < smallest) {
            smallest = c.far;
            first = "mesh " + std::to_string(i) + ": " + c.what + ": " + bad;
        }
    }
    INFO("SHADELAB_SEED=" << seed << ": " << failed << " of " << kMeshes
                          << " fans failed; the one with the nearest rim: " << first);
    CHECK(failed == 0);
}
