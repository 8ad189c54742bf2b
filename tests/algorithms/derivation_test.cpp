// Derivations (derivation.h): a traced Gouraud triangle with hand-chosen intensities is
// explained in the lecture's notation (docs/lecture.md §4.4.2 step 3), with the recorded numbers.
#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shadelab/derivation.h"
#include "shadelab/formula.h"
#include "shadelab/raster.h"
#include "shadelab/steps.h"
#include "shadelab/trace.h"

#include "check.h"

using namespace shadelab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

// One Gouraud triangle in a 16 × 16 orthographic view whose world (x, y) is screen
// (x + 8, 8 − y). Screen vertices: T = (4, 2), M = (14, 8), B = (2, 14); mesh order T, B, M
// (counter-clockwise in world space).
//
// The light travels along −z, so L = (0, 0, 1); K_d = 1, K_r = 0 and a zero constant ambient
// make each vertex intensity I = L_d = cos θ = N·L, the z of its unit normal:
//     T: N = (0, 0, 1)        → I = 1.0
//     M: N = (0, 4, 3) / 5    → I = 0.6
//     B: N = (3, 0, 4) / 5    → I = 0.8
Scene gouraud_triangle_scene() {
    Scene s;
    s.width = 16;
    s.height = 16;
    s.shading = ShadingMode::Gouraud;
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = {0, 0, 10};
    s.camera.target = {0, 0, 0};
    s.camera.ortho_height = 16;
    s.camera.near = 1;
    s.camera.far = 20;
    Light light;
    light.type = LightType::Directional;
    light.direction = {0, 0, -1};
    light.L_p = {1, 1, 1};
    light.shadows = false;
    s.lights = {light};
    Material m;
    m.K_d = {1, 1, 1};
    m.K_r = {0, 0, 0};
    m.n = 1;
    m.ambient = AmbientMode::Constant;
    m.ambient_constant = {0, 0, 0};
    s.materials = {m};
    Object o;
    o.name = "triangle";
    o.mesh.positions = {{-4, 6, 0}, {-6, -6, 0}, {6, 0, 0}};  // T, B, M
    o.mesh.triangles = {{0, 1, 2}};
    o.mesh.normals = {{0, 0, 1}, {3, 0, 4}, {0, 4, 3}};
    s.objects = {o};
    return s;
}

Trace traced(const Scene& scene) {
    Trace t;
    TraceRecorder recorder(t);
    Image image;
    render(scene, RenderOptions{}, image, recorder);
    return t;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

// The one pixel record at (x, y).
std::uint32_t pixel_at(const Trace& t, int x, int y) {
    const auto hits = seek_pixel(t, make_pixel_index(t), x, y);
    REQUIRE(hits.size() == 1);
    return hits[0];
}

std::string n3(float v) {
    return format_number(v, 3);
}
std::string n4(float v) {
    return format_number(v, 4);
}

// Float arithmetic on these small numbers (|v| < 16, a few operations) is within a few ulp
// of 16, about 1e-5: that is the tolerance against the exact fractions worked out by hand.
constexpr double kTol = 1e-5;

}  // namespace

