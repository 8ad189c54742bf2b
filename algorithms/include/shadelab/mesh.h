// Indexed triangle meshes and a face's normal, as types only (docs/lecture.md §4.4): what the
// geometry's functions (geometry.h) take and return, and the part of the exercises' contract
// a face normal's step returns. Positions are world-space; triangles wind counter-clockwise
// seen from the front, so the face normal is normalize((p1 - p0) x (p2 - p0)).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace shadelab {

using Triangle = std::array<std::uint32_t, 3>;  // indices into Mesh::positions

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<Triangle> triangles;
    // Explicit per-vertex normals (same length as positions), or empty: then the vertex
    // normals are averaged from the faces (normals.h). Need not be unit length.
    std::vector<glm::vec3> normals;
};

// The face normal of triangle (p0, p1, p2) and its area. `unit` is nullopt when the triangle
// has zero area (collinear or coincident points): it has no defined normal.
struct FaceNormal {
    glm::vec3 cross{0.0f};          // (p1 - p0) x (p2 - p0), length = 2 * area
    float area = 0.0f;              // |cross| / 2
    std::optional<glm::vec3> unit;  // cross / |cross|, or nullopt for zero area
};

}  // namespace shadelab
