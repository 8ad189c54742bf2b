// Mesh generators, face normals and mesh validation.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/geometry.h"

#include "check.h"

using namespace shadelab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

TEST_CASE("A UV sphere has 2 + (S − 1)·s vertices and 2·s·(S − 1) outward triangles",
          "[geometry]") {
    // S = 8 stacks, s = 12 slices: 2 + 7 · 12 = 86 vertices; 12 + 12 polar caps plus
    // 2 · 12 · 6 middle = 168 = 2 · 12 · 7 triangles.
    const glm::vec3 centre(1, 2, 3);
    const Mesh m = make_uv_sphere(centre, 2.0f, 8, 12);
    CHECK(m.positions.size() == 86);
    CHECK(m.triangles.size() == 168);
    for (const glm::vec3& p : m.positions)
        CHECK_THAT(glm::length(p - centre), WithinAbs(2.0, 1e-5));
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const auto f = face_normal(m, t);
        REQUIRE(f.unit);
        const glm::vec3 centroid =
            (m.positions[m.triangles[t][0]] + m.positions[m.triangles[t][1]] +
             m.positions[m.triangles[t][2]]) /
            3.0f;
        INFO("triangle " << t);
        CHECK(glm::dot(*f.unit, centroid - centre) > 0.0f);  // faces outwards
    }
}

TEST_CASE("A quad of n × n cells has (n + 1)² vertices and 2n² front-facing triangles",
          "[geometry]") {
    // Corners CCW seen from +y: the front normal is +y. n = 3: 16 vertices, 18 triangles.
    const Mesh m = make_quad({glm::vec3(-1, 0, 1), {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}}, 3);
    CHECK(m.positions.size() == 16);
    CHECK(m.triangles.size() == 18);
    float area = 0.0f;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
        const auto f = face_normal(m, t);
        REQUIRE(f.unit);
        CHECK_THAT(f.unit->y, WithinAbs(1.0, 1e-6));
        area += f.area;
    }
    CHECK_THAT(area, WithinAbs(4.0, 1e-5));  // a 2 × 2 square
}

TEST_CASE("A cube has 12 outward triangles of area edge²/2", "[geometry]") {
    const Mesh m = make_cube(glm::vec3(0.0f), 2.0f);
    REQUIRE(m.triangles.size() == 12);
    for (std::uint32_t t = 0; t < 12; ++t) {
        INFO("triangle " << t);
        const auto f = face_normal(m, t);
        REQUIRE(f.unit);
        const glm::vec3 centroid =
            (m.positions[m.triangles[t][0]] + m.positions[m.triangles[t][1]] +
             m.positions[m.triangles[t][2]]) /
            3.0f;
        CHECK_THAT(f.area, WithinAbs(2.0, 1e-6));
        CHECK(glm::dot(*f.unit, centroid) > 0.0f);
    }
}

TEST_CASE("The face normal follows the counter-clockwise winding", "[geometry]") {
    // (0,0,0), (2,0,0), (0,3,0): cross = (2,0,0) × (0,3,0) = (0,0,6), area 3, unit +z
    const auto f = face_normal({0, 0, 0}, {2, 0, 0}, {0, 3, 0});
    CHECK(f.cross == glm::vec3(0, 0, 6));
    CHECK(f.area == 3.0f);
    REQUIRE(f.unit);
    CHECK(*f.unit == glm::vec3(0, 0, 1));
    // Collinear points: zero area, no normal.
    CHECK_FALSE(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}).unit);
}

TEST_CASE("validate_mesh names the bad vertex, normal or index", "[geometry][errors]") {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    CHECK_NOTHROW(validate_mesh(m, "t"));
    SECTION("non-finite position") {
        m.positions[1].y = NAN;
        CHECK_THROWS_WITH(validate_mesh(m, "scene.json: /objects/0"),
                          Contains("scene.json: /objects/0: vertex 1 is not finite"));
    }
    SECTION("index out of range") {
        m.triangles[0][2] = 7;
        try {
            validate_mesh(m, "t");
            FAIL("expected an InputError");
        } catch (const InputError& e) {
            CHECK(e.code() == ErrorCode::BadReference);
            CHECK_THAT(e.what(), Contains("triangle 0 refers to vertex 7"));
        }
    }
    SECTION("wrong normal count") {
        m.normals = {{0, 0, 1}};
        CHECK_THROWS_WITH(validate_mesh(m, "t"), Contains("1 normals for 3 vertices"));
    }
}
