// Questions: posed from the real render of the step's state, graded with the derivation and
// the typical slips recomputed from the same records.
//
// Index of this file
//   [SECTION] Random parameters
//   [SECTION] Reading the answer from the trace
//   [SECTION] Posing
//   [SECTION] Grading
#include "shadelab/lessons/question.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/formula.h"
#include "shadelab/random.h"

namespace shadelab::lessons {

namespace {

std::string num(double v, int precision = 3) {
    return format_number(float(v), precision);
}

int channel_index(char c) {
    switch (c) {
        case 'g':
        case 'y':
            return 1;
        case 'b':
        case 'z':
            return 2;
        default:
            return 0;
    }
}

// ------------------------------------------------------------------------------------------
// [SECTION] Random parameters
// ------------------------------------------------------------------------------------------

using Rng = SplitMix64;

// Rounded to what a student can type back: 2 decimals (angles: whole degrees).
float round_to(float v, float step) {
    return std::round(v / step) * step;
}

std::string vec_text(glm::vec3 v) {
    return "(" + num(v.x, 2) + ", " + num(v.y, 2) + ", " + num(v.z, 2) + ")";
}

// ------------------------------------------------------------------------------------------
// [SECTION] Reading the answer from the trace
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

// The local model at a lighting record recomputed with another normal (the slip of an
// unnormalised N), with the same lights, view and shadow results.
LocalModel relight(const Trace& t, std::uint32_t lighting, const Material& m, glm::vec3 N) {
    const LightingRecord& r = t.lightings[lighting];
    std::vector<LightSample> samples;
    for (std::uint32_t i = 0; i < t.header.light_count; ++i) {
        const LightTermRecord& lt = t.light_terms[first_light_term(t, lighting) + i];
        samples.push_back(
            {lt.L, t.lights[i].L_p, ShadowResult(lt.shadow) == ShadowResult::Blocked});
    }
    return evaluate_local_model(m, N, r.V, samples);
}

void add_slip(QuestionInstance& q, Text name, std::string formula, double value) {
    if (!std::isfinite(value)) return;
    if (std::fabs(value - q.expected) <= std::max(1e-4, double(q.question.tolerance)))
        return;  // the slip gives the right answer here: it tells nothing
    q.slips.push_back({std::move(name), std::move(formula), value});
}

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
        if (ShadingMode(tri.shading) != ShadingMode::Phong) {
            const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
            const float I_a = sl.I_a[c], I_b = sl.I_b[c];
            add_slip(q, {"重みの入れ替え", "the two weights swapped"},
                     "I_a (x_p − x_a)/(x_b − x_a) + I_b (x_b − x_p)/(x_b − x_a) = " + num(I_a) +
                         " · " + num(w.w_b, 4) + " + " + num(I_b) + " · " + num(w.w_a, 4),
                     I_a * w.w_b + I_b * w.w_a);
            add_slip(q, {"(x_b − x_a) で割り忘れ", "no division by (x_b − x_a)"},
                     "I_a (x_b − x_p) + I_b (x_p − x_a) = " + num(I_a) + " · " + num(sl.x_b - x_p) +
                         " + " + num(I_b) + " · " + num(x_p - sl.x_a),
                     I_a * (sl.x_b - x_p) + I_b * (x_p - sl.x_a));
        } else if (at.lighting != kNone) {
            const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
            const glm::vec3 N_raw = interpolate_span(sl.I_a, sl.I_b, w);
            const LocalModel m = relight(t, at.lighting, material, N_raw);
            add_slip(q, {"N_p の正規化忘れ", "N_p not normalised"},
                     "the local model with N_p = " + vec_text(N_raw) +
                         " (|N_p| = " + num(glm::length(N_raw), 4) + ")",
                     m.L_surface[c]);
        }
        return;
    }
    if (q.question.quantity == Quantity::L_t) {
        if (at.composite == kNone)
            no_source(place, "pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                                 ") is not transparent: it has no L_t");
        const CompositeRecord& cr = t.composites[at.composite];
        const float L_p = t.pixels[pixel].I_p[c];
        q.expected = cr.L_t[c];
        add_slip(q, {"K_t と (1 − K_t) の入れ替え", "K_t and (1 − K_t) swapped"},
                 "(1 − K_t) · L_b + K_t · L_p' = " + num(1.0f - cr.K_t) + " · " + num(cr.L_b[c]) +
                     " + " + num(cr.K_t) + " · " + num(L_p),
                 (1.0f - cr.K_t) * cr.L_b[c] + cr.K_t * L_p);
        return;
    }
    const std::uint32_t k = pixel_lighting(t, pixel, place);
    const LightingRecord& r = t.lightings[k];
    if (t.header.light_count == 0) no_source(place, "the scene has no light");
    const LightTermRecord& lt = t.light_terms[first_light_term(t, k)];
    const glm::vec3 L_p = t.lights[0].L_p;
    // The unnormalised light vector of a point light: the slip of a missing normalisation.
    const bool point = LightType(t.lights[0].type) == LightType::Point;
    const glm::vec3 L_raw = t.lights[0].position - r.P;
    const float cos_raw = glm::dot(r.N, L_raw);
    switch (q.question.quantity) {
        case Quantity::cos_theta:
            q.expected = lt.cos_theta;
            if (point)
                add_slip(q, {"L の正規化忘れ", "L not normalised"},
                         "N·(P_light − P) = " + vec_text(r.N) + "·" + vec_text(L_raw), cos_raw);
            break;
        case Quantity::cos_alpha:
            q.expected = lt.cos_alpha;
            add_slip(q, {"cos α と cos θ の取り違え", "cos θ taken for cos α"},
                     "N·L = " + num(lt.cos_theta), lt.cos_theta);
            break;
        case Quantity::cos_n_alpha:
            q.expected = lt.cos_n_alpha;
            add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                     "cos α = " + num(lt.cos_alpha), std::max(lt.cos_alpha, 0.0f));
            break;
        case Quantity::L_d:
            q.expected = lt.L_d[c];
            if (point)
                add_slip(q, {"L の正規化忘れ", "L not normalised"},
                         "K_d · L_p · N·(P_light − P) = " + num(material.K_d[c]) + " · " +
                             num(L_p[c]) + " · " + num(cos_raw),
                         material.K_d[c] * L_p[c] * cos_raw);
            add_slip(q, {"cos θ < 0 を 0 にし忘れ", "cos θ < 0 not set to 0"},
                     "K_d · L_p · cos θ = " + num(material.K_d[c]) + " · " + num(L_p[c]) + " · " +
                         num(lt.cos_theta),
                     material.K_d[c] * L_p[c] * lt.cos_theta);
            break;
        case Quantity::L_r:
            q.expected = lt.L_r[c];
            add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                     "K_r · L_p · cos α = " + num(lt.K_r[c]) + " · " + num(L_p[c]) + " · " +
                         num(lt.cos_alpha),
                     lt.K_r[c] * L_p[c] * std::max(lt.cos_alpha, 0.0f));
            break;
        case Quantity::L_c:
            q.expected = r.L_c[c];
            if (material.ambient == AmbientMode::Fraction)
                add_slip(q, {"1/10 の掛け忘れ", "the fraction (1/10) left out"},
                         "L_d + L_r = " + num(r.L_d[c]) + " + " + num(r.L_r[c]),
                         r.L_d[c] + r.L_r[c]);
            else
                add_slip(
                    q,
                    {"定数の環境光に 1/10 の規則を適用",
                     "the 1/10 rule used for a constant ambient"},
                    "(1/10)(L_d + L_r) = 0.1 · (" + num(r.L_d[c]) + " + " + num(r.L_r[c]) + ")",
                    0.1f * (r.L_d[c] + r.L_r[c]));
            break;
        case Quantity::K_t: {
            q.expected = r.K_t;
            if (!material.transparent)
                no_source(place, "the material at the pixel is opaque: it has no K_t");
            const float swapped =
                transmission_K_t(material.K_1, material.K_0, material.p, r.cos_beta);
            add_slip(q, {"K_0 と K_1 の入れ替え", "K_0 and K_1 swapped"},
                     "K_1 − (K_1 − K_0)(1 − cos β)^p = " + num(material.K_1) + " − (" +
                         num(material.K_1) + " − " + num(material.K_0) + ")(1 − " +
                         num(r.cos_beta) + ")^" + format_exponent(material.p),
                     swapped);
            break;
        }
        default:
            break;
    }
}

