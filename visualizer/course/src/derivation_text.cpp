// The lines of a step's derivation, as `shadelab trace show` prints them, in a language: a
// pixel's, a scanline's, a vertex's, a triangle's (its lighting and its vertices) or an
// object's (what was drawn of it, then its first triangle).
#include "shadelab/course/question.h"

namespace shadelab::course {

std::vector<std::string> derivation_text(const Rendered& r, RecordRef record, Language lang,
                                         int precision) {
    DerivationOptions o;
    o.precision = precision;
    o.language = lang;
    switch (record.kind) {
        case RecordKind::Pixels:
            return derive_pixel(r.trace, record.index, o);
        case RecordKind::Scanlines:
            return derive_scanline(r.trace, record.index, o);
        case RecordKind::Vertices:
            return derive_vertex(r.trace, record.index, o);
        case RecordKind::Objects: {
            // The triangles of an object: what was drawn of it, then its first triangle.
            const ObjectRecord& ob = r.trace.objects[record.index];
            std::size_t drawn = 0;
            for (std::uint32_t k = ob.first_triangle; k < ob.first_triangle + ob.triangle_count;
                 ++k)
                drawn += TriangleOutcome(r.trace.triangles[k].outcome) == TriangleOutcome::Drawn;
            const std::string mode(to_string(ShadingMode(ob.shading)));
            const std::string n = std::to_string(ob.object);
            std::vector<std::string> out = {
                lang == Language::English
                    ? "object " + n + ": " + std::to_string(ob.triangle_count) +
                          " triangle records (" + std::to_string(drawn) + " drawn), " +
                          std::to_string(ob.normal_count) + " vertex normals, " + mode + " shading"
                    : "物体 " + n + ": 三角形の記録 " + std::to_string(ob.triangle_count) +
                          "（描画 " + std::to_string(drawn) + "）, 頂点法線 " +
                          std::to_string(ob.normal_count) + ", " + mode + " シェーディング"};
            if (ob.triangle_count > 0) {
                const auto first =
                    derivation_text(r, {RecordKind::Triangles, ob.first_triangle}, lang, precision);
                out.insert(out.end(), first.begin(), first.end());
            }
            return out;
        }
        case RecordKind::Triangles: {
            const TriangleRecord& t = r.trace.triangles[record.index];
            std::string corners;
            for (std::uint32_t v : t.v)
                corners += (corners.empty() ? "" : ", ") +
                           (r.trace.vertices[v].vertex == kNone
                                ? std::string("clip")
                                : "v" + std::to_string(r.trace.vertices[v].vertex));
            std::vector<std::string> out = {
                (lang == Language::English
                     ? "triangle " + std::to_string(t.triangle) + " of object " +
                           std::to_string(t.object) + " (" + corners + ")"
                     : "物体 " + std::to_string(t.object) + " の三角形 " +
                           std::to_string(t.triangle) + " (" + corners + ")")};
            if (t.lighting != kNone) {
                std::uint32_t material = 0;
                for (const ObjectRecord& ob : r.trace.objects)
                    if (ob.object == t.object) material = ob.material;
                const auto lit = derive_lighting(r.trace, t.lighting, material, o);
                out.insert(out.end(), lit.begin(), lit.end());
            }
            for (std::uint32_t v : t.v) {
                const auto more = derive_vertex(r.trace, v, o);
                out.insert(out.end(), more.begin(), more.end());
            }
            return out;
        }
        default:
            return {};
    }
}

}  // namespace shadelab::course
