// Indexed triangle meshes, their generators and face normals (docs/lecture.md §4.4); the
// types are mesh.h's. Positions are world-space; triangles wind counter-clockwise seen from
// the front, so the face normal is normalize((p1 - p0) x (p2 - p0)).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "shadelab/mesh.h"

namespace shadelab {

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

// The face normal of triangle (p0, p1, p2) and its area (mesh.h).
FaceNormal face_normal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2);
FaceNormal face_normal(const Mesh& mesh, std::uint32_t triangle);

}  // namespace shadelab