TEST_CASE("derive_pixel shows the lecture's I_a, I_b and I_p with the recorded numbers",
          "[derivation]") {
    const Trace t = traced(gouraud_triangle_scene());
    REQUIRE(t.triangles.size() == 1);

    // Pixel (5, 4): x_p = 5.5, y_p = 4.5, in the upper half (2 <= y_p < 8), where
    // 1 = top T (v0), 2 = middle M (v2), 3 = bottom B (v1).
    const std::uint32_t p = pixel_at(t, 5, 4);
    const PixelRecord& px = t.pixels[p];
    const ScanlineRecord& sl = t.scanlines[locate_pixel(t, p).scanline];
    const std::string text = joined(derive_pixel(t, p));
    INFO(text);

    CHECK_THAT(text, Contains("pixel (5, 4): centre (x_p, y_p) = (5.5, 4.5)"));
    CHECK_THAT(text, Contains("upper half: 1 = v0, 2 = v2, 3 = v1"));
    CHECK_THAT(text, Contains("y_1 = 2.000, y_2 = 8.000, y_3 = 14.000"));

    // The recorded vertex intensities are the hand-chosen ones.
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const VertexRecord& v1 = t.vertices[role[0]];
    const VertexRecord& v2 = t.vertices[role[1]];
    const VertexRecord& v3 = t.vertices[role[2]];
    CHECK(v1.y == 2.0f);
    CHECK(v2.y == 8.0f);
    CHECK(v3.y == 14.0f);
    CHECK_THAT(v1.I.r, WithinAbs(1.0, kTol));
    CHECK_THAT(v2.I.r, WithinAbs(0.6, kTol));
    CHECK_THAT(v3.I.r, WithinAbs(0.8, kTol));

    SECTION("I_a on edge 1–2") {
        // w_a1 = (y_p − y_2)/(y_1 − y_2) = (4.5 − 8)/(2 − 8) = 7/12 = 0.58333
        // w_a2 = (y_1 − y_p)/(y_1 − y_2) = (2 − 4.5)/(2 − 8) = 5/12 = 0.41667
        // I_a  = 1.0 · 7/12 + 0.6 · 5/12 = 0.58333 + 0.25 = 5/6 = 0.83333
        CHECK_THAT(sl.w_a1, WithinAbs(7.0 / 12, kTol));
        CHECK_THAT(sl.w_a2, WithinAbs(5.0 / 12, kTol));
        CHECK_THAT(sl.I_a.r, WithinAbs(5.0 / 6, kTol));
        CHECK(n3(sl.I_a.r) == "0.833");
        CHECK_THAT(text,
                   Contains("I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)"));
        CHECK_THAT(text, Contains("= " + n3(v1.I.r) + " · (4.5 − " + n3(v2.y) + ")/(" + n3(v1.y) +
                                  " − " + n3(v2.y) + ") + " + n3(v2.I.r) + " · (" + n3(v1.y) +
                                  " − 4.5)/(" + n3(v1.y) + " − " + n3(v2.y) + ")"));
        CHECK_THAT(text, Contains("= " + n3(v1.I.r) + " · " + n4(sl.w_a1) + " + " + n3(v2.I.r) +
                                  " · " + n4(sl.w_a2) + " = " + n3(sl.I_a.r)));
        CHECK_THAT(text, Contains("= 1.000 · 0.5833 + 0.600 · 0.4167 = 0.833"));
    }
    SECTION("I_b on edge 1–3") {
        // w_b1 = (4.5 − 14)/(2 − 14) = 19/24 = 0.79167, w_b3 = (2 − 4.5)/(2 − 14) = 5/24
        // I_b  = 1.0 · 19/24 + 0.8 · 5/24 = (19 + 4)/24 = 23/24 = 0.95833
        CHECK_THAT(sl.I_b.r, WithinAbs(23.0 / 24, kTol));
        CHECK(n3(sl.I_b.r) == "0.958");
        CHECK_THAT(text,
                   Contains("I_b = I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (y_1 − y_p)/(y_1 − y_3)"));
        CHECK_THAT(text, Contains("= " + n3(v1.I.r) + " · " + n4(sl.w_b1) + " + " + n3(v3.I.r) +
                                  " · " + n4(sl.w_b3) + " = " + n3(sl.I_b.r)));
    }
    SECTION("x_a and x_b, the crossings") {
        // x_a = 4 · 7/12 + 14 · 5/12 = (28 + 70)/12 = 98/12 = 8.16667
        // x_b = 4 · 19/24 + 2 · 5/24 = (76 + 10)/24 = 43/12 = 3.58333
        CHECK_THAT(sl.x_a, WithinAbs(98.0 / 12, kTol));
        CHECK_THAT(sl.x_b, WithinAbs(43.0 / 12, kTol));
        CHECK_THAT(text,
                   Contains("x_a = x_1 (y_p − y_2)/(y_1 − y_2) + x_2 (y_1 − y_p)/(y_1 − y_2)"));
        CHECK_THAT(text, Contains(" = " + n3(sl.x_a)));
        CHECK_THAT(text, Contains(" = " + n3(sl.x_b)));
    }
    SECTION("I_p along the span") {
        // x_b − x_p = 43/12 − 66/12 = −23/12,  x_p − x_a = 66/12 − 98/12 = −32/12,
        // x_b − x_a = 43/12 − 98/12 = −55/12 (b lies left of a here):
        // I_p = 5/6 · 23/55 + 23/24 · 32/55 = (460 + 736)/1320 = 299/330 = 0.90606
        CHECK_THAT(px.I_p.r, WithinAbs(299.0 / 330, kTol));
        CHECK(n3(px.I_p.r) == "0.906");
        CHECK_THAT(text,
                   Contains("I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)"));
        const SpanWeights w = span_weights(sl.x_a, sl.x_b, 5.5f);
        CHECK_THAT(w.w_a, WithinAbs(23.0 / 55, kTol));
        CHECK_THAT(text,
                   Contains("= " + n3(sl.I_a.r) + " · (" + n3(sl.x_b) + " − 5.5)/(" + n3(sl.x_b) +
                            " − " + n3(sl.x_a) + ") + " + n3(sl.I_b.r) + " · (5.5 − " + n3(sl.x_a) +
                            ")/(" + n3(sl.x_b) + " − " + n3(sl.x_a) + ")"));
        CHECK_THAT(text, Contains("= " + n3(sl.I_a.r) + " · " + n4(w.w_a) + " + " + n3(sl.I_b.r) +
                                  " · " + n4(w.w_b) + " = " + n3(px.I_p.r)));
        CHECK_THAT(text, Contains("= 0.833 · 0.4182 + 0.958 · 0.5818 = 0.906"));
    }
    SECTION("the vertices' lighting") {
        // Each vertex of a Gouraud triangle shows its local model: L_d = K_d · L_p · cos θ.
        CHECK_THAT(text, Contains("I = local model:"));
        CHECK_THAT(text, Contains("L_d = K_d · L_p · cos θ"));
        CHECK_THAT(text, Contains("(given by the scene)"));  // explicit normals
    }
}

