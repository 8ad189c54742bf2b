// The scanline rasterizer (docs/lecture.md §4.4): exactness against independent barycentric
// re-computation, the lecture's formulas on every recorded scanline, watertight coverage,
// edge cases, shadows, transparency, and traced == untraced. The trace's own functions
// (seeking, selective recording, validation) are tested in trace_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "shadelab/error.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

#include "check.h"
#include "scenes.h"

using namespace shadelab;
using namespace shadelab::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

// Number of pixel records per pixel (every hit, written or not).
std::map<std::pair<int, int>, int> hits(const Trace& t) {
    std::map<std::pair<int, int>, int> h;
    for (std::uint32_t i = 0; i < t.pixels.size(); ++i) {
        const PixelPlace at = locate_pixel(t, i);
        ++h[{at.x, at.y}];
    }
    return h;
}

double edge_fn(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
    return double(b.x - a.x) * double(p.y - a.y) - double(b.y - a.y) * double(p.x - a.x);
}

}  // namespace

TEST_CASE("The fill rule takes the pixel centres from lo up to, not including, hi", "[raster]") {
    // Centres 0.5, 1.5, 2.5, …: [0.5, 3.5) holds 0.5, 1.5, 2.5 → pixels 0..2 (end 3)
    CHECK(pixel_centres_in(0.5f, 3.5f, 10).first == 0);
    CHECK(pixel_centres_in(0.5f, 3.5f, 10).end == 3);
    // [0.6, 3.4): 1.5, 2.5 → pixels 1..2
    CHECK(pixel_centres_in(0.6f, 3.4f, 10).first == 1);
    CHECK(pixel_centres_in(0.6f, 3.4f, 10).end == 3);
    // Clamped to the image, and empty when hi <= lo
    CHECK(pixel_centres_in(-5.0f, 100.0f, 10).first == 0);
    CHECK(pixel_centres_in(-5.0f, 100.0f, 10).end == 10);
    CHECK(pixel_centres_in(2.5f, 2.5f, 10).end - pixel_centres_in(2.5f, 2.5f, 10).first == 0);
}

TEST_CASE("The edge weights are the lecture's and symmetric in the edge's ends", "[raster]") {
    // y_1 = 2, y_2 = 10, y_p = 4: w_1 = (4 − 10)/(2 − 10) = 0.75, w_2 = (2 − 4)/(2 − 10) = 0.25
    const EdgeWeights w = edge_weights(2.0f, 10.0f, 4.0f);
    CHECK(w.w_1 == 0.75f);
    CHECK(w.w_2 == 0.25f);
    // Swapping the ends swaps the weights exactly, so x on a shared edge is the same bits.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-500.0f, 500.0f);
    for (int i = 0; i < 1000; ++i) {
        const float y1 = u(rng), y2 = u(rng), yp = u(rng), x1 = u(rng), x2 = u(rng);
        if (y1 == y2) continue;
        const float forward = interpolate_edge(x1, x2, edge_weights(y1, y2, yp));
        const float backward = interpolate_edge(x2, x1, edge_weights(y2, y1, yp));
        REQUIRE(forward == backward);
    }
}

TEST_CASE("Gouraud I_p equals the barycentric value at the pixel centre", "[raster][exact]") {
    // I is affine in screen space over a triangle; the lecture's two-step interpolation and
    // barycentric coordinates are two ways to evaluate it. 200 random triangles, fixed seed.
    std::mt19937 rng(2026);
    std::uniform_real_distribution<float> pos(-40.0f, 140.0f);
    std::uniform_real_distribution<float> dir(-1.0f, 1.0f);
    int pixels_checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Scene s = ortho_scene(100, 80);
        std::vector<glm::vec3> p, n;
        for (int k = 0; k < 3; ++k) {
            p.push_back(world(s, pos(rng), pos(rng) * 0.8f, dir(rng)));
            n.push_back(glm::normalize(glm::vec3(dir(rng), dir(rng), 1.5f)));
        }
        s.objects = {triangles_object(p, {{0, 1, 2}}, n)};
        Trace trace;
        TraceRecorder rec(trace);
        Image img;
        render(s, {}, img, rec);
        for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
            const PixelRecord& px = trace.pixels[i];
            const PixelPlace at = locate_pixel(trace, i);
            const ScanlineRecord& sl = trace.scanlines[at.scanline];
            const TriangleRecord& tr = trace.triangles[sl.triangle];
            const VertexRecord* v[3] = {&trace.vertices[tr.v[0]], &trace.vertices[tr.v[1]],
                                        &trace.vertices[tr.v[2]]};
            // Barycentric coordinates of (x_p, y_p) in double precision.
            const glm::dvec2 a(v[0]->x, v[0]->y), b(v[1]->x, v[1]->y), c(v[2]->x, v[2]->y);
            const glm::dvec2 q(at.x + 0.5, at.y + 0.5);
            const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
            const double l1 = ((b.x - q.x) * (c.y - q.y) - (c.x - q.x) * (b.y - q.y)) / area;
            const double l2 = ((c.x - q.x) * (a.y - q.y) - (a.x - q.x) * (c.y - q.y)) / area;
            const double l3 = 1.0 - l1 - l2;
            for (int ch = 0; ch < 3; ++ch) {
                const double want = l1 * v[0]->I[ch] + l2 * v[1]->I[ch] + l3 * v[2]->I[ch];
                INFO("trial " << trial << " " << to_string(trace, i) << " " << to_string(sl));
                // 1e-5: single-precision interpolation of values <= ~1 over < 200 pixels.
                REQUIRE_THAT(px.I_p[ch], WithinAbs(want, 1e-5));
            }
            ++pixels_checked;
        }
    }
    CHECK(pixels_checked > 10000);
}

