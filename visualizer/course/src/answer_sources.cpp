// The answer sources of number questions: each quantity read from the records of the step's
// render (a pixel's I_p or local-model term, a scanline's x_a, x_b, I_a, I_b, a vertex's I,
// m, N_v, the count of local-model evaluations) or computed from angles by the classroom
// calculator, then its typical slips (typical_slips.cpp) and its derivation.
//
// Index of this file
//   [SECTION] Shared: the error, materials, lightings, derivations
//   [SECTION] At a pixel
//   [SECTION] At a scanline, at a vertex
//   [SECTION] From angles, of the whole render
#include <array>

#include "question_internal.h"
#include "shadelab/error.h"

namespace shadelab::course {

// ------------------------------------------------------------------------------------------
// [SECTION] Shared: the error, materials, lightings, derivations
// ------------------------------------------------------------------------------------------

[[noreturn]] void no_source(const std::string& place, const std::string& message) {
    throw InputError(ErrorCode::BadReference, place, "no answer source: " + message);
}

std::uint32_t material_of(const Trace& t, std::uint32_t object) {
    for (const ObjectRecord& o : t.objects)
        if (o.object == object) return o.material;
    return 0;
}

// The lighting that decided a pixel: a Phong pixel's own, or a flat face's.
std::uint32_t pixel_lighting(const Trace& t, std::uint32_t pixel, const std::string& place) {
    const PixelPlace at = locate_pixel(t, pixel);
    if (at.lighting != kNone) return at.lighting;
    const TriangleRecord& tri = t.triangles[t.scanlines[at.scanline].triangle];
    if (ShadingMode(tri.shading) == ShadingMode::Flat && tri.lighting != kNone) return tri.lighting;
    no_source(place, "pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                         ") is not lit on its own under " +
                         std::string(to_string(ShadingMode(tri.shading))) +
                         " shading (the local model runs at the vertices); ask for I_p, or "
                         "switch the step to phong or flat");
}

Material question_material(const QuestionInstance& q) {
    const Scene& s = q.state.scene;
    const std::uint32_t object = q.question.object.value_or(0);  // "object" of the question
    return s.materials[s.objects[std::min<std::size_t>(object, s.objects.size() - 1)].material];
}

double model_value(const LocalModel& lm, Quantity quantity, int c) {
    switch (quantity) {
        case Quantity::model_L_d:
            return lm.L_d[c];
        case Quantity::model_L_r:
            return lm.L_r[c];
        case Quantity::model_L_c:
            return lm.L_c[c];
        case Quantity::model_K_t:
            return lm.K_t;
        default:
            return lm.L[c];
    }
}

namespace {

void append_lines(std::vector<DerivationLine>& out, std::vector<DerivationLine> more) {
    out.insert(out.end(), more.begin(), more.end());
}

}  // namespace

void derive_why(QuestionInstance& q, RecordRef at) {
    const Trace& t = q.rendered.trace;
    for (int lang = 0; lang < 2; ++lang) {
        DerivationOptions o;
        o.language = lang ? Language::Japanese : Language::English;
        std::vector<DerivationLine>& out = lang ? q.why_ja : q.why;
        switch (at.kind) {
            case RecordKind::Pixels:
                append_lines(out, derive_pixel_lines(t, at.index, o));
                break;
            case RecordKind::Scanlines:
                append_lines(out, derive_scanline_lines(t, at.index, o));
                break;
            case RecordKind::Vertices:
                append_lines(out, derive_vertex_lines(t, at.index, o));
                break;
            default:
                break;
        }
    }
}

// ------------------------------------------------------------------------------------------
// [SECTION] At a pixel
// ------------------------------------------------------------------------------------------