TEST_CASE("Below the middle vertex, vertex 1 is the bottom one", "[derivation]") {
    const Trace t = traced(gouraud_triangle_scene());
    // Row 10 (y_p = 10.5) is in the lower half (8 <= y_p < 14): 1 = B (v1), 2 = M (v2),
    // 3 = T (v0). The scanline of triangle record 0 at row 10, by seeking:
    const auto s = seek_scanline(t, 0, 10);
    REQUIRE(s);
    const ScanlineRecord& sl = t.scanlines[*s];
    CHECK(sl.half == 1);
    // w_a1 = (10.5 − 8)/(14 − 8) = 5/12; I_a = 0.8 · 5/12 + 0.6 · 7/12 = (4 + 4.2)/12 = 0.68333
    // x_a  = 2 · 5/12 + 14 · 7/12 = 108/12 = 9
    CHECK_THAT(sl.I_a.r, WithinAbs(8.2 / 12, kTol));
    CHECK_THAT(sl.x_a, WithinAbs(9.0, kTol));
    const std::string text = joined(derive_scanline(t, *s));
    INFO(text);
    CHECK_THAT(text, Contains("scanline y_p = 10.5 (row 10, lower half: 1 = v1, 2 = v2, 3 = v0)"));
    CHECK_THAT(text, Contains("y_1 = 14.000, y_2 = 8.000, y_3 = 2.000"));
    CHECK_THAT(text, Contains(" = " + n3(sl.I_a.r)));
    CHECK(n3(sl.I_a.r) == "0.683");
}

