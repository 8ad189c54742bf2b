// Derivations of trace steps, in the lecture's notation, from the recorded numbers only.
#include "shadelab/derivation.h"

#include <array>
#include <cstdio>

#include "shadelab/formula.h"
#include "shadelab/raster.h"

namespace shadelab {

const char* formula_text(Formula f) {
    switch (f) {
        case Formula::NormalAverage:
            return "N_v = (Σ_{i=1..m} N_i) / m";
        case Formula::LocalModel:
            return "L = L_d + L_r + L_c + L_t";
        case Formula::EdgeA:
            return "I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)";
        case Formula::EdgeB:
            return "I_b = I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (y_1 − y_p)/(y_1 − y_3)";
        case Formula::Span:
            return "I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)";
        case Formula::NormalSpan:
            return "N_p = N_a (x_b − x_p)/(x_b − x_a) + N_b (x_p − x_a)/(x_b − x_a)";
        case Formula::Composite:
            return "L_t = K_t · L_b + (1 − K_t) · L_p'";
    }
    return "?";
}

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
    if (depth >= 8) return "clip vertex (…)";
    return "clip vertex (" + vertex_name(t, r.clip_from, depth + 1) + "→" +
           vertex_name(t, r.clip_to, depth + 1) + ", t = " + num(r.clip_t, 3) + ")";
}

const char* shadow_text(ShadowResult s) {
    switch (s) {
        case ShadowResult::NotTested:
            return "not tested (no shadows, or the light is behind)";
        case ShadowResult::Lit:
            return "lit (the shadow map sees this point)";
        case ShadowResult::Blocked:
            return "IN SHADOW (an occluder is nearer the light)";
        case ShadowResult::OutsideMap:
            return "outside the shadow map: treated as lit";
    }
    return "?";
}

// The object a triangle record belongs to, found through the trace's object records.
std::uint32_t material_of_object(const Trace& t, std::uint32_t object) {
    for (const ObjectRecord& o : t.objects)
        if (o.object == object) return o.material;
    return 0;
}

void append(std::vector<std::string>& out, const std::vector<std::string>& more,
            const std::string& indent) {
    for (const std::string& s : more) out.push_back(indent + s);
}

}  // namespace

std::string format_rgb(glm::vec3 v, int precision) {
    const std::string r = num(v.r, precision), g = num(v.g, precision), b = num(v.b, precision);
    if (r == g && g == b) return r;
    return "(" + r + ", " + g + ", " + b + ")";
}

