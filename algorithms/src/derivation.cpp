// Derivations of trace steps as data (DerivationLine), in the lecture's notation, from the
// recorded numbers only; the formulas come from the one table in formula.h.
#include "shadelab/derivation.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>

#include "shadelab/formula.h"
#include "shadelab/lighting.h"
#include "shadelab/raster.h"
#include "shadelab/steps.h"
#include "shadelab/trace_compare.h"

namespace shadelab {

namespace {

std::string num(float v, int precision) {
    return format_number(v, precision);
}

std::string vec3_text(glm::vec3 v, int precision) {
    return "(" + num(v.x, precision) + ", " + num(v.y, precision) + ", " + num(v.z, precision) +
           ")";
}

// "v12" for a mesh vertex, "clip vertex (v3→v7, t = 0.25)" for one made by clipping (at
// the near plane or the guard band; the ends may be clip vertices themselves). The nesting
// is bounded (a real trace has at most 5 levels: the near plane and 4 guard lines, and
// validate_trace refuses deeper chains); beyond the bound an end is written "…".
std::string vertex_name(const Trace& t, std::uint32_t v, int depth = 0) {
    if (v == kNone) return "?";
    const VertexRecord& r = t.vertices[v];
    if (r.vertex != kNone) return "v" + std::to_string(r.vertex);
    if (depth >= kMaxClipDepth) return "clip vertex (…)";
    return "clip vertex (" + vertex_name(t, r.clip_from, depth + 1) + "→" +
           vertex_name(t, r.clip_to, depth + 1) + ", t = " + num(r.clip_t, 3) + ")";
}

// The words of a line in the derivation's language (the notation stays as it is).
std::string say(const DerivationOptions& o, const std::string& en, const std::string& ja) {
    return o.language == Language::English ? en : ja;
}

std::string shadow_text(ShadowResult s, const DerivationOptions& o) {
    switch (s) {
        case ShadowResult::NotTested:
            return say(o, "not tested (no shadows, or the light is behind)",
                       "判定なし（影なし、または光源が裏側）");
        case ShadowResult::Lit:
            return say(o, "lit (the shadow map sees this point)",
                       "照らされている（シャドウマップから見える）");
        case ShadowResult::Blocked:
            return say(o, "IN SHADOW (an occluder is nearer the light)",
                       "影の中（光源との間に遮るものがある）");
        case ShadowResult::OutsideMap:
            return say(o, "outside the shadow map: treated as lit",
                       "シャドウマップの外: 照らされているとみなす");
    }
    return "?";
}

std::string shading_name(ShadingMode m, const DerivationOptions& o) {
    switch (m) {
        case ShadingMode::Flat:
            return say(o, "flat shading", "フラット（コンスタント）シェーディング");
        case ShadingMode::Gouraud:
            return say(o, "gouraud shading", "グーローシェーディング");
        case ShadingMode::Phong:
            return say(o, "phong shading", "フォンシェーディング");
    }
    return "?";
}

// The object a triangle record belongs to, found through the trace's object records.
std::uint32_t material_of_object(const Trace& t, std::uint32_t object) {
    for (const ObjectRecord& o : t.objects)
        if (o.object == object) return o.material;
    return 0;
}

using Lines = std::vector<DerivationLine>;

// A statement line: a heading, a fact or a note.
DerivationLine statement(int depth, std::string text, RecordRef record = {}) {
    DerivationLine l;
    l.depth = depth;
    l.text = std::move(text);
    l.record = record;
    return l;
}
// A formula on one line: "name = symbolic = value", its text as printed.
DerivationLine one_line(int depth, Formula f, std::string name, std::string symbolic,
                        std::string value, RecordRef record) {
    DerivationLine l;
    l.depth = depth;
    l.formula = f;
    l.name = std::move(name);
    l.symbolic = std::move(symbolic);
    l.value = std::move(value);
    l.text = l.name + (l.symbolic.empty() ? "" : " = " + l.symbolic) + " = " + l.value;
    l.record = record;
    return l;
}
// A formula stacked over several lines: its symbolic form, then each substitution.
DerivationLine stacked(int depth, Formula f, std::vector<std::string> steps, std::string value,
                       RecordRef record) {
    DerivationLine l;
    l.depth = depth;
    l.formula = f;
    l.name = std::string(formula_name(f));
    l.symbolic = std::string(formula_symbolic(f));
    l.steps = std::move(steps);
    l.value = std::move(value);
    l.record = record;
    return l;
}

// A value as the derivation prints it: a number, or a vector (vec3_text).
std::string text_of(float v, int precision) {
    return num(v, precision);
}
std::string text_of(glm::vec3 v, int precision) {
    return vec3_text(v, precision);
}

// A formula's result where the trace's is not what the formula gives with the trace's own
// numbers (a step function that is not the lecture's: a student's): the formula's value, then
// the recorded one, so that no "=" claims what does not hold.
std::string formula_mismatch(const DerivationOptions& o, const std::string& formula_value,
                             Formula f, const std::string& recorded) {
    const std::string name(formula_name(f));
    return formula_value + " ≠ " + recorded +
           say(o,
               " (this trace's " + name +
                   ": the function that computed it does not follow "
                   "this formula)",
               " (このトレースの " + name + ": それを計算した関数はこの式に従っていない)");
}

void append(Lines& out, Lines more, int depth) {
    for (DerivationLine& l : more) {
        l.depth += depth;
        out.push_back(std::move(l));
    }
}

}  // namespace

std::string format_rgb(glm::vec3 v, int precision) {
    const std::string r = num(v.r, precision), g = num(v.g, precision), b = num(v.b, precision);
    if (r == g && g == b) return r;
    return "(" + r + ", " + g + ", " + b + ")";
}

std::vector<std::string> to_text(const std::vector<DerivationLine>& lines) {
    std::vector<std::string> out;
    for (const DerivationLine& l : lines) {
        const std::string indent(std::size_t(2 * l.depth), ' ');
        if (!l.text.empty() || l.steps.empty()) {
            out.push_back(indent + l.label + l.text);
            continue;
        }
        out.push_back(indent + l.label + l.name + " = " + l.symbolic);
        // Each substitution under the formula, its "=" indented past the name.
        const std::string cont = indent + (l.depth == 0 ? "      = " : "    = ");
        for (std::size_t i = 0; i < l.steps.size(); ++i) {
            const bool last = i + 1 == l.steps.size();
            out.push_back(cont + l.steps[i] + (last && !l.value.empty() ? " = " + l.value : ""));
        }
    }
    return out;
}

namespace {

// The formula of a local-model line (FormulaTerm) in the one table.
std::optional<Formula> formula_of(const FormulaLine& l, const Material& m) {
    switch (l.term) {
        case FormulaTerm::CosTheta:
            return Formula::CosTheta;
        case FormulaTerm::CosAlpha:
            return Formula::CosAlpha;
        case FormulaTerm::CosNAlpha:
            return Formula::CosNAlpha;
        case FormulaTerm::K_r:
            if (m.specular == SpecularModel::Schlick) return Formula::K_r_Schlick;
            return std::nullopt;  // a given constant
        case FormulaTerm::L_d:
            return Formula::L_d;
        case FormulaTerm::L_r:
            return Formula::L_r;
        case FormulaTerm::L_c:
            if (m.ambient == AmbientMode::Constant) return std::nullopt;
            return m.ambient_fraction == 0.1f ? Formula::L_c_Tenth : Formula::L_c_Fraction;
        case FormulaTerm::CosBeta:
            return Formula::CosBeta;
        case FormulaTerm::K_t:
            return Formula::K_t;
        case FormulaTerm::L_p_prime:
            return Formula::L_p_prime;
        case FormulaTerm::L_t:
            return Formula::L_t;
        case FormulaTerm::L:
            return Formula::L;
    }
    return std::nullopt;
}

}  // namespace

namespace {

std::vector<DerivationLine> lighting_lines(const Trace& t, std::uint32_t lighting,
                                           std::uint32_t material, const DerivationOptions& o) {
    Lines out;
    const LightingRecord& r = t.lightings[lighting];
    const RecordRef here{RecordKind::Lightings, lighting};
    out.push_back(statement(0,
                            say(o, "at P = ", "点 P = ") + vec3_text(r.P, o.precision) +
                                ", N = " + vec3_text(r.N, o.precision) +
                                ", V = " + vec3_text(r.V, o.precision),
                            here));
    // Rebuild the LocalModel from the recorded numbers and let formula.h lay it out.
    LocalModel m;
    m.N = r.N;
    m.V = r.V;
    m.light_count = t.header.light_count;
    for (std::uint32_t i = 0; i < t.header.light_count && i < kMaxLights; ++i) {
        const auto term = std::uint32_t(first_light_term(t, lighting) + i);
        const LightTermRecord& l = t.light_terms[term];
        m.lights[i] = from_record(l, t.lights[i].L_p);
        std::string line = say(o, "light ", "光源 ") + std::to_string(i + 1) +
                           ": L = " + vec3_text(l.L, o.precision) + say(o, ", shadow: ", ", 影: ") +
                           shadow_text(ShadowResult(l.shadow), o);
        if (ShadowResult(l.shadow) == ShadowResult::Blocked ||
            ShadowResult(l.shadow) == ShadowResult::Lit)
            line += say(o, " [depth ", " [深度 ") + num(l.shadow_depth, 4) +
                    say(o, " vs map ", " 対 マップ ") + num(l.occluder_depth, 4) + "]";
        out.push_back(statement(0, line, {RecordKind::LightTerms, term}));
    }
    m.L_d = r.L_d;
    m.L_r = r.L_r;
    m.L_c = r.L_c;
    m.L_surface = r.L_surface;
    m.cos_beta = r.cos_beta;
    m.K_t = r.K_t;
    m.L = r.L_surface;  // compositing happens per pixel (see derive_pixel)
    const Material mat =
        material < t.materials.size() ? from_record(t.materials[material]) : Material{};
    Material shown = mat;
    shown.transparent = false;  // the pixel's composite is derived separately
    if (!o.local_model) {
        out.push_back(one_line(0, Formula::L, "L", "", format_rgb(r.L_surface, o.precision), here));
        return out;
    }
    FormulaOptions fo;
    fo.precision = o.precision;
    // What each term's formula gives with the numbers its line shows (the recorded inputs):
    // a line whose recorded value is not that (a step function of another's, a student's)
    // shows the formula's value, and the recorded one beside it.
    const auto formula_value = [&](const FormulaLine& fl) -> std::optional<float> {
        const int c = fl.channel == 'g' ? 1 : fl.channel == 'b' ? 2 : 0;
        const std::size_t n = m.light_count;
        const bool per_light = fl.light >= 0 || n == 1;
        const LightTerms& l = m.lights[std::size_t(std::max(fl.light, 0))];
        const auto sum = [&](glm::vec3 LightTerms::*member) {
            float total = 0.0f;
            for (std::size_t i = 0; i < n && i < kMaxLights; ++i) total += (m.lights[i].*member)[c];
            return total;
        };
        switch (fl.term) {
            case FormulaTerm::CosNAlpha:  // a shadowed light's is 0, as its L_d and L_r
                if (l.in_shadow) return 0.0f;
                return specular_gate(l.cos_theta, l.cos_alpha,
                                     specular_power(l.cos_alpha, shown.n));
            case FormulaTerm::L_d:
                if (!per_light) return sum(&LightTerms::L_d);
                return l.in_shadow ? 0.0f : lambert_diffuse(mat.K_d[c], l.L_p[c], l.cos_theta);
            case FormulaTerm::L_r:
                if (!per_light) return sum(&LightTerms::L_r);
                return l.in_shadow
                           ? 0.0f
                           : phong_specular(l.K_r[c], l.L_p[c],
                                            specular_gate(l.cos_theta, l.cos_alpha,
                                                          specular_power(l.cos_alpha, shown.n)));
            case FormulaTerm::L_c:
                if (shown.ambient == AmbientMode::Constant) return std::nullopt;
                return ambient_term(shown, m.L_d, m.L_r)[c];
            case FormulaTerm::K_t:
                return transmission_K_t(mat.K_0, mat.K_1, mat.p, m.cos_beta);
            default:
                return std::nullopt;  // given numbers, or sums formed where they are shown
        }
    };
    for (FormulaLine fl : format_local_model(shown, m, fo)) {
        if (const std::optional<float> want = formula_value(fl);
            want && !values_agree(*want, fl.value)) {
            const std::string recorded = format_number(fl.value, o.precision);
            const std::string name(to_string(fl.term));
            const std::string en = "≠ " + recorded + ", this trace's " + name +
                                   ": the function that computed it does not follow this formula";
            const std::string ja = "≠ " + recorded + "、このトレースの " + name +
                                   ": それを計算した関数はこの式に従っていない";
            fl.note = fl.note.empty() ? en : fl.note + "; " + en;
            fl.note_ja = fl.note_ja.empty() ? ja : fl.note_ja + "; " + ja;
            fl.value = *want;
        }
        if (mat.transparent && fl.term == FormulaTerm::L_t) continue;  // formed at the pixel
        if (mat.transparent && fl.term == FormulaTerm::L) {
            // A transparent surface's own light: L_p' = L_d + L_r + L_c. It is not yet what the
            // pixel shows; L_t = K_t · L_b + (1 − K_t) · L_p' is formed where the pixel is
            // written, over what was drawn behind it (derive_pixel's "transparent:" line).
            const int c = fl.channel ? fl.channel == 'g' ? 1 : fl.channel == 'b' ? 2 : 0 : 0;
            fl.name = "L_p'";
            fl.symbolic = "L_d + L_r + L_c";
            fl.substituted = num(r.L_d[c], o.precision) + " + " + num(r.L_r[c], o.precision) +
                             " + " + num(r.L_c[c], o.precision);
            fl.special = FormulaCase::Normal;
            fl.note = "the glass's own light; L_t = K_t · L_b + (1 − K_t) · L_p' at the pixel";
            fl.note_ja = "ガラス自身の明るさ。画素で L_t = K_t · L_b + (1 − K_t) · L_p' とする";
        }
        DerivationLine l;
        l.formula = formula_of(fl, shown);
        l.name = fl.name;
        l.symbolic = fl.symbolic;
        if (!fl.substituted.empty()) l.steps = {fl.substituted};
        l.value = format_number(fl.value, o.precision);
        l.text = to_text(fl, o.language);
        l.record = here;
        out.push_back(std::move(l));
    }
    return out;
}

std::vector<DerivationLine> vertex_lines(const Trace& t, std::uint32_t v,
                                         const DerivationOptions& o) {
    Lines out;
    const VertexRecord& r = t.vertices[v];
    const int p = o.precision;
    out.push_back(statement(0,
                            vertex_name(t, v) + ": P = " + vec3_text(r.P, p) +
                                say(o, ", screen (x, y) = (", ", 画面 (x, y) = (") + num(r.x, 2) +
                                ", " + num(r.y, 2) + "), z = " + num(r.z, 4),
                            {RecordKind::Vertices, v}));
    if (r.vertex != kNone) {
        for (std::uint32_t k = 0; k < t.normals.size(); ++k) {
            const NormalRecord& n = t.normals[k];
            if (n.object != r.object || n.vertex != r.vertex) continue;
            const RecordRef normal{RecordKind::Normals, k};
            if (NormalOutcome(n.outcome) == NormalOutcome::Explicit) {
                out.push_back(statement(1,
                                        "N = " + vec3_text(n.unit, p) +
                                            say(o, " (given by the scene)", "（シーンで指定）"),
                                        normal));
                break;
            }
            std::string sum;
            for (std::uint32_t c = n.first_contribution; c < n.first_contribution + n.m; ++c) {
                if (!sum.empty()) sum += " + ";
                sum += vec3_text(t.contributions[c].N_i, p);
            }
            out.push_back(stacked(1, Formula::NormalAverage,
                                  {"(" + sum + ") / " + std::to_string(n.m)}, vec3_text(n.N_v, p),
                                  normal));
            if (NormalOutcome(n.outcome) == NormalOutcome::SumIsZero)
                out.push_back(
                    statement(1,
                              say(o, "the N_i cancel (Σ N_i = 0): N = N_1 of the first face = ",
                                  "N_i が打ち消し合う (Σ N_i = 0): N = 最初の面の N_1 = ") +
                                  vec3_text(n.unit, p),
                              normal));
            else
                out.push_back(one_line(1, Formula::UnitNormal, "N",
                                       std::string(formula_symbolic(Formula::UnitNormal)),
                                       vec3_text(n.unit, p), normal));
            break;
        }
    } else {
        out.push_back(
            statement(1,
                      say(o, "made by clipping its edge (near plane or guard band): N = ",
                          "辺のクリッピングで生成（前方クリップ面またはガードバンド）: N = ") +
                          vec3_text(r.N, p) + ", I = " + format_rgb(r.I, p),
                      {RecordKind::Vertices, v}));
    }
    if (r.lighting != kNone) {
        out.push_back(statement(1, say(o, "I = local model:", "I = 局所照明モデル:"),
                                {RecordKind::Lightings, r.lighting}));
        append(out, lighting_lines(t, r.lighting, material_of_object(t, r.object), o), 2);
    }
    return out;
}

std::vector<DerivationLine> scanline_lines(const Trace& t, std::uint32_t s,
                                           const DerivationOptions& o) {
    Lines out;
    const ScanlineRecord& sl = t.scanlines[s];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const bool phong = ShadingMode(tri.shading) == ShadingMode::Phong;
    const bool flat = ShadingMode(tri.shading) == ShadingMode::Flat;
    const int p = o.precision;
    const RecordRef here{RecordKind::Scanlines, s};
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const VertexRecord& v1 = t.vertices[role[0]];
    const VertexRecord& v2 = t.vertices[role[1]];
    const VertexRecord& v3 = t.vertices[role[2]];
    const float y_p = shadelab::y_p(sl), y_1 = v1.y;
    out.push_back(statement(
        0,
        say(o, "scanline y_p = ", "走査線 y_p = ") + num(y_p, 1) + say(o, " (row ", "（行 ") +
            std::to_string(sl.y) + ", " +
            (sl.half == 0 ? say(o, "upper half", "上半分") : say(o, "lower half", "下半分")) +
            ": 1 = " + vertex_name(t, role[0]) + ", 2 = " + vertex_name(t, role[1]) +
            ", 3 = " + vertex_name(t, role[2]) + ")",
        here));
    out.push_back(statement(
        1, "y_1 = " + num(v1.y, 3) + ", y_2 = " + num(v2.y, 3) + ", y_3 = " + num(v3.y, 3), here));
    // Edge 1–k at y_p: the formula, its terms with y substituted, then the weights. Each "="
    // holds of the recorded numbers: weights that are not the formula's (a step function of
    // another's) are shown as recorded, and a result that is not the formula's is shown
    // after what the formula gives (formula_mismatch).
    auto edge = [&](Formula f, float y_k, float w_1, float w_k, auto v_1, auto v_k, auto v_a,
                    const std::string& at_1, const std::string& at_k, const std::string& result) {
        const EdgeWeights fw = edge_weights(y_1, y_k, y_p);
        const bool own_weights = values_agree(fw.w_1, w_1) && values_agree(fw.w_2, w_k);
        std::vector<std::string> steps;
        if (own_weights)
            steps.push_back(at_1 + " · (" + num(y_p, 1) + " − " + num(y_k, 3) + ")/(" +
                            num(y_1, 3) + " − " + num(y_k, 3) + ") + " + at_k + " · (" +
                            num(y_1, 3) + " − " + num(y_p, 1) + ")/(" + num(y_1, 3) + " − " +
                            num(y_k, 3) + ")");
        steps.push_back(at_1 + " · " + num(w_1, 4) + " + " + at_k + " · " + num(w_k, 4));
        const auto formula_value = interpolate_edge(v_1, v_k, EdgeWeights{w_1, w_k});
        const bool agrees = values_agree(formula_value, v_a);
        out.push_back(stacked(
            1, f, std::move(steps),
            agrees ? result : formula_mismatch(o, text_of(formula_value, p), f, result), here));
        if (!own_weights)
            out.push_back(
                statement(2,
                          say(o, "the weights as this trace records them; the formula's are ",
                              "重みはこのトレースの記録どおり。式の重みは ") +
                              num(fw.w_1, 4) + ", " + num(fw.w_2, 4),
                          here));
    };
    edge(Formula::EdgeXa, v2.y, sl.w_a1, sl.w_a2, v1.x, v2.x, sl.x_a, num(v1.x, 3), num(v2.x, 3),
         num(sl.x_a, 3));
    edge(Formula::EdgeXb, v3.y, sl.w_b1, sl.w_b3, v1.x, v3.x, sl.x_b, num(v1.x, 3), num(v3.x, 3),
         num(sl.x_b, 3));
    if (flat) {
        out.push_back(statement(1,
                                say(o, "flat shading: I_a = I_b = the face's I = ",
                                    "フラットシェーディング: I_a = I_b = 面の I = ") +
                                    format_rgb(sl.I_a, p),
                                here));
    } else if (phong) {
        edge(Formula::EdgeNa, v2.y, sl.w_a1, sl.w_a2, v1.N, v2.N, sl.I_a, vec3_text(v1.N, p),
             vec3_text(v2.N, p), vec3_text(sl.I_a, p));
        edge(Formula::EdgeNb, v3.y, sl.w_b1, sl.w_b3, v1.N, v3.N, sl.I_b, vec3_text(v1.N, p),
             vec3_text(v3.N, p), vec3_text(sl.I_b, p));
    } else {
        edge(Formula::EdgeA, v2.y, sl.w_a1, sl.w_a2, v1.I, v2.I, sl.I_a, format_rgb(v1.I, p),
             format_rgb(v2.I, p), format_rgb(sl.I_a, p));
        edge(Formula::EdgeB, v3.y, sl.w_b1, sl.w_b3, v1.I, v3.I, sl.I_b, format_rgb(v1.I, p),
             format_rgb(v3.I, p), format_rgb(sl.I_b, p));
    }
    return out;
}

std::vector<DerivationLine> pixel_lines(const Trace& t, std::uint32_t pixel,
                                        const DerivationOptions& o) {
    Lines out;
    const PixelRecord& px = t.pixels[pixel];
    const PixelPlace at = locate_pixel(t, pixel);
    const ScanlineRecord& sl = t.scanlines[at.scanline];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const ShadingMode mode = ShadingMode(tri.shading);
    const int p = o.precision;
    const float x_p = float(at.x) + 0.5f;
    const RecordRef here{RecordKind::Pixels, pixel};
    // A pixel that fails the depth test is not written: Gouraud still interpolates its I_p
    // (recorded, so the derivation shows it), Phong does not light it (I_p = 0 recorded).
    const bool shaded = (px.flags & PixelDepthPass) != 0;
    out.push_back(statement(0,
                            say(o, "pixel (", "画素 (") + std::to_string(at.x) + ", " +
                                std::to_string(at.y) +
                                say(o, "): centre (x_p, y_p) = (", "): 中心 (x_p, y_p) = (") +
                                num(x_p, 1) + ", " + num(y_p(sl), 1) + ")",
                            here));
    out.push_back(statement(
        0,
        say(o, "object ", "物体 ") + std::to_string(tri.object) +
            say(o, ", triangle ", ", 三角形 ") + std::to_string(tri.triangle) +
            (tri.clip_part
                 ? say(o, " (part " + std::to_string(tri.clip_part + 1) + " of it after clipping)",
                       "（クリッピング後の第 " + std::to_string(tri.clip_part + 1) + " 部分）")
                 : std::string()) +
            ", " + shading_name(mode, o),
        {RecordKind::Triangles, sl.triangle}));
    out.push_back(statement(0, ""));
    if (mode == ShadingMode::Flat) {
        out.push_back(
            statement(0, say(o, "the face is lit once, at its centroid, with its unit normal:",
                             "面は重心で一度だけ、単位法線で照明される:")));
        if (tri.lighting != kNone)
            append(out, lighting_lines(t, tri.lighting, material_of_object(t, tri.object), o), 1);
        out.push_back(statement(0, ""));
    } else {
        // Above the middle vertex, 1 is the top vertex; below it, the bottom one.
        const std::string top = say(o, "top", "上"), middle = say(o, "middle", "中"),
                          bottom = say(o, "bottom", "下");
        const std::string place_upper[3] = {top, middle, bottom};
        const std::string place_lower[3] = {bottom, middle, top};
        out.push_back(statement(
            0, sl.half == 0 ? say(o, "the vertices, numbered as on this scanline (upper half):",
                                  "頂点（この走査線での番号、上半分）:")
                            : say(o, "the vertices, numbered as on this scanline (lower half):",
                                  "頂点（この走査線での番号、下半分）:")));
        const std::array<std::uint32_t, 3> roles = scanline_roles(t, sl);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = roles[std::size_t(k)];
            const std::string role = std::to_string(k + 1);
            out.push_back(statement(1,
                                    say(o, "vertex ", "頂点 ") + role + " = " + vertex_name(t, v) +
                                        " (" + (sl.half == 0 ? place_upper[k] : place_lower[k]) +
                                        ")",
                                    {RecordKind::Vertices, v}));
            DerivationOptions vo = o;
            vo.local_model = o.local_model && mode == ShadingMode::Gouraud;
            append(out, vertex_lines(t, v, vo), 2);
            if (mode == ShadingMode::Gouraud)
                out.push_back(statement(2, "I_" + role + " = " + format_rgb(t.vertices[v].I, p),
                                        {RecordKind::Vertices, v}));
            else
                out.push_back(statement(2, "N_" + role + " = " + vec3_text(t.vertices[v].N, p),
                                        {RecordKind::Vertices, v}));
        }
        out.push_back(statement(0, ""));
    }
    append(out, scanline_lines(t, at.scanline, o), 0);
    const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
    const std::string xs = "(" + num(sl.x_b, 3) + " − " + num(x_p, 1) + ")/(" + num(sl.x_b, 3) +
                           " − " + num(sl.x_a, 3) + ")";
    const std::string xs2 = "(" + num(x_p, 1) + " − " + num(sl.x_a, 3) + ")/(" + num(sl.x_b, 3) +
                            " − " + num(sl.x_a, 3) + ")";
    if (mode == ShadingMode::Phong) {
        out.push_back(
            stacked(1, Formula::NormalSpan,
                    {vec3_text(sl.I_a, p) + " · " + xs + " + " + vec3_text(sl.I_b, p) + " · " + xs2,
                     vec3_text(sl.I_a, p) + " · " + num(w.w_a, 4) + " + " + vec3_text(sl.I_b, p) +
                         " · " + num(w.w_b, 4)},
                    "", here));
        if (at.lighting != kNone) {
            out.push_back(statement(1,
                                    say(o, "N_p / |N_p| and the local model at the pixel:",
                                        "N_p / |N_p| と画素での局所照明モデル:"),
                                    {RecordKind::Lightings, at.lighting}));
            append(out, lighting_lines(t, at.lighting, material_of_object(t, tri.object), o), 2);
        }
        if (shaded)
            // Phong's I_p is the surface's own light at the pixel, L_p' of the model above.
            out.push_back(one_line(1, Formula::L_p_prime, "I_p", "", format_rgb(px.I_p, p), here));
        else
            out.push_back(statement(
                1,
                say(o,
                    "(not lit: the depth test below failed, so the local model was not evaluated)",
                    "（照明なし: 下の深度テストで不合格のため、局所照明モデルは評価されない）"),
                here));
    } else if (mode == ShadingMode::Flat) {
        out.push_back(statement(1, "I_p = I_a = I_b = " + format_rgb(px.I_p, p), here));
    } else {
        // The span's weights are not recorded: the formula's, from the recorded x_a, x_b, x_p;
        // a recorded I_p that is not what they give is shown after it (formula_mismatch).
        const glm::vec3 formula_value = interpolate_span(sl.I_a, sl.I_b, w);
        const bool agrees = values_agree(formula_value, px.I_p);
        out.push_back(stacked(
            1, Formula::Span,
            {format_rgb(sl.I_a, p) + " · " + xs + " + " + format_rgb(sl.I_b, p) + " · " + xs2,
             format_rgb(sl.I_a, p) + " · " + num(w.w_a, 4) + " + " + format_rgb(sl.I_b, p) + " · " +
                 num(w.w_b, 4)},
            agrees ? format_rgb(px.I_p, p)
                   : formula_mismatch(o, format_rgb(formula_value, p), Formula::Span,
                                      format_rgb(px.I_p, p)),
            here));
        if (!shaded)
            out.push_back(statement(
                1,
                say(o,
                    "(not written: the depth test below failed, a nearer surface keeps the pixel)",
                    "（書き込みなし: 下の深度テストで不合格、より手前の面が画素を保つ）"),
                here));
    }
    out.push_back(statement(0, ""));
    const std::string verdict =
        (px.flags & PixelDepthPass)
            ? say(o, "nearer than what was there: written", "既にあるものより手前: 書き込む")
        : (px.flags & PixelBeyondFar)
            ? say(o, "beyond the far plane: not written", "遠方クリップ面より奥: 書き込まない")
            : say(o, "hidden behind a nearer surface: not written",
                  "より手前の面に隠れる: 書き込まない");
    DerivationLine depth = one_line(
        0, Formula::Depth, "z_p",
        num(sl.z_a, 5) + " · " + num(w.w_a, 4) + " + " + num(sl.z_b, 5) + " · " + num(w.w_b, 4),
        num(px.z_p, 5), here);
    depth.label = say(o, "depth: ", "深度: ");
    depth.text += " → " + verdict;
    out.push_back(depth);
    if (at.composite != kNone) {
        const CompositeRecord& c = t.composites[at.composite];
        const glm::vec3 formula_value = composite_transparent(c.K_t, c.L_b, px.I_p);
        DerivationLine l = stacked(0, Formula::Composite,
                                   {num(c.K_t, p) + " · " + format_rgb(c.L_b, p) + " + (1 − " +
                                    num(c.K_t, p) + ") · " + format_rgb(px.I_p, p)},
                                   values_agree(formula_value, c.L_t)
                                       ? format_rgb(c.L_t, p)
                                       : formula_mismatch(o, format_rgb(formula_value, p),
                                                          Formula::Composite, format_rgb(c.L_t, p)),
                                   {RecordKind::Composites, at.composite});
        l.label = say(o, "transparent: ", "透過: ");
        out.push_back(l);
    }
    return out;
}

// ja+en: the Japanese lines, each statement followed by its English in parentheses (the two
// derivations have the same lines in the same order; the formulas are the same in both).
template <class Derive>
Lines in_language(const DerivationOptions& o, Derive derive) {
    if (o.language != Language::JapaneseEnglish) return derive(o);
    DerivationOptions ja = o;
    ja.language = Language::Japanese;
    Lines lines = derive(ja);
    DerivationOptions en = o;
    en.language = Language::English;
    const Lines english = derive(en);
    for (std::size_t i = 0; i < lines.size() && i < english.size(); ++i) {
        DerivationLine& l = lines[i];
        const DerivationLine& e = english[i];
        if (!l.formula && l.text != e.text) l.text += "  (" + e.text + ")";
        if (l.label != e.label) l.label += "(" + e.label.substr(0, e.label.size() - 2) + "): ";
    }
    return lines;
}

}  // namespace

