// Two traces of the same scene compared record by record (trace_compare.h).
#include "shadelab/trace_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <type_traits>

#include "shadelab/derivation.h"

namespace shadelab {

bool values_agree(float want, float got) {
    if (std::isnan(got) || std::isnan(want)) return false;
    if (std::isinf(want) || std::isinf(got)) return got == want;
    return std::abs(double(got) - double(want)) <= 1e-5 + 1e-4 * std::abs(double(want));
}

bool values_agree(glm::vec3 want, glm::vec3 got) {
    return values_agree(want.x, got.x) && values_agree(want.y, got.y) &&
           values_agree(want.z, got.z);
}

std::string format_value(float v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", double(v));
    return buffer;
}

std::string format_value(glm::vec3 v) {
    return "(" + format_value(v.x) + ", " + format_value(v.y) + ", " + format_value(v.z) + ")";
}

std::string_view to_string(CompareStage s) {
    switch (s) {
        case CompareStage::VertexNormals:
            return "vertex normals";
        case CompareStage::Vertices:
            return "vertices";
        case CompareStage::Triangles:
            return "triangles";
        case CompareStage::Scanlines:
            return "scanlines";
        case CompareStage::Pixels:
            return "pixels";
    }
    return "?";
}

namespace {

using Fields = std::vector<FieldDifference>;

template <class T>
void field(Fields& d, const char* name, T want, T got) {
    if constexpr (std::is_integral_v<T>) {
        if (want != got) d.push_back({name, std::to_string(want), std::to_string(got)});
    } else {
        if (!values_agree(want, got)) d.push_back({name, format_value(want), format_value(got)});
    }
}

std::uint32_t material_of(const Trace& t, std::uint32_t object) {
    for (const ObjectRecord& o : t.objects)
        if (o.object == object) return o.material;
    return 0;
}

Fields lighting_fields(const Trace& a, std::uint32_t i, const Trace& b, std::uint32_t j) {
    Fields d;
    const LightingRecord &x = a.lightings[i], &y = b.lightings[j];
    field(d, "N", x.N, y.N);
    for (std::uint32_t k = 0; k < a.header.light_count; ++k) {
        const LightTermRecord& p = a.light_terms[first_light_term(a, i) + k];
        const LightTermRecord& q = b.light_terms[first_light_term(b, j) + k];
        field(d, "R", p.R, q.R);
        field(d, "cos θ", p.cos_theta, q.cos_theta);
        field(d, "cos α", p.cos_alpha, q.cos_alpha);
        field(d, "cos^n α", p.cos_n_alpha, q.cos_n_alpha);
        field(d, "L_d (one light)", p.L_d, q.L_d);
        field(d, "L_r (one light)", p.L_r, q.L_r);
    }
    field(d, "L_d", x.L_d, y.L_d);
    field(d, "L_r", x.L_r, y.L_r);
    field(d, "L_c", x.L_c, y.L_c);
    field(d, "K_t", x.K_t, y.K_t);
    field(d, "L_p'", x.L_surface, y.L_surface);
    return d;
}

StepName mesh_triangle(const Trace& t, std::uint32_t tri) {
    StepName n;
    n.kind = StepName::Kind::MeshTriangle;
    n.object = t.triangles[tri].object;
    n.triangle = t.triangles[tri].triangle;
    return n;
}

StepName mesh_vertex(std::uint32_t object, std::uint32_t vertex) {
    StepName n;
    n.kind = StepName::Kind::MeshVertex;
    n.object = object;
    n.vertex = vertex;
    return n;
}

TraceDifference count_difference(CompareStage stage, const char* what, std::size_t want,
                                 std::size_t got) {
    TraceDifference d;
    d.stage = stage;
    d.record_count = true;
    d.fields.push_back({what, std::to_string(want), std::to_string(got)});
    d.differing_records = 0;
    return d;
}

}  // namespace

std::optional<TraceDifference> compare_traces(const Trace& a, const Trace& b) {
    std::optional<TraceDifference> found;
    int count = 0;
    // Records one differing record: the first is kept (with its derivation), the rest counted.
    auto note = [&](TraceDifference where, Fields d,
                    const std::function<std::vector<std::string>()>& derive) {
        if (d.empty()) return;
        ++count;
        if (!found) {
            where.fields = std::move(d);
            where.derivation = derive();
            found = std::move(where);
        }
    };
    const auto finish = [&] {
        found->differing_records = count;
        return found;
    };
    // 1. The vertex normals.
    if (a.normals.size() == b.normals.size()) {
        for (std::uint32_t k = 0; k < a.normals.size() && !found; ++k) {
            const NormalRecord &x = a.normals[k], &y = b.normals[k];
            Fields d;
            field(d, "Σ N_i", x.sum, y.sum);
            field(d, "N_v", x.N_v, y.N_v);
            field(d, "N_v / |N_v|", x.unit, y.unit);
            TraceDifference w;
            w.stage = CompareStage::VertexNormals;
            w.step = mesh_vertex(x.object, x.vertex);
            w.want_record = w.got_record = {RecordKind::Normals, k};
            note(w, d, [&] {
                const RecordRef r = find_step(a, *w.step);
                return r.kind == RecordKind::Vertices ? derive_vertex(a, r.index)
                                                      : std::vector<std::string>{};
            });
        }
    }
    if (found) return finish();
    // 2. The vertices and their lightings (Gouraud: I_1, I_2, I_3).
    if (a.vertices.size() != b.vertices.size())
        return count_difference(CompareStage::Vertices, "vertex records", a.vertices.size(),
                                b.vertices.size());
    for (std::uint32_t k = 0; k < a.vertices.size(); ++k) {
        const VertexRecord &x = a.vertices[k], &y = b.vertices[k];
        Fields d;
        field(d, "N", x.N, y.N);
        field(d, "x", x.x, y.x);
        field(d, "y", x.y, y.y);
        field(d, "I", x.I, y.I);
        field(d, "K_t", x.K_t, y.K_t);
        if (x.lighting != kNone && y.lighting != kNone) {
            const Fields l = lighting_fields(a, x.lighting, b, y.lighting);
            d.insert(d.begin(), l.begin(), l.end());
        }
        TraceDifference w;
        w.stage = CompareStage::Vertices;
        if (x.vertex == kNone)
            w.clip_vertex = k;
        else
            w.step = mesh_vertex(x.object, x.vertex);
        w.want_record = w.got_record = {RecordKind::Vertices, k};
        note(w, d, [&] { return derive_vertex(a, k); });
    }
    if (found) return finish();
    // 3. The triangles (flat: the face's lighting and I).
    if (a.triangles.size() != b.triangles.size())
        return count_difference(CompareStage::Triangles, "triangle records", a.triangles.size(),
                                b.triangles.size());
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &x = a.triangles[k], &y = b.triangles[k];
        Fields d;
        if (x.lighting != kNone && y.lighting != kNone)
            d = lighting_fields(a, x.lighting, b, y.lighting);
        field(d, "I (flat)", x.I_flat, y.I_flat);
        field(d, "outcome", x.outcome, y.outcome);
        field(d, "first row", x.first_y, y.first_y);
        field(d, "scanlines", x.scanline_count, y.scanline_count);
        TraceDifference w;
        w.stage = CompareStage::Triangles;
        w.step = w.triangle = mesh_triangle(a, k);
        w.want_record = w.got_record = {RecordKind::Triangles, k};
        note(w, d, [&] {
            return x.lighting == kNone ? std::vector<std::string>{}
                                       : derive_lighting(a, x.lighting, material_of(a, x.object));
        });
    }
    if (found) return finish();
    // 4. The scanlines, row by row within each triangle.
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &ta = a.triangles[k], &tb = b.triangles[k];
        for (std::uint32_t r = 0; r < std::min(ta.scanline_count, tb.scanline_count); ++r) {
            const std::uint32_t i = ta.first_scanline + r, j = tb.first_scanline + r;
            const ScanlineRecord &x = a.scanlines[i], &y = b.scanlines[j];
            Fields d;
            field(d, "w_1 of edge 1–2 (y_p − y_2)/(y_1 − y_2)", x.w_a1, y.w_a1);
            field(d, "w_2 of edge 1–2 (y_1 − y_p)/(y_1 − y_2)", x.w_a2, y.w_a2);
            field(d, "w_1 of edge 1–3 (y_p − y_3)/(y_1 − y_3)", x.w_b1, y.w_b1);
            field(d, "w_3 of edge 1–3 (y_1 − y_p)/(y_1 − y_3)", x.w_b3, y.w_b3);
            field(d, "x_a", x.x_a, y.x_a);
            field(d, "x_b", x.x_b, y.x_b);
            const bool phong = ta.shading == std::uint32_t(ShadingMode::Phong);
            field(d, phong ? "N_a" : "I_a", x.I_a, y.I_a);
            field(d, phong ? "N_b" : "I_b", x.I_b, y.I_b);
            field(d, "K_t at a", x.K_t_a, y.K_t_a);
            field(d, "K_t at b", x.K_t_b, y.K_t_b);
            TraceDifference w;
            w.stage = CompareStage::Scanlines;
            StepName n;
            n.kind = StepName::Kind::Scanline, n.object = ta.object, n.triangle = ta.triangle,
            n.y = x.y;
            w.step = n;
            w.triangle = mesh_triangle(a, k);
            w.y_p = y_p(x);
            w.half = x.half;
            w.want_record = {RecordKind::Scanlines, i};
            w.got_record = {RecordKind::Scanlines, j};
            note(w, d, [&] { return derive_scanline(a, i); });
        }
    }
    if (found) return finish();
    // 5. The pixels, column by column within each scanline (a span that ends one pixel
    // sooner because x_a moved in its last bits is not a difference), with Phong's lightings.
    for (std::uint32_t k = 0; k < a.triangles.size(); ++k) {
        const TriangleRecord &ta = a.triangles[k], &tb = b.triangles[k];
        for (std::uint32_t r = 0; r < std::min(ta.scanline_count, tb.scanline_count); ++r) {
            const ScanlineRecord& x = a.scanlines[ta.first_scanline + r];
            const ScanlineRecord& y = b.scanlines[tb.first_scanline + r];
            for (std::uint32_t p = 0; p < x.pixel_count; ++p) {
                const int column = x.first_x + int(p);
                const int q = column - y.first_x;
                if (q < 0 || q >= int(y.pixel_count)) continue;
                const std::uint32_t i = x.first_pixel + p, j = y.first_pixel + std::uint32_t(q);
                const PixelRecord &u = a.pixels[i], &v = b.pixels[j];
                Fields d;
                const PixelPlace pa = locate_pixel(a, i), pb = locate_pixel(b, j);
                if (pa.lighting != kNone && pb.lighting != kNone)
                    d = lighting_fields(a, pa.lighting, b, pb.lighting);
                field(d, "I_p", u.I_p, v.I_p);
                field(d, "z_p", u.z_p, v.z_p);
                if (pa.composite != kNone && pb.composite != kNone) {
                    field(d, "K_t", a.composites[pa.composite].K_t, b.composites[pb.composite].K_t);
                    field(d, "L_t", a.composites[pa.composite].L_t, b.composites[pb.composite].L_t);
                }
                TraceDifference w;
                w.stage = CompareStage::Pixels;
                StepName n;
                n.kind = StepName::Kind::Pixel, n.x = column, n.y = x.y;
                n.object = ta.object, n.triangle = ta.triangle;
                w.step = n;
                w.triangle = mesh_triangle(a, k);
                w.x_p = float(column) + 0.5f;
                w.y_p = y_p(x);
                w.half = x.half;
                w.want_record = {RecordKind::Pixels, i};
                w.got_record = {RecordKind::Pixels, j};
                note(w, d, [&] { return derive_pixel(a, i); });
            }
        }
    }
    if (found) return finish();
    return std::nullopt;
}

