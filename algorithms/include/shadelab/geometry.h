// Indexed triangle meshes, their generators and face normals (docs/lecture.md §4.4).
// Positions are world-space; triangles wind counter-clockwise seen from the front, so the
// face normal is normalize((p1 - p0) x (p2 - p0)).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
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

// Throws InputError(BadGeometry, place, ...) naming the first non-finite position or
// normal, out-of-range index or wrong normals count. `place` prefixes the message.
void validate_mesh(const Mesh& mesh, const std::string& place);

// UV sphere: `stacks` >= 2 bands from pole to pole, `slices` >= 3 around the axis (+y up).
// Each pole is one shared vertex, so the pole's normal is averaged over `slices` faces.
Mesh make_uv_sphere(glm::vec3 centre, float radius, int stacks, int slices);

// Quad from four corners in counter-clockwise order (seen from the front), as two
// triangles (0,1,2) and (0,2,3), optionally subdivided into `divisions` x `divisions` cells.
Mesh make_quad(const std::array<glm::vec3, 4>& corners, int divisions = 1);

// Axis-aligned cube of the given centre and edge length; 8 shared corner vertices,
// 12 triangles, outward-facing: each corner is shared by 3 sides (3 to 6 triangles).
Mesh make_cube(glm::vec3 centre, float edge);

// Appends `other` to `mesh`, offsetting its indices.
void append_mesh(Mesh& mesh, const Mesh& other);

// Face normal of triangle (p0, p1, p2) and its area. `unit` is nullopt when the triangle has
// zero area (collinear or coincident points): it has no defined normal.
struct FaceNormal {
    glm::vec3 cross{0.0f};          // (p1 - p0) x (p2 - p0), length = 2 * area
    float area = 0.0f;              // |cross| / 2
    std::optional<glm::vec3> unit;  // cross / |cross|, or nullopt for zero area
};
FaceNormal face_normal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2);
FaceNormal face_normal(const Mesh& mesh, std::uint32_t triangle);

}  // namespace shadelab
