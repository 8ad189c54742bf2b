// Shadow acne, counted from a trace: the shadow tests where each mode takes them (Phong: the
// pixel that shows, Gouraud: every mesh vertex, flat: every face) and those that are
// isolated — blocked from a light while every neighbour on the same object sees it (Phong:
// the 8 pixels around, all on the same object; Gouraud: the vertices sharing a triangle with
// it; flat: the faces sharing a vertex). A real shadow is a region, so such a lone sample is
// the surface shadowing itself. One kind is told apart: a sample on a facet that faces away
// from the light (a face normal at N_f·L <= 0, while the interpolated normal faces it) is
// shadowed by its own mesh, the "shadow terminator" of smooth normals on coarse geometry,
// not by the map's sampling. Shared by the rasterizer's and the shipped scenes' tests.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "shadelab/geometry.h"

#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab::test {

enum class Seen : std::uint8_t { None, Received, Blocked };  // None: not tested, not drawn

inline Seen seen_from(const Trace& trace, std::uint32_t lighting, std::uint32_t light) {
    if (lighting == kNone) return Seen::None;
    const auto r =
        ShadowResult(trace.light_terms[first_light_term(trace, lighting) + light].shadow);
    if (r == ShadowResult::Blocked) return Seen::Blocked;
    if (r == ShadowResult::Lit || r == ShadowResult::OutsideMap) return Seen::Received;
    return Seen::None;
}

struct ShadowCensus {
    std::size_t tested = 0, blocked = 0;  // shadow tests by light, over all objects
    std::size_t isolated = 0;             // isolated, on facets facing the light: acne
    std::size_t terminator = 0;           // isolated, on a facet facing away from the light
    std::string first;                    // the first isolated one, said
};

// Needs a trace of the whole render, at the pixel level when an object is shaded Phong.
inline ShadowCensus census_of_shadows(const Scene& scene, const Trace& trace) {
    ShadowCensus c;
    const int W = int(trace.header.width), H = int(trace.header.height);
    const std::uint32_t lights = trace.header.light_count;
    auto note = [&](const std::string& what, bool facing_away) {
        if (facing_away) {
            ++c.terminator;
            return;
        }
        ++c.isolated;
        if (c.first.empty()) c.first = what;
    };
    // Does face t of object o face away from light l, whose L the lighting record holds?
    auto away = [&](std::uint32_t o, std::uint32_t t, std::uint32_t lighting, std::uint32_t l) {
        const Mesh& mesh = scene.objects[o].mesh;
        const FaceNormal f = face_normal(mesh, t);
        const glm::vec3 L = trace.light_terms[first_light_term(trace, lighting) + l].L;
        return !f.unit || glm::dot(*f.unit, L) <= 0.0f;
    };
    // Phong: the opaque pixel that shows at (x, y), and its lighting.
    std::vector<std::uint32_t> object(std::size_t(W) * std::size_t(H), kNone);
    std::vector<std::uint32_t> lighting(object.size(), kNone), triangle(object.size(), kNone);
    bool any_phong = false;
    for (const ScanlineRecord& s : trace.scanlines) {
        const TriangleRecord& t = trace.triangles[s.triangle];
        if (ShadingMode(t.shading) != ShadingMode::Phong || t.transparent) continue;
        any_phong = true;
        std::uint32_t next = s.first_lighting;
        for (std::uint32_t j = 0; j < s.pixel_count; ++j) {
            const PixelRecord& p = trace.pixels[s.first_pixel + j];
            const std::uint32_t lit = p.flags & PixelLit ? next++ : kNone;
            if (!(p.flags & PixelDepthPass)) continue;
            const std::size_t at = std::size_t(s.y) * std::size_t(W) + s.first_x + j;
            object[at] = t.object;
            lighting[at] = lit;
            triangle[at] = t.triangle;
        }
    }
    for (std::uint32_t l = 0; any_phong && l < lights; ++l) {
        for (int y = 0; y < H; ++y) {
            for (int x = 0; x < W; ++x) {
                const std::size_t at = std::size_t(y) * std::size_t(W) + std::size_t(x);
                const Seen here = seen_from(trace, lighting[at], l);
                if (here != Seen::None) ++c.tested;
                if (here != Seen::Blocked) continue;
                ++c.blocked;
                bool alone = x > 0 && y > 0 && x + 1 < W && y + 1 < H;
                for (int dy = -1; alone && dy <= 1; ++dy) {
                    for (int dx = -1; alone && dx <= 1; ++dx) {
                        const std::size_t n = at + std::size_t(dy * W + dx);
                        if (n == at) continue;
                        alone = object[n] == object[at] &&
                                seen_from(trace, lighting[n], l) == Seen::Received;
                    }
                }
                if (alone) {
                    std::ostringstream o;
                    o << "pixel (" << x << ", " << y << ") of object " << object[at] << ", light "
                      << l;
                    note(o.str(), away(object[at], triangle[at], lighting[at], l));
                }
            }
        }
    }
    // Gouraud vertices and flat faces, with their mesh neighbours.
    for (const ObjectRecord& rec : trace.objects) {
        const Mesh& mesh = scene.objects[rec.object].mesh;
        const auto mode = ShadingMode(rec.shading);
        if (mode == ShadingMode::Phong) continue;
        // The sample of each vertex (Gouraud) or face (flat): its lighting record.
        const bool flat = mode == ShadingMode::Flat;
        std::vector<std::uint32_t> sample(flat ? mesh.triangles.size() : mesh.positions.size(),
                                          kNone);
        if (flat) {
            for (std::uint32_t k = 0; k < rec.triangle_count; ++k) {
                const TriangleRecord& t = trace.triangles[rec.first_triangle + k];
                if (t.lighting != kNone) sample[t.triangle] = t.lighting;
            }
        } else {
            for (std::uint32_t k = 0; k < rec.vertex_count; ++k) {
                const VertexRecord& v = trace.vertices[rec.first_vertex + k];
                if (v.vertex != kNone) sample[v.vertex] = v.lighting;
            }
        }
        // Neighbours: vertices sharing a triangle, or faces sharing a vertex.
        std::vector<std::vector<std::uint32_t>> around(sample.size());
        std::vector<std::vector<std::uint32_t>> faces_of(mesh.positions.size());
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
            for (std::uint32_t v : mesh.triangles[t]) faces_of[v].push_back(t);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            for (std::uint32_t v : mesh.triangles[t]) {
                if (flat) {
                    for (std::uint32_t f : faces_of[v])
                        if (f != t) around[t].push_back(f);
                } else {
                    for (std::uint32_t u : mesh.triangles[t])
                        if (u != v) around[v].push_back(u);
                }
            }
        }
        for (std::uint32_t l = 0; l < lights; ++l) {
            for (std::uint32_t i = 0; i < sample.size(); ++i) {
                const Seen here = seen_from(trace, sample[i], l);
                if (here != Seen::None) ++c.tested;
                if (here != Seen::Blocked) continue;
                ++c.blocked;
                bool alone = !around[i].empty();
                for (std::uint32_t n : around[i])
                    alone = alone && seen_from(trace, sample[n], l) == Seen::Received;
                if (alone) {
                    std::ostringstream o;
                    o << (flat ? "face " : "vertex ") << i << " of object " << rec.object
                      << ", light " << l;
                    bool facing_away = false;  // a vertex: any of its faces
                    if (!flat)
                        for (std::uint32_t f : faces_of[i])
                            facing_away = facing_away || away(rec.object, f, sample[i], l);
                    note(o.str(), facing_away);
                }
            }
        }
    }
    return c;
}

}  // namespace shadelab::test
