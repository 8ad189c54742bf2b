// The conformance cases' oracle (conformance_oracle.h): coverage by edge functions in double
// precision, and a render's hits counted from its trace.
#include "conformance_oracle.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

namespace shadelab::test::conformance {

// --- counting ---------------------------------------------------------------------------------

void count_hits(Run& r) {
    const int W = r.image.width, H = r.image.height;
    r.hits.assign(std::size_t(W) * std::size_t(H), 0);
    for (const ScanlineRecord& s : r.trace.scanlines)
        for (int k = 0; k < s.pixel_count; ++k)
            ++r.hits[std::size_t(s.y) * std::size_t(W) + std::size_t(s.first_x + k)];
}

Run run(const Scene& s, const RenderOptions& o) {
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

// --- the oracle --------------------------------------------------------------------------------

double signed_area2(const Polygon& p) {
    double a = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const P2 u = p[i], v = p[(i + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return a;
}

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

}  // namespace shadelab::test::conformance