void number_at_pixel(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    const std::uint32_t pixel = q.record->index;
    const int c = channel_index(q.question.channel);
    const PixelPlace at = locate_pixel(t, pixel);
    const ScanlineRecord& sl = t.scanlines[at.scanline];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const Material material = from_record(t.materials[material_of(t, tri.object)]);
    const float x_p = float(at.x) + 0.5f;
    if (q.question.quantity == Quantity::I_p) {
        q.expected = t.pixels[pixel].I_p[c];
        if (ShadingMode(tri.shading) != ShadingMode::Phong)
            span_slips(q, sl, x_p, c);
        else if (at.lighting != kNone)
            phong_normal_slips(q, t, at.lighting, material, sl, x_p, c);
        return;
    }
    if (q.question.quantity == Quantity::N_p) {
        // N_p / |N_p|: the normal the Phong pixel was lit with (the lighting record's N).
        if (ShadingMode(tri.shading) != ShadingMode::Phong || at.lighting == kNone)
            no_source(place, "pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                                 ") has no N_p: only Phong shading interpolates the normal; "
                                 "switch the step to phong");
        q.expected = t.lightings[at.lighting].N[c];
        const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
        const glm::vec3 N_raw = interpolate_span(sl.I_a, sl.I_b, w);
        add_slip(
            q, {"N_p の正規化忘れ", "N_p not normalised"},
            "N_p = N_a (x_b − x_p)/(x_b − x_a) + N_b (x_p − x_a)/(x_b − x_a) = " + vec_text(N_raw),
            N_raw[c]);
        add_slip(q, {"重みの入れ替え", "the two weights swapped"},
                 "N_a (x_p − x_a)/(x_b − x_a) + N_b (x_b − x_p)/(x_b − x_a), normalised",
                 glm::normalize(sl.I_a * w.w_b + sl.I_b * w.w_a)[c]);
        return;
    }
    if (q.question.quantity == Quantity::L_t) {
        if (at.composite == kNone)
            no_source(place, "pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                                 ") is not transparent: it has no L_t");
        const CompositeRecord& cr = t.composites[at.composite];
        const float L_p = t.pixels[pixel].I_p[c];
        q.expected = cr.L_t[c];
        composite_slips(q, cr, L_p, c);
        return;
    }
    const std::uint32_t k = pixel_lighting(t, pixel, place);
    const LightingRecord& r = t.lightings[k];
    if (t.header.light_count == 0) no_source(place, "the scene has no light");
    const LightTermRecord& lt = t.light_terms[first_light_term(t, k)];
    switch (q.question.quantity) {
        case Quantity::cos_theta:
            q.expected = lt.cos_theta;
            break;
        case Quantity::cos_alpha:
            q.expected = lt.cos_alpha;
            break;
        case Quantity::cos_n_alpha:
            q.expected = lt.cos_n_alpha;
            break;
        case Quantity::L_d:
            q.expected = lt.L_d[c];
            break;
        case Quantity::L_r:
            q.expected = lt.L_r[c];
            break;
        case Quantity::L_c:
            q.expected = r.L_c[c];
            break;
        case Quantity::K_t:
            q.expected = r.K_t;
            if (!material.transparent)
                no_source(place, "the material at the pixel is opaque: it has no K_t");
            break;
        default:
            break;
    }
    lighting_slips(q, t, k, material, c);
}

// ------------------------------------------------------------------------------------------
// [SECTION] At a scanline, at a vertex
// ------------------------------------------------------------------------------------------

