// The player's model without a window: the steps of a real trace, seeking, stepping at each
// grain, the image "pixels written so far" forwards and backwards, the inspector, a re-trace,
// and every bad file.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "app/support/scratch.h"
#include "shadelab/app/player.h"
#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {

const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;
const std::filesystem::path kTriangle = kSource / "lessons/scenes/single_triangle.json";

std::filesystem::path temp_file(const std::string& name) {
    return testing::scratch_dir() / ("shadelab_player_test_" + name);
}

bool has_line(const std::vector<DerivationLine>& lines, const std::string& text) {
    for (const std::string& l : to_text(lines))
        if (l.find(text) != std::string::npos) return true;
    return false;
}

// The whole state of step k, as the player shows it.
struct Snapshot {
    std::uint64_t k;
    Step step;
    StepPlace place;
    std::uint32_t applied;
    std::vector<std::uint8_t> image;
    std::vector<std::uint32_t> writers;
    std::vector<std::string> formula;
    bool operator==(const Snapshot&) const = default;
};
Snapshot snapshot(const Player& p) {
    Snapshot s{p.step_index(), p.current(), p.place(), p.pixels_applied(), p.image_rgb8(), {}, {}};
    for (int y = 0; y < p.height(); ++y)
        for (int x = 0; x < p.width(); ++x) s.writers.push_back(p.written_by(x, y));
    s.formula = to_text(p.formula_lines({}));
    return s;
}

// The image at step k worked out again without the player's bookkeeping: every pixel record
// whose step is at most k, placed by locate_pixel, the last depth-passing one wins.
std::vector<std::uint8_t> image_by_brute_force(const Player& p, std::uint64_t k,
                                               glm::vec3 background) {
    const Trace& t = p.trace();
    std::vector<glm::vec3> c(std::size_t(p.width()) * p.height(), background);
    for (std::uint32_t i = 0; i < t.pixels.size(); ++i) {
        if (*p.step_of({RecordKind::Pixels, i}) > k) break;
        if (!(t.pixels[i].flags & PixelDepthPass)) continue;
        const PixelPlace at = locate_pixel(t, i);
        c[std::size_t(at.y) * p.width() + at.x] = written_colour(t, i);
    }
    Image img;
    img.width = p.width();
    img.height = p.height();
    img.color = c;
    return to_rgb8(img);
}

}  // namespace

TEST_CASE("The player's steps are the trace's records in drawing order", "[app][player]") {
    Player p;
    p.open_file(kTriangle);
    const Trace& t = p.trace();
    // One object: the object step, 3 normals, 3 vertices, then each triangle record, its
    // scanlines and their pixels.
    std::uint64_t expected = t.objects.size() + t.normals.size() + t.vertices.size() +
                             t.triangles.size() + t.scanlines.size() + t.pixels.size();
    CHECK(p.step_count() == expected);
    CHECK(t.normals.size() == 3);
    CHECK(t.vertices.size() == 3);
    CHECK(p.step_at(0) == Step{Grain::Object, 0});
    CHECK(p.step_at(1) == Step{Grain::Normal, 0});
    CHECK(p.step_at(4) == Step{Grain::Vertex, 0});
    CHECK(p.step_at(7) == Step{Grain::Triangle, 0});
    CHECK(p.step_at(8) == Step{Grain::Scanline, 0});
    // Every record's step maps back to it (step_of and step_at are inverse), and the steps of
    // one kind increase with the record index.
    for (std::uint64_t k = 0; k < p.step_count(); ++k) {
        const Step s = p.step_at(k);
        const RecordKind kinds[] = {RecordKind::Objects,   RecordKind::Normals,
                                    RecordKind::Vertices,  RecordKind::Triangles,
                                    RecordKind::Scanlines, RecordKind::Pixels};
        REQUIRE(p.step_of({kinds[int(s.kind)], s.record}) == k);
    }
    // The pixel steps of a scanline follow it, one per column.
    const ScanlineRecord& s0 = t.scanlines[0];
    if (s0.pixel_count > 0) CHECK(p.step_at(9) == Step{Grain::Pixel, s0.first_pixel});
}

