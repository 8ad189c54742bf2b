// The seam of step functions (steps.h): a render with the reference table takes the plain
// path and still gives the fast path's bits, and a deliberately wrong function shows its
// error in the trace at exactly the records that used it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>

#include "scenes.h"
#include "shadelab/raster.h"
#include "shadelab/steps.h"
#include "shadelab/trace.h"

namespace {

using namespace shadelab;

template <class T, class A>
bool same_bytes(const std::vector<T, A>& a, const std::vector<T, A>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_trace(const Trace& a, const Trace& b) {
    return std::memcmp(&a.header, &b.header, sizeof a.header) == 0 &&
           same_bytes(a.objects, b.objects) && same_bytes(a.normals, b.normals) &&
           same_bytes(a.contributions, b.contributions) && same_bytes(a.vertices, b.vertices) &&
           same_bytes(a.lightings, b.lightings) && same_bytes(a.light_terms, b.light_terms) &&
           same_bytes(a.triangles, b.triangles) && same_bytes(a.scanlines, b.scanlines) &&
           same_bytes(a.pixels, b.pixels) && same_bytes(a.composites, b.composites);
}

struct Traced {
    Image image;
    Trace trace;
    RenderStats stats;
};

Traced render_traced(const Scene& scene, const RenderOptions& options,
                     const TraceOptions& trace_options = {}) {
    Traced out;
    TraceRecorder recorder(out.trace, trace_options);
    out.stats = render(scene, options, out.image, recorder);
    return out;
}

// One Gouraud triangle of the 48 × 36 orthographic test view, with explicit vertex normals
// so that I_1, I_2, I_3 differ; vertex 2 faces away from the light.
Scene one_triangle(ShadingMode mode) {
    Scene s = test::ortho_scene(48, 36);
    s.shading = mode;
    const glm::vec3 L = -s.lights[0].direction;  // towards the light
    s.objects = {test::triangles_object(
        {test::world(s, 4.2f, 2.6f), test::world(s, 40.3f, 14.1f), test::world(s, 11.7f, 30.4f)},
        {{0, 2, 1}},
        {glm::vec3(0, 0, 1), -L + glm::vec3(0, 0, 0.2f), glm::vec3(0.6f, 0.0f, 0.8f)})};
    return s;
}

// The mirror image of the lecture's I_a: I_1 takes the weight of I_2 and back.
glm::vec3 swapped_edge_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    return I_1 * w.w_2 + I_2 * w.w_1;
}
// Lambert without the clamp at cos θ < 0.
glm::vec3 unclamped_diffuse(glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
    return K_d * L_p * cos_theta;
}
// Phong's N_p without the normalisation.
glm::vec3 unnormalised_N_p(glm::vec3 N_a, glm::vec3 N_b, SpanWeights w, glm::vec3) {
    return interpolate_span(N_a, N_b, w);
}

}  // namespace

TEST_CASE("The reference table on the plain path gives the fast path's image and trace bytes",
          "[steps][raster][exact]") {
    const Scene scene = test::every_branch_scene();
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        INFO("mode " << to_string(mode));
        RenderOptions fast;
        fast.shading = mode;
        RenderOptions plain = fast;
        plain.steps = &reference_steps();
        Image fast_image, plain_image;
        render(scene, fast, fast_image);
        render(scene, plain, plain_image);
        CHECK(test::same_colours(fast_image, plain_image));
        const Traced a = render_traced(scene, fast), b = render_traced(scene, plain);
        CHECK(test::same_colours(a.image, fast_image));
        CHECK(test::same_colours(b.image, fast_image));
        CHECK(same_trace(a.trace, b.trace));
        CHECK(a.trace.pixels.size() > 1000);  // the view is really drawn
        // Cut by max_bytes, or a region and an object: the same records on both paths (the
        // lanes count the lightings they owe, so the cut falls where the plain path's does).
        TraceOptions cut_small, cut_large, window;
        cut_small.max_bytes = 20000;
        cut_large.max_bytes = 150000;
        window.region_x0 = 30, window.region_y0 = 20, window.region_x1 = 70, window.region_y1 = 60;
        window.object = 1;
        for (const TraceOptions& t : {cut_small, cut_large, window}) {
            INFO("max_bytes " << t.max_bytes << ", object " << t.object);
            const Traced c = render_traced(scene, fast, t), d = render_traced(scene, plain, t);
            CHECK(same_trace(c.trace, d.trace));
            CHECK(c.trace.header.truncated == (t.max_bytes < 1000000 ? 1u : 0u));
        }
    }
}