TEST_CASE("Every scanline record satisfies the lecture's three formulas with its own numbers",
          "[raster][exact]") {
    Scene s = ortho_scene(64, 64);
    s.objects = {
        triangles_object({world(s, 8.3f, 3.1f), world(s, 60.2f, 30.7f), world(s, 20.9f, 61.4f)},
                         {{0, 1, 2}}, {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}})};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    REQUIRE(trace.scanlines.size() > 50);
    for (const ScanlineRecord& sl : trace.scanlines) {
        INFO(to_string(sl));
        // Vertex 1 is shared by both crossed edges: the top vertex above the middle one.
        const TriangleRecord& t = trace.triangles[sl.triangle];
        const VertexRecord& v1 = trace.vertices[sl.half == 0 ? t.top : t.bottom];
        const VertexRecord& v2 = trace.vertices[t.mid];
        const VertexRecord& v3 = trace.vertices[sl.half == 0 ? t.bottom : t.top];
        const double y_p = sl.y + 0.5, y_1 = v1.y, y_2 = v2.y, y_3 = v3.y;
        // The half is the one whose rows hold y_p: upper y_top <= y_p < y_mid.
        CHECK((sl.half == 0 ? (y_1 <= y_p && y_p < y_2) : (y_2 <= y_p && y_p < y_1)));
        // The recorded terms are the lecture's weights:
        const double wa1 = (y_p - y_2) / (y_1 - y_2);
        const double wa2 = (y_1 - y_p) / (y_1 - y_2);
        const double wb1 = (y_p - y_3) / (y_1 - y_3);
        const double wb3 = (y_1 - y_p) / (y_1 - y_3);
        CHECK_THAT(sl.w_a1, WithinAbs(wa1, 1e-6));
        CHECK_THAT(sl.w_a2, WithinAbs(wa2, 1e-6));
        CHECK_THAT(sl.w_b1, WithinAbs(wb1, 1e-6));
        CHECK_THAT(sl.w_b3, WithinAbs(wb3, 1e-6));
        // I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
        CHECK_THAT(sl.I_a.r, WithinAbs(v1.I.r * wa1 + v2.I.r * wa2, 1e-6));
        CHECK_THAT(sl.I_b.r, WithinAbs(v1.I.r * wb1 + v3.I.r * wb3, 1e-6));
        CHECK_THAT(sl.x_a, WithinAbs(v1.x * wa1 + v2.x * wa2, 1e-4));
        CHECK_THAT(sl.x_b, WithinAbs(v1.x * wb1 + v3.x * wb3, 1e-4));
        // I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)
        for (std::uint32_t i = sl.first_pixel; i < sl.first_pixel + sl.pixel_count; ++i) {
            const PixelRecord& p = trace.pixels[i];
            const double x_p = sl.first_x + (i - sl.first_pixel) + 0.5;
            const double want = sl.I_a.g * (sl.x_b - x_p) / (double(sl.x_b) - sl.x_a) +
                                sl.I_b.g * (x_p - sl.x_a) / (double(sl.x_b) - sl.x_a);
            CHECK_THAT(p.I_p.g, WithinAbs(want, 1e-6));
        }
    }
}