TEST_CASE("A pixel hidden by the depth test shows its interpolated I_p and that it was not written",
          "[derivation][edge-cases]") {
    // A second, larger triangle 1 unit behind the first (z = −1), drawn after it: at pixel
    // (5, 4) its record fails the depth test. Its record still holds a defined I_p (the
    // lecture's interpolation at that pixel, never a number left over from another step),
    // and the derivation says the pixel was not written.
    Scene scene = gouraud_triangle_scene();
    Object behind = scene.objects[0];
    behind.mesh.positions = {{-8, 8, -1}, {-8, -8, -1}, {8, 0, -1}};
    scene.objects.push_back(behind);
    const Trace t = traced(scene);
    const auto hits = seek_pixel(t, make_pixel_index(t), 5, 4);
    REQUIRE(hits.size() == 2);
    const PixelRecord& front = t.pixels[hits[0]];
    const PixelRecord& back = t.pixels[hits[1]];
    REQUIRE((front.flags & PixelDepthPass) != 0);
    REQUIRE((back.flags & PixelDepthPass) == 0);

    const std::string text = joined(derive_pixel(t, hits[1]));
    INFO(text);
    // Row 4 of the back triangle, upper half: I_1 = 1.000 (v0), I_2 = 0.600, I_3 = 0.800;
    // x_a = 9.000, x_b = 0.000, so at x_p = 5.5:
    //   I_a = 1.000 · 0.4375 + 0.600 · 0.5625 = 0.775,  I_b = 1.000 · 0.7188 + 0.800 · 0.2812
    //   = 0.944,  I_p = 0.775 · (0 − 5.5)/(0 − 9) + 0.944 · (5.5 − 9)/(0 − 9)
    //   = 0.775 · 0.6111 + 0.944 · 0.3889 = 0.841.
    CHECK_THAT(text, Contains("= 0.775 · 0.6111 + 0.944 · 0.3889 = 0.841"));
    CHECK(n3(back.I_p.r) == "0.841");
    CHECK_THAT(text, Contains("not written: the depth test below failed"));
    CHECK_THAT(text, Contains("hidden behind a nearer surface: not written"));
    // The front record shows its result, and says nothing of a failed test.
    const std::string front_text = joined(derive_pixel(t, hits[0]));
    CHECK_THAT(front_text, Contains("= 0.833 · 0.4182 + 0.958 · 0.5818 = 0.906"));
    CHECK_THAT(front_text, !Contains("not written: the depth test"));
}

TEST_CASE("Each formula has its own text, and derivations quote that text", "[derivation]") {
    // The formula panel, the figures and `shadelab trace show` all format from formula_text,
    // so a Gouraud pixel's derivation must carry its three formulas word for word, and each
    // text must define the symbol its step computes (a swapped case would print the wrong one).
    const std::pair<Formula, std::string> defines[] = {
        {Formula::NormalAverage, "N_v = "}, {Formula::LocalModel, "L = "},
        {Formula::EdgeA, "I_a = "},         {Formula::EdgeB, "I_b = "},
        {Formula::Span, "I_p = "},          {Formula::NormalSpan, "N_p = "},
        {Formula::Composite, "L_t = "},
    };
    std::set<std::string> texts;
    for (const auto& [f, symbol] : defines) {
        const std::string text = formula_text(f);
        INFO("formula " << int(f) << ": " << text);
        CHECK(text.rfind(symbol, 0) == 0);
        CHECK(texts.insert(text).second);
    }
    const Trace t = traced(gouraud_triangle_scene());
    const std::vector<std::string> lines = derive_pixel(t, pixel_at(t, 5, 4));
    INFO(joined(lines));
    for (Formula f : {Formula::EdgeA, Formula::EdgeB, Formula::Span}) {
        INFO("formula " << int(f));
        CHECK(std::count(lines.begin(), lines.end(), "  " + std::string(formula_text(f))) == 1);
    }
}