TEST_CASE("Seeking to step k shows step k's numbers from the trace's records", "[app][player]") {
    Player p;
    p.open_file(kTriangle);
    const Trace& t = p.trace();
    // Pixel (20, 14), worked by hand in tests/CMakeLists.txt from single_triangle.json:
    //   I_1 = (0.941, 0.632, 0.322) (v2), I_2 = (0.554, 0.369, 0.185) (v1),
    //   I_3 = (0.789, 0.527, 0.264) (v0); y_p = 14.5: x_a = 33.067, x_b = 18.793,
    //   I_a = (0.746, 0.499, 0.253), I_b = (0.875, 0.586, 0.297);
    //   x_p = 20.5: weights 0.1196, 0.8804 → I_p = (0.860, 0.576, 0.292).
    p.seek_to({StepName::Kind::Pixel, 0, 0, 0, 20, 14});
    const Step s = p.current();
    REQUIRE(s.kind == Grain::Pixel);
    const PixelRecord& px = t.pixels[s.record];
    CHECK(px.I_p.r == Approx(0.860).margin(0.0006));
    CHECK(px.I_p.g == Approx(0.576).margin(0.0006));
    CHECK(px.I_p.b == Approx(0.292).margin(0.0006));
    const auto lines = p.formula_lines({});
    CHECK(has_line(lines,
                   "= (0.746, 0.499, 0.253) · 0.1196 + (0.875, 0.586, 0.297) · 0.8804 = "
                   "(0.860, 0.576, 0.292)"));
    CHECK(has_line(lines, "= 25.800 · 0.4954 + 40.200 · 0.5046 = 33.067"));
    // The panel's lines are derive_pixel_lines's, the text `trace show --pixel` prints.
    CHECK(to_text(lines) == derive_pixel(t, s.record));
    // The place: its scanline is row 14 of the one triangle.
    const StepPlace at = p.place();
    REQUIRE(at.scanline != kNone);
    CHECK(t.scanlines[at.scanline].y == 14);
    CHECK(at.triangle == t.scanlines[at.scanline].triangle);
    CHECK(t.scanlines[at.scanline].x_a == Approx(33.067).margin(0.001));
    CHECK(t.scanlines[at.scanline].x_b == Approx(18.793).margin(0.001));

    // At every step the panel's lines name the record of the step, and its values are the
    // record's: a scanline step shows x_a and x_b as recorded.
    for (std::uint64_t k = 0; k < p.step_count(); ++k) {
        p.seek(k);
        const Step st = p.current();
        const auto f = p.formula_lines({});
        REQUIRE_FALSE(f.empty());
        if (st.kind == Grain::Scanline) {
            const ScanlineRecord& sl = t.scanlines[st.record];
            CHECK(to_text(f) == derive_scanline(t, st.record));
            char want[64];
            std::snprintf(want, sizeof want, "= %.3f", double(sl.x_a));
            CHECK(has_line(f, want));
        }
        if (st.kind == Grain::Vertex) CHECK(to_text(f) == derive_vertex(t, st.record));
    }
}

TEST_CASE("Stepping back from k + 1 gives exactly the state at k", "[app][player]") {
    Player p;
    p.open_file(kSource / "lessons/scenes/coarse_sphere.json");
    const glm::vec3 bg = load_scene(kSource / "lessons/scenes/coarse_sphere.json").background;
    Player fresh;
    fresh.open_file(kSource / "lessons/scenes/coarse_sphere.json");
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint64_t> any(0, p.step_count() - 2);
    for (int i = 0; i < 40; ++i) {
        const std::uint64_t k = any(rng);
        p.seek(k + 1);
        p.seek(k);
        fresh.seek(0);
        fresh.seek(k);  // the same k reached forwards from the start
        const Snapshot back = snapshot(p), fwd = snapshot(fresh);
        REQUIRE(back == fwd);
        REQUIRE(back.image == image_by_brute_force(p, k, bg));
    }
    // Long jumps both ways, and the end: the render's own image.
    p.seek(p.step_count() - 1);
    CHECK(p.image_rgb8() == to_rgb8(*p.rendered()));
    CHECK(p.final_rgb8() == to_rgb8(*p.rendered()));
    p.seek(3);
    CHECK(p.image_rgb8() == image_by_brute_force(p, 3, bg));
}