TEST_CASE("A tessellated screen-filling grid covers every pixel exactly once",
          "[raster][coverage]") {
    // 97 × 61 pixels, covered by one quad of 11 × 11 cells (12 × 12 vertices, 242
    // triangles). Its cells are 97/11 × 61/11 px, so many edges pass near pixel centres.
    Scene s = ortho_scene(97, 61);
    const float hw = 97 / 2.0f, hh = 61 / 2.0f;
    Object grid;
    grid.mesh = make_quad({glm::vec3(-hw, -hh, 0), {hw, -hh, 0}, {hw, hh, 0}, {-hw, hh, 0}}, 11);
    // Jitter the inner vertices: still a tiling, no longer a regular one.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> j(-1.5f, 1.5f);
    for (int i = 1; i < 11; ++i)
        for (int k = 1; k < 11; ++k)
            grid.mesh.positions[i * 12 + k] += glm::vec3(j(rng), j(rng), 0);
    s.objects = {grid};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    const auto h = hits(trace);
    CHECK(h.size() == 97u * 61u);
    for (const auto& [xy, count] : h) {
        INFO("pixel (" << xy.first << ", " << xy.second << ")");
        REQUIRE(count == 1);
    }
}

TEST_CASE("Fans and strips are watertight: no cracks, no double hits", "[raster][coverage]") {
    Scene s = ortho_scene(80, 80);
    SECTION("a fan of 17 triangles round an off-centre point") {
        std::vector<glm::vec3> p = {world(s, 41.3f, 38.7f)};
        std::vector<Triangle> tris;
        const int n = 17;
        for (int i = 0; i < n; ++i) {
            const float a = 2.0f * 3.14159265f * float(i) / float(n);
            p.push_back(world(s, 40.0f + 33.0f * std::cos(a), 40.0f + 33.0f * std::sin(a)));
        }
        // The rim runs clockwise on screen = counter-clockwise in world (y up).
        for (int i = 0; i < n; ++i)
            tris.push_back({0, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % n)});
        s.objects = {triangles_object(p, tris)};
    }
    SECTION("a strip of needle triangles") {
        std::vector<glm::vec3> p;
        std::vector<Triangle> tris;
        for (int i = 0; i <= 40; ++i) {
            p.push_back(world(s, 2.0f + 1.9f * float(i), 3.3f));
            p.push_back(world(s, 2.0f + 1.9f * float(i) + 0.37f, 76.1f));
        }
        for (std::uint32_t i = 0; i < 40; ++i) {
            tris.push_back({2 * i, 2 * i + 1, 2 * i + 2});
            tris.push_back({2 * i + 1, 2 * i + 3, 2 * i + 2});
        }
        s.objects = {triangles_object(p, tris)};
    }
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    const auto h = hits(trace);
    REQUIRE(h.size() > 1000);
    for (const auto& [xy, count] : h) {
        INFO("pixel (" << xy.first << ", " << xy.second << ")");
        REQUIRE(count == 1);
    }
    // No crack: every pixel centre strictly inside the outline (by an independent edge test
    // against the triangles, with a margin) was hit.
    const Mesh& m = s.objects[0].mesh;
    for (int y = 0; y < 80; ++y) {
        for (int x = 0; x < 80; ++x) {
            const glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
            bool inside = false;
            for (const Triangle& t : m.triangles) {
                glm::vec2 v[3];
                for (int k = 0; k < 3; ++k) {
                    const glm::vec3 w = m.positions[t[k]];
                    v[k] = {w.x + 40.0f, 40.0f - w.y};
                }
                const double e0 = edge_fn(v[0], v[1], q), e1 = edge_fn(v[1], v[2], q),
                             e2 = edge_fn(v[2], v[0], q);
                const double margin = 1e-3;
                if ((e0 > margin && e1 > margin && e2 > margin) ||
                    (e0 < -margin && e1 < -margin && e2 < -margin))
                    inside = true;
            }
            if (inside) {
                INFO("pixel (" << x << ", " << y << ") is inside but was not drawn");
                REQUIRE(h.count({x, y}) == 1);
            }
        }
    }
}

