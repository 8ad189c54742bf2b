// Trace files (visualizer/formats/trace_file.h): the binary .sltrace round trip is exact,
// every kind of damage gets its own ErrorCode naming the file and the section, and the JSON
// export holds the recorded numbers. Layout: docs/trace-format.md.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using shadelab::ErrorCode;
using shadelab::InputError;
using shadelab::Trace;

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);
const std::filesystem::path kOut = std::filesystem::path(SHADELAB_BINARY_DIR) / "test-output/trace";

// The shipped single-triangle scene (48 × 36, Gouraud), rendered with every level traced.
const Trace& single_triangle_trace() {
    static const Trace trace = [] {
        const shadelab::Scene scene =
            shadelab::load_scene(kRoot / "lessons/scenes/single_triangle.json");
        Trace t;
        shadelab::TraceRecorder recorder(t);
        shadelab::Image image;
        shadelab::render(scene, shadelab::RenderOptions{}, image, recorder);
        return t;
    }();
    return trace;
}

std::filesystem::path out_file(const std::string& name) {
    std::filesystem::create_directories(kOut);
    return kOut / name;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// The good file's bytes, written once by write_trace.
const std::vector<std::uint8_t>& good_bytes() {
    static const std::vector<std::uint8_t> bytes = [] {
        const auto file = out_file("good.sltrace");
        shadelab::formats::write_trace(file, single_triangle_trace());
        return read_bytes(file);
    }();
    return bytes;
}

template <class T>
T get(const std::vector<std::uint8_t>& b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof v);
    return v;
}
template <class T>
void put(std::vector<std::uint8_t>& b, std::size_t at, T v) {
    std::memcpy(b.data() + at, &v, sizeof v);
}

// FNV-1a, 64 bits, written out here independently of trace_file.cpp.
std::uint64_t fnv1a_64(const std::uint8_t* p, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;  // offset basis
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;  // FNV prime
    }
    return h;
}
void fix_checksum(std::vector<std::uint8_t>& b) {
    put<std::uint64_t>(b, b.size() - 8, fnv1a_64(b.data(), b.size() - 8));
}

// Where a section starts (its u32 tag), found by walking the layout of docs/trace-format.md:
// 8-byte magic, u32 version, u32 count, then sections of 16 header bytes + size × count.
std::size_t section_offset(const std::vector<std::uint8_t>& b, const char (&name)[5]) {
    std::uint32_t want;
    std::memcpy(&want, name, 4);
    std::size_t at = 16;
    while (at + 16 <= b.size() - 8) {
        if (get<std::uint32_t>(b, at) == want) return at;
        at += 16 + std::size_t(get<std::uint32_t>(b, at + 4)) *
                       std::size_t(get<std::uint64_t>(b, at + 8));
    }
    FAIL("no section " << name);
    return 0;
}

