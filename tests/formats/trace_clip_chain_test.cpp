// Crafted traces whose clip vertices form long chains (VertexRecord.clip_from / clip_to
// naming earlier clip vertices): with a valid checksum they used to pass validation and then
// overflow the stack or take exponential time in `trace show`. validate_trace bounds a clip
// vertex's ancestry (docs/trace-format.md, "What the reader rejects").
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

using Catch::Matchers::Contains;
using shadelab::ErrorCode;
using shadelab::InputError;
using shadelab::Trace;
using shadelab::VertexRecord;

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);
const std::filesystem::path kOut = std::filesystem::path(SHADELAB_BINARY_DIR) / "test-output/trace";

// The shipped single-triangle scene, traced: 3 mesh vertex records (0, 1, 2).
Trace triangle_trace() {
    const shadelab::Scene scene =
        shadelab::load_scene(kRoot / "lessons/scenes/single_triangle.json");
    Trace t;
    shadelab::TraceRecorder recorder(t);
    shadelab::Image image;
    shadelab::render(scene, shadelab::RenderOptions{}, image, recorder);
    return t;
}

VertexRecord clip_vertex(std::uint32_t from, std::uint32_t to) {
    VertexRecord r;
    r.vertex = shadelab::kNone;
    r.clip_from = from;
    r.clip_to = to;
    r.clip_t = 0.5f;
    return r;
}

// Appends `n` clip vertices; "line": each cuts the edge from the previous one to v0;
// "fibonacci": each cuts the edge between the previous two (2^depth paths to the mesh). They
// are the last object's, as the recorder counts an object's clip vertices in its range (the
// reader refuses vertices no object counts).
void add_chain(Trace& t, std::size_t n, bool fibonacci) {
    for (std::size_t k = 0; k < n; ++k) {
        const auto last = std::uint32_t(t.vertices.size() - 1);
        t.vertices.push_back(fibonacci ? clip_vertex(last, last - 1) : clip_vertex(last, 0));
    }
    t.objects.back().vertex_count += std::uint32_t(n);
}

// Writes the trace (with a valid checksum: write_trace computes it) and reads it back.
InputError read_error(const std::string& name, const Trace& t) {
    std::filesystem::create_directories(kOut);
    const auto file = kOut / name;
    shadelab::formats::write_trace(file, t);
    try {
        shadelab::formats::read_trace(file);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << name);
    throw;  // unreachable: FAIL throws
}

}  // namespace

TEST_CASE("A chain of clip vertices deeper than 8 is Corrupt, naming the first too deep",
          "[formats][trace][errors]") {
    Trace t = triangle_trace();
    REQUIRE(t.vertices.size() == 3);
    SECTION("a line of 20 000") {
        add_chain(t, 20000, false);
        const InputError e = read_error("clip_line.sltrace", t);
        CHECK(e.code() == ErrorCode::Corrupt);
        // vertices[3] has depth 1, so vertices[11] is the first of depth 9.
        CHECK_THAT(e.place(), Contains("clip_line.sltrace: vertices[11]"));
        CHECK_THAT(e.message(), Contains("more than 8 clips in a row"));
    }
    SECTION("a Fibonacci chain of 40") {
        add_chain(t, 40, true);
        const InputError e = read_error("clip_fibonacci.sltrace", t);
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK_THAT(e.place(), Contains("vertices[11]"));
    }
    SECTION("a line of 200 000 is refused as quickly") {
        add_chain(t, 200000, false);
        CHECK(read_error("clip_long.sltrace", t).code() == ErrorCode::Corrupt);
    }
}

TEST_CASE("A chain of 8 clips (real clipping makes at most 5) reads and is named in full",
          "[formats][trace]") {
    Trace t = triangle_trace();
    add_chain(t, 8, true);  // depths 1..8: the bound itself is accepted
    std::filesystem::create_directories(kOut);
    const auto file = kOut / "clip_ok.sltrace";
    shadelab::formats::write_trace(file, t);
    const Trace back = shadelab::formats::read_trace(file);
    REQUIRE(back.vertices.size() == 11);
    // vertices[4] = clip of (vertices[3] = clip of (v2→v1)) and v2.
    const std::vector<std::string> lines = shadelab::derive_vertex(back, 4, {});
    REQUIRE_FALSE(lines.empty());
    CHECK_THAT(lines[0], Contains("clip vertex (clip vertex (v2→v1, t = 0.500)→v2, t = 0.500)"));
}

TEST_CASE("Naming a clip vertex is bounded even in a trace never validated", "[formats][trace]") {
    Trace t = triangle_trace();
    add_chain(t, 20000, false);  // in memory only: validate_trace would refuse it
    const std::vector<std::string> lines =
        shadelab::derive_vertex(t, std::uint32_t(t.vertices.size() - 1), {});
    REQUIRE_FALSE(lines.empty());
    CHECK_THAT(lines[0], Contains("clip vertex (…)"));
    CHECK(lines[0].size() < 2000);
}