void number_at_scanline(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    const ScanlineRecord& sl = t.scanlines[q.record->index];
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const VertexRecord& v1 = t.vertices[role[0]];
    const VertexRecord& v2 = t.vertices[role[1]];
    const VertexRecord& v3 = t.vertices[role[2]];
    const float y_p = shadelab::y_p(sl);
    const int c = channel_index(q.question.channel);
    const bool b = q.question.quantity == Quantity::x_b || q.question.quantity == Quantity::I_b ||
                   q.question.quantity == Quantity::N_b;
    const bool normal =
        q.question.quantity == Quantity::N_a || q.question.quantity == Quantity::N_b;
    const VertexRecord& vk = b ? v3 : v2;
    const float w_1 = b ? sl.w_b1 : sl.w_a1, w_k = b ? sl.w_b3 : sl.w_a2;
    const std::string k = b ? "3" : "2";
    float at_1 = 0.0f, at_k = 0.0f;
    std::string sym;
    if (q.question.quantity == Quantity::x_a || q.question.quantity == Quantity::x_b) {
        q.expected = b ? sl.x_b : sl.x_a;
        at_1 = v1.x;
        at_k = vk.x;
        sym = "x";
    } else if (normal) {
        // Under Phong shading the scanline carries N_a and N_b (unnormalised, as interpolated).
        if (ShadingMode(t.triangles[sl.triangle].shading) != ShadingMode::Phong)
            no_source(place,
                      "only Phong shading interpolates N_a and N_b along the edges; "
                      "switch the step to phong");
        q.expected = (b ? sl.I_b : sl.I_a)[c];
        at_1 = v1.N[c];
        at_k = vk.N[c];
        sym = "N";
    } else {
        const ShadingMode mode = ShadingMode(t.triangles[sl.triangle].shading);
        if (mode == ShadingMode::Phong)
            no_source(place,
                      "under phong shading the scanline carries N_a and N_b, not I_a and "
                      "I_b; switch the step to gouraud");
        q.expected = (b ? sl.I_b : sl.I_a)[c];
        at_1 = v1.I[c];
        at_k = vk.I[c];
        sym = "I";
    }
    scanline_slips(q, sym, k, at_1, at_k, w_1, w_k, y_p, v1.y, vk.y);
}

void number_at_vertex(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    const VertexRecord& v = t.vertices[q.record->index];
    const ObjectRecord* object = nullptr;
    for (const ObjectRecord& o : t.objects)
        if (o.object == v.object) object = &o;
    const NormalRecord& nr = t.normals[object->first_normal + v.vertex];
    const int c = channel_index(q.question.channel);
    switch (q.question.quantity) {
        case Quantity::I_vertex:
            if (v.lighting == kNone)
                no_source(place,
                          "the vertex is not lit on its own: its intensity I is computed "
                          "under gouraud shading only");
            q.expected = v.I[c];
            break;
        case Quantity::m:
            q.expected = nr.m;
            break;
        case Quantity::N_v:
            q.expected = nr.N_v[c];
            break;
        default:
            break;
    }
    vertex_slips(q, t, v, nr, object->material, c);
}

// ------------------------------------------------------------------------------------------
// [SECTION] From angles, of the whole render
// ------------------------------------------------------------------------------------------

void number_from_angles(QuestionInstance& q) {
    const Material m = question_material(q);
    const glm::vec3 L_p =
        q.state.scene.lights.empty() ? glm::vec3(1.0f) : q.state.scene.lights[0].L_p;
    const float th = q.question.theta, al = q.question.alpha, be = q.question.beta;
    const int c = channel_index(q.question.channel);
    const LocalModel model = local_model_from_angles(m, th, al, be, L_p);
    q.expected = model_value(model, q.question.quantity, c);
    angle_slips(q, m, L_p, model, c);
    // The derivation: the local model's lines, as `shadelab shade` prints them.
    for (int lang = 0; lang < 2; ++lang) {
        std::vector<DerivationLine>& out = lang ? q.why_ja : q.why;
        DerivationLine head;
        head.text = (lang ? "θ = " : "θ = ") + num(th, 1) + "°, α = " + num(al, 1) +
                    "°, β = " + num(be, 1) + "°, L_p = " + num(L_p[c]);
        out.push_back(head);
        for (const FormulaLine& fl : format_local_model(m, model)) {
            DerivationLine l;
            l.depth = 1;
            l.text = to_text(fl, lang ? Language::Japanese : Language::English);
            out.push_back(l);
        }
    }
}

void number_of_evaluations(QuestionInstance& q) {
    q.expected = double(q.rendered.stats.lighting_evaluations);
    const std::string mode(to_string(q.state.options.shading.value_or(q.state.scene.shading)));
    const std::string counts = std::to_string(q.rendered.stats.triangles_drawn) +
                               " triangles drawn, " +
                               std::to_string(q.rendered.stats.pixels_written) + " pixels written";
    q.why.push_back({0, {}, "", "", "", {}, "", mode + ": " + counts, {}});
    q.why_ja.push_back({0, {}, "", "", "", {}, "", mode + ": " + counts, {}});
    evaluation_slips(q);
}

}  // namespace shadelab::course