TEST_CASE("A derivation is data: each line names its formula, its value and its record",
          "[derivation]") {
    const Trace t = traced(gouraud_triangle_scene());
    const std::uint32_t pixel = pixel_at(t, 5, 4);
    const std::vector<DerivationLine> lines = derive_pixel_lines(t, pixel);
    // The printed derivation is these lines, as trace show prints them.
    CHECK(to_text(lines) == derive_pixel(t, pixel));
    const PixelPlace at = locate_pixel(t, pixel);
    const ScanlineRecord& sl = t.scanlines[at.scanline];
    auto find = [&](Formula f) -> const DerivationLine* {
        for (const DerivationLine& l : lines)
            if (l.formula == f) return &l;
        return nullptr;
    };
    const DerivationLine* I_a = find(Formula::EdgeA);
    const DerivationLine* I_p = find(Formula::Span);
    REQUIRE(I_a != nullptr);
    REQUIRE(I_p != nullptr);
    // I_a comes from the scanline record, I_p from the pixel record; their values are the
    // recorded numbers as printed, their symbolic forms the table's.
    CHECK(I_a->record.kind == RecordKind::Scanlines);
    CHECK(I_a->record.index == at.scanline);
    CHECK(I_a->name == "I_a");
    CHECK(I_a->symbolic == formula_symbolic(Formula::EdgeA));
    CHECK(I_a->value == format_rgb(sl.I_a));
    REQUIRE(I_a->steps.size() == 2);
    CHECK(I_p->record.kind == RecordKind::Pixels);
    CHECK(I_p->record.index == pixel);
    CHECK(I_p->value == format_rgb(t.pixels[pixel].I_p));
    // The vertices' local-model lines name their lighting records.
    std::size_t lambert = 0;
    for (const DerivationLine& l : lines) {
        if (l.formula != Formula::L_d) continue;
        ++lambert;
        CHECK(l.record.kind == RecordKind::Lightings);
        CHECK(l.symbolic == formula_symbolic(Formula::L_d));
    }
    CHECK(lambert == 3);  // one per vertex, all three channels equal (K_d, L_p grey)
}

TEST_CASE("Hidden pixels hold defined values: Gouraud its I_p, Phong 0", "[derivation][trace]") {
    Scene scene = gouraud_triangle_scene();
    Object behind = scene.objects[0];
    behind.mesh.positions = {{-8, 8, -1}, {-8, -8, -1}, {8, 0, -1}};
    scene.objects.push_back(behind);
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        INFO(to_string(mode));
        scene.shading = mode;
        const Trace t = traced(scene);
        std::size_t hidden = 0;
        for (std::uint32_t i = 0; i < t.pixels.size(); ++i) {
            const PixelRecord& px = t.pixels[i];
            if (px.flags & PixelDepthPass) continue;
            ++hidden;
            const PixelPlace at = locate_pixel(t, i);
            const ScanlineRecord& sl = t.scanlines[at.scanline];
            const SpanWeights w = span_weights(sl.x_a, sl.x_b, float(at.x) + 0.5f);
            if (mode == ShadingMode::Gouraud)
                CHECK(px.I_p == interpolate_span(sl.I_a, sl.I_b, w));
            else
                CHECK(px.I_p == glm::vec3(0.0f));
            CHECK(at.lighting == kNone);
        }
        CHECK(hidden > 50);  // the front triangle hides part of the back one
    }
}

