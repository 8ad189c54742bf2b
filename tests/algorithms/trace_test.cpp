// The trace's own functions (trace.h): where a pixel record sits (locate_pixel), which
// vertices play 1, 2, 3 on a scanline (scanline_roles), seeking, selective and truncated
// recording, validation, and the one-line summaries that failed assertions print.
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "shadelab/error.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

#include "check.h"
#include "scenes.h"

using namespace shadelab;
using namespace shadelab::test;
using Catch::Matchers::Contains;

TEST_CASE("scanline_roles makes vertex 1 the one both crossed edges share", "[trace]") {
    // Screen vertices T = (4, 2), M = (14, 8), B = (2, 14), in mesh order T, B, M
    // (vertex records 0, 1, 2). Above M (2 <= y_p < 8) the crossed edges T–M and T–B meet
    // at T: roles (1, 2, 3) = (T, M, B) = records (0, 2, 1). Below M (8 <= y_p < 14) the
    // edges B–M and B–T meet at B: (1, 2, 3) = (B, M, T) = records (1, 2, 0).
    Scene s = ortho_scene(16, 16);
    s.objects = {triangles_object({world(s, 4, 2), world(s, 2, 14), world(s, 14, 8)}, {{0, 1, 2}})};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    REQUIRE(trace.triangles.size() == 1);
    REQUIRE(trace.vertices.size() == 3);
    for (std::uint32_t v = 0; v < 3; ++v) REQUIRE(trace.vertices[v].vertex == v);
    const auto upper = seek_scanline(trace, 0, 4);   // y_p = 4.5
    const auto lower = seek_scanline(trace, 0, 10);  // y_p = 10.5
    REQUIRE(upper);
    REQUIRE(lower);
    const ScanlineRecord& su = trace.scanlines[*upper];
    const ScanlineRecord& sd = trace.scanlines[*lower];
    CHECK(su.half == 0);
    CHECK(sd.half == 1);
    SHADELAB_CHECK_EQ(scanline_roles(trace, su), (std::array<std::uint32_t, 3>{0, 2, 1}));
    SHADELAB_CHECK_EQ(scanline_roles(trace, sd), (std::array<std::uint32_t, 3>{1, 2, 0}));
    // Rows 2..7 are upper, 8..13 lower: every scanline's y_p lies in its half.
    for (const ScanlineRecord& sl : trace.scanlines) {
        INFO(to_string(sl));
        const auto role = scanline_roles(trace, sl);
        const float y_1 = trace.vertices[role[0]].y, y_2 = trace.vertices[role[1]].y;
        CHECK(
            (sl.half == 0 ? (y_1 <= y_p(sl) && y_p(sl) < y_2) : (y_2 <= y_p(sl) && y_p(sl) < y_1)));
    }
    CHECK(trace.scanlines.size() == 12);
}

TEST_CASE("locate_pixel finds a pixel's scanline and column from the records' order alone",
          "[trace]") {
    // Three scanlines by hand: row 7 with 2 pixels from x = 5, row 8 with none, row 9 with 3
    // pixels from x = 1. Pixel records 0, 1 belong to row 7 (x = 5, 6); records 2, 3, 4 to
    // row 9 (x = 1, 2, 3), the empty scanline owning none.
    Trace t;
    t.scanlines.resize(3);
    t.scanlines[0].y = 7;
    t.scanlines[0].first_pixel = 0;
    t.scanlines[0].first_x = 5;
    t.scanlines[0].pixel_count = 2;
    t.scanlines[1].y = 8;
    t.scanlines[1].first_pixel = 2;
    t.scanlines[1].first_x = 0;
    t.scanlines[1].pixel_count = 0;
    t.scanlines[2].y = 9;
    t.scanlines[2].first_pixel = 2;
    t.scanlines[2].first_x = 1;
    t.scanlines[2].pixel_count = 3;
    t.pixels.resize(5);
    const int want[5][3] = {{0, 5, 7}, {0, 6, 7}, {2, 1, 9}, {2, 2, 9}, {2, 3, 9}};
    for (std::uint32_t i = 0; i < 5; ++i) {
        INFO("pixel record " << i);
        const PixelPlace at = locate_pixel(t, i);
        CHECK(at.scanline == std::uint32_t(want[i][0]));
        CHECK(at.x == want[i][1]);
        CHECK(at.y == want[i][2]);
        CHECK(at.lighting == kNone);
        CHECK(at.composite == kNone);
    }
    // A record beyond the pixels has no place.
    CHECK(locate_pixel(t, 5).scanline == kNone);
}