TEST_CASE("Degenerate and awkward triangles take defined paths", "[raster][edge-cases]") {
    Scene s = ortho_scene(32, 32);
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    SECTION("a zero-area triangle is skipped and says why") {
        s.objects = {
            triangles_object({world(s, 2, 2), world(s, 10, 10), world(s, 20, 20)}, {{0, 1, 2}})};
        const RenderStats st = render(s, {}, img, rec);
        REQUIRE(trace.triangles.size() == 1);
        CHECK(trace.triangles[0].outcome == std::uint32_t(TriangleOutcome::ZeroArea));
        CHECK(trace.pixels.empty());
        CHECK(st.triangles_skipped == 1);
    }
    SECTION("horizontal edges (y_1 = y_2) give one half and no division by zero") {
        // Flat-top triangle: y = 4.5 for two vertices, apex at y = 20.5; rows 4..19 → 16 rows
        s.objects = {triangles_object({world(s, 4, 4.5f), world(s, 28, 4.5f), world(s, 16, 20.5f)},
                                      {{0, 2, 1}})};
        render(s, {}, img, rec);
        CHECK(trace.scanlines.size() == 16);
        for (const ScanlineRecord& sl : trace.scanlines) {
            CHECK(sl.half == 1);
            CHECK(std::isfinite(sl.x_a));
            CHECK(std::isfinite(sl.I_a.r));
        }
    }
    SECTION("vertices exactly on pixel centres follow the top-left rule") {
        // A right triangle with corners on centres (4.5, 4.5), (12.5, 4.5), (4.5, 12.5):
        // its top edge (y = 4.5) and left edge (x = 4.5) are inside, the centres on the
        // hypotenuse x + y = 17 are not (it is a right edge). Pixel (x, y) has its centre at
        // (x + 0.5, y + 0.5), so it is drawn when x >= 4, y >= 4 and x + y + 1 < 17: row y
        // (4 <= y <= 11) holds x = 4 … 15 − y, that is 12 − y pixels, and in all
        // 8 + 7 + … + 1 = 36 pixels.
        s.objects = {triangles_object(
            {world(s, 4.5f, 4.5f), world(s, 4.5f, 12.5f), world(s, 12.5f, 4.5f)}, {{0, 1, 2}})};
        render(s, {}, img, rec);
        CHECK(trace.pixels.size() == 36);
    }
    SECTION("a needle thinner than a pixel draws only the centres it covers") {
        s.objects = {triangles_object(
            {world(s, 10.4f, 1), world(s, 10.6f, 1), world(s, 10.55f, 30)}, {{0, 2, 1}})};
        render(s, {}, img, rec);
        for (std::uint32_t i = 0; i < trace.pixels.size(); ++i)
            CHECK(locate_pixel(trace, i).x == 10);
        CHECK(trace.pixels.size() > 5);
    }
    SECTION("a triangle far off screen draws nothing") {
        s.objects = {triangles_object(
            {world(s, 5000, 5000), world(s, 6000, 5000), world(s, 5000, 6000)}, {{0, 1, 2}})};
        const RenderStats st = render(s, {}, img, rec);
        CHECK(trace.pixels.empty());
        CHECK(st.pixels_tested == 0);
    }
    SECTION("NaN or inf coordinates are a clear error naming the vertex") {
        s.objects = {triangles_object({world(s, 5, 5), {NAN, 0, 0}, world(s, 5, 20)}, {{0, 1, 2}})};
        CHECK_THROWS_WITH(render(s, {}, img), Contains("objects/0 (test): vertex 1 is not finite"));
        s.objects[0].mesh.positions[1] = {INFINITY, 0, 0};
        CHECK_THROWS_AS(render(s, {}, img), InputError);
    }
}

TEST_CASE("A triangle partly behind the camera is clipped at the near plane",
          "[raster][edge-cases][clipping]") {
    // Perspective camera at the origin looking down −z; one vertex behind it (z = +2).
    Scene s = ortho_scene(64, 64);
    s.camera.projection = Projection::Perspective;
    s.camera.eye = {0, 0, 0};
    s.camera.target = {0, 0, -1};
    s.camera.fov_y_degrees = 90;
    s.camera.near = 0.5f;
    s.objects = {triangles_object({{-1, -1, -3}, {1, -1, -3}, {0, 0.5f, 2}}, {{0, 1, 2}})};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    const RenderStats st = render(s, {}, img, rec);
    CHECK(st.clipped == 1);
    // One vertex behind: the part in front is a quad → two sub-triangles, two clip vertices.
    REQUIRE(trace.triangles.size() == 2);
    CHECK(trace.triangles[1].clip_part == 1);
    int clip_vertices = 0;
    for (const VertexRecord& v : trace.vertices) clip_vertices += v.vertex == kNone;
    CHECK(clip_vertices == 2);
    CHECK(!trace.pixels.empty());
    for (const PixelRecord& p : trace.pixels) CHECK((std::isfinite(p.I_p.r) && p.z_p >= -1.0f));
    // The two halves of the quad share their diagonal: no double hits.
    for (const auto& [xy, count] : hits(trace)) REQUIRE(count == 1);
}

