// Clipping: the part of a triangle in front of the near plane (cut in clip space) and inside
// the guard band (cut in screen space), as a convex polygon the scanlines draw as a fan.
// Every cut takes an edge from an end both triangles on it agree on (the near plane: the
// canonical first; a guard line: the nearer), so two triangles sharing the edge get the same
// new vertex, bit for bit, and the mesh stays watertight.
#include <cmath>

#include "internal.h"

namespace shadelab::detail {

namespace {

// The point where edge a–b crosses the near plane (clip z = −w), always interpolated from
// the vertex with the smaller key so both triangles sharing the edge get the same bits.
WorkVertex clip_edge(const WorkVertex& a0, const WorkVertex& b0, float& t_out) {
    const bool swap = b0.key < a0.key;
    const WorkVertex& a = swap ? b0 : a0;
    const WorkVertex& b = swap ? a0 : b0;
    const float da = a.clip.z + a.clip.w, db = b.clip.z + b.clip.w;
    const float t = da / (da - db);
    WorkVertex v;
    v.clip = a.clip + t * (b.clip - a.clip);
    v.P = a.P + t * (b.P - a.P);
    v.N = a.N + t * (b.N - a.N);
    v.I = a.I + t * (b.I - a.I);
    v.K_t = a.K_t + t * (b.K_t - a.K_t);
    v.key = kNone;
    t_out = swap ? 1.0f - t : t;
    return v;
}

// Guard-band clipping, in screen space: the polygon left after the near clip is cut by the
// four lines x = −G, x = W + G, y = −G, y = H + G. A new vertex takes every attribute at the
// screen-space parameter s of its edge, which is how the scanlines interpolate them anyway,
// so the visible pixels keep the values the unclipped triangle would give. Coordinates are
// computed in double from the clip coordinates; an edge is always cut from its end nearer
// the line (ties: the canonical first, lower key, then lower x, y), so two triangles sharing
// it get the same bits.
struct GuardVertex {
    WorkVertex v;
    double x = 0.0, y = 0.0;  // screen position, pixels
    ClipOrigin origin;        // a new vertex: its edge's records, and s
    bool made = false;
};

bool before(const GuardVertex& a, const GuardVertex& b) {
    if (a.v.key != b.v.key) return a.v.key < b.v.key;
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// Clips `in` (n vertices) to one guard line: keeps coordinate `axis` (0 x, 1 y) on the side
// `sign` · (c − limit) <= 0. Returns the vertex count of `out`.
int clip_to_line(const GuardVertex* in, int n, GuardVertex* out, int axis, double limit,
                 double sign) {
    int m = 0;
    auto coord = [axis](const GuardVertex& g) { return axis == 0 ? g.x : g.y; };
    auto side = [&](const GuardVertex& g) { return sign * (coord(g) - limit); };  // <= 0: in
    for (int k = 0; k < n; ++k) {
        const GuardVertex& a0 = in[k];
        const GuardVertex& b0 = in[(k + 1) % n];
        const double da = side(a0), db = side(b0);
        if (da <= 0.0) out[m++] = a0;
        // Cut only an edge whose ends lie strictly on opposite sides: an end on the line is
        // kept as it is, and no second vertex is made in its place.
        if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) continue;
        // Cut from the end nearer the line (ties: the canonical first): s = (limit − a)/(b − a)
        // is then at most 1/2, and a + s (b − a) keeps the near end's precision; from the
        // far end, 1e18 px away, s would round to 1 and the cut land ~100 px off the edge.
        // Both triangles on the edge see the same two ends, so they choose alike.
        const double na = std::fabs(da), nb = std::fabs(db);
        const bool swap = nb < na || (nb == na && before(b0, a0));
        const GuardVertex& a = swap ? b0 : a0;
        const GuardVertex& b = swap ? a0 : b0;
        const double s = (limit - coord(a)) / (coord(b) - coord(a));
        const float t = float(s);
        GuardVertex g;
        g.v = a.v;
        g.v.P = a.v.P + t * (b.v.P - a.v.P);
        g.v.N = a.v.N + t * (b.v.N - a.v.N);
        g.v.I = a.v.I + t * (b.v.I - a.v.I);
        g.v.K_t = a.v.K_t + t * (b.v.K_t - a.v.K_t);
        g.v.z = a.v.z + t * (b.v.z - a.v.z);
        g.v.key = kNone;
        g.v.record = kNone;
        g.x = axis == 0 ? limit : a.x + s * (b.x - a.x);
        g.y = axis == 1 ? limit : a.y + s * (b.y - a.y);
        g.v.x = float(g.x);
        g.v.y = float(g.y);
        g.origin = {a.v.record, b.v.record, t};
        g.made = true;
        out[m++] = g;
    }
    return m;
}

}  // namespace

ClipPolygon clip_triangle(const WorkVertex& v0, const WorkVertex& v1, const WorkVertex& v2, float W,
                          float H, FunctionRef<void(WorkVertex&)> project,
                          FunctionRef<void(WorkVertex&, const ClipOrigin&)> made) {
    // 1. The near plane: keep the part in front (a triangle or a quad).
    const WorkVertex* tri[3] = {&v0, &v1, &v2};
    std::array<GuardVertex, 8> poly, next;
    int count = 0;
    for (int k = 0; k < 3; ++k) {
        const WorkVertex& a = *tri[k];
        const WorkVertex& b = *tri[(k + 1) % 3];
        if (in_front(a)) poly[count++].v = a;
        if (in_front(a) != in_front(b)) {
            float t = 0.0f;
            WorkVertex c = clip_edge(a, b, t);
            made(c, {a.record, b.record, t});
            project(c);
            poly[count++].v = c;
        }
    }
    // 2. The guard band, in double screen coordinates from the clip ones.
    bool guard = false;
    for (int k = 0; k < count; ++k) {
        const glm::vec4& c = poly[k].v.clip;
        poly[k].x = (double(c.x) / double(c.w) + 1.0) * 0.5 * double(W);
        poly[k].y = (1.0 - double(c.y) / double(c.w)) * 0.5 * double(H);
        guard = guard || !in_guard_band(poly[k].v, W, H);
    }
    if (guard) {
        const struct {
            int axis;
            double limit, sign;
        } lines[4] = {{0, -kGuardBand, -1.0},
                      {0, double(W) + kGuardBand, 1.0},
                      {1, -kGuardBand, -1.0},
                      {1, double(H) + kGuardBand, 1.0}};
        for (const auto& line : lines) {
            count = clip_to_line(poly.data(), count, next.data(), line.axis, line.limit, line.sign);
            poly = next;
            // Name the vertices this line made, before the next line may cut their edges.
            for (int k = 0; k < count; ++k) {
                GuardVertex& g = poly[k];
                if (!g.made) continue;
                g.made = false;
                made(g.v, g.origin);
            }
        }
    }
    ClipPolygon out;
    out.count = count;
    for (int k = 0; k < count; ++k) out.v[std::size_t(k)] = poly[std::size_t(k)].v;
    return out;
}

}  // namespace shadelab::detail