TEST_CASE("The flagship's last step is the render's image", "[app][player]") {
    Player p;
    p.settings().width = 160;  // small, so the brute-force check stays quick
    p.settings().height = 120;
    p.open_file(kSource / "lessons/scenes/four_spheres.json");
    p.seek(p.step_count() - 1);  // every pixel record applied, in drawing order
    CHECK(p.image_rgb8() == to_rgb8(*p.rendered()));
    const std::uint64_t mid = p.step_count() / 2;
    p.seek(mid);
    CHECK(p.image_rgb8() ==
          image_by_brute_force(
              p, mid, load_scene(kSource / "lessons/scenes/four_spheres.json").background));
}

TEST_CASE("Stepping at each grain visits that grain's records in order", "[app][player]") {
    Player p;
    p.open_file(kTriangle);
    const Trace& t = p.trace();
    for (int g = 0; g < kGrainCount; ++g) {
        p.seek(0);
        std::uint64_t visited = p.current().kind == Grain(g) ? 1 : 0;
        std::uint32_t last = p.current().kind == Grain(g) ? p.current().record : kNone;
        while (p.step(Grain(g), +1)) {
            REQUIRE(p.current().kind == Grain(g));
            REQUIRE(p.current().record == (last == kNone ? 0 : last + 1));
            last = p.current().record;
            ++visited;
        }
        CHECK(visited == p.grain_count(Grain(g)));
        // And back to the first.
        std::uint64_t back = 1;
        while (p.step(Grain(g), -1)) ++back;
        CHECK(back == visited);
    }
    CHECK(p.grain_count(Grain::Scanline) == t.scanlines.size());
    CHECK(parse_grain("scanline") == Grain::Scanline);
    CHECK_FALSE(parse_grain("row"));
}

TEST_CASE("Inspecting pixel (x, y) gives its I_p and the step that wrote it", "[app][player]") {
    Player p;
    p.open_file(kTriangle);
    p.seek(0);
    const std::uint32_t r = p.final_writer(20, 14);
    REQUIRE(r != kNone);
    CHECK(p.trace().pixels[r].I_p.r == Approx(0.860).margin(0.0006));  // worked above
    CHECK(p.records_at(20, 14) == std::vector<std::uint32_t>{r});      // one triangle covers it
    CHECK(p.written_by(20, 14) == kNone);                              // not yet at step 0
    p.take_dirty_rows();                                               // after opening: every row
    p.seek(*p.step_of({RecordKind::Pixels, r}));
    CHECK(p.written_by(20, 14) == r);
    // The rows written on the way (the triangle's top, row 3, down to row 14) are dirty,
    // and nothing after that.
    const auto rows = p.take_dirty_rows();
    CHECK(rows.first <= 14);
    CHECK(rows.second == 15);
    const auto none = p.take_dirty_rows();
    CHECK(none.first >= none.second);
    // 0.860 · 255 = 219.3 → 219; 0.576 · 255 = 146.9 → 147; 0.292 · 255 = 74.5 → 74 or 75.
    const std::size_t at = 3 * (14 * std::size_t(p.width()) + 20);
    CHECK(int(p.image_rgb8()[at]) == 219);
    CHECK(int(p.image_rgb8()[at + 1]) == 147);
    CHECK(p.records_at(-1, 0).empty());
    CHECK(p.records_at(0, 0).empty());  // the top-left corner is background
}