TEST_CASE("A derivation in Japanese has the same formulas and numbers, in Japanese words",
          "[derivation][lang]") {
    const Trace t = traced(gouraud_triangle_scene());
    const std::uint32_t pixel = pixel_at(t, 5, 4);
    DerivationOptions ja;
    ja.language = Language::Japanese;
    const std::vector<DerivationLine> en_lines = derive_pixel_lines(t, pixel);
    const std::vector<DerivationLine> ja_lines = derive_pixel_lines(t, pixel, ja);
    REQUIRE(en_lines.size() == ja_lines.size());
    for (std::size_t i = 0; i < en_lines.size(); ++i) {
        // Line by line the same formula, symbolic form, substitutions and value.
        CHECK(en_lines[i].formula == ja_lines[i].formula);
        CHECK(en_lines[i].symbolic == ja_lines[i].symbolic);
        CHECK(en_lines[i].steps == ja_lines[i].steps);
        CHECK(en_lines[i].value == ja_lines[i].value);
    }
    const std::string text = joined(to_text(ja_lines));
    INFO(text);
    CHECK_THAT(text, Contains("画素 (5, 4): 中心 (x_p, y_p) = (5.5, 4.5)"));
    CHECK_THAT(text, Contains("走査線 y_p = 4.5（行 4, 上半分: 1 = v0"));
    CHECK_THAT(text, Contains("グーローシェーディング"));
    CHECK_THAT(text, Contains("深度: z_p = "));
    CHECK_THAT(text, !Contains("scanline"));
    ja.language = Language::JapaneseEnglish;
    CHECK_THAT(joined(derive_pixel(t, pixel, ja)),
               Contains("走査線 y_p = 4.5（行 4, 上半分: 1 = v0, 2 = v2, 3 = v1)  (scanline y_p = "
                        "4.5 (row 4, upper half: 1 = v0, 2 = v2, 3 = v1))"));
}

TEST_CASE("format_rgb merges equal channels and keeps different ones", "[derivation]") {
    CHECK(format_rgb({0.5f, 0.5f, 0.5f}) == "0.500");
    CHECK(format_rgb({0.5f, 0.25f, -1.0f}) == "(0.500, 0.250, −1.000)");
    CHECK(format_rgb({0.5f, 0.5f, 0.25f}, 2) == "(0.50, 0.50, 0.25)");
}

TEST_CASE("A student's step in the trace: the line gives the formula's value, then the trace's",
          "[derivation]") {
    // L_d made by a function that halves it: at T (N = L, K_d = L_p = 1) the lecture's
    // K_d · L_p · cos θ is 1 · 1 · 1 = 1, the trace records 0.5. The line may not claim
    // "= 0.500" after "1.000 · 1.000 · 1.000": it gives 1.000, then the recorded 0.500.
    StepFunctions halved = reference_steps();
    halved.diffuse = [](glm::vec3 K_d, glm::vec3 L_p, float cos_theta) {
        return 0.5f * K_d * L_p * std::max(cos_theta, 0.0f);
    };
    const Scene scene = gouraud_triangle_scene();
    RenderOptions options;
    options.steps = &halved;
    Trace student;
    {
        TraceRecorder recorder(student);
        Image image;
        render(scene, options, image, recorder);
    }
    const Trace reference = traced(scene);
    const std::string theirs = joined(derive_vertex(student, 0));
    const std::string ours = joined(derive_vertex(reference, 0));
    INFO(theirs);
    CHECK_THAT(theirs, Contains("L_d = K_d · L_p · cos θ = 1.000 · 1.000 · 1.000 = 1.000 (≠ 0.500, "
                                "this trace's L_d: the function that computed it does not follow "
                                "this formula)"));
    CHECK_THAT(ours, Contains("L_d = K_d · L_p · cos θ = 1.000 · 1.000 · 1.000 = 1.000"));
    CHECK(ours.find("≠") == std::string::npos);
    // The interpolations downstream agree with their own (recorded) inputs: no mark there.
    const std::string pixel = joined(derive_pixel(student, pixel_at(student, 5, 4)));
    INFO(pixel);
    CHECK(pixel.find("this trace's I_") == std::string::npos);
}
