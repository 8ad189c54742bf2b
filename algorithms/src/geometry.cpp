// Meshes, generators and face normals (docs/lecture.md §4.4).
#include "shadelab/geometry.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>

#include "shadelab/error.h"

namespace shadelab {

namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string format_vec(glm::vec3 v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

}  // namespace

void validate_mesh(const Mesh& mesh, const std::string& place) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!finite(mesh.positions[i]))
            throw InputError(
                ErrorCode::BadGeometry, place,
                "vertex " + std::to_string(i) + " is not finite: " + format_vec(mesh.positions[i]));
    }
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
        throw InputError(ErrorCode::BadGeometry, place,
                         std::to_string(mesh.normals.size()) + " normals for " +
                             std::to_string(mesh.positions.size()) +
                             " vertices; expected one normal per vertex");
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
        if (!finite(mesh.normals[i]))
            throw InputError(
                ErrorCode::BadGeometry, place,
                "normal " + std::to_string(i) + " is not finite: " + format_vec(mesh.normals[i]));
        if (glm::length(mesh.normals[i]) == 0.0f)
            throw InputError(ErrorCode::BadGeometry, place,
                             "normal " + std::to_string(i) + " has zero length");
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (std::uint32_t index : mesh.triangles[t]) {
            if (index >= mesh.positions.size())
                throw InputError(ErrorCode::BadReference, place,
                                 "triangle " + std::to_string(t) + " refers to vertex " +
                                     std::to_string(index) + ", but there are only " +
                                     std::to_string(mesh.positions.size()) + " vertices");
        }
    }
}

Mesh make_uv_sphere(glm::vec3 centre, float radius, int stacks, int slices) {
    if (stacks < 2 || slices < 3 || !(radius > 0.0f))
        throw InputError(ErrorCode::OutOfRange, "make_uv_sphere",
                         "expected stacks >= 2, slices >= 3, radius > 0");
    Mesh mesh;
    const float pi = std::numbers::pi_v<float>;
    // Vertex 0 is the north pole (+y), then (stacks - 1) rings of `slices` vertices, then
    // the south pole. Each pole is one shared vertex, as in the lecture's sphere.
    mesh.positions.push_back(centre + glm::vec3(0.0f, radius, 0.0f));
    for (int i = 1; i < stacks; ++i) {
        const float phi = pi * float(i) / float(stacks);  // polar angle from +y
        for (int j = 0; j < slices; ++j) {
            const float lambda = 2.0f * pi * float(j) / float(slices);
            mesh.positions.push_back(
                centre + radius * glm::vec3(std::sin(phi) * std::cos(lambda), std::cos(phi),
                                            -std::sin(phi) * std::sin(lambda)));
        }
    }
    const auto south = std::uint32_t(mesh.positions.size());
    mesh.positions.push_back(centre + glm::vec3(0.0f, -radius, 0.0f));

    auto ring = [&](int i, int j) {  // vertex j of ring i (1-based rings)
        return std::uint32_t(1 + (i - 1) * slices + (j % slices));
    };
    // Counter-clockwise seen from outside: longitude λ grows towards -z, i.e. anticlockwise
    // seen from above (+y), so (ring i, j) -> (ring i+1, j) -> (ring i+1, j+1) faces out.
    for (int j = 0; j < slices; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i < stacks - 1; ++i) {
        for (int j = 0; j < slices; ++j) {
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    }
    for (int j = 0; j < slices; ++j)
        mesh.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
    return mesh;
}

Mesh make_quad(const std::array<glm::vec3, 4>& corners, int divisions) {
    if (divisions < 1)
        throw InputError(ErrorCode::OutOfRange, "make_quad", "expected divisions >= 1");
    Mesh mesh;
    const int n = divisions;
    // Bilinear grid: u runs from corner 0 to 1, v from corner 0 to 3.
    for (int i = 0; i <= n; ++i) {
        const float v = float(i) / float(n);
        for (int j = 0; j <= n; ++j) {
            const float u = float(j) / float(n);
            mesh.positions.push_back((1 - u) * (1 - v) * corners[0] + u * (1 - v) * corners[1] +
                                     u * v * corners[2] + (1 - u) * v * corners[3]);
        }
    }
    auto at = [&](int i, int j) { return std::uint32_t(i * (n + 1) + j); };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
    }
    return mesh;
}

Mesh make_cube(glm::vec3 centre, float edge) {
    const float h = edge / 2.0f;
    Mesh mesh;
    // Corner k has x = bit 0, y = bit 1, z = bit 2 (0 -> -h, 1 -> +h).
    for (int k = 0; k < 8; ++k)
        mesh.positions.push_back(centre +
                                 glm::vec3(k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h));
    // Each face as a CCW quad seen from outside, split along its first diagonal.
    const int faces[6][4] = {
        {0, 4, 6, 2},  // -x
        {1, 3, 7, 5},  // +x
        {0, 1, 5, 4},  // -y
        {2, 6, 7, 3},  // +y
        {0, 2, 3, 1},  // -z
        {4, 5, 7, 6},  // +z
    };
    for (const auto& f : faces) {
        mesh.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
        mesh.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
    }
    return mesh;
}

void append_mesh(Mesh& mesh, const Mesh& other) {
    const auto offset = std::uint32_t(mesh.positions.size());
    const bool had_normals = !mesh.normals.empty() || mesh.positions.empty();
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    if (had_normals && !other.normals.empty())
        mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
    else
        mesh.normals.clear();  // mixed explicit / averaged: average everything
    for (Triangle t : other.triangles)
        mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

FaceNormal face_normal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
    FaceNormal f;
    f.cross = glm::cross(p1 - p0, p2 - p0);
    const float length = glm::length(f.cross);
    f.area = length / 2.0f;
    if (length > 0.0f && std::isfinite(length)) f.unit = f.cross / length;
    return f;
}

FaceNormal face_normal(const Mesh& mesh, std::uint32_t triangle) {
    const Triangle& t = mesh.triangles[triangle];
    return face_normal(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
}

}  // namespace shadelab
