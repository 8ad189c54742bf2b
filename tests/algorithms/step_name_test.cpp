// Steps named by meaning (trace.h: find_step): what a lesson, the player or a figure says
// ("scanline y = 12 of triangle 3") resolves to the record, or to an error naming what exists.
#include <catch2/catch.hpp>

#include "scenes.h"
#include "shadelab/error.h"
#include "shadelab/trace.h"

namespace {

using namespace shadelab;
using Catch::Matchers::Contains;
using Kind = StepName::Kind;

// Two triangles of the 48 × 36 test view: a quad's halves from screen (8, 6) to (40, 30),
// and a third triangle in front of them (z = 1) over the quad's middle, drawn last.
Trace quad_trace() {
    Scene s = test::ortho_scene(48, 36);
    const auto at = [&](float x, float y, float z = 0.0f) { return test::world(s, x, y, z); };
    s.objects = {
        test::triangles_object({at(8, 6), at(40, 6), at(40, 30), at(8, 30)},
                               {{0, 3, 2}, {0, 2, 1}}),
        test::triangles_object({at(20, 10, 1), at(30, 20, 1), at(20, 20, 1)}, {{0, 2, 1}})};
    Trace t;
    TraceRecorder recorder(t);
    Image image;
    render(s, RenderOptions{}, image, recorder);
    return t;
}

}  // namespace

TEST_CASE("A step named by meaning resolves to its record", "[trace][steps]") {
    const Trace t = quad_trace();
    SECTION("a vertex of an object") {
        const RecordRef r = find_step(t, {Kind::MeshVertex, 0, 2});
        REQUIRE(r.kind == RecordKind::Vertices);
        CHECK(t.vertices[r.index].object == 0);
        CHECK(t.vertices[r.index].vertex == 2);
        // Screen (40, 30), up to the float rounding of the projection (a few ulps of 40).
        CHECK_THAT(t.vertices[r.index].x, Catch::Matchers::WithinAbs(40.0, 1e-4));
        CHECK_THAT(t.vertices[r.index].y, Catch::Matchers::WithinAbs(30.0, 1e-4));
    }
    SECTION("a triangle and one of its scanlines") {
        const RecordRef tri = find_step(t, {Kind::MeshTriangle, 0, 0, 1});
        REQUIRE(tri.kind == RecordKind::Triangles);
        CHECK(t.triangles[tri.index].triangle == 1);
        StepName row{Kind::Scanline, 0, 0, 1};
        row.y = 12;
        const RecordRef s = find_step(t, row);
        REQUIRE(s.kind == RecordKind::Scanlines);
        CHECK(t.scanlines[s.index].y == 12);
        CHECK(t.scanlines[s.index].triangle == tri.index);
    }
    SECTION("a pixel: the record that decided it, the nearer triangle drawn last") {
        StepName px{Kind::Pixel};
        px.x = 22, px.y = 18;  // inside the front triangle (20..30 × 10..20)
        const RecordRef r = find_step(t, px);
        REQUIRE(r.kind == RecordKind::Pixels);
        const PixelPlace at = locate_pixel(t, r.index);
        CHECK(at.x == 22);
        CHECK(at.y == 18);
        CHECK((t.pixels[r.index].flags & PixelDepthPass) != 0);
        CHECK(t.triangles[t.scanlines[at.scanline].triangle].object == 1);
    }
}

TEST_CASE("A step that is not in the trace is an error naming what is", "[trace][steps][errors]") {
    const Trace t = quad_trace();
    StepName bad{Kind::MeshTriangle, 0, 0, 40};
    REQUIRE_THROWS_WITH(find_step(t, bad, "lesson.json: /steps/4"),
                        Contains("lesson.json: /steps/4") &&
                            Contains("triangle 40 of object 0 is not in the trace; it holds "
                                     "triangles 0..1"));
    CHECK_THROWS_AS(find_step(t, bad), InputError);
    StepName object{Kind::WholeObject, 5};
    CHECK_THROWS_WITH(find_step(t, object), Contains("it holds objects 0..1"));
    StepName vertex{Kind::MeshVertex, 1, 9};
    CHECK_THROWS_WITH(find_step(t, vertex), Contains("it holds vertices 0..2"));
    StepName row{Kind::Scanline, 0, 0, 0};
    row.y = 33;  // the quad's rows are 6..29
    CHECK_THROWS_WITH(find_step(t, row), Contains("it holds the triangle's rows 6..29"));
    StepName outside{Kind::Pixel};
    outside.x = 60, outside.y = 3;
    CHECK_THROWS_WITH(find_step(t, outside), Contains("outside the 48×36 image"));
    // A trace of a region: what it holds are runs, and the message says why.
    {
        Scene s = test::ortho_scene(48, 36);
        const auto at = [&](float x, float y) { return test::world(s, x, y); };
        s.objects = {test::triangles_object({at(2, 2), at(10, 2), at(6, 8), at(20, 2), at(28, 2),
                                             at(24, 8), at(38, 2), at(46, 2), at(42, 8)},
                                            {{0, 2, 1}, {3, 5, 4}, {6, 8, 7}})};
        TraceOptions left_and_right;  // the middle triangle (x 20..28) is outside the region
        left_and_right.region_x0 = 0, left_and_right.region_x1 = 12;
        Trace u;
        TraceRecorder r(u, left_and_right);
        Image image;
        render(s, RenderOptions{}, image, r);
        StepName middle{Kind::MeshTriangle, 0, 0, 1};
        CHECK_THROWS_WITH(find_step(u, middle),
                          Contains("it holds triangles 0 (recorded in the region 0,0 to 12,"));
    }
    StepName empty{Kind::Pixel};
    empty.x = 2, empty.y = 2;
    CHECK_THROWS_WITH(find_step(t, empty), Contains("no triangle drew there"));
}
