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
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/formats/trace_sections.h"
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

// The good file's bytes, written once by write_trace with the records stored as they are
// (level 0), so that a test can change a record in place.
const std::vector<std::uint8_t>& good_bytes() {
    static const std::vector<std::uint8_t> bytes = [] {
        const auto file = out_file("good.sltrace");
        shadelab::formats::TraceWriteOptions o;
        o.level = 0;
        shadelab::formats::write_trace(file, single_triangle_trace(), o);
        return read_bytes(file);
    }();
    return bytes;
}

// The same trace as write_trace stores it by default: every section but the header
// compressed.
const std::vector<std::uint8_t>& compressed_bytes() {
    static const std::vector<std::uint8_t> bytes = [] {
        const auto file = out_file("compressed.sltrace");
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

// FNV-1a, 64 bits, written out here independently of trace_file.cpp, from the standard
// offset basis (what version 4 files use), or from another (versions 2 and 3 began from
// 1469598103934665603, the basis with its last decimal digit lost).
constexpr std::uint64_t kFnvBasis = 14695981039346656037ull;  // 0xcbf29ce484222325
constexpr std::uint64_t kOldBasis = 1469598103934665603ull;
std::uint64_t fnv1a_64(const std::uint8_t* p, std::size_t n, std::uint64_t h = kFnvBasis) {
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;  // FNV prime
    }
    return h;
}
void fix_checksum(std::vector<std::uint8_t>& b) {
    std::uint32_t version = 0;
    std::memcpy(&version, b.data() + 8, 4);
    put<std::uint64_t>(b, b.size() - 8,
                       fnv1a_64(b.data(), b.size() - 8, version >= 4 ? kFnvBasis : kOldBasis));
}

// Where a section starts (its u32 tag), found by walking the layout of docs/trace-format.md:
// 8-byte magic, u32 version, u32 count, then sections. Version 3: 28 header bytes (u32 tag,
// u32 record size, u64 count, u32 encoding, u64 stored bytes) + the stored bytes; version 2:
// 16 header bytes + size × count.
constexpr std::size_t kSectionHeader = 28;
std::size_t section_offset(const std::vector<std::uint8_t>& b, const char (&name)[5]) {
    std::uint32_t want;
    std::memcpy(&want, name, 4);
    const bool v2 = get<std::uint32_t>(b, 8) == 2;
    std::size_t at = 16;
    while (at + 16 <= b.size() - 8) {
        if (get<std::uint32_t>(b, at) == want) return at;
        at += v2 ? 16 + std::size_t(get<std::uint32_t>(b, at + 4)) *
                            std::size_t(get<std::uint64_t>(b, at + 8))
                 : kSectionHeader + std::size_t(get<std::uint64_t>(b, at + 20));
    }
    FAIL("no section " << name);
    return 0;
}
// The stored bytes of a version 3 section, and the file with them replaced (the section's
// stored size updated and the checksum recomputed).
std::vector<std::uint8_t> stored_of(const std::vector<std::uint8_t>& b, const char (&name)[5]) {
    const std::size_t at = section_offset(b, name);
    const auto n = std::size_t(get<std::uint64_t>(b, at + 20));
    return {b.begin() + std::ptrdiff_t(at + kSectionHeader),
            b.begin() + std::ptrdiff_t(at + kSectionHeader + n)};
}
std::vector<std::uint8_t> with_stored(const std::vector<std::uint8_t>& b, const char (&name)[5],
                                      const std::vector<std::uint8_t>& stored) {
    const std::size_t at = section_offset(b, name);
    const auto n = std::size_t(get<std::uint64_t>(b, at + 20));
    std::vector<std::uint8_t> out(b.begin(), b.begin() + std::ptrdiff_t(at + kSectionHeader));
    put<std::uint64_t>(out, at + 20, stored.size());
    out.insert(out.end(), stored.begin(), stored.end());
    out.insert(out.end(), b.begin() + std::ptrdiff_t(at + kSectionHeader + n), b.end());
    fix_checksum(out);
    return out;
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

template <class T, class A>
void require_same_records(const std::vector<T, A>& a, const std::vector<T, A>& b,
                          const char* name) {
    INFO(name);
    REQUIRE(a.size() == b.size());
    if (!a.empty()) CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// One record section seen as bytes: its name, record count and size, and its records.
struct SectionBytes {
    const char* name;
    std::size_t count, record_size;
    const void* data;
};

std::vector<SectionBytes> section_bytes(const Trace& t) {
    std::vector<SectionBytes> sections;
    shadelab::formats::for_each_section(t, [&](std::uint32_t, const char* name, const auto& v) {
        using Record = typename std::decay_t<decltype(v)>::value_type;
        sections.push_back({name, v.size(), sizeof(Record), v.data()});
    });
    return sections;
}

// a and b hold the same header and, byte for byte, the same records in every section of the
// file's own list (trace_sections.h), so a section added there is compared here too.
void require_same_trace(const Trace& a, const Trace& b) {
    CHECK(std::memcmp(&a.header, &b.header, sizeof a.header) == 0);
    const std::vector<SectionBytes> sa = section_bytes(a), sb = section_bytes(b);
    REQUIRE(sb.size() == sa.size());
    for (std::size_t i = 0; i < sa.size(); ++i) {
        INFO(sa[i].name);
        REQUIRE(sa[i].count == sb[i].count);
        REQUIRE(sa[i].record_size == sb[i].record_size);
        if (sa[i].count != 0)
            CHECK(std::memcmp(sa[i].data, sb[i].data, sa[i].count * sa[i].record_size) == 0);
    }
    CHECK(a.byte_size() == b.byte_size());
}

// A zstd frame by hand (RFC 8878): magic, a frame header descriptor 0xE0 (single segment, an
// 8-byte content size, no checksum), the content size, then RLE blocks, each a 3-byte header
// (bit 0 last block, bits 1-2 type 1 = RLE, bits 3-23 the size, at most 128 KiB) and the one
// byte repeated.
std::vector<std::uint8_t> rle_frame(std::uint64_t content, std::size_t blocks) {
    std::vector<std::uint8_t> f = {0x28, 0xB5, 0x2F, 0xFD, 0xE0};
    for (int i = 0; i < 8; ++i) f.push_back(std::uint8_t(content >> (8 * i)));
    for (std::size_t k = 0; k < blocks; ++k) {
        const std::uint64_t left = content - std::min<std::uint64_t>(content, k * 131072ull);
        const auto n = std::uint32_t(std::min<std::uint64_t>(left, 131072));
        const std::uint32_t h = (k + 1 == blocks ? 1u : 0u) | (1u << 1) | (n << 3);
        f.push_back(std::uint8_t(h));
        f.push_back(std::uint8_t(h >> 8));
        f.push_back(std::uint8_t(h >> 16));
        f.push_back(0);
    }
    return f;
}

// `bytes` (a compressed trace) with section `tag` made to claim `count` zero records of
// `record_size` bytes: a valid frame of RLE blocks, a few kilobytes that unpack to hundreds of
// megabytes, with the section's count and the file's checksum to match.
std::vector<std::uint8_t> claiming(const std::vector<std::uint8_t>& bytes, const char (&tag)[5],
                                   std::uint64_t count, std::size_t record_size) {
    const std::uint64_t content = count * record_size;
    std::vector<std::uint8_t> b =
        with_stored(bytes, tag, rle_frame(content, std::size_t((content + 131071) / 131072)));
    const std::size_t at = section_offset(b, tag);
    put<std::uint64_t>(b, at + 8, count);
    put<std::uint32_t>(b, at + 16, 1);  // zstd, also for a section written as it was (a small one)
    fix_checksum(b);
    return b;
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

    require_same_trace(r, t);
}

TEST_CASE("The file is magic, version, 13 sections of the documented sizes and a checksum",
          "[formats][trace]") {
    const Trace& t = single_triangle_trace();
    for (const bool compressed : {false, true}) {
        INFO((compressed ? "compressed" : "stored as they are"));
        const auto& b = compressed ? compressed_bytes() : good_bytes();
        CHECK(std::memcmp(b.data(), "SLTRACE\0", 8) == 0);
        CHECK(get<std::uint32_t>(b, 8) == 4);    // version
        CHECK(get<std::uint32_t>(b, 12) == 13);  // HEAD + 12 record sections
        // HEAD is the first section, always stored as it is: one 60-byte header record.
        CHECK(section_offset(b, "HEAD") == 16);
        CHECK(get<std::uint32_t>(b, 20) == 60);
        CHECK(get<std::uint64_t>(b, 24) == 1);
        CHECK(get<std::uint32_t>(b, 32) == 0);   // encoding 0: as it is
        CHECK(get<std::uint64_t>(b, 36) == 60);  // stored bytes
        CHECK(std::memcmp(b.data() + 44, &t.header, 60) == 0);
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
        CHECK(get<std::uint64_t>(b, b.size() - 8) == fnv1a_64(b.data(), b.size() - 8));
        if (!compressed) {
            // Every section stored as it is: 16 file-header bytes, 28 per section header (13
            // sections), the records as in memory, and the 8-byte checksum.
            CHECK(b.size() == 16 + 13 * 28 + t.byte_size() + 8);
            CHECK(get<std::uint32_t>(b, pixl + 16) == 0);
            CHECK(get<std::uint64_t>(b, pixl + 20) == t.pixels.size() * 20);
            CHECK(std::memcmp(b.data() + pixl + 28, t.pixels.data(), t.pixels.size() * 20) == 0);
        } else {
            // The pixels and scanlines are one zstd frame each (encoding 1; a frame starts with
            // zstd's magic number 0xFD2FB528), in fewer bytes than the records.
            for (const std::size_t at : {pixl, scan}) {
                CHECK(get<std::uint32_t>(b, at + 16) == 1);
                CHECK(get<std::uint32_t>(b, at + 28) == 0xFD2FB528u);
            }
            CHECK(get<std::uint64_t>(b, pixl + 20) < t.pixels.size() * 20);
            CHECK(b.size() < good_bytes().size());
        }
    }
}

TEST_CASE("Every shipped scene in every mode round-trips bit for bit, compressed or not",
          "[formats][trace]") {
    const char* scenes[] = {"single_triangle", "coarse_sphere", "four_spheres", "african_head",
                            "glass_sphere",    "lit_sphere",    "normal_fan"};
    const shadelab::ShadingMode modes[] = {
        shadelab::ShadingMode::Flat, shadelab::ShadingMode::Gouraud, shadelab::ShadingMode::Phong};
    for (const char* name : scenes) {
        const shadelab::Scene scene =
            shadelab::load_scene(kRoot / "lessons/scenes" / (std::string(name) + ".json"));
        for (const shadelab::ShadingMode mode : modes) {
            shadelab::RenderOptions options;
            options.shading = mode;
            Trace t;
            shadelab::TraceRecorder recorder(t);
            shadelab::Image image;
            shadelab::render(scene, options, image, recorder);
            for (const int level : {0, shadelab::formats::kTraceCompressionLevel}) {
                INFO(name << ", mode " << int(mode) << ", level " << level);
                const auto file = out_file("every_scene.sltrace");
                shadelab::formats::TraceWriteOptions o;
                o.level = level;
                const std::uint64_t size = shadelab::formats::write_trace(file, t, o);
                CHECK(size == std::filesystem::file_size(file));
                if (level == 0) CHECK(size == 16 + 13 * 28 + t.byte_size() + 8);
                shadelab::formats::TraceFileInfo info;
                const Trace r = shadelab::formats::read_trace(file, &info);
                CHECK(info.version == 4);
                CHECK(info.file_bytes == size);
                require_same_trace(r, t);
            }
        }
    }
}

TEST_CASE("The checksum is FNV-1a as defined (version 4); version 3 files are still read",
          "[formats][trace]") {
    // FNV-1a's published test values: "" gives the offset basis, "a" 0xaf63dc4c8601ec8c.
    CHECK(fnv1a_64(nullptr, 0) == 0xcbf29ce484222325ull);
    const std::uint8_t a = 'a';
    CHECK(fnv1a_64(&a, 1) == 0xaf63dc4c8601ec8cull);
    // A file checksummed by any standard FNV-1a (here the one above) is read.
    std::vector<std::uint8_t> b = good_bytes();
    REQUIRE(get<std::uint32_t>(b, 8) == 4);
    CHECK(get<std::uint64_t>(b, b.size() - 8) == fnv1a_64(b.data(), b.size() - 8, kFnvBasis));
    // Version 3: the same layout, checksummed from the old basis, still read; written when
    // asked, for a build that reads up to version 3.
    const Trace& t = single_triangle_trace();
    const auto v3 = out_file("v3.sltrace");
    shadelab::formats::TraceWriteOptions o;
    o.version = 3;
    shadelab::formats::write_trace(v3, t, o);
    const auto b3 = read_bytes(v3);
    CHECK(get<std::uint32_t>(b3, 8) == 3);
    CHECK(get<std::uint64_t>(b3, b3.size() - 8) == fnv1a_64(b3.data(), b3.size() - 8, kOldBasis));
    shadelab::formats::TraceFileInfo info;
    CHECK(shadelab::formats::read_trace(v3, &info).pixels.size() == t.pixels.size());
    CHECK(info.version == 3);
    // A version 3 file carrying the version 4 checksum is damaged.
    std::vector<std::uint8_t> mixed = b3;
    put<std::uint64_t>(mixed, mixed.size() - 8, fnv1a_64(mixed.data(), mixed.size() - 8));
    CHECK_THAT(read_error("v3_new_sum.sltrace", mixed).message(), Contains("checksum mismatch"));
}

TEST_CASE("A section larger than the sections before it allow is refused before it is read",
          "[formats][trace][errors]") {
    // Records that no earlier record owns, appended to a real trace and written with a valid
    // checksum: the reader refuses the count itself, naming the section and the bound, before
    // it allocates or unpacks anything (a 300 kB file used to claim gigabytes of pixels).
    const Trace& good = single_triangle_trace();
    auto refused = [&](const std::string& name, const Trace& t, int level) {
        const auto file = out_file(name);
        shadelab::formats::TraceWriteOptions o;
        o.level = level;
        shadelab::formats::write_trace(file, t, o);
        try {
            (void)shadelab::formats::read_trace(file);
        } catch (const InputError& e) {
            return e;
        }
        FAIL("expected an InputError reading " << name);
        throw;
    };
    {
        Trace t = good;
        t.pixels.resize(t.pixels.size() + 1000000);  // 20 MB of zeros: a few kB of zstd
        const InputError e = refused("many_pixels.sltrace", t, 3);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(),
                   StartsWith("section 'pixels' (at byte ") &&
                       Contains(std::to_string(t.pixels.size()) +
                                " records, but the scanlines' pixel counts allow at most " +
                                std::to_string(good.pixels.size())));
    }
    {
        Trace t = good;
        t.scanlines.resize(t.scanlines.size() + 10);
        CHECK_THAT(refused("many_scanlines.sltrace", t, 0).message(),
                   Contains("section 'scanlines'") &&
                       Contains("the triangles' scanline counts allow at most " +
                                std::to_string(good.scanlines.size())));
    }
    {
        Trace t = good;
        t.light_terms.resize(t.light_terms.size() + 1);
        CHECK_THAT(refused("many_terms.sltrace", t, 0).message(),
                   Contains("section 'light_terms'") && Contains("light count allow at most"));
    }
    {
        Trace t = good;
        t.composites.resize(t.pixels.size() + 1);
        CHECK_THAT(refused("many_composites.sltrace", t, 3).message(),
                   Contains("section 'composites'") && Contains("one per pixel record allows"));
    }
}

TEST_CASE(
    "Normals, contributions, vertices, lightings and triangles are bounded by the sections "
    "before them",
    "[formats][trace][errors]") {
    // A small file (a valid zstd frame of RLE blocks, checksum right) claiming ten million
    // records of one section: refused by its count, naming the section and what allows how
    // many, before anything is allocated or unpacked (only the read limit used to stop them).
    const std::vector<std::uint8_t>& c = compressed_bytes();
    const Trace& t = single_triangle_trace();  // one Gouraud object: 3 vertices, 1 triangle
    REQUIRE(t.objects.size() == 1);
    REQUIRE(t.objects[0].normal_count == 3);
    REQUIRE(t.objects[0].vertex_count == 3);
    REQUIRE(t.objects[0].triangle_count == 1);
    REQUIRE(t.normals.size() == 3);
    REQUIRE(t.contributions.empty());
    const std::uint64_t claim = 10'000'000;
    struct Case {
        char tag[5];
        const char* name;
        std::size_t record_size;
        std::string allows;
    };
    const Case cases[] = {
        {"NORM", "normals", sizeof(shadelab::NormalRecord),
         "the objects' normal counts allow at most 3"},
        // the scene gives its vertex normals: none is averaged, m = 0 at each vertex
        {"CONT", "contributions", sizeof(shadelab::NormalContribution),
         "the normals' contribution counts (m) allow at most 0"},
        {"VERT", "vertices", sizeof(shadelab::VertexRecord),
         "the objects' vertex counts allow at most 3"},
        // Gouraud: one per mesh vertex, counted from its normals (3) and its vertex records (3)
        {"LITE", "lightings", sizeof(shadelab::LightingRecord), "allow at most 6"},
        {"TRIS", "triangles", sizeof(shadelab::TriangleRecord),
         "the objects' triangle counts allow at most 1"},
    };
    for (const Case& k : cases) {
        INFO(k.name);
        const std::vector<std::uint8_t> b = claiming(c, k.tag, claim, k.record_size);
        CHECK(b.size() < c.size() + 40'000);  // at most 4 bytes per 128 KiB of records
        const InputError e = read_error(std::string("claims_") + k.name + ".sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains(std::string("claims_") + k.name + ".sltrace"));
        CHECK_THAT(e.message(), StartsWith(std::string("section '") + k.name + "' (at byte " +
                                           std::to_string(section_offset(b, k.tag)) +
                                           "): " + std::to_string(claim) + " records, but ") &&
                                    Contains(k.allows));
    }

    // The lightings of the other modes: flat, one per face (the scene's at most
    // kMaxSceneTriangles); Phong, one per pixel of the image per triangle (48 × 36 = 1728).
    const shadelab::Scene scene =
        shadelab::load_scene(kRoot / "lessons/scenes/single_triangle.json");
    auto lightings_refused = [&](shadelab::ShadingMode mode, const std::string& name) {
        Trace m;
        shadelab::TraceRecorder recorder(m);
        shadelab::Image image;
        shadelab::RenderOptions o;
        o.shading = mode;
        shadelab::render(scene, o, image, recorder);
        REQUIRE(m.header.truncated == 0);
        const auto file = out_file(name);
        shadelab::formats::write_trace(file, m);
        (void)shadelab::formats::read_trace(file);  // as written, it is read
        return read_error(name, claiming(read_bytes(file), "LITE", claim,
                                         sizeof(shadelab::LightingRecord)))
            .message();
    };
    CHECK_THAT(
        lightings_refused(shadelab::ShadingMode::Flat, "claims_flat.sltrace"),
        Contains(std::to_string(claim) + " records, but the objects") &&
            Contains("allow at most " + std::to_string(shadelab::formats::kMaxSceneTriangles)));
    CHECK_THAT(lightings_refused(shadelab::ShadingMode::Phong, "claims_phong.sltrace"),
               Contains(std::to_string(claim) + " records, but the objects") &&
                   Contains("allow at most 1728"));
}

TEST_CASE("A version 2 file (the records as they are, 16-byte section headers) is still read",
          "[formats][trace]") {
    const Trace& t = single_triangle_trace();
    const auto file = out_file("v2.sltrace");
    shadelab::formats::TraceWriteOptions o;
    o.version = 2;
    shadelab::formats::write_trace(file, t, o);
    const auto b = read_bytes(file);
    // The version 2 layout, checked here by hand: 16 + 13 × 16 + the records + 8 bytes, each
    // section a u32 tag, u32 size, u64 count and the records exactly as in memory.
    REQUIRE(b.size() == 16 + 13 * 16 + t.byte_size() + 8);
    CHECK(get<std::uint32_t>(b, 8) == 2);
    CHECK(section_offset(b, "MATL") == 92);  // 16 + HEAD's 16 + 60
    const std::size_t pixl = section_offset(b, "PIXL");
    CHECK(get<std::uint64_t>(b, pixl + 8) == t.pixels.size());
    CHECK(std::memcmp(b.data() + pixl + 16, t.pixels.data(), t.pixels.size() * 20) == 0);
    CHECK(get<std::uint64_t>(b, b.size() - 8) == fnv1a_64(b.data(), b.size() - 8, kOldBasis));
    shadelab::formats::TraceFileInfo info;
    const Trace r = shadelab::formats::read_trace(file, &info);
    CHECK(info.version == 2);
    CHECK(info.stored[11] == t.pixels.size() * 20);  // pixels: the twelfth section
    require_same_trace(r, t);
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
        // 16 file-header bytes + 28 section-header bytes; the 60-byte record is cut.
        const InputError e = read_error("cut62.sltrace", first_bytes(62));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.message(), Contains("section 'header'"));
    }
    SECTION("inside the pixel records") {
        // Three whole pixel records and 5 bytes of the fourth, then nothing.
        const std::size_t cut = section_offset(g, "PIXL") + kSectionHeader + 3 * 20 + 5;
        const InputError e = read_error("cut_pixels.sltrace", first_bytes(cut));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK_THAT(e.what(), Contains("cut_pixels.sltrace"));
        CHECK_THAT(e.message(), Contains("section 'pixels'"));
    }
    SECTION("the checksum missing") {
        // The last 8 bytes were the checksum: the reader takes the last 8 it has as the
        // checksum, so the final section (composites, empty: 28 header bytes) loses its
        // stored size.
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
    const std::size_t at = section_offset(b, "PIXL") + kSectionHeader + 4;
    b[at] ^= 0x40;
    const InputError e = read_error("flipped.sltrace", b);
    CHECK(e.code() == ErrorCode::Corrupt);
    CHECK_THAT(e.place(), Contains("flipped.sltrace"));
    CHECK_THAT(e.message(), Contains("checksum mismatch"));
}

TEST_CASE("A newer version, another file, a changed record size or extra bytes are named",
          "[formats][trace][errors]") {
    std::vector<std::uint8_t> b = good_bytes();
    SECTION("version 5") {
        put<std::uint32_t>(b, 8, 5);
        const InputError e = read_error("v5.sltrace", b);
        CHECK(e.code() == ErrorCode::UnsupportedVersion);
        CHECK_THAT(e.place(), Contains("v5.sltrace"));
        CHECK(e.message() == "version 5 is newer than this build reads (up to 4)");
    }
    SECTION("version 1, the layout before the compact records") {
        put<std::uint32_t>(b, 8, 1);
        const InputError e = read_error("v1.sltrace", b);
        CHECK(e.code() == ErrorCode::UnsupportedVersion);
        CHECK(e.message() ==
              "version 1 is older than this build reads (2 to 4): render the scene "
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
    const std::size_t scan0 = section_offset(b, "SCAN") + kSectionHeader;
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
        put<std::uint32_t>(b, section_offset(b, "PIXL") + kSectionHeader + 3 * 20, 0x100u);
        fix_checksum(b);
        const InputError e = read_error("bad_flags.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("pixels[3]"));
        CHECK_THAT(e.message(), Contains("unknown flags 256"));
    }
    SECTION("a lit pixel in a Gouraud scanline, which owns no lighting records") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + kSectionHeader + 3 * 20,
                           shadelab::PixelDepthPass | shadelab::PixelLit);
        fix_checksum(b);
        const InputError e = read_error("bad_lit.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), Contains("lit pixels but no first_lighting"));
    }
    SECTION("a transparent pixel without its composite") {
        put<std::uint32_t>(b, section_offset(b, "PIXL") + kSectionHeader + 3 * 20,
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

TEST_CASE("Damaged compressed records are located errors", "[formats][trace][errors]") {
    const auto& c = compressed_bytes();
    const Trace& t = single_triangle_trace();
    const std::size_t pixl = section_offset(c, "PIXL");
    REQUIRE(get<std::uint32_t>(c, pixl + 16) == 1);  // compressed
    const std::string at = "section 'pixels' (at byte " + std::to_string(pixl) + ")";
    const std::vector<std::uint8_t> frame = stored_of(c, "PIXL");
    const std::size_t frame_at = pixl + kSectionHeader, frame_end = frame_at + frame.size();
    const std::size_t raw = t.pixels.size() * 20;  // 355 records of 20 bytes: 7100
    REQUIRE(raw == 7100);
    SECTION("a flipped byte in the frame's own checksum (its last 4 bytes)") {
        std::vector<std::uint8_t> b = c;
        b[frame_end - 1] ^= 0x01;
        fix_checksum(b);  // the file's checksum is right: only zstd's can tell
        const InputError e = read_error("z_checksum.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("z_checksum.sltrace"));
        CHECK(e.message() ==
              at + ": the compressed records are damaged (Restored data doesn't match checksum)");
    }
    SECTION("a flipped byte inside the frame, the file's checksum left as it was") {
        // The section walk (and zstd) runs before the file's checksum is compared.
        std::vector<std::uint8_t> b = c;
        b[frame_at + frame.size() / 2] ^= 0x20;
        const InputError e = read_error("z_flipped.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.message(), StartsWith(at + ": the compressed records are damaged ("));
    }
    SECTION("the frame cut short, its stored size cut to match") {
        const std::vector<std::uint8_t> half(frame.begin(),
                                             frame.begin() + std::ptrdiff_t(frame.size() / 2));
        const InputError e = read_error("z_short.sltrace", with_stored(c, "PIXL", half));
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK(e.message() == at + ": the compressed records end after 0 of 7100 bytes");
    }
    SECTION("the file cut inside a compressed section") {
        // 20 bytes of the frame, the last 8 of which the reader takes for the checksum.
        std::vector<std::uint8_t> b(c.begin(), c.begin() + std::ptrdiff_t(frame_at + 20));
        const InputError e = read_error("z_cut.sltrace", b);
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK(e.message() == at + " claims " + std::to_string(frame.size()) +
                                 " stored bytes but the file ends after 12");
    }
    SECTION("a record count the frame's size does not match") {
        std::vector<std::uint8_t> b = c;
        put<std::uint64_t>(b, pixl + 8, t.pixels.size() + 1);
        fix_checksum(b);
        const InputError e = read_error("z_count.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() ==
              at + ": the zstd frame declares 7100 bytes, expected 356 records × 20 = 7120");
    }
    SECTION("a bomb: a 17-byte frame that declares 100 000 pixel records, 2 MB") {
        // One block holds at most 128 KiB, and takes at least 4 bytes: 17 bytes hold at most
        // 32768 · 17 = 557 056. Refused before anything is allocated.
        std::vector<std::uint8_t> b = with_stored(c, "PIXL", rle_frame(2'000'000, 1));
        put<std::uint64_t>(b, pixl + 8, 100'000);
        fix_checksum(b);
        const InputError e = read_error("z_bomb.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == at + ": the zstd frame declares 2000000 bytes, more than its 17 " +
                                 "stored bytes can hold (at most 557056)");
    }
    SECTION("a real bomb: 610 kB of RLE blocks that unpack to 20 GB of pixel records") {
        // 10⁹ records of 20 bytes = 2·10¹⁰ bytes in ⌈2·10¹⁰ / 131072⌉ = 152 588 blocks of 4
        // bytes: a valid frame, refused because the trace would pass kMaxTraceReadBytes.
        const std::uint64_t content = 20'000'000'000ull;
        const std::vector<std::uint8_t> f = rle_frame(content, 152'588);
        REQUIRE(f.size() == 13 + 4 * 152'588);
        std::vector<std::uint8_t> b = with_stored(c, "PIXL", f);
        put<std::uint64_t>(b, pixl + 8, 1'000'000'000ull);
        fix_checksum(b);
        const InputError e = read_error("z_real_bomb.sltrace", b);
        CHECK(e.code() == ErrorCode::LimitExceeded);
        // Counted so far: every section before the pixels (the header included), then these.
        const std::uint64_t total = t.byte_size() - raw + content;
        CHECK(e.message() == at + ": the records reach " + std::to_string(total) +
                                 " bytes in memory, more than a trace may hold (17179869184, "
                                 "kMaxTraceReadBytes in shadelab/formats/trace_file.h)");
    }
    SECTION("a damaged file's large frame is not unpacked: the checksum is checked first") {
        // 4·10⁸ records of 20 bytes = 8·10⁹ bytes (under kMaxTraceReadBytes) in ⌈8·10⁹ /
        // 131072⌉ = 61 036 RLE blocks: 244 kB that would fill 8 GB. The last block's type is
        // made the reserved one (bits 1-2 = 3), so unpacking first would end in "the compressed
        // records are damaged" after 8 GB; the checksum is left as the original file's, so the
        // file is damaged, and that is said before any unpacking.
        const std::uint64_t content = 8'000'000'000ull;
        std::vector<std::uint8_t> f = rle_frame(content, 61'036);
        f[f.size() - 4] |= 0x06;
        std::vector<std::uint8_t> b = with_stored(c, "PIXL", f);
        put<std::uint64_t>(b, pixl + 8, 400'000'000ull);
        const InputError e = read_error("z_damaged_bomb.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == "checksum mismatch: the file was changed or damaged");
    }
    SECTION("stored bytes that are not a zstd frame") {
        const std::string text = "not a zstd frame";
        const InputError e =
            read_error("z_not_zstd.sltrace",
                       with_stored(c, "PIXL", std::vector<std::uint8_t>(text.begin(), text.end())));
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == at + ": the stored bytes are not a zstd frame");
    }
    SECTION("bytes after the frame") {
        std::vector<std::uint8_t> longer = frame;
        longer.insert(longer.end(), 3, std::uint8_t(0));
        const InputError e = read_error("z_after.sltrace", with_stored(c, "PIXL", longer));
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == at + ": 3 stored bytes after the zstd frame");
    }
    SECTION("an unknown encoding") {
        std::vector<std::uint8_t> b = c;
        put<std::uint32_t>(b, pixl + 16, 7);
        fix_checksum(b);
        const InputError e = read_error("z_encoding.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == at + ": unknown encoding 7 (0 as is, 1 zstd)");
    }
    SECTION("records stored as they are, with a stored size that disagrees") {
        std::vector<std::uint8_t> b = good_bytes();
        const std::size_t p = section_offset(b, "PIXL");
        put<std::uint64_t>(b, p + 20, raw + 1);
        fix_checksum(b);
        const InputError e = read_error("z_raw_size.sltrace", b);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(e.message() == "section 'pixels' (at byte " + std::to_string(p) +
                                 "): 7101 stored bytes for 355 records of 20 bytes stored as "
                                 "they are");
    }
}

TEST_CASE("A compressed trace cut at every byte, or with any one byte changed, is refused",
          "[formats][trace][errors]") {
    const auto& c = compressed_bytes();
    for (std::size_t n = 0; n < c.size(); ++n) {
        INFO("the first " << n << " bytes");
        try {
            (void)shadelab::formats::parse_trace(c.data(), n, "cut");
            FAIL("loaded");
        } catch (const InputError& e) {
            CHECK((e.code() == ErrorCode::Truncated || e.code() == ErrorCode::Corrupt));
            CHECK_THAT(std::string(e.what()), StartsWith("cut: "));
        }
    }
    // Each byte flipped with the file's checksum recomputed, so that the change reaches the
    // section walk, zstd and validate_trace: it loads (a changed float in the header, say) or
    // is an InputError, never a crash. A flip inside a zstd frame never changes a record
    // silently: zstd's structure or its checksum of the records refuses it, or the flip hit a
    // bit zstd does not read (the frame header's unused bit, a table entry no symbol uses)
    // and every record is as written.
    const Trace& t = single_triangle_trace();
    std::vector<bool> in_frame(c.size(), false);
    std::size_t frames = 0;
    for (std::size_t at = 16; at + 8 < c.size();) {
        const auto stored = std::size_t(get<std::uint64_t>(c, at + 20));
        if (get<std::uint32_t>(c, at + 16) == 1) {
            ++frames;
            for (std::size_t k = 0; k < stored; ++k) in_frame[at + kSectionHeader + k] = true;
        }
        at += kSectionHeader + stored;
    }
    CHECK(frames >= 5);  // at least the normals, vertices, lightings, scanlines, pixels
    std::size_t refused = 0, flips = 0;
    for (std::size_t at = 0; at + 8 < c.size(); ++at) {
        std::vector<std::uint8_t> b = c;
        b[at] ^= 0x10;
        fix_checksum(b);
        try {
            const Trace r = shadelab::formats::parse_trace(b.data(), b.size(), "flipped");
            if (in_frame[at]) {
                INFO("byte " << at << ", inside a zstd frame, loaded");
                require_same_records(r.normals, t.normals, "normals");
                require_same_records(r.vertices, t.vertices, "vertices");
                require_same_records(r.lightings, t.lightings, "lightings");
                require_same_records(r.light_terms, t.light_terms, "light_terms");
                require_same_records(r.triangles, t.triangles, "triangles");
                require_same_records(r.scanlines, t.scanlines, "scanlines");
                require_same_records(r.pixels, t.pixels, "pixels");
            }
        } catch (const InputError& e) {
            refused += in_frame[at] ? 1 : 0;
            CHECK_THAT(std::string(e.what()), StartsWith("flipped: "));
        }
        flips += in_frame[at] ? 1 : 0;
    }
    CHECK(refused * 10 >= flips * 9);  // zstd refuses nearly every flip in a frame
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

TEST_CASE("The JSON export is the same from a file of either version as it was before",
          "[formats][trace][json]") {
    // kBefore: the FNV-1a of the single triangle's export made by the build before trace
    // format 3 (shadelab trace export t.sltrace -o t.json, a version 2 file).
    constexpr std::uint64_t kBefore = 0x4be5a9912dd62f40ull;
    const Trace& t = single_triangle_trace();
    for (const std::uint32_t version : {2u, 3u, 4u}) {
        INFO("version " << version);
        const auto file = out_file("json_v" + std::to_string(version) + ".sltrace");
        shadelab::formats::TraceWriteOptions o;
        o.version = version;
        shadelab::formats::write_trace(file, t, o);
        std::ostringstream out;
        shadelab::formats::export_trace_json(shadelab::formats::read_trace(file), out);
        const std::string json = out.str();
        CHECK(fnv1a_64(reinterpret_cast<const std::uint8_t*>(json.data()), json.size(),
                       kOldBasis) == kBefore);
        CHECK_THAT(json, Contains("\"version\": 2"));
    }
}

TEST_CASE("The JSON export refuses more pixel records than its limit",
          "[formats][trace][json][errors]") {
    const Trace& t = single_triangle_trace();
    std::uint64_t all = 1;  // the header
    shadelab::formats::for_each_section(
        t, [&](std::uint32_t, const char*, const auto& v) { all += v.size(); });
    std::ostringstream out;
    CHECK_NOTHROW(shadelab::formats::export_trace_json(t, out, all));
    try {
        shadelab::formats::export_trace_json(t, out, all - 1);
        FAIL("expected LimitExceeded");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK_THAT(e.message(), Contains(std::to_string(t.pixels.size()) + " of them pixels") &&
                                    Contains("--region"));
    }
}

TEST_CASE("The JSON export's limit counts every record it writes, not the pixels alone",
          "[formats][trace][json][errors]") {
    // A million triangles and few pixels: as large a document as a million pixels (it used to
    // pass the limit, then take 14.5 GB and end in std::bad_alloc).
    Trace t = single_triangle_trace();
    std::uint64_t all = 1;  // the header
    shadelab::formats::for_each_section(
        t, [&](std::uint32_t, const char*, const auto& v) { all += v.size(); });
    std::ostringstream out;
    CHECK_NOTHROW(shadelab::formats::export_trace_json(t, out, all));
    CHECK_THROWS_WITH(shadelab::formats::export_trace_json(t, out, all - 1),
                      Contains(std::to_string(all) + " records"));
    const std::uint64_t more = 1000000 - t.triangles.size();
    t.triangles.resize(1000000);
    REQUIRE(t.pixels.size() < 200000);
    try {
        std::ostringstream big;
        shadelab::formats::export_trace_json(t, big);
        FAIL("expected LimitExceeded");
    } catch (const InputError& e) {
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK_THAT(e.message(), Contains(std::to_string(all + more) + " records") &&
                                    Contains("stops at 200000"));
    }
}