TEST_CASE("Changing n re-traces: the lit pixels change, the player stays on its pixel",
          "[app][player]") {
    Player p;
    p.open_file(kTriangle);
    p.seek_to({StepName::Kind::Pixel, 0, 0, 0, 20, 14});
    const glm::vec3 before = p.trace().pixels[p.current().record].I_p;
    // n = 8 → 1: cos^n α grows for every α < 90°, so L_r, and with it I at each vertex and
    // I_p, grows in every channel (K_r = 0.4 is grey).
    p.scene().materials[0].n = 1.0f;
    p.retrace();
    REQUIRE(p.current().kind == Grain::Pixel);
    const StepName here = p.current_name();
    CHECK(here.x == 20);
    CHECK(here.y == 14);
    const glm::vec3 after = p.trace().pixels[p.current().record].I_p;
    CHECK(after.r > before.r + 0.01f);
    CHECK(after.g > before.g + 0.01f);
    CHECK(after.b > before.b + 0.01f);
    CHECK(p.final_rgb8() == to_rgb8(*p.rendered()));
    // Flat shading: the whole face takes one I, so the step is still pixel (20, 14).
    p.settings().shading = ShadingMode::Flat;
    p.retrace();
    CHECK(p.current_name().x == 20);
    const glm::vec3 flat = p.trace().pixels[p.current().record].I_p;
    const TriangleRecord& tr = p.trace().triangles[p.place().triangle];
    CHECK(flat == tr.I_flat);
}