// Writes `bytes` to `name` and reads it back, expecting an InputError.
InputError read_error(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const auto file = out_file(name);
    write_bytes(file, bytes);
    try {
        shadelab::formats::read_trace(file);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError reading " << file);
    throw;  // unreachable: FAIL throws
}

std::vector<std::uint8_t> first_bytes(std::size_t n) {
    const auto& g = good_bytes();
    return {g.begin(), g.begin() + std::ptrdiff_t(n)};
}

template <class T>
void require_same_records(const std::vector<T>& a, const std::vector<T>& b, const char* name) {
    INFO(name);
    REQUIRE(a.size() == b.size());
    if (!a.empty()) CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

// --- Round trip --------------------------------------------------------------------------

TEST_CASE("A trace written and read back has byte-identical records", "[formats][trace]") {
    const Trace& t = single_triangle_trace();
    // The scene is one triangle of 3 vertices, Gouraud: every level must be there to compare.
    REQUIRE(t.objects.size() == 1);
    REQUIRE(t.vertices.size() == 3);
    REQUIRE(t.triangles.size() == 1);
    REQUIRE(t.lightings.size() == 3);  // one local model per vertex (Gouraud)
    REQUIRE(!t.scanlines.empty());
    REQUIRE(!t.pixels.empty());

    const auto file = out_file("round_trip.sltrace");
    shadelab::formats::write_trace(file, t);
    const Trace r = shadelab::formats::read_trace(file);

    CHECK(std::memcmp(&r.header, &t.header, sizeof t.header) == 0);
    require_same_records(r.materials, t.materials, "materials");
    require_same_records(r.lights, t.lights, "lights");
    require_same_records(r.objects, t.objects, "objects");
    require_same_records(r.normals, t.normals, "normals");
    require_same_records(r.contributions, t.contributions, "contributions");
    require_same_records(r.vertices, t.vertices, "vertices");
    require_same_records(r.lightings, t.lightings, "lightings");
    require_same_records(r.light_terms, t.light_terms, "light_terms");
    require_same_records(r.triangles, t.triangles, "triangles");
    require_same_records(r.scanlines, t.scanlines, "scanlines");
    require_same_records(r.pixels, t.pixels, "pixels");
    require_same_records(r.composites, t.composites, "composites");
    CHECK(r.byte_size() == t.byte_size());
}

TEST_CASE("The file is magic, version, 13 sections of the documented sizes and a checksum",
          "[formats][trace]") {
    const auto& b = good_bytes();
    const Trace& t = single_triangle_trace();
    CHECK(std::memcmp(b.data(), "SLTRACE\0", 8) == 0);
    CHECK(get<std::uint32_t>(b, 8) == 2);    // version
    CHECK(get<std::uint32_t>(b, 12) == 13);  // HEAD + 12 record sections
    // HEAD is the first section: one 60-byte header record.
    CHECK(section_offset(b, "HEAD") == 16);
    CHECK(get<std::uint32_t>(b, 20) == 60);
    CHECK(get<std::uint64_t>(b, 24) == 1);
    // PIXL: 20-byte records, as many as the trace holds; SCAN: 84-byte records.
    const std::size_t pixl = section_offset(b, "PIXL");
    CHECK(get<std::uint32_t>(b, pixl + 4) == 20);
    CHECK(get<std::uint64_t>(b, pixl + 8) == t.pixels.size());
    const std::size_t scan = section_offset(b, "SCAN");
    CHECK(get<std::uint32_t>(b, scan + 4) == 84);
    CHECK(get<std::uint64_t>(b, scan + 8) == t.scanlines.size());
    // LGHT: the scene's one light, 44 bytes.
    const std::size_t lght = section_offset(b, "LGHT");
    CHECK(get<std::uint32_t>(b, lght + 4) == 44);
    CHECK(get<std::uint64_t>(b, lght + 8) == 1);
    // Size: 16 file-header bytes, 16 per section header (13 sections), the records, and the
    // 8-byte checksum. byte_size() counts the header record and every record vector.
    CHECK(b.size() == 16 + 13 * 16 + t.byte_size() + 8);
    CHECK(get<std::uint64_t>(b, b.size() - 8) == fnv1a_64(b.data(), b.size() - 8));
}

// --- Damage ------------------------------------------------------------------------------

TEST_CASE("A truncated trace is Truncated, naming the file and where it ends",
          "[formats][trace][errors]") {
    const auto& g = good_bytes();
    // Truncation is found by the section walk, which runs before the checksum is compared,
    // so every cut is reported as Truncated (never as a checksum mismatch).
    SECTION("7 bytes: inside the signature") {
        const InputError e = read_error("cut7.sltrace", first_bytes(7));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.place(), Contains("cut7.sltrace"));
        CHECK_THAT(e.message(), StartsWith("ends inside the file signature"));
    }
    SECTION("10 bytes: inside the version") {
        const InputError e = read_error("cut10.sltrace", first_bytes(10));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.message(), StartsWith("ends inside the version"));
    }
    SECTION("14 bytes: too short to hold a checksum") {
        const InputError e = read_error("cut14.sltrace", first_bytes(14));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.message(), Contains("checksum"));
    }
    SECTION("62 bytes: inside the header record") {
        // 16 file-header bytes + 16 section-header bytes; the 60-byte record is cut.
        const InputError e = read_error("cut62.sltrace", first_bytes(62));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.message(), Contains("section 'header'"));
    }
    SECTION("inside the pixel records") {
        // Three whole pixel records and 5 bytes of the fourth, then nothing.
        const std::size_t cut = section_offset(g, "PIXL") + 16 + 3 * 20 + 5;
        const InputError e = read_error("cut_pixels.sltrace", first_bytes(cut));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.what(), Contains("cut_pixels.sltrace"));
        CHECK_THAT(e.message(), Contains("section 'pixels'"));
    }
    SECTION("the checksum missing") {
        // The last 8 bytes were the checksum: the reader takes the last 8 it has as the
        // checksum, so the final section (composites, empty: 16 header bytes) loses its count.
        REQUIRE(single_triangle_trace().composites.empty());
        const InputError e = read_error("no_checksum.sltrace", first_bytes(g.size() - 8));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.message(), Contains("composites"));
    }
}

TEST_CASE("A changed byte fails the checksum", "[formats][trace][errors]") {
    std::vector<std::uint8_t> b = good_bytes();
    // Byte 4 of pixel record 0 is the first byte of its z_p (after the u32 flags); the
    // structure stays valid.
    static_assert(offsetof(shadelab::PixelRecord, z_p) == 4);
    const std::size_t at = section_offset(b, "PIXL") + 16 + 4;
    b[at] ^= 0x40;
    const InputError e = read_error("flipped.sltrace", b);
    CHECK(e.code() == ErrorCode::Corrupt);
    CHECK_THAT(e.place(), Contains("flipped.sltrace"));
    CHECK_THAT(e.message(), Contains("checksum mismatch"));
}

