// Vertex-normal averaging, lecture §4.4.2 step 1, on meshes whose averages are known by hand.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "shadelab/geometry.h"
#include "shadelab/normals.h"

#include "check.h"

using namespace shadelab;
using Catch::Matchers::WithinAbs;

constexpr double kTol = 1e-6;  // unit vectors from exact axis-aligned inputs

TEST_CASE("A cube corner averages the normals of the triangles that share it", "[normals]") {
    const Mesh cube = make_cube(glm::vec3(0.0f), 2.0f);
    const auto avg = average_vertex_normals(cube);

    SECTION("corner (+,+,+) lies in two triangles of each of the +x, +y, +z sides") {
        // m = 6, Σ N_i = 2(1,0,0) + 2(0,1,0) + 2(0,0,1) = (2,2,2), N_v = (1/3,1/3,1/3),
        // unit = (1,1,1)/√3 = (0.577350, 0.577350, 0.577350)
        const auto& r = avg.vertices[7];
        CHECK(r.m == 6);
        CHECK(r.outcome == NormalOutcome::Averaged);
        SHADELAB_CHECK_NEAR(r.sum, glm::vec3(2, 2, 2), kTol);
        SHADELAB_CHECK_NEAR(r.N_v, glm::vec3(1.0f / 3, 1.0f / 3, 1.0f / 3), kTol);
        SHADELAB_CHECK_NEAR(r.unit, glm::vec3(1.0f / std::sqrt(3.0f)), kTol);
    }
    SECTION("corner (+,−,−) is in 2 triangles of +x but 1 of −y and 1 of −z") {
        // The plain mean counts triangles, not sides: m = 4, Σ = (2, −1, −1),
        // N_v = (0.5, −0.25, −0.25), unit = (2, −1, −1)/√6 = (0.816497, −0.408248, −0.408248)
        const auto& r = avg.vertices[1];
        CHECK(r.m == 4);
        SHADELAB_CHECK_NEAR(r.sum, glm::vec3(2, -1, -1), kTol);
        SHADELAB_CHECK_NEAR(r.N_v, glm::vec3(0.5f, -0.25f, -0.25f), kTol);
        SHADELAB_CHECK_NEAR(r.unit, glm::vec3(0.816497f, -0.408248f, -0.408248f), kTol);
        // Each N_i is recorded with its face.
        for (std::uint32_t c = r.first_contribution; c < r.first_contribution + r.m; ++c) {
            const auto& n = avg.contributions[c];
            SHADELAB_CHECK_NEAR(n.N_i, *face_normal(cube, n.face).unit, kTol);
        }
    }
    SECTION("angle weighting gives every side of the corner 90° in total") {
        // +x: two angles of 45°, −y: 90°, −z: 90° → Σ = (π/2)(1, −1, −1), unit = (1,−1,−1)/√3
        const auto angle = average_vertex_normals(cube, NormalWeighting::Angle);
        const auto& r = angle.vertices[1];
        const float half_pi = std::numbers::pi_v<float> / 2;
        CHECK_THAT(r.weight_sum, WithinAbs(3 * half_pi, 1e-5));
        SHADELAB_CHECK_NEAR(r.sum, half_pi * glm::vec3(1, -1, -1), 1e-5);
        SHADELAB_CHECK_NEAR(r.unit, glm::vec3(1, -1, -1) / std::sqrt(3.0f), kTol);
    }
}

TEST_CASE("A sphere's pole averages its ring of faces to the axis", "[normals]") {
    // 4 stacks × 6 slices: the north pole (vertex 0) is in 6 triangles, the same N_i rotated
    // by 60° steps, so the x and z parts cancel: N_v = (0, N_i.y, 0), unit = (0, 1, 0).
    const Mesh sphere = make_uv_sphere(glm::vec3(0.0f), 1.0f, 4, 6);
    const auto avg = average_vertex_normals(sphere);
    const auto& pole = avg.vertices[0];
    CHECK(pole.m == 6);
    CHECK(pole.outcome == NormalOutcome::Averaged);
    // Independent: the first face's normal from its three corners.
    const glm::vec3 N_1 =
        *face_normal(sphere, avg.contributions[pole.first_contribution].face).unit;
    SHADELAB_CHECK_NEAR(pole.N_v, glm::vec3(0.0f, N_1.y, 0.0f), kTol);
    SHADELAB_CHECK_NEAR(pole.unit, glm::vec3(0.0f, 1.0f, 0.0f), kTol);
    // The ring faces tilt away from the axis, so |N_v| < 1 although each N_i is unit.
    CHECK(glm::length(pole.N_v) < 1.0f);
}