TEST_CASE("Bad files get an error naming the file, and the player keeps what it had",
          "[app][player][errors]") {
    Player p;
    p.open_file(kTriangle);
    p.seek(20);
    const Snapshot kept = snapshot(p);
    const auto refused = [&](const std::filesystem::path& file, ErrorCode code,
                             const std::string& says) {
        INFO(file.string());
        try {
            p.open_file(file);
            FAIL("opened");
        } catch (const InputError& e) {
            CHECK(e.code() == code);
            CHECK_THAT(e.what(), Catch::Contains(file.string()));
            CHECK_THAT(e.what(), Catch::Contains(says));
        }
        CHECK(snapshot(p) == kept);
        CHECK(p.label() == kTriangle.string());
    };
    refused(temp_file("missing.sltrace"), ErrorCode::MissingFile, "no such file");

    // A real trace, then cut, then its version made 4, then bytes that are no trace.
    Scene tri = load_scene(kTriangle);
    Trace t;
    TraceRecorder rec(t);
    Image img;
    render(tri, {}, img, rec);
    const auto good = temp_file("good.sltrace");
    formats::write_trace(good, t);
    std::string bytes;
    {
        std::ifstream in(good, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto write = [](const std::filesystem::path& f, const std::string& b) {
        std::ofstream(f, std::ios::binary) << b;
    };
    const auto cut = temp_file("cut.sltrace");
    write(cut, bytes.substr(0, bytes.size() / 2));
    refused(cut, ErrorCode::Truncated, "");
    const auto newer = temp_file("newer.sltrace");
    std::string v4 = bytes;
    v4[8] = 5;  // u32 version at byte 8 (docs/trace-format.md); this build reads 2 to 4
    write(newer, v4);
    refused(newer, ErrorCode::UnsupportedVersion, "version 5 is newer");
    const auto junk = temp_file("junk.png");
    write(junk, "\x89PNG\r\n\x1a\n not a trace at all, but long enough to have a header");
    refused(junk, ErrorCode::ParseError, "not a ShadeLab trace");
    // A scene with an error: the scene reader's message, with the JSON place.
    refused(kSource / "tests/formats/data/negative_radius.json", ErrorCode::OutOfRange, "/radius");

    // And the good trace opens: the same steps as the scene it came from.
    p.open_file(good);
    CHECK_FALSE(p.has_scene());
    CHECK(p.label() == good.string());
    Player q;
    q.open_file(kTriangle);
    CHECK(p.step_count() == q.step_count());
    CHECK(p.final_rgb8() == q.final_rgb8());
    CHECK_THROWS_AS(p.retrace(), InputError);
    for (const auto& f : {good, cut, newer, junk}) std::filesystem::remove(f);
}

TEST_CASE("A trace too large or a scene that cannot be drawn is refused, and nothing changes",
          "[app][player][errors]") {
    Player p;
    p.open_file(kTriangle);
    p.seek(20);
    const Snapshot kept = snapshot(p);
    const std::uint64_t count = p.step_count();
    // A header of 65535 × 2 (the format's u16 sides allow it): 65535 > kMaxImageSide = 8192.
    Trace huge;
    huge.header.width = 65535;
    huge.header.height = 2;
    try {
        p.open_trace(std::move(huge), "huge.sltrace");
        FAIL("opened");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK_THAT(e.what(), Catch::Contains("huge.sltrace"));
        CHECK_THAT(e.what(), Catch::Contains("8192"));
    }
    CHECK(snapshot(p) == kept);
    CHECK(p.label() == kTriangle.string());

    // A re-trace the rasterizer refuses (a side of 100000): the error names the scene's file,
    // and the player keeps its scene, so a re-trace at a drawable size works again.
    p.settings().width = 100000;
    try {
        p.retrace();
        FAIL("re-traced");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains(kTriangle.string()));
    }
    CHECK(p.has_scene());
    CHECK(snapshot(p) == kept);
    p.settings().width = 0;
    p.retrace();
    CHECK(p.step_count() == count);
    CHECK(p.step_index() == 20);
}

TEST_CASE("A trace whose records are not in drawing order is refused, naming the file",
          "[app][player][errors]") {
    Scene tri = load_scene(kTriangle);
    Trace good;
    TraceRecorder rec(good);
    Image img;
    render(tri, {}, img, rec);
    REQUIRE(good.objects.size() == 1);
    REQUIRE(good.scanlines.size() >= 2);
    Player p;
    p.open_trace(good, "good.sltrace");  // the recorder's own order passes
    const std::uint64_t count = p.step_count();
    const auto refused = [&](Trace t, const std::string& says) {
        INFO(says);
        try {
            p.open_trace(std::move(t), "crafted.sltrace");
            FAIL("opened");
        } catch (const InputError& e) {
            CHECK(e.code() == ErrorCode::Corrupt);
            CHECK_THAT(e.what(), Catch::Contains("crafted.sltrace"));
            CHECK_THAT(e.what(), Catch::Contains(says));
        }
        CHECK(p.label() == "good.sltrace");
        CHECK(p.step_count() == count);
    };
    // Two objects claiming the same normals, vertices and triangles: the second's
    // first_normal is 0, not the running sum normal_count of the first.
    Trace twice = good;
    twice.objects.push_back(twice.objects[0]);
    refused(twice, "object 1: first_normal is not " + std::to_string(good.objects[0].normal_count));
    // A scanline that names another triangle than the one that owns it (there is one: 0).
    Trace stranger = good;
    stranger.scanlines[1].triangle = 7;
    refused(stranger, "scanline 1 names triangle 7, not its owner 0");
    // A scanline whose pixels start past the previous one's end.
    Trace gap = good;
    gap.scanlines[1].first_pixel += 1;
    refused(gap, "scanline 1: first_pixel is not " + std::to_string(good.scanlines[0].pixel_count));
}

TEST_CASE("written_by is kNone outside the image and in an empty player", "[app][player]") {
    Player empty;
    CHECK(empty.written_by(0, 0) == kNone);
    Player p;
    p.open_file(kTriangle);
    p.seek(p.step_count() - 1);
    const int w = p.width(), h = p.height();
    REQUIRE(w > 0);
    for (const auto& [x, y] : {std::pair{-1, 0}, {0, -1}, {w, 0}, {0, h}, {w, h}, {-5, -5}})
        CHECK(p.written_by(x, y) == kNone);
    // Inside, it is the inspector's final writer at the last step.
    bool some = false;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            CHECK(p.written_by(x, y) == p.final_writer(x, y));
            some = some || p.written_by(x, y) != kNone;
        }
    CHECK(some);
}

TEST_CASE("A transparent scene's last step, drawn from L_t, is the render's image",
          "[app][player]") {
    Player p;
    p.open_file(kSource / "lessons/scenes/glass_sphere.json");
    REQUIRE(p.rendered() != nullptr);
    REQUIRE_FALSE(p.trace().composites.empty());  // the composite path is taken
    p.seek(p.step_count() - 1);
    // Applied pixel by pixel (written_colour: L_t for a transparent pixel), compared with the
    // rasterizer's own image through the same 8-bit rule: equal byte for byte.
    CHECK(p.image_rgb8() == to_rgb8(*p.rendered()));
}