TEST_CASE("Triangles reaching far beyond the image are clipped to the guard band, exactly",
          "[raster][edge-cases][clipping]") {
    // Screen coordinates of 1e8 pixels: the rasterizer cuts such triangles 16384 pixels
    // beyond the image's edges, in screen space, so what is visible is unchanged.
    Scene s = ortho_scene(64, 48);
    Image img;
    Trace trace;
    TraceRecorder rec(trace);
    SECTION("a fan around an on-screen centre covers every pixel exactly once") {
        // Twelve spokes to a circle of radius 1e8 px: every edge but the spokes' far ends is
        // shared, and the far parts are cut by several guard lines.
        std::vector<glm::vec3> p = {world(s, 32.3f, 23.7f)};
        std::vector<Triangle> tris;
        for (int i = 0; i < 12; ++i) {
            const double a = 2.0 * 3.14159265358979 * (i + 0.37) / 12.0;
            p.push_back(world(s, float(32.3 + 1e8 * std::cos(a)), float(23.7 + 1e8 * std::sin(a))));
            tris.push_back({0, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % 12)});
        }
        s.objects = {triangles_object(p, tris)};
        const RenderStats st = render(s, {}, img, rec);
        CHECK(st.clipped == 12);
        const auto h = hits(trace);
        CHECK(h.size() == 64u * 48u);
        for (const auto& [xy, count] : h) REQUIRE(count == 1);
        CHECK_NOTHROW(validate_trace(trace, "fan"));
        // Where two triangles cut their shared spoke, they make the same vertex, bit for bit
        // (each cut is computed from the edge's canonical end).
        std::map<std::pair<long, long>, std::vector<const VertexRecord*>> at;
        for (const VertexRecord& r : trace.vertices)
            if (r.vertex == kNone) at[{std::lround(r.x / 4), std::lround(r.y / 4)}].push_back(&r);
        int shared = 0;
        for (const auto& [place, rs] : at) {
            for (const VertexRecord* r : rs) {
                CHECK(r->x == rs[0]->x);
                CHECK(r->y == rs[0]->y);
                CHECK(r->P == rs[0]->P);
            }
            shared += rs.size() > 1 ? 1 : 0;
        }
        CHECK(shared >= 12);
    }
    SECTION("I_p is still the barycentric value of the original triangle") {
        // One Gouraud triangle with screen corners far outside, lit differently at each
        // corner (explicit normals), drawn over the whole image.
        const glm::vec2 q[3] = {{-3.0e6f, -2.0e6f}, {5.0e6f, 40.0f}, {30.0f, 9.0e6f}};
        s.objects = {triangles_object(
            {world(s, q[0].x, q[0].y), world(s, q[1].x, q[1].y), world(s, q[2].x, q[2].y)},
            {{0, 1, 2}}, {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}})};
        render(s, {}, img, rec);
        REQUIRE(trace.pixels.size() == 64u * 48u);
        CHECK_NOTHROW(validate_trace(trace, "big"));
        // The mesh vertices' records keep their own screen positions and intensities.
        const VertexRecord* v[3] = {&trace.vertices[0], &trace.vertices[1], &trace.vertices[2]};
        const glm::dvec2 a(v[0]->x, v[0]->y), b(v[1]->x, v[1]->y), c(v[2]->x, v[2]->y);
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
            const PixelPlace at = locate_pixel(trace, i);
            const glm::dvec2 x(at.x + 0.5, at.y + 0.5);
            const double l1 = ((b.x - x.x) * (c.y - x.y) - (c.x - x.x) * (b.y - x.y)) / area;
            const double l2 = ((c.x - x.x) * (a.y - x.y) - (a.x - x.x) * (c.y - x.y)) / area;
            const double want = l1 * v[0]->I.r + l2 * v[1]->I.r + (1.0 - l1 - l2) * v[2]->I.r;
            REQUIRE_THAT(trace.pixels[i].I_p.r, WithinAbs(want, 1e-5));
        }
        // The guard vertices say where they lie: P = P_from + t (P_to − P_from).
        int guard_vertices = 0;
        for (const VertexRecord& r : trace.vertices) {
            if (r.vertex != kNone) continue;
            ++guard_vertices;
            const VertexRecord& f = trace.vertices[r.clip_from];
            const VertexRecord& t = trace.vertices[r.clip_to];
            const glm::vec3 P = f.P + r.clip_t * (t.P - f.P);
            CHECK_THAT(double(glm::length(P - r.P)), WithinAbs(0.0, 1e-6 * glm::length(f.P - t.P)));
            const bool on_a_line =
                std::abs(r.x + 16384.0f) < 1.0f || std::abs(r.x - (64 + 16384.0f)) < 1.0f ||
                std::abs(r.y + 16384.0f) < 1.0f || std::abs(r.y - (48 + 16384.0f)) < 1.0f;
            CHECK(on_a_line);
        }
        CHECK(guard_vertices >= 3);
    }
    SECTION("a vertex exactly on a guard line is kept, not doubled") {
        // Screen x = 64 + 16384 is the right guard line; one corner lies on it, the next far
        // beyond it. The edge between them is not cut (that would double the corner and
        // leave a zero-area fan part); only the edge from beyond back to the screen is.
        s.objects = {triangles_object(
            {world(s, 16448.0f, 10), world(s, 3e6f, 20), world(s, 30, 40)}, {{0, 1, 2}})};
        render(s, {}, img, rec);
        CHECK_NOTHROW(validate_trace(trace, "on a line"));
        for (const TriangleRecord& t : trace.triangles)
            CHECK(TriangleOutcome(t.outcome) == TriangleOutcome::Drawn);
        std::set<std::pair<float, float>> places;
        for (const VertexRecord& r : trace.vertices) CHECK(places.insert({r.x, r.y}).second);
        CHECK(trace.vertices.size() == 4);  // 3 mesh vertices and 1 cut
    }
    SECTION("a triangle wholly beyond one guard line is off screen") {
        s.objects = {triangles_object(
            {world(s, 1e6f, 10), world(s, 2e6f, 10), world(s, 1.5e6f, 3e6f)}, {{0, 1, 2}})};
        const RenderStats st = render(s, {}, img, rec);
        CHECK(st.triangles_skipped == 1);
        REQUIRE(trace.triangles.size() == 1);
        CHECK(TriangleOutcome(trace.triangles[0].outcome) == TriangleOutcome::OffScreen);
        CHECK(trace.pixels.empty());
    }
}