TEST_CASE("A newer version, another file, a changed record size or extra bytes are named",
          "[formats][trace][errors]") {
    std::vector<std::uint8_t> b = good_bytes();
    SECTION("version 3") {
        put<std::uint32_t>(b, 8, 3);
        const InputError e = read_error("v3.sltrace", b);
        CHECK(e.code() == ErrorCode::UnsupportedVersion);
        CHECK_THAT(e.place(), Contains("v3.sltrace"));
        CHECK(e.message() == "version 3 is newer than this build reads (up to 2)");
    }
    SECTION("version 1, the layout before the compact records") {
        put<std::uint32_t>(b, 8, 1);
        const InputError e = read_error("v1.sltrace", b);
        CHECK(e.code() == ErrorCode::UnsupportedVersion);
        CHECK(e.message() ==
              "version 1 is older than this build reads (2): render the scene "
              "again to make a new trace");
    }
    SECTION("version 0") {
        put<std::uint32_t>(b, 8, 0);
        const InputError e = read_error("v0.sltrace", b);
        CHECK(e.code() == ErrorCode::UnsupportedVersion);
        CHECK_THAT(e.message(), Contains("version 0"));
    }
    SECTION("wrong magic") {
        std::memcpy(b.data(), "PNG\r\n\x1a\n\0", 8);
        const InputError e = read_error("not_a_trace.sltrace", b);
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK_THAT(e.message(), StartsWith("not a ShadeLab trace"));
    }
    SECTION("a record size changed") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + 4, 32);
        const InputError e = read_error("record_size.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("section 'pixels'") && Contains("32 bytes, expected 20"));
    }
    SECTION("a section tag changed") {
        std::memcpy(b.data() + section_offset(b, "SCAN"), "SCAM", 4);
        const InputError e = read_error("tag.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("expected section 'scanlines'"));
    }
    SECTION("a section count changed") {
        put<std::uint32_t>(b, 12, 12);
        const InputError e = read_error("sections.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("12 sections, expected 13"));
    }
    SECTION("bytes appended") {
        // The reader takes the new last 8 bytes as the checksum; the old one is left over.
        b.insert(b.end(), 8, std::uint8_t(0));
        const InputError e = read_error("appended.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("8 unexpected bytes after the last section"));
    }
}

TEST_CASE("A valid checksum over a bad cross-reference is Corrupt, naming the record",
          "[formats][trace][errors]") {
    std::vector<std::uint8_t> b = good_bytes();
    const Trace& t = single_triangle_trace();
    REQUIRE(t.pixels.size() > 3);
    // Where a ScanlineRecord's fields sit (docs/trace-format.md): u32 triangle, u16 y, u16
    // half, then w_a1, w_a2, w_b1, w_b3, x_a, x_b, z_a, z_b, I_a[3], I_b[3], K_t_a, K_t_b.
    static_assert(offsetof(shadelab::ScanlineRecord, half) == 6);
    static_assert(offsetof(shadelab::ScanlineRecord, first_pixel) == 18 * 4);
    static_assert(offsetof(shadelab::ScanlineRecord, first_x) == 19 * 4);
    const std::size_t scan0 = section_offset(b, "SCAN") + 16;
    SECTION("a scanline's pixel range") {
        put<std::uint32_t>(b, scan0 + 18 * 4, 0x7fffff00u);
        fix_checksum(b);
        const InputError e = read_error("bad_range.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("bad_range.sltrace") && Contains("scanlines[0]"));
        CHECK_THAT(e.message(), Contains("pixels start at 2147483392, expected 0"));
    }
    SECTION("pixels past the image's right edge") {
        REQUIRE(t.scanlines[0].pixel_count > 0);
        put<std::uint16_t>(b, scan0 + 19 * 4, 48);  // first_x 48 of a 48-wide image
        fix_checksum(b);
        const InputError e = read_error("bad_first_x.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("scanlines[0]"));
        CHECK_THAT(e.message(), Contains("past the image's right edge"));
    }
    SECTION("a half that is neither upper nor lower") {
        put<std::uint16_t>(b, scan0 + 6, 2);
        fix_checksum(b);
        const InputError e = read_error("bad_half.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("half 2 is not 0 or 1"));
    }
    SECTION("a pixel's unknown flag") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + 16 + 3 * 20, 0x100u);
        fix_checksum(b);
        const InputError e = read_error("bad_flags.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("pixels[3]"));
        CHECK_THAT(e.message(), Contains("unknown flags 256"));
    }
    SECTION("a lit pixel in a Gouraud scanline, which owns no lighting records") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + 16 + 3 * 20,
                           shadelab::PixelDepthPass | shadelab::PixelLit);
        fix_checksum(b);
        const InputError e = read_error("bad_lit.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("lit pixels but no first_lighting"));
    }
    SECTION("a transparent pixel without its composite") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + 16 + 3 * 20,
                           shadelab::PixelDepthPass | shadelab::PixelTransparent);
        fix_checksum(b);
        const InputError e = read_error("bad_composite.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("composites"));
        CHECK_THAT(e.message(), Contains("0 records for 1 transparent pixels"));
    }
    SECTION("the same bytes without the fix are a checksum mismatch") {
        put<std::uint32_t>(b, scan0 + 18 * 4, 0x7fffff00u);
        const InputError e = read_error("bad_range_unsummed.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("checksum mismatch"));
    }
}

TEST_CASE("A missing trace file is MissingFile, naming it", "[formats][trace][errors]") {
    const auto file = kOut / "does_not_exist.sltrace";
    std::filesystem::remove(file);
    try {
        shadelab::formats::read_trace(file);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::MissingFile);
        CHECK(e.place() == file.string());
    }
}

// --- JSON export -------------------------------------------------------------------------

TEST_CASE("The JSON export holds the recorded numbers under trace.h's names",
          "[formats][trace][json]") {
    const Trace& t = single_triangle_trace();
    std::ostringstream out;
    shadelab::formats::export_trace_json(t, out);
    const nlohmann::json doc = nlohmann::json::parse(out.str());

    CHECK(doc["format"] == "shadelab-trace");
    CHECK(doc["version"] == 2);
    CHECK(doc["header"]["width"] == 48);  // single_triangle.json: "image": 48 × 36
    CHECK(doc["header"]["height"] == 36);
    CHECK(doc["header"]["shading"] == "gouraud");
    CHECK(doc["header"]["level"] == "pixels");
    CHECK(doc["header"]["object_filter"].is_null());  // kNone is written as null
    REQUIRE(doc["pixels"].size() == t.pixels.size());
    REQUIRE(doc["scanlines"].size() == t.scanlines.size());

    // Floats go out as doubles and come back exactly: compare bit for bit.
    const shadelab::PixelRecord& p = t.pixels[0];
    const nlohmann::json& jp = doc["pixels"][0];
    CHECK(jp["I_p"][0].get<float>() == p.I_p.r);
    CHECK(jp["I_p"][1].get<float>() == p.I_p.g);
    CHECK(jp["I_p"][2].get<float>() == p.I_p.b);
    // What the binary records imply is spelled out: pixel 0 is the first of scanline 0.
    CHECK(jp["scanline"] == 0);
    CHECK(jp["x"] == t.scanlines[0].first_x);
    CHECK(jp["y"] == t.scanlines[0].y);
    CHECK(jp["x_p"].get<float>() == float(t.scanlines[0].first_x) + 0.5f);
    CHECK(jp["lighting"].is_null());  // Gouraud pixels are not lit themselves
    CHECK(doc["lights"].size() == 1);
    CHECK(doc["lights"][0]["L_p"][0].get<float>() == t.lights[0].L_p.r);

    const shadelab::ScanlineRecord& s = t.scanlines[0];
    const nlohmann::json& js = doc["scanlines"][0];
    CHECK(js["x_a"].get<float>() == s.x_a);
    CHECK(js["x_b"].get<float>() == s.x_b);
    CHECK(js["I_a"][0].get<float>() == s.I_a.r);
    CHECK(js["y_p"].get<float>() == float(s.y) + 0.5f);
    CHECK(js["half"] == (s.half == 0 ? "upper" : "lower"));
    const shadelab::TriangleRecord& tri = t.triangles[s.triangle];
    CHECK(js["role"][0] == (s.half == 0 ? tri.top : tri.bottom));
    CHECK(js["role"][1] == tri.mid);

    CHECK(doc["vertices"][1]["I"][0].get<float>() == t.vertices[1].I.r);
    CHECK(doc["triangles"][0]["outcome"] == "drawn");
}

TEST_CASE("The JSON export refuses more pixel records than its limit",
          "[formats][trace][json][errors]") {
    const Trace& t = single_triangle_trace();
    std::ostringstream out;
    CHECK_NOTHROW(shadelab::formats::export_trace_json(t, out, t.pixels.size()));
    try {
        shadelab::formats::export_trace_json(t, out, t.pixels.size() - 1);
        FAIL("expected LimitExceeded");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK_THAT(e.message(), Contains(std::to_string(t.pixels.size()) + " pixel records") &&
                                    Contains("--region"));
    }
}