TEST_CASE("Opposite normals that cancel take the first face's normal, never NaN",
          "[normals][edge-cases]") {
    // Triangles (0,1,2) and (0,2,1): the same points wound both ways. N_1 = +z, N_2 = −z,
    // Σ = 0 at every vertex → outcome SumIsZero, unit = N_1 = (0, 0, 1).
    Mesh sheet;
    sheet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    sheet.triangles = {{0, 1, 2}, {0, 2, 1}};
    const auto avg = average_vertex_normals(sheet);
    for (const auto& r : avg.vertices) {
        CHECK(r.m == 2);
        CHECK(r.outcome == NormalOutcome::SumIsZero);
        SHADELAB_CHECK_NEAR(r.sum, glm::vec3(0, 0, 0), kTol);
        SHADELAB_CHECK_NEAR(r.unit, glm::vec3(0, 0, 1), kTol);
        CHECK_FALSE(std::isnan(r.unit.x));
    }
}

TEST_CASE("Zero-area faces are left out of every average and listed", "[normals][edge-cases]") {
    // Triangle 0 is a right triangle in z = 0 (N = +z); triangle 1 is collinear (no normal).
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 1, 3}};
    const auto avg = average_vertex_normals(mesh);
    REQUIRE(avg.degenerate_faces == std::vector<std::uint32_t>{1});
    CHECK(avg.vertices[0].m == 1);
    SHADELAB_CHECK_NEAR(avg.vertices[0].unit, glm::vec3(0, 0, 1), kTol);
    CHECK(avg.vertices[3].m == 0);
    CHECK(avg.vertices[3].outcome == NormalOutcome::NoFaces);
}

TEST_CASE("Area weighting weighs each N_i by its face's area", "[normals]") {
    // Vertex 0 is shared by a triangle in z = 0 with area 1/2 (N = +z) and one in x = 0 with
    // area 2 · 2 / 2 = 2 (N = +x). Mean: N_v = (0.5, 0, 0.5). Area: Σ = (2, 0, 0.5),
    // Σw = 2.5, N_v = (0.8, 0, 0.2), unit = (4, 0, 1)/√17 = (0.970143, 0, 0.242536)
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 0, 2}};
    mesh.triangles = {{0, 1, 2}, {0, 3, 4}};
    SHADELAB_CHECK_NEAR(average_vertex_normals(mesh).vertices[0].N_v, glm::vec3(0.5f, 0.0f, 0.5f),
                        kTol);
    const NormalAveraging area = average_vertex_normals(mesh, NormalWeighting::Area);
    const VertexNormalRecord& r = area.vertices[0];
    CHECK_THAT(r.weight_sum, WithinAbs(2.5, kTol));
    SHADELAB_CHECK_NEAR(r.N_v, glm::vec3(0.8f, 0.0f, 0.2f), kTol);
    SHADELAB_CHECK_NEAR(r.unit, glm::vec3(0.970143f, 0.0f, 0.242536f), kTol);
}

TEST_CASE("Explicit normals are used as given, normalised", "[normals]") {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}};
    mesh.normals = {{0, 0, 2}, {1, 0, 1}, {0, 3, 4}};
    const auto avg = average_vertex_normals(mesh);
    CHECK(avg.vertices[1].outcome == NormalOutcome::Explicit);
    CHECK(avg.contributions.empty());
    SHADELAB_CHECK_NEAR(avg.vertices[0].unit, glm::vec3(0, 0, 1), kTol);
    SHADELAB_CHECK_NEAR(avg.vertices[2].unit, glm::vec3(0, 0.6f, 0.8f), kTol);  // (0,3,4)/5
}