TEST_CASE("Traced and untraced renders write bit-identical images", "[raster][trace]") {
    Scene s = every_branch_scene();
    SECTION("perspective") {}
    SECTION("orthographic") {
        s.camera.projection = Projection::Orthographic;
        s.camera.ortho_height = 6;
    }
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        RenderOptions o;
        o.shading = mode;
        Image plain, traced;
        render(s, o, plain);
        Trace trace;
        TraceRecorder rec(trace);
        render(s, o, traced, rec);
        INFO("mode " << to_string(mode));
        REQUIRE(plain.color.size() == traced.color.size());
        CHECK(same_colours(plain, traced));
        CHECK(std::memcmp(plain.depth.data(), traced.depth.data(),
                          plain.depth.size() * sizeof(float)) == 0);
        CHECK_NOTHROW(validate_trace(trace, "trace"));
    }
}

TEST_CASE("Phong lanes record what evaluate_local_model computes, term by term",
          "[raster][trace][exact]") {
    // Opaque Phong pixels are lit 32 at a time (traced or not). Every lighting they record
    // must be, bit for bit, what the plain function gives for the same N, V, L and shadow.
    Scene s = every_branch_scene();
    SECTION("perspective") {}
    SECTION("orthographic") {
        s.camera.projection = Projection::Orthographic;
        s.camera.ortho_height = 6;
    }
    RenderOptions o;
    o.shading = ShadingMode::Phong;
    Image img;
    Trace trace;
    TraceRecorder rec(trace);
    render(s, o, img, rec);
    const std::size_t n = s.lights.size();
    REQUIRE(trace.header.light_count == n);
    std::size_t checked = 0, shadowed = 0, schlick = 0;
    for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
        if (!(trace.pixels[i].flags & PixelLit)) continue;
        const PixelPlace at = locate_pixel(trace, i);
        REQUIRE(at.lighting != kNone);
        const LightingRecord& r = trace.lightings[at.lighting];
        const TriangleRecord& tri = trace.triangles[trace.scanlines[at.scanline].triangle];
        const Material& m = s.materials[s.objects[tri.object].material];
        std::vector<LightSample> samples(n);
        for (std::size_t l = 0; l < n; ++l) {
            const LightTermRecord& t = trace.light_terms[first_light_term(trace, at.lighting) + l];
            samples[l].L = t.L;
            samples[l].L_p = s.lights[l].L_p;
            samples[l].in_shadow = ShadowResult(t.shadow) == ShadowResult::Blocked;
            shadowed += samples[l].in_shadow ? 1 : 0;
        }
        // The point light's L is taken at the recorded surface point.
        CHECK(samples[0].L == glm::normalize(s.lights[0].position - r.P));
        const LocalModel want = evaluate_local_model(m, r.N, r.V, samples);
        INFO(to_string(trace, i));
        for (std::size_t l = 0; l < n; ++l) {
            const LightTermRecord& t = trace.light_terms[first_light_term(trace, at.lighting) + l];
            const LightTerms& w = want.lights[l];
            REQUIRE(t.R == w.R);
            REQUIRE(t.cos_theta == w.cos_theta);
            REQUIRE(t.cos_alpha == w.cos_alpha);
            REQUIRE(t.cos_n_alpha == w.cos_n_alpha);
            REQUIRE(t.K_r == w.K_r);
            REQUIRE(t.L_d == w.L_d);
            REQUIRE(t.L_r == w.L_r);
        }
        REQUIRE(r.L_d == want.L_d);
        REQUIRE(r.L_r == want.L_r);
        REQUIRE(r.L_c == want.L_c);
        REQUIRE(r.L_surface == want.L_surface);
        REQUIRE(r.cos_beta == want.cos_beta);
        REQUIRE(r.K_t == want.K_t);
        // The pixel's I_p is the lit L_p', and the image holds it where nothing nearer
        // came later.
        REQUIRE(trace.pixels[i].I_p == r.L_surface);
        schlick += m.specular == SpecularModel::Schlick ? 1 : 0;
        ++checked;
    }
    // Every branch was exercised: many pixels, some in shadow, some Schlick.
    CHECK(checked > 3000);
    CHECK(shadowed > 100);
    CHECK(schlick > 100);
}

