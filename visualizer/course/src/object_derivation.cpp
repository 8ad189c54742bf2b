// The derivations of an object record and of a triangle record (object_derivation.h), in a
// step's form (the player's formula panel) and in full (a lesson's derivation_text).
#include "shadelab/course/object_derivation.h"

#include <string>
#include <utility>

#include "shadelab/course/step_view.h"

namespace shadelab::course {

namespace {

DerivationLine statement(std::string text, RecordRef record) {
    DerivationLine l;
    l.text = std::move(text);
    l.record = record;
    return l;
}

void append(std::vector<DerivationLine>& out, std::vector<DerivationLine> more) {
    for (DerivationLine& l : more) out.push_back(std::move(l));
}

// "object 0: gouraud, 8 normals, 8 vertices, 12 triangles"
DerivationLine object_counts(const ObjectRecord& ob, std::uint32_t object, bool ja) {
    return statement((ja ? "物体 " : "object ") + std::to_string(ob.object) + ": " +
                         std::string(to_string(ShadingMode(ob.shading))) + ", " +
                         std::to_string(ob.normal_count) + (ja ? " 法線, " : " normals, ") +
                         std::to_string(ob.vertex_count) + (ja ? " 頂点, " : " vertices, ") +
                         std::to_string(ob.triangle_count) + (ja ? " 三角形" : " triangles"),
                     {RecordKind::Objects, object});
}

// "object 0: 12 triangle records (10 drawn), 8 vertex normals, gouraud shading"
DerivationLine object_drawn(const Trace& t, const ObjectRecord& ob, std::uint32_t object, bool ja) {
    std::size_t drawn = 0;
    for (std::uint32_t k = ob.first_triangle; k < ob.first_triangle + ob.triangle_count; ++k)
        drawn += TriangleOutcome(t.triangles[k].outcome) == TriangleOutcome::Drawn;
    const std::string mode(to_string(ShadingMode(ob.shading)));
    const std::string mode_ja = mode_name_ja(ShadingMode(ob.shading));
    const std::string n = std::to_string(ob.object);
    return statement(!ja ? "object " + n + ": " + std::to_string(ob.triangle_count) +
                               " triangle records (" + std::to_string(drawn) + " drawn), " +
                               std::to_string(ob.normal_count) + " vertex normals, " + mode +
                               " shading"
                         : "物体 " + n + ": 三角形の記録 " + std::to_string(ob.triangle_count) +
                               "（描画 " + std::to_string(drawn) + "）, 頂点法線 " +
                               std::to_string(ob.normal_count) + ", " + mode_ja + "シェーディング",
                     {RecordKind::Objects, object});
}

// "triangle 3 of object 0 (v1, v2, clip)"
DerivationLine triangle_corners(const Trace& t, std::uint32_t triangle, bool ja) {
    const TriangleRecord& tr = t.triangles[triangle];
    std::string corners;
    for (std::uint32_t v : tr.v)
        corners += (corners.empty() ? "" : ", ") +
                   (t.vertices[v].vertex == kNone ? std::string("clip")
                                                  : "v" + std::to_string(t.vertices[v].vertex));
    return statement(!ja ? "triangle " + std::to_string(tr.triangle) + " of object " +
                               std::to_string(tr.object) + " (" + corners + ")"
                         : "物体 " + std::to_string(tr.object) + " の三角形 " +
                               std::to_string(tr.triangle) + " (" + corners + ")",
                     {RecordKind::Triangles, triangle});
}

// Flat shading's one evaluation of the local model, with the material of its object.
std::vector<DerivationLine> triangle_lighting(const Trace& t, std::uint32_t triangle,
                                              const DerivationOptions& o) {
    const TriangleRecord& tr = t.triangles[triangle];
    if (tr.lighting == kNone) return {};
    const std::uint32_t ob = object_of_triangle(t, triangle);
    return derive_lighting_lines(t, tr.lighting, ob == kNone ? 0 : t.objects[ob].material, o);
}

}  // namespace

std::uint32_t object_of_triangle(const Trace& t, std::uint32_t triangle) {
    for (std::uint32_t i = 0; i < t.objects.size(); ++i)
        if (triangle >= t.objects[i].first_triangle &&
            triangle - t.objects[i].first_triangle < t.objects[i].triangle_count)
            return i;
    return kNone;
}

std::vector<DerivationLine> derive_object_lines(const Trace& t, std::uint32_t object,
                                                const DerivationOptions& o, DerivationForm form) {
    const ObjectRecord& ob = t.objects[object];
    const bool ja = o.language != Language::English;
    if (form == DerivationForm::Step) return {object_counts(ob, object, ja)};
    std::vector<DerivationLine> out = {object_drawn(t, ob, object, ja)};
    if (ob.triangle_count > 0) append(out, derive_triangle_lines(t, ob.first_triangle, o, form));
    return out;
}

std::vector<DerivationLine> derive_triangle_lines(const Trace& t, std::uint32_t triangle,
                                                  const DerivationOptions& o, DerivationForm form) {
    const TriangleRecord& tr = t.triangles[triangle];
    std::vector<DerivationLine> out;
    if (form == DerivationForm::Step) {
        for (std::uint32_t v : tr.v)
            if (v != kNone) {
                std::vector<DerivationLine> lines = derive_vertex_lines(t, v, o);
                if (!lines.empty()) out.push_back(std::move(lines.front()));
            }
        append(out, triangle_lighting(t, triangle, o));
        return out;
    }
    out.push_back(triangle_corners(t, triangle, o.language != Language::English));
    append(out, triangle_lighting(t, triangle, o));
    for (std::uint32_t v : tr.v) append(out, derive_vertex_lines(t, v, o));
    return out;
}

}  // namespace shadelab::course
