// The trace's records: their sizes (the file format's), conversion to and from the scene's
// and the lighting's types, the trace's size and clearing, and one-line summaries.
#include "shadelab/trace.h"

#include <cstdio>

namespace shadelab {

// The binary trace file stores these records as they are: their sizes are part of the format
// (docs/trace-format.md), and a change here must bump its version.
static_assert(kPlainRecord<ObjectRecord> && sizeof(ObjectRecord) == 36);
static_assert(kPlainRecord<NormalRecord> && sizeof(NormalRecord) == 60);
static_assert(kPlainRecord<NormalContribution> && sizeof(NormalContribution) == 20);
static_assert(kPlainRecord<VertexRecord> && sizeof(VertexRecord) == 76);
static_assert(kPlainRecord<LightingRecord> && sizeof(LightingRecord) == 92);
static_assert(kPlainRecord<LightTermRecord> && sizeof(LightTermRecord) == 84);
static_assert(kPlainRecord<LightRecord> && sizeof(LightRecord) == 44);
static_assert(kPlainRecord<TriangleRecord> && sizeof(TriangleRecord) == 76);
static_assert(kPlainRecord<ScanlineRecord> && sizeof(ScanlineRecord) == 84);
static_assert(kPlainRecord<PixelRecord> && sizeof(PixelRecord) == 20);
static_assert(kPlainRecord<CompositeRecord> && sizeof(CompositeRecord) == 32);
static_assert(kPlainRecord<TraceHeader> && sizeof(TraceHeader) == 60);
static_assert(kPlainRecord<MaterialRecord> && sizeof(MaterialRecord) == 68);

MaterialRecord to_record(const Material& m) {
    return {m.K_d,
            m.K_r,
            std::uint32_t(m.specular),
            m.n,
            std::uint32_t(m.ambient),
            m.ambient_fraction,
            m.ambient_constant,
            m.transparent ? 1u : 0u,
            m.K_0,
            m.K_1,
            m.p};
}

Material from_record(const MaterialRecord& r) {
    Material m;
    m.K_d = r.K_d;
    m.K_r = r.K_r;
    m.specular = r.specular == 1 ? SpecularModel::Schlick : SpecularModel::Constant;
    m.n = r.n;
    m.ambient = r.ambient == 1 ? AmbientMode::Constant : AmbientMode::Fraction;
    m.ambient_fraction = r.ambient_fraction;
    m.ambient_constant = r.ambient_constant;
    m.transparent = r.transparent != 0;
    m.K_0 = r.K_0;
    m.K_1 = r.K_1;
    m.p = r.p;
    return m;
}

LightRecord to_record(const Light& l) {
    return {std::uint32_t(l.type), l.position, l.direction, l.L_p, l.shadows ? 1u : 0u};
}

void fill_record(const LocalModel& m, glm::vec3 P, LightingRecord& out) {
    out.P = P;
    out.N = m.N;
    out.V = m.V;
    out.L_d = m.L_d;
    out.L_r = m.L_r;
    out.L_c = m.L_c;
    out.L_surface = m.L_surface;
    out.cos_beta = m.cos_beta;
    out.K_t = m.K_t;
}

void fill_record(const LightTerms& t, ShadowResult shadow, float shadow_depth, float occluder_depth,
                 LightTermRecord& out) {
    out.L = t.L;
    out.R = t.R;
    out.cos_theta = t.cos_theta;
    out.cos_alpha = t.cos_alpha;
    out.cos_n_alpha = t.cos_n_alpha;
    out.K_r = t.K_r;
    out.L_d = t.L_d;
    out.L_r = t.L_r;
    out.shadow = std::uint32_t(shadow);
    out.shadow_depth = shadow_depth;
    out.occluder_depth = occluder_depth;
}

LightTerms from_record(const LightTermRecord& r, glm::vec3 L_p) {
    LightTerms t;
    t.L = r.L;
    t.R = r.R;
    t.L_p = L_p;
    t.cos_theta = r.cos_theta;
    t.cos_alpha = r.cos_alpha;
    t.cos_n_alpha = r.cos_n_alpha;
    t.K_r = r.K_r;
    t.L_d = r.L_d;
    t.L_r = r.L_r;
    t.in_shadow = ShadowResult(r.shadow) == ShadowResult::Blocked;
    return t;
}

std::string_view to_string(TraceLevel l) {
    switch (l) {
        case TraceLevel::Objects:
            return "objects";
        case TraceLevel::Triangles:
            return "triangles";
        case TraceLevel::Scanlines:
            return "scanlines";
        case TraceLevel::Pixels:
            return "pixels";
    }
    return "?";
}

template <class T, class A>
static std::uint64_t bytes(const std::vector<T, A>& v) {
    return std::uint64_t(v.size()) * sizeof(T);
}

std::uint64_t Trace::byte_size() const {
    return sizeof(TraceHeader) + bytes(materials) + bytes(lights) + bytes(objects) +
           bytes(normals) + bytes(contributions) + bytes(vertices) + bytes(lightings) +
           bytes(light_terms) + bytes(triangles) + bytes(scanlines) + bytes(pixels) +
           bytes(composites);
}

void Trace::clear() {
    header = TraceHeader{};
    materials.clear();
    lights.clear();
    objects.clear();
    normals.clear();
    contributions.clear();
    vertices.clear();
    lightings.clear();
    light_terms.clear();
    triangles.clear();
    scanlines.clear();
    pixels.clear();
    composites.clear();
}

std::string to_string(const ScanlineRecord& s) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "scanline{tri %u half %u y_p %.3f x_a %.4f x_b %.4f I_a %.4f I_b %.4f "
                  "pixels %u}",
                  s.triangle, unsigned(s.half), double(y_p(s)), double(s.x_a), double(s.x_b),
                  double(s.I_a.r), double(s.I_b.r), unsigned(s.pixel_count));
    return buf;
}

std::string to_string(const Trace& trace, std::uint32_t pixel) {
    const PixelRecord& p = trace.pixels[pixel];
    const PixelPlace at = locate_pixel(trace, pixel);
    char buf[192];
    std::snprintf(buf, sizeof buf,
                  "pixel{scanline %u (%d, %d) flags %u z_p %.5f I_p (%.4f, %.4f, %.4f)}",
                  at.scanline, at.x, at.y, p.flags, double(p.z_p), double(p.I_p.r), double(p.I_p.g),
                  double(p.I_p.b));
    return buf;
}

}  // namespace shadelab