TEST_CASE("A point under a sphere is in its shadow, and the trace says which light",
          "[raster][shadow]") {
    // Floor y = −1, sphere radius 1 at (0, 0.5, 0), point light straight above at y = 8.
    Scene s = ortho_scene(64, 64);
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = {0, 10, 0.001f};
    s.camera.target = {0, 0, 0};
    s.camera.up = {0, 0, -1};
    s.camera.ortho_height = 8;
    s.lights[0] = Light{};
    s.lights[0].position = {0, 8, 0};
    Object floor;
    floor.mesh = make_quad({glm::vec3(-4, -1, 4), {4, -1, 4}, {4, -1, -4}, {-4, -1, -4}}, 4);
    s.objects = {floor};
    Object ball;
    ball.mesh = make_uv_sphere({0, 0.5f, 0}, 1, 12, 16);
    s.objects.push_back(ball);
    RenderOptions o;
    o.shading = ShadingMode::Phong;
    Trace trace;
    TraceOptions to;
    to.object = 0;  // the floor only
    TraceRecorder rec(trace, to);
    Image img;
    render(s, o, img, rec);
    const PixelIndex index = make_pixel_index(trace);
    auto shadow_at = [&](int x, int y) {
        const auto hits_xy = seek_pixel(trace, index, x, y);
        REQUIRE(hits_xy.size() == 1);
        const PixelPlace at = locate_pixel(trace, hits_xy[0]);
        REQUIRE(at.lighting != kNone);
        return ShadowResult(trace.light_terms[first_light_term(trace, at.lighting)].shadow);
    };
    // Screen centre (32, 32) is world (0, ·, 0): right below the sphere. The image corner
    // (2, 2) is world (−3.75, ·, −3.75): in the open.
    CHECK(shadow_at(32, 32) == ShadowResult::Blocked);
    CHECK(shadow_at(2, 2) == ShadowResult::Lit);
    // The shadowed floor gets no direct light, so the fraction rule gives it no ambient
    // either: I_p = 0 (the image there shows the sphere, drawn later and nearer).
    CHECK(trace.pixels[seek_pixel(trace, index, 32, 32)[0]].I_p == glm::vec3(0.0f));
    CHECK(trace.pixels[seek_pixel(trace, index, 2, 2)[0]].I_p.r > 0.1f);
}