void number_at_scanline(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    const ScanlineRecord& sl = t.scanlines[q.record->index];
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const VertexRecord& v1 = t.vertices[role[0]];
    const VertexRecord& v2 = t.vertices[role[1]];
    const VertexRecord& v3 = t.vertices[role[2]];
    const float y_p = shadelab::y_p(sl);
    const int c = channel_index(q.question.channel);
    const bool b = q.question.quantity == Quantity::x_b || q.question.quantity == Quantity::I_b;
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
    add_slip(q, {"重みの入れ替え", "the two weights swapped"},
             sym + "_1 (y_1 − y_p)/(y_1 − y_" + k + ") + " + sym + "_" + k + " (y_p − y_" + k +
                 ")/(y_1 − y_" + k + ") = " + num(at_1) + " · " + num(w_k, 4) + " + " + num(at_k) +
                 " · " + num(w_1, 4),
             at_1 * w_k + at_k * w_1);
    add_slip(q, {"(y_1 − y_" + k + ") で割り忘れ", "no division by (y_1 − y_" + k + ")"},
             sym + "_1 (y_p − y_" + k + ") + " + sym + "_" + k + " (y_1 − y_p) = " + num(at_1) +
                 " · " + num(y_p - vk.y) + " + " + num(at_k) + " · " + num(v1.y - y_p),
             at_1 * (y_p - vk.y) + at_k * (v1.y - y_p));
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
        case Quantity::I_vertex: {
            if (v.lighting == kNone)
                no_source(place,
                          "the vertex is not lit on its own: its intensity I is computed "
                          "under gouraud shading only");
            q.expected = v.I[c];
            const Material material = from_record(t.materials[object->material]);
            const LocalModel m = relight(t, v.lighting, material, nr.N_v);
            add_slip(q, {"N_v の正規化忘れ", "N_v not normalised"},
                     "the local model with N = N_v = " + vec_text(nr.N_v) +
                         " (|N_v| = " + num(glm::length(nr.N_v), 4) + ")",
                     m.L_surface[c]);
            break;
        }
        case Quantity::m:
            q.expected = nr.m;
            break;
        case Quantity::N_v:
            q.expected = nr.N_v[c];
            add_slip(q, {"m で割り忘れ", "no division by m"}, "Σ N_i = " + vec_text(nr.sum),
                     nr.sum[c]);
            add_slip(q, {"N_v の代わりに単位ベクトル N", "the unit N given instead of N_v"},
                     "N = N_v / |N_v| = " + vec_text(nr.unit), nr.unit[c]);
            break;
        default:
            break;
    }
}