TEST_CASE("The one-line summaries show the record's numbers", "[trace]") {
    // y = 10 → y_p = 10.5; the other fields as given, at the precisions of trace.cpp.
    ScanlineRecord sl;
    sl.triangle = 3;
    sl.half = 1;
    sl.y = 10;
    sl.x_a = 9.0f;
    sl.x_b = 3.5f;
    sl.I_a = {0.68333f, 0.1f, 0.2f};  // the summary shows the red channel
    sl.I_b = {0.5f, 0.3f, 0.4f};
    sl.pixel_count = 6;
    CHECK(to_string(sl) ==
          "scanline{tri 3 half 1 y_p 10.500 x_a 9.0000 x_b 3.5000 I_a 0.6833 I_b 0.5000 "
          "pixels 6}");
    // Pixel record 1 of a scanline at row 7 starting at x = 5 is pixel (6, 7).
    Trace t;
    t.scanlines.resize(1);
    t.scanlines[0].y = 7;
    t.scanlines[0].first_x = 5;
    t.scanlines[0].pixel_count = 2;
    t.pixels.resize(2);
    t.pixels[1].flags = PixelDepthPass;
    t.pixels[1].z_p = 0.25f;
    t.pixels[1].I_p = {0.5f, 0.25f, 0.125f};
    CHECK(to_string(t, 1) ==
          "pixel{scanline 0 (6, 7) flags 1 z_p 0.25000 I_p (0.5000, 0.2500, 0.1250)}");
}

TEST_CASE("Seeking finds a scanline of a triangle and every record of a pixel", "[trace]") {
    Scene s = ortho_scene(40, 40);
    s.objects = {
        triangles_object({world(s, 2, 2), world(s, 3, 38), world(s, 38, 20)}, {{0, 1, 2}})};
    Trace trace;
    TraceRecorder rec(trace);
    Image img;
    render(s, {}, img, rec);
    const auto sl = seek_scanline(trace, 0, 20);
    REQUIRE(sl);
    CHECK(trace.scanlines[*sl].y == 20);
    CHECK_FALSE(seek_scanline(trace, 0, 39));
    const PixelIndex index = make_pixel_index(trace);
    const auto px = seek_pixel(trace, index, 10, 20);
    REQUIRE(px.size() == 1);
    const PixelPlace at = locate_pixel(trace, px[0]);
    CHECK(at.x == 10);
    CHECK(at.y == 20);
    CHECK(trace.scanlines[at.scanline].y == 20);
    CHECK(seek_pixel(trace, index, 39, 0).empty());
}

TEST_CASE("Selective tracing records only the region asked for", "[trace]") {
    Scene s = ortho_scene(40, 40);
    s.objects = {triangles_object({world(s, 0, 0), world(s, 0, 40), world(s, 40, 0)}, {{0, 1, 2}})};
    Trace trace;
    TraceOptions o;
    o.region_x0 = 5;
    o.region_y0 = 6;
    o.region_x1 = 10;
    o.region_y1 = 8;
    TraceRecorder rec(trace, o);
    Image img;
    render(s, {}, img, rec);
    CHECK(trace.scanlines.size() == 2);  // rows 6 and 7
    CHECK(trace.pixels.size() == 10);    // x = 5..9 on each, all inside the triangle
    // A scanline's pixels start at the region's edge, not at the span's.
    for (const ScanlineRecord& sl : trace.scanlines) {
        CHECK(sl.first_x == 5);
        CHECK(sl.pixel_count == 5);
    }
    for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
        const PixelPlace at = locate_pixel(trace, i);
        CHECK((at.x >= 5 && at.x < 10));
        CHECK(at.y == 6 + int(i / 5));
    }
}

