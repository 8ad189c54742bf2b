// Vertex-normal averaging, docs/lecture.md §4.4.2 step 1: N_v = (Σ N_i) / m, with every
// contribution recorded so the trace can show it.
#include "shadelab/normals.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "step_policy.h"

namespace shadelab {

std::string_view to_string(NormalWeighting w) {
    switch (w) {
        case NormalWeighting::Mean:
            return "mean";
        case NormalWeighting::Area:
            return "area";
        case NormalWeighting::Angle:
            return "angle";
    }
    return "?";
}

std::string_view to_string(NormalOutcome o) {
    switch (o) {
        case NormalOutcome::Averaged:
            return "averaged";
        case NormalOutcome::SumIsZero:
            return "sum-is-zero";
        case NormalOutcome::NoFaces:
            return "no-faces";
        case NormalOutcome::Explicit:
            return "explicit";
    }
    return "?";
}

namespace {

// Interior angle of triangle t at its corner k (radians).
float corner_angle(const Mesh& mesh, const Triangle& t, int k) {
    const glm::vec3 p = mesh.positions[t[k]];
    const glm::vec3 a = glm::normalize(mesh.positions[t[(k + 1) % 3]] - p);
    const glm::vec3 b = glm::normalize(mesh.positions[t[(k + 2) % 3]] - p);
    return std::acos(glm::clamp(glm::dot(a, b), -1.0f, 1.0f));
}

// A sum this short relative to the number of unit vectors in it is "cancelled".
constexpr float kZeroSumTolerance = 1e-6f;

// The averaging, once, on a step policy (step_policy.h): the reference functions or a table's.
template <class Steps>
NormalAveraging average_with(const Steps& steps, const Mesh& mesh, NormalWeighting weighting) {
    NormalAveraging out;
    out.weighting = weighting;
    const std::size_t vertex_count = mesh.positions.size();
    out.vertices.resize(vertex_count);

    // Explicit normals: the lesson chose them; record and use them as given.
    if (!mesh.normals.empty()) {
        for (std::uint32_t v = 0; v < vertex_count; ++v) {
            VertexNormalRecord& r = out.vertices[v];
            r.vertex = v;
            r.N_v = mesh.normals[v];
            r.unit = glm::normalize(mesh.normals[v]);
            r.outcome = NormalOutcome::Explicit;
        }
        return out;
    }

    // 1. The unit normal N_i of every face; zero-area faces have none and are left out.
    std::vector<FaceNormal> faces(mesh.triangles.size());
    std::vector<std::uint32_t> count(vertex_count, 0);
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
        const Triangle& t = mesh.triangles[f];
        faces[f] =
            steps.face_normal(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
        if (!faces[f].unit) {
            out.degenerate_faces.push_back(f);
            continue;
        }
        for (std::uint32_t v : mesh.triangles[f]) ++count[v];
    }

    // 2. Group the contributions by vertex (a counting sort keeps faces in index order).
    std::vector<std::uint32_t> next(vertex_count, 0);
    std::uint32_t running = 0;
    for (std::uint32_t v = 0; v < vertex_count; ++v) {
        out.vertices[v].vertex = v;
        out.vertices[v].first_contribution = running;
        next[v] = running;
        running += count[v];
    }
    out.contributions.resize(running);
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
        if (!faces[f].unit) continue;
        const Triangle& t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k) {
            float weight = 1.0f;
            if (weighting == NormalWeighting::Area) weight = faces[f].area;
            if (weighting == NormalWeighting::Angle) weight = corner_angle(mesh, t, k);
            out.contributions[next[t[k]]++] = {f, *faces[f].unit, weight};
        }
    }

    // 3. N_v = Σ w_i N_i / Σ w_i (the plain mean when every w_i = 1), then the unit normal.
    [[maybe_unused]] std::vector<glm::vec3> N_i;  // the table's input
    for (std::uint32_t v = 0; v < vertex_count; ++v) {
        VertexNormalRecord& r = out.vertices[v];
        r.m = count[v];
        if (r.m == 0) {
            r.outcome = NormalOutcome::NoFaces;
            continue;
        }
        NormalSum sum;
        for (std::uint32_t c = r.first_contribution; c < r.first_contribution + r.m; ++c)
            sum.add(out.contributions[c].N_i, out.contributions[c].weight);
        r.sum = sum.sum;
        r.weight_sum = sum.weight_sum;
        r.N_v = sum.N_v();
        if constexpr (Steps::kTable) {  // the table's N_v = Σ N_i / m (the plain mean only)
            if (weighting == NormalWeighting::Mean) {
                N_i.clear();
                for (std::uint32_t c = r.first_contribution; c < r.first_contribution + r.m; ++c)
                    N_i.push_back(out.contributions[c].N_i);
                r.N_v = steps.vertex_normal(N_i);
            }
        }
        const float length = glm::length(r.N_v);
        if (length > kZeroSumTolerance) {
            r.unit = r.N_v / length;
            r.outcome = NormalOutcome::Averaged;
        } else {
            // The normals cancel (e.g. a two-sided sheet): fall back to the first face.
            r.unit = out.contributions[r.first_contribution].N_i;
            r.outcome = NormalOutcome::SumIsZero;
        }
    }
    return out;
}

}  // namespace

NormalAveraging average_vertex_normals(const Mesh& mesh, NormalWeighting weighting) {
    return average_with(detail::ReferenceSteps{}, mesh, weighting);
}

NormalAveraging average_vertex_normals(const Mesh& mesh, NormalWeighting weighting,
                                       const StepFunctions& steps) {
    return average_with(detail::TableSteps{&steps}, mesh, weighting);
}

}  // namespace shadelab