std::vector<DerivationLine> derive_pixel_lines(const Trace& t, std::uint32_t pixel,
                                               const DerivationOptions& o) {
    return in_language(o, [&](const DerivationOptions& x) { return pixel_lines(t, pixel, x); });
}
std::vector<DerivationLine> derive_scanline_lines(const Trace& t, std::uint32_t s,
                                                  const DerivationOptions& o) {
    return in_language(o, [&](const DerivationOptions& x) { return scanline_lines(t, s, x); });
}
std::vector<DerivationLine> derive_vertex_lines(const Trace& t, std::uint32_t v,
                                                const DerivationOptions& o) {
    return in_language(o, [&](const DerivationOptions& x) { return vertex_lines(t, v, x); });
}
std::vector<DerivationLine> derive_lighting_lines(const Trace& t, std::uint32_t lighting,
                                                  std::uint32_t material,
                                                  const DerivationOptions& o) {
    return in_language(
        o, [&](const DerivationOptions& x) { return lighting_lines(t, lighting, material, x); });
}

std::vector<std::string> derive_pixel(const Trace& t, std::uint32_t pixel,
                                      const DerivationOptions& o) {
    return to_text(derive_pixel_lines(t, pixel, o));
}
std::vector<std::string> derive_scanline(const Trace& t, std::uint32_t s,
                                         const DerivationOptions& o) {
    return to_text(derive_scanline_lines(t, s, o));
}
std::vector<std::string> derive_vertex(const Trace& t, std::uint32_t v,
                                       const DerivationOptions& o) {
    return to_text(derive_vertex_lines(t, v, o));
}
std::vector<std::string> derive_lighting(const Trace& t, std::uint32_t lighting,
                                         std::uint32_t material, const DerivationOptions& o) {
    return to_text(derive_lighting_lines(t, lighting, material, o));
}

}  // namespace shadelab