std::vector<std::string> derive_lighting(const Trace& t, std::uint32_t lighting,
                                         std::uint32_t material, const DerivationOptions& o) {
    std::vector<std::string> out;
    const LightingRecord& r = t.lightings[lighting];
    out.push_back("at P = " + vec3_text(r.P, o.precision) + ", N = " + vec3_text(r.N, o.precision) +
                  ", V = " + vec3_text(r.V, o.precision));
    // Rebuild the LocalModel from the recorded numbers and let formula.h lay it out.
    LocalModel m;
    m.N = r.N;
    m.V = r.V;
    m.light_count = t.header.light_count;
    for (std::uint32_t i = 0; i < t.header.light_count && i < kMaxLights; ++i) {
        const LightTermRecord& l = t.light_terms[first_light_term(t, lighting) + i];
        m.lights[i] = from_record(l, t.lights[i].L_p);
        std::string line = "light " + std::to_string(i + 1) +
                           ": L = " + vec3_text(l.L, o.precision) +
                           ", shadow: " + shadow_text(ShadowResult(l.shadow));
        if (ShadowResult(l.shadow) == ShadowResult::Blocked ||
            ShadowResult(l.shadow) == ShadowResult::Lit)
            line +=
                " [depth " + num(l.shadow_depth, 4) + " vs map " + num(l.occluder_depth, 4) + "]";
        out.push_back(line);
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
    if (o.local_model) {
        FormulaOptions fo;
        fo.precision = o.precision;
        for (const FormulaLine& line : format_local_model(shown, m, fo))
            out.push_back(to_text(line));
    } else {
        out.push_back("L = " + format_rgb(r.L_surface, o.precision));
    }
    return out;
}

std::vector<std::string> derive_vertex(const Trace& t, std::uint32_t v,
                                       const DerivationOptions& o) {
    std::vector<std::string> out;
    const VertexRecord& r = t.vertices[v];
    out.push_back(vertex_name(t, v) + ": P = " + vec3_text(r.P, o.precision) +
                  ", screen (x, y) = (" + num(r.x, 2) + ", " + num(r.y, 2) +
                  "), z = " + num(r.z, 4));
    if (r.vertex != kNone) {
        for (const NormalRecord& n : t.normals) {
            if (n.object != r.object || n.vertex != r.vertex) continue;
            if (NormalOutcome(n.outcome) == NormalOutcome::Explicit) {
                out.push_back("  N = " + vec3_text(n.unit, o.precision) + " (given by the scene)");
                break;
            }
            std::string sum;
            for (std::uint32_t c = n.first_contribution; c < n.first_contribution + n.m; ++c) {
                if (!sum.empty()) sum += " + ";
                sum += vec3_text(t.contributions[c].N_i, o.precision);
            }
            out.push_back(std::string("  ") + formula_text(Formula::NormalAverage));
            out.push_back("      = (" + sum + ") / " + std::to_string(n.m) + " = " +
                          vec3_text(n.N_v, o.precision));
            if (NormalOutcome(n.outcome) == NormalOutcome::SumIsZero)
                out.push_back("  the N_i cancel (Σ N_i = 0): N = N_1 of the first face = " +
                              vec3_text(n.unit, o.precision));
            else
                out.push_back("  N = N_v / |N_v| = " + vec3_text(n.unit, o.precision));
            break;
        }
    } else {
        out.push_back("  made by clipping its edge (near plane or guard band): N = " +
                      vec3_text(r.N, o.precision) + ", I = " + format_rgb(r.I, o.precision));
    }
    if (r.lighting != kNone) {
        out.push_back("  I = local model:");
        append(out, derive_lighting(t, r.lighting, material_of_object(t, r.object), o), "    ");
    }
    return out;
}

std::vector<std::string> derive_scanline(const Trace& t, std::uint32_t s,
                                         const DerivationOptions& o) {
    std::vector<std::string> out;
    const ScanlineRecord& sl = t.scanlines[s];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const bool phong = ShadingMode(tri.shading) == ShadingMode::Phong;
    const bool flat = ShadingMode(tri.shading) == ShadingMode::Flat;
    const int p = o.precision;
    const std::array<std::uint32_t, 3> role = scanline_roles(t, sl);
    const VertexRecord& v1 = t.vertices[role[0]];
    const VertexRecord& v2 = t.vertices[role[1]];
    const VertexRecord& v3 = t.vertices[role[2]];
    const float y_p = shadelab::y_p(sl), y_1 = v1.y;
    out.push_back("scanline y_p = " + num(y_p, 1) + " (row " + std::to_string(sl.y) + ", " +
                  (sl.half == 0 ? "upper" : "lower") + " half: 1 = " + vertex_name(t, role[0]) +
                  ", 2 = " + vertex_name(t, role[1]) + ", 3 = " + vertex_name(t, role[2]) + ")");
    out.push_back("  y_1 = " + num(v1.y, 3) + ", y_2 = " + num(v2.y, 3) +
                  ", y_3 = " + num(v3.y, 3));
    auto edge = [&](const char* lhs, const char* two, float y_2, float w_1, float w_2,
                    const std::string& v_1, const std::string& v_2, const std::string& result) {
        out.push_back(std::string("  ") + lhs + " = " + lhs[0] + "_1 (y_p − y_" + two +
                      ")/(y_1 − y_" + two + ") + " + lhs[0] + "_" + two + " (y_1 − y_p)/(y_1 − y_" +
                      two + ")");
        out.push_back("      = " + v_1 + " · (" + num(y_p, 1) + " − " + num(y_2, 3) + ")/(" +
                      num(y_1, 3) + " − " + num(y_2, 3) + ") + " + v_2 + " · (" + num(y_1, 3) +
                      " − " + num(y_p, 1) + ")/(" + num(y_1, 3) + " − " + num(y_2, 3) + ")");
        out.push_back("      = " + v_1 + " · " + num(w_1, 4) + " + " + v_2 + " · " + num(w_2, 4) +
                      " = " + result);
    };
    edge("x_a", "2", v2.y, sl.w_a1, sl.w_a2, num(v1.x, 3), num(v2.x, 3), num(sl.x_a, 3));
    edge("x_b", "3", v3.y, sl.w_b1, sl.w_b3, num(v1.x, 3), num(v3.x, 3), num(sl.x_b, 3));
    if (flat) {
        out.push_back("  flat shading: I_a = I_b = the face's I = " + format_rgb(sl.I_a, p));
    } else if (phong) {
        edge("N_a", "2", v2.y, sl.w_a1, sl.w_a2, vec3_text(v1.N, p), vec3_text(v2.N, p),
             vec3_text(sl.I_a, p));
        edge("N_b", "3", v3.y, sl.w_b1, sl.w_b3, vec3_text(v1.N, p), vec3_text(v3.N, p),
             vec3_text(sl.I_b, p));
    } else {
        edge("I_a", "2", v2.y, sl.w_a1, sl.w_a2, format_rgb(v1.I, p), format_rgb(v2.I, p),
             format_rgb(sl.I_a, p));
        edge("I_b", "3", v3.y, sl.w_b1, sl.w_b3, format_rgb(v1.I, p), format_rgb(v3.I, p),
             format_rgb(sl.I_b, p));
    }
    return out;
}

std::vector<std::string> derive_pixel(const Trace& t, std::uint32_t pixel,
                                      const DerivationOptions& o) {
    std::vector<std::string> out;
    const PixelRecord& px = t.pixels[pixel];
    const PixelPlace at = locate_pixel(t, pixel);
    const ScanlineRecord& sl = t.scanlines[at.scanline];
    const TriangleRecord& tri = t.triangles[sl.triangle];
    const ShadingMode mode = ShadingMode(tri.shading);
    const int p = o.precision;
    const float x_p = float(at.x) + 0.5f;
    // A pixel that fails the depth test is never interpolated or lit: its record holds the
    // scanline's I_a (N_a for Phong) as a placeholder, which must not be shown as a result.
    const bool shaded = (px.flags & PixelDepthPass) != 0;
    const char* const kNotShaded =
        "  (not evaluated: the depth test below failed, so I_p was never computed)";
    out.push_back("pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) +
                  "): centre (x_p, y_p) = (" + num(x_p, 1) + ", " + num(y_p(sl), 1) + ")");
    out.push_back(
        "object " + std::to_string(tri.object) + ", triangle " + std::to_string(tri.triangle) +
        (tri.clip_part ? " (part " + std::to_string(tri.clip_part + 1) + " of it after clipping)"
                       : std::string()) +
        ", " + std::string(to_string(mode)) + " shading");
    out.push_back("");
    if (mode == ShadingMode::Flat) {
        out.push_back("the face is lit once, at its centroid, with its unit normal:");
        if (tri.lighting != kNone)
            append(out, derive_lighting(t, tri.lighting, material_of_object(t, tri.object), o),
                   "  ");
        out.push_back("");
    } else {
        // Above the middle vertex, 1 is the top vertex; below it, the bottom one.
        const char* place_upper[3] = {"top", "middle", "bottom"};
        const char* place_lower[3] = {"bottom", "middle", "top"};
        out.push_back(std::string("the vertices, numbered as on this scanline (") +
                      (sl.half == 0 ? "upper" : "lower") + " half):");
        const std::array<std::uint32_t, 3> roles = scanline_roles(t, sl);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = roles[k];
            const std::string role = std::to_string(k + 1);
            out.push_back("  vertex " + role + " = " + vertex_name(t, v) + " (" +
                          (sl.half == 0 ? place_upper[k] : place_lower[k]) + ")");
            DerivationOptions vo = o;
            vo.local_model = o.local_model && mode == ShadingMode::Gouraud;
            append(out, derive_vertex(t, v, vo), "    ");
            if (mode == ShadingMode::Gouraud)
                out.push_back("    I_" + role + " = " + format_rgb(t.vertices[v].I, p));
            else
                out.push_back("    N_" + role + " = " + vec3_text(t.vertices[v].N, p));
        }
        out.push_back("");
    }
    append(out, derive_scanline(t, at.scanline, o), "");
    const SpanWeights w = span_weights(sl.x_a, sl.x_b, x_p);
    const std::string xs = "(" + num(sl.x_b, 3) + " − " + num(x_p, 1) + ")/(" + num(sl.x_b, 3) +
                           " − " + num(sl.x_a, 3) + ")";
    const std::string xs2 = "(" + num(x_p, 1) + " − " + num(sl.x_a, 3) + ")/(" + num(sl.x_b, 3) +
                            " − " + num(sl.x_a, 3) + ")";
    if (mode == ShadingMode::Phong) {
        out.push_back(std::string("  ") + formula_text(Formula::NormalSpan));
        out.push_back("      = " + vec3_text(sl.I_a, p) + " · " + xs + " + " +
                      vec3_text(sl.I_b, p) + " · " + xs2);
        out.push_back("      = " + vec3_text(sl.I_a, p) + " · " + num(w.w_a, 4) + " + " +
                      vec3_text(sl.I_b, p) + " · " + num(w.w_b, 4));
        if (at.lighting != kNone) {
            out.push_back("  N_p / |N_p| and the local model at the pixel:");
            append(out, derive_lighting(t, at.lighting, material_of_object(t, tri.object), o),
                   "    ");
        }
        if (shaded)
            out.push_back("  I_p = " + format_rgb(px.I_p, p));
        else
            out.push_back(kNotShaded);
    } else if (mode == ShadingMode::Flat) {
        out.push_back("  I_p = I_a = I_b = " + format_rgb(px.I_p, p));
    } else {
        out.push_back(std::string("  ") + formula_text(Formula::Span));
        out.push_back("      = " + format_rgb(sl.I_a, p) + " · " + xs + " + " +
                      format_rgb(sl.I_b, p) + " · " + xs2);
        out.push_back("      = " + format_rgb(sl.I_a, p) + " · " + num(w.w_a, 4) + " + " +
                      format_rgb(sl.I_b, p) + " · " + num(w.w_b, 4) +
                      (shaded ? " = " + format_rgb(px.I_p, p) : std::string()));
        if (!shaded) out.push_back(kNotShaded);
    }
    out.push_back("");
    const float z_a = sl.z_a, z_b = sl.z_b;
    out.push_back("depth: z_p = " + num(z_a, 5) + " · " + num(w.w_a, 4) + " + " + num(z_b, 5) +
                  " · " + num(w.w_b, 4) + " = " + num(px.z_p, 5) + " → " +
                  ((px.flags & PixelDepthPass)   ? "nearer than what was there: written"
                   : (px.flags & PixelBeyondFar) ? "beyond the far plane: not written"
                                                 : "hidden behind a nearer surface: not written"));
    if (at.composite != kNone) {
        const CompositeRecord& c = t.composites[at.composite];
        out.push_back(std::string("transparent: ") + formula_text(Formula::Composite));
        out.push_back("      = " + num(c.K_t, p) + " · " + format_rgb(c.L_b, p) + " + (1 − " +
                      num(c.K_t, p) + ") · " + format_rgb(px.I_p, p) + " = " +
                      format_rgb(c.L_t, p));
    }
    return out;
}

}  // namespace shadelab
