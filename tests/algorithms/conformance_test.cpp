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
//
// The oracle and the meshes are in support/ (conformance_oracle.h, random_meshes.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "shadelab/error.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

#include "scenes.h"
#include "support/conformance_oracle.h"
#include "support/random_meshes.h"

using namespace shadelab;
using namespace shadelab::test;
using namespace shadelab::test::conformance;

namespace {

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

// Renders one random case (and, drawn, its other winding) and checks it, the footprint and
// the winding too: fans reaching 1e30 px as well, since the guard band cuts from the end
// nearer its line (see the cases below). Returns whether it was rendered; counts into `tally`.
bool check_random_case(const RandomCase& c, Tally& tally, int& compared, int& clipped) {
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
        far += c.far < 1e12 ? 0 : 1;
        straddling += c.straddles ? 1 : 0;
        if (check_random_case(c, tally, compared, clipped))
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