Material question_material(const QuestionInstance& q) {
    const Scene& s = q.state.scene;
    const std::uint32_t object = q.question.object.value_or(0);  // "object" of the question
    return s.materials[s.objects[std::min<std::size_t>(object, s.objects.size() - 1)].material];
}

void number_from_angles(QuestionInstance& q) {
    const Material m = question_material(q);
    const glm::vec3 L_p =
        q.state.scene.lights.empty() ? glm::vec3(1.0f) : q.state.scene.lights[0].L_p;
    const float th = q.question.theta, al = q.question.alpha, be = q.question.beta;
    const int c = channel_index(q.question.channel);
    const LocalModel model = local_model_from_angles(m, th, al, be, L_p);
    auto pick = [&](const LocalModel& lm) -> double {
        switch (q.question.quantity) {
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
    };
    q.expected = pick(model);
    // The angles typed into a calculator in radian mode: cos(60) taken as cos(60 rad).
    const float as_rad = 180.0f / std::numbers::pi_v<float>;
    const LocalModel radians =
        local_model_from_angles(m, th * as_rad, al * as_rad, be * as_rad, L_p);
    // Lambert's term unclamped, as the calculator gives it: K_d · L_p · cos(θ rad).
    const double slip = q.question.quantity == Quantity::model_L_d
                            ? double(m.K_d[c]) * L_p[c] * std::cos(double(th))
                            : pick(radians);
    const std::string cos_rad = "cos(" + num(th, 0) + " rad)";
    add_slip(q, {"度とラジアンの取り違え", "degrees taken as radians"},
             q.question.quantity == Quantity::model_L_d
                 ? "L_d = K_d · L_p · " + cos_rad + " = " + num(m.K_d[c]) + " · " + num(L_p[c]) +
                       " · " + num(std::cos(th))
                 : "cos θ = " + cos_rad + " = " + num(std::cos(th)) + ", cos α = cos(" +
                       num(al, 0) + " rad) = " + num(std::cos(al)),
             slip);
    if (q.question.quantity == Quantity::model_L_r) {
        Material one = m;
        one.n = 1.0f;
        add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                 "K_r · L_p · cos α = " + num(m.K_r[c]) + " · " + num(L_p[c]) + " · " +
                     num(std::cos(al * std::numbers::pi_v<float> / 180.0f)),
                 pick(local_model_from_angles(one, th, al, be, L_p)));
    }
    if (q.question.quantity == Quantity::model_L_c && m.ambient == AmbientMode::Fraction)
        add_slip(q, {"1/10 の掛け忘れ", "the fraction (1/10) left out"},
                 "L_d + L_r = " + num(model.L_d[c]) + " + " + num(model.L_r[c]),
                 model.L_d[c] + model.L_r[c]);
    if (q.question.quantity == Quantity::model_K_t) {
        Material swapped = m;
        std::swap(swapped.K_0, swapped.K_1);
        add_slip(q, {"K_0 と K_1 の入れ替え", "K_0 and K_1 swapped"},
                 "K_1 − (K_1 − K_0)(1 − cos β)^p",
                 pick(local_model_from_angles(swapped, th, al, be, L_p)));
    }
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
            l.text = to_text(fl, lang ? FormulaLanguage::Japanese : FormulaLanguage::English);
            out.push_back(l);
        }
    }
}

