// Vertex-normal averaging for Gouraud and Phong shading, docs/lecture.md §4.4.2 step 1:
//     N_v = (Σ_{i=1..m} N_i) / m
// over the m faces that share the vertex's index, with the record of every contribution.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/geometry.h"

namespace shadelab {

enum class NormalWeighting {
    Mean,   // the lecture's plain mean: every face weighs 1 (the default)
    Area,   // weight = face area
    Angle,  // weight = the face's interior angle at the vertex (radians)
};
std::string_view to_string(NormalWeighting w);

// One face's part in one vertex's average.
struct NormalContribution {
    std::uint32_t face = 0;  // triangle index in the mesh
    glm::vec3 N_i{0.0f};     // the face's unit normal
    float weight = 1.0f;     // 1 (mean), area, or angle
};

// What happened at one vertex. How the unit normal was chosen:
enum class NormalOutcome {
    Averaged,   // |sum| > 0: unit = N_v / |N_v|
    SumIsZero,  // the N_i cancel (e.g. two opposite faces): unit = N_i of the first face
    NoFaces,    // the vertex is in no non-degenerate face: unit = (0, 0, 1), unused
    Explicit,   // the mesh gave this vertex's normal: unit = normalize(given)
};
std::string_view to_string(NormalOutcome o);

// N_v = Σ w_i N_i / Σ w_i, summed in the order the faces are added: the lecture's
// N_v = (Σ N_i) / m when every w_i = 1. The one copy of the formula: the averaging below and
// the reference step function (mean_normal, steps.h) both use it.
struct NormalSum {
    glm::vec3 sum{0.0f};      // Σ w_i N_i
    float weight_sum = 0.0f;  // Σ w_i (= m for the plain mean)
    void add(glm::vec3 N_i, float w) {
        sum += w * N_i;
        weight_sum += w;
    }
    glm::vec3 N_v() const { return weight_sum > 0.0f ? sum / weight_sum : glm::vec3(0.0f); }
};

struct VertexNormalRecord {
    std::uint32_t vertex = 0;
    std::uint32_t first_contribution = 0;  // range in NormalAveraging::contributions
    std::uint32_t m = 0;                   // number of faces averaged (the lecture's m)
    glm::vec3 sum{0.0f};                   // Σ weight_i N_i
    float weight_sum = 0.0f;               // Σ weight_i (= m for the plain mean)
    glm::vec3 N_v{0.0f};                   // sum / weight_sum (the lecture's N_v, not unit)
    glm::vec3 unit{0.0f, 0.0f, 1.0f};      // the unit normal used for lighting
    NormalOutcome outcome = NormalOutcome::NoFaces;
};

struct NormalAveraging {
    NormalWeighting weighting = NormalWeighting::Mean;
    std::vector<VertexNormalRecord> vertices;       // one per mesh vertex, in index order
    std::vector<NormalContribution> contributions;  // grouped by vertex
    std::vector<std::uint32_t> degenerate_faces;    // zero-area faces, left out of every sum
};

// Averages the face normals at every vertex. Explicit mesh normals, when present, are
// used as given (normalised) and recorded with outcome Explicit and no contributions.
// Never produces NaN: the zero-sum and no-face cases take the documented fallbacks.
NormalAveraging average_vertex_normals(const Mesh& mesh,
                                       NormalWeighting weighting = NormalWeighting::Mean);
// The same with the face normals and (plain mean) N_v from a table of step functions.
struct StepFunctions;
NormalAveraging average_vertex_normals(const Mesh& mesh, NormalWeighting weighting,
                                       const StepFunctions& steps);

}  // namespace shadelab
