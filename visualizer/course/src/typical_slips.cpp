// The catalogue of typical slips: for each quantity a question asks for, what a typical
// mistake gives (swapped weights, a missing division or normalisation, a degree/radian
// mix-up...), recomputed from the same records as the answer, with the wrong formula and its
// numbers. The feedback names the slip an answer matches.
//
// Index of this file
//   [SECTION] At a pixel: I_p, L_t and the local model's terms
//   [SECTION] At a scanline and at a vertex
//   [SECTION] From angles, counts, pixels
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <glm/geometric.hpp>

#include "question_internal.h"

namespace shadelab::course {

namespace {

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

}  // namespace

void add_slip(QuestionInstance& q, Text name, std::string formula, double value) {
    if (!std::isfinite(value)) return;
    if (std::fabs(value - q.expected) <= std::max(1e-4, double(q.question.tolerance)))
        return;  // the slip gives the right answer here: it tells nothing
    q.slips.push_back({std::move(name.en), std::move(name.ja), std::move(formula), value});
}

// ------------------------------------------------------------------------------------------
// [SECTION] At a pixel: I_p, L_t and the local model's terms
// ------------------------------------------------------------------------------------------

void span_slips(QuestionInstance& q, const ScanlineRecord& sl, float x_p, int c) {
    const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
    const float I_a = sl.I_a[c], I_b = sl.I_b[c];
    add_slip(q, {"重みの入れ替え", "the two weights swapped"},
             "I_a (x_p − x_a)/(x_b − x_a) + I_b (x_b − x_p)/(x_b − x_a) = " + num(I_a) + " · " +
                 num(w.w_b, 4) + " + " + num(I_b) + " · " + num(w.w_a, 4),
             I_a * w.w_b + I_b * w.w_a);
    add_slip(q, {"(x_b − x_a) で割り忘れ", "no division by (x_b − x_a)"},
             "I_a (x_b − x_p) + I_b (x_p − x_a) = " + num(I_a) + " · " + num(sl.x_b - x_p) + " + " +
                 num(I_b) + " · " + num(x_p - sl.x_a),
             I_a * (sl.x_b - x_p) + I_b * (x_p - sl.x_a));
}

void phong_normal_slips(QuestionInstance& q, const Trace& t, std::uint32_t lighting,
                        const Material& material, const ScanlineRecord& sl, float x_p, int c) {
    const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
    const glm::vec3 N_raw = interpolate_span(sl.I_a, sl.I_b, w);
    const LocalModel m = relight(t, lighting, material, N_raw);
    add_slip(q, {"N_p の正規化忘れ", "N_p not normalised"},
             "the local model with N_p = " + vec_text(N_raw) +
                 " (|N_p| = " + num(glm::length(N_raw), 4) + ")",
             m.L_surface[c]);
}

void composite_slips(QuestionInstance& q, const CompositeRecord& cr, float L_p, int c) {
    add_slip(q, {"K_t と (1 − K_t) の入れ替え", "K_t and (1 − K_t) swapped"},
             "(1 − K_t) · L_b + K_t · L_p' = " + num(1.0f - cr.K_t) + " · " + num(cr.L_b[c]) +
                 " + " + num(cr.K_t) + " · " + num(L_p),
             (1.0f - cr.K_t) * cr.L_b[c] + cr.K_t * L_p);
}

void lighting_slips(QuestionInstance& q, const Trace& t, std::uint32_t k, const Material& material,
                    int c) {
    const LightingRecord& r = t.lightings[k];
    const LightTermRecord& lt = t.light_terms[first_light_term(t, k)];
    const glm::vec3 L_p = t.lights[0].L_p;
    // The unnormalised light vector of a point light: the slip of a missing normalisation.
    const bool point = LightType(t.lights[0].type) == LightType::Point;
    const glm::vec3 L_raw = t.lights[0].position - r.P;
    const float cos_raw = glm::dot(r.N, L_raw);
    switch (q.question.quantity) {
        case Quantity::cos_theta:
            if (point)
                add_slip(q, {"L の正規化忘れ", "L not normalised"},
                         "N·(P_light − P) = " + vec_text(r.N) + "·" + vec_text(L_raw), cos_raw);
            break;
        case Quantity::cos_alpha:
            add_slip(q, {"cos α と cos θ の取り違え", "cos θ taken for cos α"},
                     "N·L = " + num(lt.cos_theta), lt.cos_theta);
            break;
        case Quantity::cos_n_alpha:
            add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                     "cos α = " + num(lt.cos_alpha), std::max(lt.cos_alpha, 0.0f));
            break;
        case Quantity::L_d:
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
            add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                     "K_r · L_p · cos α = " + num(lt.K_r[c]) + " · " + num(L_p[c]) + " · " +
                         num(lt.cos_alpha),
                     lt.K_r[c] * L_p[c] * std::max(lt.cos_alpha, 0.0f));
            break;
        default:
            break;
    }
    // The whole sum, the ambient term included, given for one of its direct terms.
    switch (q.question.quantity) {
        case Quantity::L_d:
        case Quantity::L_r:
            add_slip(q, {"環境光を含めた和", "the sum with the ambient term included"},
                     "L_d + L_r + L_c = " + num(r.L_d[c]) + " + " + num(r.L_r[c]) + " + " +
                         num(r.L_c[c]),
                     r.L_d[c] + r.L_r[c] + r.L_c[c]);
            break;
        case Quantity::L_c:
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

// ------------------------------------------------------------------------------------------
// [SECTION] At a scanline and at a vertex
// ------------------------------------------------------------------------------------------

void scanline_slips(QuestionInstance& q, const std::string& sym, const std::string& k, float at_1,
                    float at_k, float w_1, float w_k, float y_p, float y_1, float y_k) {
    add_slip(q, {"重みの入れ替え", "the two weights swapped"},
             sym + "_1 (y_1 − y_p)/(y_1 − y_" + k + ") + " + sym + "_" + k + " (y_p − y_" + k +
                 ")/(y_1 − y_" + k + ") = " + num(at_1) + " · " + num(w_k, 4) + " + " + num(at_k) +
                 " · " + num(w_1, 4),
             at_1 * w_k + at_k * w_1);
    add_slip(q, {"(y_1 − y_" + k + ") で割り忘れ", "no division by (y_1 − y_" + k + ")"},
             sym + "_1 (y_p − y_" + k + ") + " + sym + "_" + k + " (y_1 − y_p) = " + num(at_1) +
                 " · " + num(y_p - y_k) + " + " + num(at_k) + " · " + num(y_1 - y_p),
             at_1 * (y_p - y_k) + at_k * (y_1 - y_p));
}

void vertex_slips(QuestionInstance& q, const Trace& t, const VertexRecord& v,
                  const NormalRecord& nr, std::uint32_t material, int c) {
    switch (q.question.quantity) {
        case Quantity::I_vertex: {
            const LocalModel m = relight(t, v.lighting, from_record(t.materials[material]), nr.N_v);
            add_slip(q, {"N_v の正規化忘れ", "N_v not normalised"},
                     "the local model with N = N_v = " + vec_text(nr.N_v) +
                         " (|N_v| = " + num(glm::length(nr.N_v), 4) + ")",
                     m.L_surface[c]);
            break;
        }
        case Quantity::N_v:
            add_slip(q, {"m で割り忘れ", "no division by m"}, "Σ N_i = " + vec_text(nr.sum),
                     nr.sum[c]);
            add_slip(q, {"N_v の代わりに単位ベクトル N", "the unit N given instead of N_v"},
                     "N = N_v / |N_v| = " + vec_text(nr.unit), nr.unit[c]);
            break;
        default:
            break;
    }
}

// ------------------------------------------------------------------------------------------
// [SECTION] From angles, counts, pixels
// ------------------------------------------------------------------------------------------

void angle_slips(QuestionInstance& q, const Material& m, glm::vec3 L_p, const LocalModel& model,
                 int c) {
    const float th = q.question.theta, al = q.question.alpha, be = q.question.beta;
    const Quantity quantity = q.question.quantity;
    // The angles typed into a calculator in radian mode: cos(60) taken as cos(60 rad).
    const float as_rad = 180.0f / std::numbers::pi_v<float>;
    const LocalModel radians =
        local_model_from_angles(m, th * as_rad, al * as_rad, be * as_rad, L_p);
    // Lambert's term unclamped, as the calculator gives it: K_d · L_p · cos(θ rad).
    const double slip = quantity == Quantity::model_L_d
                            ? double(m.K_d[c]) * L_p[c] * std::cos(double(th))
                            : model_value(radians, quantity, c);
    const std::string cos_rad = "cos(" + num(th, 0) + " rad)";
    // A radian-mode calculator that lands on a negative cosine gives 0 (no light reaches the
    // point), which is also what a blank guess or "faces away" gives: 0 says nothing about
    // the angle's unit, so it is not named as this slip.
    if (std::fabs(slip) > std::max(1e-4, double(q.question.tolerance)))
        add_slip(q, {"度とラジアンの取り違え", "degrees taken as radians"},
                 quantity == Quantity::model_L_d
                     ? "L_d = K_d · L_p · " + cos_rad + " = " + num(m.K_d[c]) + " · " +
                           num(L_p[c]) + " · " + num(std::cos(th))
                     : "cos θ = " + cos_rad + " = " + num(std::cos(th)) + ", cos α = cos(" +
                           num(al, 0) + " rad) = " + num(std::cos(al)),
                 slip);
    if (quantity == Quantity::model_L_r) {
        Material one = m;
        one.n = 1.0f;
        add_slip(q, {"指数 n の付け忘れ", "the exponent n left out"},
                 "K_r · L_p · cos α = " + num(m.K_r[c]) + " · " + num(L_p[c]) + " · " +
                     num(std::cos(al * std::numbers::pi_v<float> / 180.0f)),
                 model_value(local_model_from_angles(one, th, al, be, L_p), quantity, c));
    }
    if (quantity == Quantity::model_L_d || quantity == Quantity::model_L_r)
        add_slip(q, {"環境光を含めた和", "the sum with the ambient term included"},
                 "L_d + L_r + L_c = " + num(model.L_d[c]) + " + " + num(model.L_r[c]) + " + " +
                     num(model.L_c[c]),
                 model.L_d[c] + model.L_r[c] + model.L_c[c]);
    if (quantity == Quantity::model_L_c && m.ambient == AmbientMode::Fraction)
        add_slip(q, {"1/10 の掛け忘れ", "the fraction (1/10) left out"},
                 "L_d + L_r = " + num(model.L_d[c]) + " + " + num(model.L_r[c]),
                 model.L_d[c] + model.L_r[c]);
    if (quantity == Quantity::model_K_t) {
        Material swapped = m;
        std::swap(swapped.K_0, swapped.K_1);
        add_slip(q, {"K_0 と K_1 の入れ替え", "K_0 and K_1 swapped"},
                 "K_1 − (K_1 − K_0)(1 − cos β)^p",
                 model_value(local_model_from_angles(swapped, th, al, be, L_p), quantity, c));
    }
}

void evaluation_slips(QuestionInstance& q) {
    add_slip(q, {"画素数と取り違え", "the count of pixels written"}, "pixels written",
             double(q.rendered.stats.pixels_written));
    add_slip(q, {"三角形数と取り違え", "the count of triangles"}, "triangles drawn",
             double(q.rendered.stats.triangles_drawn));
}

void diffuse_pixel_slip(QuestionInstance& q, const Trace& t, std::uint32_t best_diffuse) {
    if (best_diffuse == kNone) return;
    const PixelPlace d = locate_pixel(t, best_diffuse);
    const double dist = std::max(std::abs(d.x - q.x), std::abs(d.y - q.y));
    if (dist > q.question.tolerance)
        q.slips.push_back({"where the diffuse term is largest (N facing L)",
                           "拡散反射が最大の所（N が光源を向く所）",
                           "(" + std::to_string(d.x) + ", " + std::to_string(d.y) + ")", 0.0, d.x,
                           d.y});
}

}  // namespace shadelab::course