// Every pixel's final owner: the object and the pixel record that set its colour.
struct Owner {
    std::uint32_t object = kNone;
    std::uint32_t pixel = kNone;
};
std::vector<Owner> owners(const Trace& t) {
    std::vector<Owner> out(std::size_t(t.header.width) * t.header.height);
    for (const ScanlineRecord& sl : t.scanlines) {
        const std::uint32_t object = t.triangles[sl.triangle].object;
        for (std::uint32_t i = 0; i < sl.pixel_count; ++i) {
            const std::uint32_t p = sl.first_pixel + i;
            if (!(t.pixels[p].flags & PixelDepthPass)) continue;
            out[std::size_t(sl.y) * t.header.width + sl.first_x + i] = {object, p};
        }
    }
    return out;
}

void append_lines(std::vector<DerivationLine>& out, std::vector<DerivationLine> more) {
    out.insert(out.end(), more.begin(), more.end());
}

void derive_why(QuestionInstance& q, RecordRef at) {
    const Trace& t = q.rendered.trace;
    for (int lang = 0; lang < 2; ++lang) {
        DerivationOptions o;
        o.language = lang ? FormulaLanguage::Japanese : FormulaLanguage::English;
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
// [SECTION] Posing
// ------------------------------------------------------------------------------------------

void draw_random(QuestionInstance& q, const Lesson& lesson, const std::string& place) {
    const RandomSpec& r = *q.question.random;
    Rng rng{r.seed ^ (q.attempt * 0xD1B54A32D192ED03ull)};
    Scene& s = q.state.scene;
    std::vector<std::string> drawn;
    if (r.n) {
        const float n = std::round(rng.uniform((*r.n)[0], (*r.n)[1] + 0.999f) - 0.4995f);
        for (Material& m : s.materials) m.n = std::clamp(n, (*r.n)[0], (*r.n)[1]);
        drawn.push_back("n = " + format_exponent(s.materials[0].n));
    }
    if (r.K_d) {
        const float k = round_to(rng.uniform((*r.K_d)[0], (*r.K_d)[1]), 0.01f);
        for (Material& m : s.materials) m.K_d = glm::vec3(k);
        drawn.push_back("K_d = " + num(k, 2));
    }
    if (r.L_p && !s.lights.empty()) {
        const float l = round_to(rng.uniform((*r.L_p)[0], (*r.L_p)[1]), 0.01f);
        s.lights[0].L_p = glm::vec3(l);
        drawn.push_back("L_p = " + num(l, 2));
    }
    if (r.light_position && !s.lights.empty()) {
        glm::vec3 p;
        for (int i = 0; i < 3; ++i)
            p[i] =
                round_to(rng.uniform((*r.light_position)[0][i], (*r.light_position)[1][i]), 0.1f);
        s.lights[0].position = p;
        s.lights[0].type = LightType::Point;
        drawn.push_back("light at " + vec_text(p));
    }
    auto angle = [&](const std::optional<std::array<float, 2>>& range, float& out,
                     const char* name) {
        if (!range) return;
        out = std::round(rng.uniform((*range)[0], (*range)[1]));
        drawn.push_back(std::string(name) + " = " + num(out, 0) + "°");
    };
    angle(r.theta, q.question.theta, "θ");
    angle(r.alpha, q.question.alpha, "α");
    angle(r.beta, q.question.beta, "β");
    (void)lesson;
    if (r.triangle_object) {
        Object& o = s.objects[*r.triangle_object];
        const Triangle tri = o.mesh.triangles[0];
        const Step& step = lesson.steps[q.step];
        Scene candidate = s;
        bool covered = false;
        for (int attempt = 0; attempt < 64 && !covered; ++attempt) {
            for (int v = 0; v < 3; ++v)
                for (int i = 0; i < 3; ++i)
                    candidate.objects[*r.triangle_object].mesh.positions[tri[std::size_t(v)]][i] =
                        round_to(rng.uniform(r.triangle_box[0][i], r.triangle_box[1][i]), 0.05f);
            if (!step.target) break;
            StepState st = q.state;
            st.scene = candidate;
            try {
                const Rendered probe = render_state(st);
                (void)find_step(probe.trace, *step.target, place);
                covered = true;
            } catch (const InputError&) {
            }
        }
        if (step.target && !covered)
            throw InputError(ErrorCode::BadReference, place,
                             "no random triangle in the box covers the step's target in 64 "
                             "draws; widen \"random\"/\"triangle\" or move the target");
        s = candidate;
        std::string v;
        for (int k = 0; k < 3; ++k)
            v += (k ? ", " : "") +
                 vec_text(s.objects[*r.triangle_object].mesh.positions[tri[std::size_t(k)]]);
        drawn.push_back("triangle " + v);
    }
    for (std::size_t i = 0; i < drawn.size(); ++i) q.drawn += (i ? ", " : "") + drawn[i];
}

std::string vertex_label(const Trace& t, std::uint32_t v) {
    const VertexRecord& r = t.vertices[v];
    const std::string at = "(" + num(r.x, 1) + ", " + num(r.y, 1) + ")";
    return r.vertex == kNone ? "clip vertex at " + at : "v" + std::to_string(r.vertex) + " " + at;
}

void pose_choice(QuestionInstance& q, const std::string& place) {
    const Trace& t = q.rendered.trace;
    switch (q.question.quantity) {
        case Quantity::vertex_1:
        case Quantity::vertex_2:
        case Quantity::vertex_3: {
            const ScanlineRecord& sl = t.scanlines[q.record->index];
            const TriangleRecord& tri = t.triangles[sl.triangle];
            const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
            const std::size_t k = q.question.quantity == Quantity::vertex_1   ? 0
                                  : q.question.quantity == Quantity::vertex_2 ? 1
                                                                              : 2;
            for (std::uint32_t v : tri.v) {
                const std::string id = t.vertices[v].vertex == kNone
                                           ? "c" + std::to_string(v)
                                           : "v" + std::to_string(t.vertices[v].vertex);
                // The choice's id names the vertex; its label says where it is on screen.
                const std::string at =
                    "(" + num(t.vertices[v].x, 1) + ", " + num(t.vertices[v].y, 1) + ")";
                if (v == role[k]) q.correct_choice = q.choices.size();
                q.choices.push_back({id, {"画面上 " + at, "on screen at " + at}});
            }
            const bool upper = sl.half == 0;
            q.reason = {
                std::string("頂点 1 は交差する 2 辺が共有する頂点: "
                            "中間の頂点より上では一番上、下では一番下。") +
                    "この走査線 y_p = " + num(y_p(sl), 1) + " は" + (upper ? "上半分" : "下半分") +
                    "なので 1 = " + vertex_label(t, role[0]) + ", 2 = " + vertex_label(t, role[1]) +
                    ", 3 = " + vertex_label(t, role[2]),
                std::string(
                    "vertex 1 is the one both crossed edges share: the top vertex above the "
                    "middle vertex, the bottom one below it. Scanline y_p = ") +
                    num(y_p(sl), 1) + " is in the " + (upper ? "upper" : "lower") +
                    " half, so 1 = " + vertex_label(t, role[0]) +
                    ", 2 = " + vertex_label(t, role[1]) + ", 3 = " + vertex_label(t, role[2])};
            derive_why(q, *q.record);
            break;
        }
        case Quantity::transparent_end: {
            const Material m = question_material(q);
            if (m.K_0 == m.K_1) no_source(place, "K_0 = K_1: neither end is more transparent");
            const float head_on = transmission_K_t(m.K_0, m.K_1, m.p, 1.0f);
            const float grazing = transmission_K_t(m.K_0, m.K_1, m.p, 0.0f);
            q.choices = {{"K_0", {"β = 0°、正面", "β = 0°, head-on"}},
                         {"K_1", {"β = 90°、輪郭", "β = 90°, at the rim"}}};
            q.correct_choice = head_on > grazing ? 0 : 1;
            const std::string numbers = "K_t(β = 0°) = " + num(head_on) +
                                        ", K_t(β = 90°) = " + num(grazing) +
                                        " (K_0 = " + num(m.K_0) + ", K_1 = " + num(m.K_1) +
                                        ", p = " + format_exponent(m.p) + ")";
            q.reason = {
                "式 L_t = K_t · L_b + (1 − K_t) · L_p' では K_t は背景の重み: K_t が大きいほど"
                "透けて見える。" +
                    numbers +
                    "。スライドの「K_t = 1 で不透明」という"
                    "ラベルは式と逆になっている",
                "in L_t = K_t · L_b + (1 − K_t) · L_p', K_t weighs the background: the larger "
                "K_t, the more you see through. " +
                    numbers +
                    ". The slide's label "
                    "\"K_t = 1: opaque\" says the opposite of its formula"};
            break;
        }
        case Quantity::costliest_mode: {
            const ShadingMode modes[3] = {ShadingMode::Flat, ShadingMode::Gouraud,
                                          ShadingMode::Phong};
            std::uint64_t counts[3] = {};
            std::string list;
            for (int i = 0; i < 3; ++i) {
                RenderOptions o = q.state.options;
                o.shading = modes[i];
                Image image;
                counts[i] = render(q.state.scene, o, image).lighting_evaluations;
                q.choices.push_back({std::string(to_string(modes[i])),
                                     {i == 0   ? "フラット"
                                      : i == 1 ? "グーロー"
                                               : "フォン",
                                      i == 0   ? "flat shading"
                                      : i == 1 ? "Gouraud shading"
                                               : "Phong shading"}});
                list += (i ? ", " : "") + std::string(to_string(modes[i])) + " " +
                        std::to_string(counts[i]);
            }
            q.correct_choice = std::size_t(std::max_element(counts, counts + 3) - counts);
            q.reason = {"局所照明モデルの評価回数: " + list +
                            "（フラットは面ごと、グーローは頂点ごと、フォンは画素ごと）",
                        "evaluations of the local model: " + list +
                            " (flat: once per face, Gouraud: per vertex, Phong: per pixel)"};
            break;
        }
        case Quantity::in_shadow: {
            const std::uint32_t k = pixel_lighting(t, q.record->index, place);
            if (t.header.light_count == 0) no_source(place, "the scene has no light");
            const LightTermRecord& lt = t.light_terms[first_light_term(t, k)];
            q.choices = {{"yes", {"影の中", "in shadow"}}, {"no", {"光が届く", "lit"}}};
            const bool blocked = ShadowResult(lt.shadow) == ShadowResult::Blocked;
            q.correct_choice = blocked ? 0 : 1;
            q.reason = {
                blocked ? "光源とこの点の間に遮る物がある: L_d = L_r = 0、残るのは環境光 L_c だけ"
                        : "光源からこの点が見える: 影ではない",
                blocked ? "an occluder lies between the light and this point: L_d = L_r = 0, "
                          "only the ambient L_c remains"
                        : "the light sees this point: it is not in shadow"};
            derive_why(q, *q.record);
            break;
        }
        default:
            break;
    }
}

void pose_pixel(QuestionInstance& q, const std::string& place) {
    const std::uint32_t object = q.question.object.value_or(0);
    std::uint32_t best = kNone, best_diffuse = kNone;
    float best_value = -1.0f, best_diffuse_value = -1.0f;
    if (q.question.quantity == Quantity::highlight) {
        // Where the highlight is under Phong shading: the largest L_r over the object.
        StepState st = q.state;
        st.options.shading = ShadingMode::Phong;
        q.rendered = render_state(st);
        const Trace& t = q.rendered.trace;
        const std::vector<Owner> own = owners(t);
        for (std::size_t i = 0; i < own.size(); ++i) {
            if (own[i].object != object) continue;
            const PixelPlace at = locate_pixel(t, own[i].pixel);
            if (at.lighting == kNone) continue;
            const LightingRecord& r = t.lightings[at.lighting];
            const float L_r = r.L_r.x + r.L_r.y + r.L_r.z, L_d = r.L_d.x + r.L_d.y + r.L_d.z;
            if (L_r > best_value) best_value = L_r, best = own[i].pixel;
            if (L_d > best_diffuse_value) best_diffuse_value = L_d, best_diffuse = own[i].pixel;
        }
        if (best == kNone || best_value <= 0.0f)
            no_source(place, "object " + std::to_string(object) + " has no highlight in the image");
        q.reason = {
            "ハイライトは R が視点を向く所 (cos α が最大、L_r = K_r · L_p · cos^n α が最大)",
            "the highlight is where R points at the viewer (cos α largest, so "
            "L_r = K_r · L_p · cos^n α largest)"};
    } else {
        const Trace& t = q.rendered.trace;
        const std::vector<Owner> own = owners(t);
        for (std::size_t i = 0; i < own.size(); ++i) {
            if (own[i].object != object) continue;
            const glm::vec3 c = q.rendered.image.color[i];
            const float v = c.x + c.y + c.z;
            if (v > best_value) best_value = v, best = own[i].pixel;
        }
        if (best == kNone)
            no_source(place, "object " + std::to_string(object) + " is not in the image");
        q.reason = {"画像の中でこの物体の最も明るい画素",
                    "the brightest pixel of this object in the image"};
    }
    const Trace& t = q.rendered.trace;
    const PixelPlace at = locate_pixel(t, best);
    q.x = at.x;
    q.y = at.y;
    q.record = RecordRef{RecordKind::Pixels, best};
    if (best_diffuse != kNone) {
        const PixelPlace d = locate_pixel(t, best_diffuse);
        const double dist = std::max(std::abs(d.x - q.x), std::abs(d.y - q.y));
        if (dist > q.question.tolerance)
            q.slips.push_back({{"拡散反射が最大の所（N が光源を向く所）",
                                "where the diffuse term is largest (N facing L)"},
                               "(" + std::to_string(d.x) + ", " + std::to_string(d.y) + ")",
                               0.0,
                               d.x,
                               d.y});
    }
    derive_why(q, *q.record);
}

}  // namespace

QuestionInstance pose(const Lesson& lesson, std::size_t step, std::uint64_t attempt) {
    const Step& s = lesson.steps.at(step);
    const std::string place = lesson.file + ": /steps/" + std::to_string(step) + "/question";
    if (!s.question) throw InputError(ErrorCode::BadArgument, place, "the step asks no question");
    QuestionInstance q;
    q.step = step;
    q.attempt = attempt;
    q.question = *s.question;
    q.state = state_at(lesson, step);
    if (q.question.random) draw_random(q, lesson, place);
    q.prompt = q.question.prompt;
    if (!q.drawn.empty()) {
        q.prompt.ja += "（" + q.drawn + "）";
        q.prompt.en += " (" + q.drawn + ")";
    }
    q.rendered = render_state(q.state);
    if (s.target) q.record = find_step(q.rendered.trace, *s.target, place);
    switch (q.question.kind) {
        case QuestionKind::Number:
            switch (q.question.quantity) {
                case Quantity::x_a:
                case Quantity::x_b:
                case Quantity::I_a:
                case Quantity::I_b:
                    number_at_scanline(q, place);
                    derive_why(q, *q.record);
                    break;
                case Quantity::I_vertex:
                case Quantity::m:
                case Quantity::N_v:
                    number_at_vertex(q, place);
                    derive_why(q, *q.record);
                    break;
                case Quantity::lighting_evaluations: {
                    q.expected = double(q.rendered.stats.lighting_evaluations);
                    const std::string mode(
                        to_string(q.state.options.shading.value_or(q.state.scene.shading)));
                    const std::string counts =
                        std::to_string(q.rendered.stats.triangles_drawn) + " triangles drawn, " +
                        std::to_string(q.rendered.stats.pixels_written) + " pixels written";
                    q.why.push_back({0, {}, "", "", "", {}, "", mode + ": " + counts, {}});
                    q.why_ja.push_back({0, {}, "", "", "", {}, "", mode + ": " + counts, {}});
                    add_slip(q, {"画素数と取り違え", "the count of pixels written"},
                             "pixels written", double(q.rendered.stats.pixels_written));
                    add_slip(q, {"三角形数と取り違え", "the count of triangles"}, "triangles drawn",
                             double(q.rendered.stats.triangles_drawn));
                    break;
                }
                case Quantity::model_L_d:
                case Quantity::model_L_r:
                case Quantity::model_L_c:
                case Quantity::model_K_t:
                case Quantity::model_L:
                    number_from_angles(q);
                    break;
                default:
                    number_at_pixel(q, place);
                    derive_why(q, *q.record);
                    break;
            }
            break;
        case QuestionKind::Choice:
            pose_choice(q, place);
            break;
        case QuestionKind::Pixel:
            pose_pixel(q, place);
            break;
    }
    if (q.question.kind == QuestionKind::Number && !std::isfinite(q.expected))
        no_source(place, "the computed answer is not a finite number");
    return q;
}

std::string answer_text(const QuestionInstance& q) {
    switch (q.question.kind) {
        case QuestionKind::Number: {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.6g", q.expected);
            return buf;
        }
        case QuestionKind::Choice:
            return q.choices[q.correct_choice].id;
        case QuestionKind::Pixel:
            return std::to_string(q.x) + "," + std::to_string(q.y);
    }
    return "";
}

std::vector<std::string> derivation_text(const Rendered& r, RecordRef record, Lang lang,
                                         int precision) {
    DerivationOptions o;
    o.precision = precision;
    o.language = lang == Lang::English ? FormulaLanguage::English : FormulaLanguage::Japanese;
    o.with_english = lang == Lang::JapaneseEnglish;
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
                lang == Lang::English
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
                (lang == Lang::English ? "triangle " + std::to_string(t.triangle) + " of object " +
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

Feedback grade(const QuestionInstance& q, std::string_view answer, Lang lang) {
    auto say = [lang](const std::string& en, const std::string& ja) {
        return in_language({ja, en}, lang);
    };
    // What the answer should have been, in each language: {ja, en}.
    auto bad = [&](const Text& expected) -> Feedback {
        throw InputError(
            ErrorCode::BadArgument, "answer",
            say("expected " + expected.en + ", got \"" + std::string(answer) + "\"",
                expected.ja + "を入力してください（入力: \"" + std::string(answer) + "\"）"));
    };
    Feedback f;
    std::string given;
    const QuestionKind kind = q.question.kind;
    const std::string name(to_string(q.question.quantity));
    if (kind == QuestionKind::Number) {
        const std::string text(answer);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
            return bad({"数値", "a number"});
        f.correct = std::fabs(v - q.expected) <= double(q.question.tolerance) + 1e-9;
        given = text;
        const std::string expected =
            num(q.expected, 4) + " (± " + num(q.question.tolerance, 4) + ")";
        f.lines.push_back(
            f.correct
                ? say("correct: " + name + " = " + expected, "正解: " + name + " = " + expected)
                : say("not yet: you answered " + given + "; expected " + name + " = " + expected,
                      "不正解: 答え " + given + "; 正しくは " + name + " = " + expected));
        if (!f.correct)
            for (const Slip& s : q.slips)
                if (std::fabs(v - s.value) <=
                    std::max(double(q.question.tolerance), 0.0015 * std::fabs(s.value))) {
                    f.slip = s;
                    break;
                }
    } else if (kind == QuestionKind::Choice) {
        const std::string text(answer);
        std::size_t chosen = q.choices.size();
        for (std::size_t i = 0; i < q.choices.size(); ++i)
            if (q.choices[i].id == text || std::to_string(i + 1) == text) chosen = i;
        if (chosen == q.choices.size()) {
            std::string ids;
            for (std::size_t i = 0; i < q.choices.size(); ++i)
                ids += (i ? ", " : "") + q.choices[i].id;
            return bad({ids + " のいずれか", "one of " + ids});
        }
        f.correct = chosen == q.correct_choice;
        const ChoiceOption& c = q.choices[q.correct_choice];
        const std::string right_en = c.id + " (" + c.label.en + ")";
        const std::string right_ja = c.id + "（" + c.label.ja + "）";
        f.lines.push_back(
            f.correct
                ? say("correct: " + right_en, "正解: " + right_ja)
                : say("not yet: you chose " + q.choices[chosen].id + "; expected " + right_en,
                      "不正解: 選んだのは " + q.choices[chosen].id + "; 正しくは " + right_ja));
    } else {
        int x = 0, y = 0;
        const std::string text(answer);
        const std::size_t comma = text.find(',');
        if (comma == std::string::npos) return bad({"画素の座標「x,y」", "a pixel x,y"});
        const auto r1 = std::from_chars(text.data(), text.data() + comma, x);
        const auto r2 = std::from_chars(text.data() + comma + 1, text.data() + text.size(), y);
        if (r1.ec != std::errc() || r1.ptr != text.data() + comma || r2.ec != std::errc() ||
            r2.ptr != text.data() + text.size())
            return bad({"画素の座標「x,y」", "a pixel x,y"});
        const int dist = std::max(std::abs(x - q.x), std::abs(y - q.y));
        f.correct = dist <= int(q.question.tolerance);
        const std::string at = "(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ")";
        const std::string tol = std::to_string(int(q.question.tolerance));
        f.lines.push_back(
            f.correct
                ? say("correct: " + at + " (within " + tol + " pixels)",
                      "正解: " + at + "（" + tol + " 画素以内）")
                : say("not yet: you clicked (" + std::to_string(x) + ", " + std::to_string(y) +
                          "), " + std::to_string(dist) + " pixels away; expected " + at,
                      "不正解: (" + std::to_string(x) + ", " + std::to_string(y) + ") は " +
                          std::to_string(dist) + " 画素離れている; 正しくは " + at));
        if (!f.correct)
            for (const Slip& s : q.slips) {
                if (std::max(std::abs(x - s.x), std::abs(y - s.y)) <= int(q.question.tolerance))
                    f.slip = s;
            }
    }
    if (f.slip)
        f.lines.push_back(
            say("your answer is what you get with " + f.slip->name.en + ": " + f.slip->formula +
                    " = " + (kind == QuestionKind::Pixel ? std::string() : num(f.slip->value, 4)),
                "その答えは「" + f.slip->name.ja + "」の結果: " + f.slip->formula +
                    (kind == QuestionKind::Pixel ? std::string() : " = " + num(f.slip->value, 4))));
    if (!q.reason.en.empty()) f.lines.push_back(say("why: " + q.reason.en, "理由: " + q.reason.ja));
    const std::vector<DerivationLine>& why = lang == Lang::English ? q.why : q.why_ja;
    if (!why.empty()) {
        f.lines.push_back(say("the derivation:", "導出:"));
        for (const std::string& l : to_text(why)) f.lines.push_back("  " + l);
    }
    if (!q.question.explanation.en.empty())
        f.lines.push_back(in_language(q.question.explanation, lang));
    return f;
}

}  // namespace shadelab::lessons