std::vector<std::uint8_t> differing_pixels(std::span<const glm::vec3> want,
                                           std::span<const glm::vec3> got) {
    if (want.size() != got.size()) return {};
    std::vector<std::uint8_t> mask(want.size(), 0);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = !values_agree(want[i], got[i]);
    return mask;
}

Image side_by_side(const Image& want, const Image& got, std::size_t* differing) {
    const int w = want.width, h = want.height;
    const int scale = std::max(1, (240 + h - 1) / std::max(h, 1));
    const int gap = 4, panel_w = w * scale;
    Image out;
    out.width = 3 * panel_w + 2 * gap;
    out.height = h * scale;
    out.color.assign(std::size_t(out.width) * std::size_t(out.height), glm::vec3(0.5f));
    out.depth.assign(out.color.size(), 0.0f);
    const bool same_size = got.color.size() == want.color.size();
    const std::vector<std::uint8_t> mask = differing_pixels(want.color, got.color);
    std::size_t count = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const glm::vec3 a = want.color[i];
            const glm::vec3 b = same_size ? got.color[i] : glm::vec3(0);
            const bool differs = !same_size || mask[i] != 0;
            count += differs;
            const glm::vec3 marked = differs ? glm::vec3(1.0f, 0.0f, 1.0f) : 0.35f * a;
            for (int dy = 0; dy < scale; ++dy) {
                for (int dx = 0; dx < scale; ++dx) {
                    const std::size_t row = std::size_t(y * scale + dy) * std::size_t(out.width);
                    const int column = x * scale + dx;
                    out.color[row + std::size_t(column)] = a;
                    out.color[row + std::size_t(panel_w + gap + column)] = b;
                    out.color[row + std::size_t(2 * (panel_w + gap) + column)] = marked;
                }
            }
        }
    }
    if (differing) *differing = count;
    return out;
}

}  // namespace shadelab