TEST_CASE("A table's empty entries take the reference functions", "[steps][raster]") {
    const Scene scene = one_triangle(ShadingMode::Gouraud);
    StepFunctions only_I_a{};  // every entry empty but one
    only_I_a.edge_I = swapped_edge_I;
    StepFunctions full = reference_steps();
    full.edge_I = swapped_edge_I;
    RenderOptions a, b;
    a.steps = &only_I_a;
    b.steps = &full;
    const Traced x = render_traced(scene, a), y = render_traced(scene, b);
    CHECK(same_trace(x.trace, y.trace));
    CHECK(test::same_colours(x.image, y.image));
}

TEST_CASE(
    "A swapped I_a shows in every scanline record where the weights differ, and nowhere "
    "before",
    "[steps][raster]") {
    const Scene scene = one_triangle(ShadingMode::Gouraud);
    StepFunctions wrong = reference_steps();
    wrong.edge_I = swapped_edge_I;
    RenderOptions ref_options, wrong_options;
    wrong_options.steps = &wrong;
    const Traced ref = render_traced(scene, ref_options);
    const Traced got = render_traced(scene, wrong_options);

    // Nothing before the scanlines changes: the vertices and their lightings are the same.
    CHECK(same_bytes(ref.trace.vertices, got.trace.vertices));
    CHECK(same_bytes(ref.trace.lightings, got.trace.lightings));
    REQUIRE(ref.trace.scanlines.size() == got.trace.scanlines.size());
    // Rows 3 .. 13 above the middle vertex (centres 3.5 .. 13.5 in [2.6, 14.1)), 14 .. 29 below.
    REQUIRE(ref.trace.scanlines.size() == 27);

    std::size_t differing = 0;
    for (std::size_t k = 0; k < ref.trace.scanlines.size(); ++k) {
        const ScanlineRecord& r = ref.trace.scanlines[k];
        const ScanlineRecord& g = got.trace.scanlines[k];
        INFO("scanline " << k << " y = " << r.y);
        // x_a, x_b and the weights are not the replaced step: the same bits.
        CHECK(g.x_a == r.x_a);
        CHECK(g.x_b == r.x_b);
        CHECK(g.w_a1 == r.w_a1);
        CHECK(g.w_a2 == r.w_a2);
        // I_a: the reference is I_1 w_1 + I_2 w_2; the wrong one I_1 w_2 + I_2 w_1, exactly.
        const auto roles = scanline_roles(ref.trace, r);
        const glm::vec3 I_1 = ref.trace.vertices[roles[0]].I, I_2 = ref.trace.vertices[roles[1]].I,
                        I_3 = ref.trace.vertices[roles[2]].I;
        CHECK(r.I_a == I_1 * r.w_a1 + I_2 * r.w_a2);
        CHECK(g.I_a == I_1 * r.w_a2 + I_2 * r.w_a1);
        CHECK(g.I_b == I_1 * r.w_b3 + I_3 * r.w_b1);
        if (g.I_a != r.I_a) ++differing;
    }
    // Vertex 1 of each half has a different I from vertex 2, and w_1 = w_2 = 1/2 holds on no
    // row (the middle of edge 1–2 falls between pixel centres): every scanline is wrong.
    CHECK(differing == ref.trace.scanlines.size());
    // The pixels follow: their I_p interpolates the wrong I_a and I_b with the right weights.
    REQUIRE(ref.trace.pixels.size() == got.trace.pixels.size());
    const PixelPlace at = locate_pixel(got.trace, 100);
    const ScanlineRecord& s = got.trace.scanlines[at.scanline];
    const SpanWeights w = span_weights(s.x_a, s.x_b, float(at.x) + 0.5f);
    CHECK(got.trace.pixels[100].I_p == interpolate_span(s.I_a, s.I_b, w));
    CHECK(got.trace.pixels[100].I_p != ref.trace.pixels[100].I_p);
    CHECK_FALSE(test::same_colours(ref.image, got.image));
}