TEST_CASE("A trace cut short by max_bytes, or limited to a region, stays consistent", "[trace]") {
    // Every mode, including the Phong lanes whose lightings are recorded when a batch is
    // lit: the records that are there must validate, and the image must not change.
    const Scene s = every_branch_scene();
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        INFO("mode " << to_string(mode));
        RenderOptions o;
        o.shading = mode;
        Image plain;
        render(s, o, plain);
        SECTION(std::string("max_bytes ") + std::string(to_string(mode))) {
            Trace trace;
            TraceOptions to;
            to.max_bytes = 60000;
            TraceRecorder rec(trace, to);
            Image img;
            render(s, o, img, rec);
            CHECK(trace.header.truncated == 1);
            // The budget holds the vectors' capacity, not only their records: they never
            // pass it, and the records fill at least a third of it (a reallocation needs the
            // old buffer and the new one at once, both counted).
            CHECK(rec.capacity_bytes() <= to.max_bytes);
            CHECK(trace.byte_size() <= to.max_bytes);
            CHECK(trace.byte_size() * 3 >= to.max_bytes);
            CHECK_NOTHROW(validate_trace(trace, "truncated"));
            CHECK(same_colours(plain, img));
        }
        SECTION(std::string("region ") + std::string(to_string(mode))) {
            Trace trace;
            TraceOptions to;
            to.region_x0 = 40;
            to.region_y0 = 30;
            to.region_x1 = 70;
            to.region_y1 = 50;
            TraceRecorder rec(trace, to);
            Image img;
            render(s, o, img, rec);
            CHECK_NOTHROW(validate_trace(trace, "region"));
            REQUIRE(!trace.pixels.empty());
            std::size_t lit = 0;
            for (std::uint32_t i = 0; i < trace.pixels.size(); ++i) {
                const PixelPlace at = locate_pixel(trace, i);
                CHECK((at.x >= 40 && at.x < 70 && at.y >= 30 && at.y < 50));
                lit += (trace.pixels[i].flags & PixelLit) ? 1 : 0;
            }
            // Phong records the lighting of exactly the lit pixels it keeps.
            if (mode == ShadingMode::Phong) {
                CHECK(lit > 100);
                CHECK(trace.lightings.size() == lit);  // no vertex or face lightings in Phong
            }
            CHECK(same_colours(plain, img));
        }
    }
}

TEST_CASE("validate_trace rejects what would mislead or trap a reader of the implied links",
          "[trace][errors]") {
    // A real Phong trace with glass (composites) and lit pixels, then one flaw at a time.
    const Scene s = every_branch_scene();
    RenderOptions o;
    o.shading = ShadingMode::Phong;
    Image img;
    Trace good;
    TraceRecorder rec(good);
    render(s, o, img, rec);
    REQUIRE_NOTHROW(validate_trace(good, "good"));
    REQUIRE(good.composites.size() > 2);
    auto message = [](const Trace& t) {
        try {
            validate_trace(t, "t");
        } catch (const InputError& e) {
            CHECK(e.code() == ErrorCode::Corrupt);
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    Trace t = good;
    SECTION("composites out of pixel order") {
        std::swap(t.composites[0], t.composites[1]);
        CHECK_THAT(message(t), Contains("composites[1]") && Contains("out of pixel order"));
    }
    SECTION("a scanline's lit pixels running past the lightings") {
        auto lit_scanline = std::find_if(t.scanlines.begin(), t.scanlines.end(), [&](auto& sl) {
            return sl.first_lighting != kNone && sl.pixel_count > 1 &&
                   (t.pixels[sl.first_pixel].flags & PixelLit) &&
                   (t.pixels[sl.first_pixel + 1].flags & PixelLit);
        });
        REQUIRE(lit_scanline != t.scanlines.end());
        lit_scanline->first_lighting = std::uint32_t(t.lightings.size() - 1);
        CHECK_THAT(message(t), Contains("lighting range out of bounds"));
    }
    SECTION("a clip vertex naming itself as its edge's end") {
        t.vertices[0].vertex = kNone;
        t.vertices[0].clip_from = t.vertices[0].clip_to = 0;
        CHECK_THAT(message(t), Contains("vertices[0]") && Contains("not earlier vertex records"));
    }
    SECTION("more lights than the local model takes") {
        t.header.light_count = 9;
        CHECK_THAT(message(t), Contains("9 lights; at most 8"));
    }
}