TEST_CASE("A transparent pane composites K_t · L_b + (1 − K_t) · I_p", "[raster][transparency]") {
    Scene s = ortho_scene(32, 32);
    s.background = {0.0f, 0.0f, 1.0f};
    Material glass;
    glass.transparent = true;
    glass.K_0 = 0.9f;
    glass.K_1 = 0.2f;
    s.materials.push_back(glass);
    Object pane =
        triangles_object({world(s, 0, 0, 1), world(s, 0, 32, 1), world(s, 32, 0, 1)}, {{0, 1, 2}});
    pane.material = 1;
    s.objects = {pane};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    REQUIRE(!trace.pixels.empty());
    REQUIRE(trace.composites.size() == trace.pixels.size());
    for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
        const PixelRecord& p = trace.pixels[i];
        const PixelPlace at = locate_pixel(trace, i);
        REQUIRE(at.composite == i);  // every pixel of the pane is composited, in order
        const CompositeRecord& c = trace.composites[at.composite];
        CHECK(c.pixel == i);
        CHECK(c.L_b == glm::vec3(0, 0, 1));  // the background behind the pane
        // The view is head-on (β = 0): K_t = K_0 = 0.9
        CHECK_THAT(c.K_t, WithinAbs(0.9, 1e-6));
        for (int ch = 0; ch < 3; ++ch)
            CHECK_THAT(c.L_t[ch], WithinAbs(0.9 * c.L_b[ch] + 0.1 * p.I_p[ch], 1e-6));
        CHECK(img.color[std::size_t(at.y) * 32 + std::size_t(at.x)] == c.L_t);
    }
}

TEST_CASE("Flat transparency blends with the face's own K_t, unchanged across the face",
          "[raster][transparency]") {
    // A glass sphere over a blue background, flat shaded: each face is lit once, at its
    // centroid, and that lighting's K_t is the weight of L_b at every pixel of the face.
    Scene s = ortho_scene(48, 48);
    s.background = {0.0f, 0.0f, 1.0f};
    Material glass;
    glass.transparent = true;
    glass.K_0 = 0.9f;
    glass.K_1 = 0.2f;
    glass.p = 2.0f;
    s.materials = {glass};
    Object ball;
    ball.mesh = make_uv_sphere({0, 0, 0}, 20, 6, 8);
    s.objects = {ball};
    RenderOptions o;
    o.shading = ShadingMode::Flat;
    Image img;
    Trace trace;
    TraceRecorder rec(trace);
    render(s, o, img, rec);
    REQUIRE(!trace.composites.empty());
    std::set<float> weights;
    for (const CompositeRecord& c : trace.composites) {
        const PixelPlace at = locate_pixel(trace, c.pixel);
        const ScanlineRecord& sl = trace.scanlines[at.scanline];
        const TriangleRecord& tri = trace.triangles[sl.triangle];
        REQUIRE(tri.lighting != kNone);
        const float K_t = trace.lightings[tri.lighting].K_t;
        CHECK(sl.K_t_a == K_t);
        CHECK(sl.K_t_b == K_t);
        CHECK(c.K_t == K_t);  // bit for bit, not an interpolation of equal values
        weights.insert(K_t);
    }
    // K_t = K_0 − (K_0 − K_1)(1 − cos β)^p differs from face to face (the view is head-on
    // only at the middle), and stays between K_1 and K_0.
    CHECK(weights.size() > 10);
    CHECK(*weights.begin() >= 0.2f);
    CHECK(*weights.rbegin() <= 0.9f);
}

TEST_CASE("Flat shading lights each face once; Phong lights every pixel", "[raster]") {
    Scene s = ortho_scene(48, 48);
    Object ball;
    ball.mesh = make_uv_sphere({0, 0, 0}, 20, 6, 8);
    s.objects = {ball};
    RenderOptions o;
    Image img;
    o.shading = ShadingMode::Flat;
    Trace flat;
    TraceRecorder rec(flat);
    const RenderStats f = render(s, o, img, rec);
    CHECK(f.lighting_evaluations == ball.mesh.triangles.size());  // 2·8·5 = 80 faces
    for (std::uint32_t i = 0; i < flat.pixels.size(); ++i) {
        const TriangleRecord& t =
            flat.triangles[flat.scanlines[locate_pixel(flat, i).scanline].triangle];
        CHECK(flat.pixels[i].I_p == t.I_flat);
        CHECK((flat.pixels[i].flags & PixelLit) == 0);  // lit per face, not per pixel
    }
    o.shading = ShadingMode::Gouraud;
    CHECK(render(s, o, img).lighting_evaluations == ball.mesh.positions.size());  // 2 + 5·8 = 42
    o.shading = ShadingMode::Phong;
    const RenderStats ph = render(s, o, img);
    CHECK(ph.lighting_evaluations == ph.pixels_written);
}