TEST_CASE("An unclamped Lambert term changes only the lighting of the vertex that faces away",
          "[steps][lighting]") {
    const Scene scene = one_triangle(ShadingMode::Gouraud);
    StepFunctions wrong = reference_steps();
    wrong.diffuse = unclamped_diffuse;
    RenderOptions ref_options, wrong_options;
    wrong_options.steps = &wrong;
    const Traced ref = render_traced(scene, ref_options);
    const Traced got = render_traced(scene, wrong_options);
    REQUIRE(ref.trace.lightings.size() == 3);  // one per vertex
    const glm::vec3 K_d = scene.materials[0].K_d, L_p = scene.lights[0].L_p;
    int facing_away = 0;
    for (std::uint32_t v = 0; v < 3; ++v) {
        const LightTermRecord& r = ref.trace.light_terms[v];
        const LightTermRecord& g = got.trace.light_terms[v];
        INFO("vertex " << v << " cos θ = " << r.cos_theta);
        CHECK(g.cos_theta == r.cos_theta);
        if (r.cos_theta >= 0.0f) {
            CHECK(g.L_d == r.L_d);  // where cos θ >= 0 the clamp does nothing
        } else {
            // Vertex 1 (mesh index 1) faces away: the reference gives 0, the slip K_d L_p cos θ.
            CHECK(v == 1);
            CHECK(r.L_d == glm::vec3(0.0f));
            CHECK(g.L_d == K_d * L_p * r.cos_theta);
            CHECK(g.L_d.r < 0.0f);
            ++facing_away;
        }
        if (r.cos_theta >= 0.0f) {  // the other vertices' lightings are the same, whole
            CHECK(std::memcmp(&ref.trace.lightings[v], &got.trace.lightings[v],
                              sizeof(LightingRecord)) == 0);
        }
    }
    CHECK(facing_away == 1);
}

TEST_CASE("An unnormalised N_p reaches the Phong lighting of every lit pixel, not the lanes",
          "[steps][phong]") {
    const Scene scene = one_triangle(ShadingMode::Phong);
    StepFunctions wrong = reference_steps();
    wrong.phong_normal = unnormalised_N_p;
    RenderOptions options;
    options.steps = &wrong;
    const Traced got = render_traced(scene, options);
    REQUIRE(got.trace.lightings.size() > 300);
    std::size_t short_normals = 0;
    for (std::uint32_t i = 0; i < got.trace.pixels.size(); ++i) {
        const PixelPlace at = locate_pixel(got.trace, i);
        if (at.lighting == kNone) continue;
        const ScanlineRecord& s = got.trace.scanlines[at.scanline];
        const SpanWeights w = span_weights(s.x_a, s.x_b, float(at.x) + 0.5f);
        // The lighting used the table's N_p as it came: N_a, N_b interpolated, not unit.
        const glm::vec3 N = got.trace.lightings[at.lighting].N;
        CHECK(N == interpolate_span(s.I_a, s.I_b, w));
        if (glm::length(N) < 0.999f) ++short_normals;
    }
    // The unit normals at the vertices differ, so their blends inside are shorter than 1.
    CHECK(short_normals > 100);
}
