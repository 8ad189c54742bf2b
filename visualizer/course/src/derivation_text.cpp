// The lines of a step's derivation, as `shadelab trace show` prints them, in a language: a
// pixel's, a scanline's, a vertex's, a triangle's (its lighting and its vertices) or an
// object's (what was drawn of it, then its first triangle: object_derivation.h).
#include "shadelab/course/question.h"

#include "shadelab/course/object_derivation.h"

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
        case RecordKind::Objects:  // what was drawn of it, then its first triangle
            return to_text(derive_object_lines(r.trace, record.index, o, DerivationForm::Record));
        case RecordKind::Triangles:  // its corners, its lighting, its vertices
            return to_text(derive_triangle_lines(r.trace, record.index, o, DerivationForm::Record));
        default:
            return {};
    }
}

}  // namespace shadelab::course
