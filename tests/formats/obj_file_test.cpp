// OBJ loading (visualizer/formats/obj_file.h): the lecture's test model, and every error
// naming its file and OBJ line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "shadelab/error.h"
#include "shadelab/formats/obj_file.h"

namespace {

using Catch::Matchers::Contains;
using shadelab::ErrorCode;
using shadelab::InputError;

const std::filesystem::path kData =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "tests/formats/data";

// Loads `file`, expecting an InputError; returns it for the checks.
InputError obj_error(const std::filesystem::path& file) {
    try {
        shadelab::formats::load_obj(file);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << file);
    throw;  // unreachable: FAIL throws
}

// The head ships in lessons/models/ (its credit: lessons/models/README.md).
std::filesystem::path find_african_head() {
    return std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/models/african_head.obj";
}

}  // namespace

TEST_CASE("The african head loads with its 1258 vertices and 2492 triangles", "[formats][obj]") {
    const std::filesystem::path head = find_african_head();
    const shadelab::Mesh mesh = shadelab::formats::load_obj(head);
    // Counted in the file: 1258 `v` lines, 2492 `f` lines of 3 corners each (grep -c).
    CHECK(mesh.positions.size() == 1258);
    CHECK(mesh.triangles.size() == 2492);
    // Every corner is v/vt/vn with the same index for v and vn, so each vertex has one
    // normal and the file's normals are kept.
    CHECK(mesh.normals.size() == 1258);
    // The file's first vertex is "v -0.000581696 -0.734665 -0.623267".
    CHECK(mesh.positions[0].y == Approx(-0.734665f));
    // The first face is "f 24/1/24 25/2/25 26/3/26": 1-based, so indices 23, 24, 25.
    CHECK(mesh.triangles[0] == shadelab::Triangle{23, 24, 25});
}

TEST_CASE("A small OBJ loads in file order with 1-based indices made 0-based", "[formats][obj]") {
    const shadelab::Mesh mesh = shadelab::formats::load_obj(kData / "tetra.obj");
    CHECK(mesh.positions.size() == 4);
    CHECK(mesh.triangles.size() == 4);
    // "f 1 3 2" -> {0, 2, 1}; "f 2 3 4" -> {1, 2, 3}.
    CHECK(mesh.triangles[0] == shadelab::Triangle{0, 2, 1});
    CHECK(mesh.triangles[3] == shadelab::Triangle{1, 2, 3});
    CHECK(mesh.normals.empty());  // no `vn` lines: averaged later
}

TEST_CASE("OBJ normals are kept only when every vertex has exactly one", "[formats][obj]") {
    SECTION("one normal per vertex: kept, in vertex order") {
        const shadelab::Mesh mesh = shadelab::formats::load_obj(kData / "normals.obj");
        REQUIRE(mesh.normals.size() == 4);
        // Vertex 2 (1-based) is paired with "vn 0.1 0 1".
        CHECK(mesh.normals[1].x == Approx(0.1f));
        CHECK(mesh.normals[1].z == Approx(1.0f));
    }
    SECTION("a vertex with two different normals (hard edge): dropped, to be averaged") {
        const shadelab::Mesh mesh = shadelab::formats::load_obj(kData / "hard_edge.obj");
        CHECK(mesh.triangles.size() == 2);
        CHECK(mesh.normals.empty());
    }
}

TEST_CASE("OBJ errors name the file, the line and the problem", "[formats][obj][errors]") {
    SECTION("missing file") {
        const InputError e = obj_error(kData / "no_such_model.obj");
        CHECK(e.code() == ErrorCode::MissingFile);
        CHECK_THAT(e.what(), Contains("no_such_model.obj"));
    }
    SECTION("vertex index out of range: the face's line") {
        // bad_index.obj: a comment, 4 `v` lines, a blank line, then faces on lines 7-10;
        // the third face, "f 1 4 7", is on line 9 and names vertex 7 of 4.
        const InputError e = obj_error(kData / "bad_index.obj");
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK_THAT(e.place(), Contains("bad_index.obj:9"));
        CHECK_THAT(e.message(), Contains("refers to vertex 7, expected 1..4"));
    }
    SECTION("coordinate not finite as a float: the vertex's line") {
        // nan_vertex.obj line 4: "v 0 1e39 0"; 1e39 > FLT_MAX (about 3.4e38).
        const InputError e = obj_error(kData / "nan_vertex.obj");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK_THAT(e.place(), Contains("nan_vertex.obj:4"));
        CHECK_THAT(e.message(), Contains("1e39"));
    }
    SECTION("coordinate that is not a number: the vertex's line") {
        // not_a_number.obj line 3: "v 1 zero 0" (tinyobjloader alone would read 0).
        const InputError e = obj_error(kData / "not_a_number.obj");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK_THAT(e.place(), Contains("not_a_number.obj:3"));
        CHECK_THAT(e.message(), Contains("\"zero\""));
    }
    SECTION("face with 4 vertices: rejected, not triangulated") {
        // quad.obj line 6: "f 1 2 3 4".
        const InputError e = obj_error(kData / "quad.obj");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK_THAT(e.what(), Contains("quad.obj:6: face with 4 vertices"));
    }
    SECTION("no faces at all") {
        const InputError e = obj_error(kData / "empty.obj");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK_THAT(e.message(), Contains("no triangles"));
    }
}
