// The trace's index, seeking, validation and one-line summaries.
#include "shadelab/trace.h"

#include <algorithm>
#include <cstdio>

#include "shadelab/error.h"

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

std::optional<std::uint32_t> seek_scanline(const Trace& trace, std::uint32_t t, int y) {
    if (t >= trace.triangles.size()) return std::nullopt;
    const TriangleRecord& r = trace.triangles[t];
    // Scanlines of a triangle are consecutive rows (the two halves meet without a gap), but a
    // region filter may drop some: search the triangle's range by row.
    const auto first = trace.scanlines.begin() + r.first_scanline;
    const auto last = first + r.scanline_count;
    const auto it = std::lower_bound(first, last, y,
                                     [](const ScanlineRecord& s, int row) { return s.y < row; });
    if (it == last || it->y != y) return std::nullopt;
    return std::uint32_t(it - trace.scanlines.begin());
}

std::array<std::uint32_t, 3> scanline_roles(const Trace& trace, const ScanlineRecord& s) {
    const TriangleRecord& t = trace.triangles[s.triangle];
    return s.half == 0 ? std::array{t.top, t.mid, t.bottom} : std::array{t.bottom, t.mid, t.top};
}

PixelPlace locate_pixel(const Trace& trace, std::uint32_t pixel) {
    PixelPlace at;
    // Scanlines own consecutive runs of pixels in order: the last one starting at or before
    // `pixel` owns it (empty scanlines before it start at the same index and are skipped).
    const auto it = std::upper_bound(
        trace.scanlines.begin(), trace.scanlines.end(), pixel,
        [](std::uint32_t i, const ScanlineRecord& s) { return i < s.first_pixel; });
    if (it == trace.scanlines.begin() || pixel >= trace.pixels.size()) return at;
    const ScanlineRecord& s = *(it - 1);
    at.scanline = std::uint32_t(it - 1 - trace.scanlines.begin());
    at.x = int(s.first_x) + int(pixel - s.first_pixel);
    at.y = int(s.y);
    const std::uint32_t flags = trace.pixels[pixel].flags;
    if ((flags & PixelLit) && s.first_lighting != kNone) {
        std::uint32_t k = s.first_lighting;
        for (std::uint32_t i = s.first_pixel; i < pixel; ++i)
            k += (trace.pixels[i].flags & PixelLit) ? 1u : 0u;
        at.lighting = k;
    }
    if (flags & PixelTransparent) {
        const auto c =
            std::lower_bound(trace.composites.begin(), trace.composites.end(), pixel,
                             [](const CompositeRecord& r, std::uint32_t i) { return r.pixel < i; });
        if (c != trace.composites.end() && c->pixel == pixel)
            at.composite = std::uint32_t(c - trace.composites.begin());
    }
    return at;
}

PixelIndex make_pixel_index(const Trace& trace) {
    PixelIndex index;
    index.keys.reserve(trace.pixels.size());
    const std::uint64_t width = trace.header.width;
    for (const ScanlineRecord& s : trace.scanlines) {
        const std::uint64_t row = std::uint64_t(s.y) * width + s.first_x;
        for (std::uint32_t k = 0; k < s.pixel_count; ++k)
            index.keys.push_back(((row + k) << 32) | (s.first_pixel + k));
    }
    std::sort(index.keys.begin(), index.keys.end());
    return index;
}

std::vector<std::uint32_t> seek_pixel(const Trace& trace, const PixelIndex& index, int x, int y) {
    std::vector<std::uint32_t> out;
    if (x < 0 || y < 0 || std::uint32_t(x) >= trace.header.width ||
        std::uint32_t(y) >= trace.header.height)
        return out;
    const std::uint64_t key = (std::uint64_t(y) * trace.header.width + std::uint64_t(x)) << 32;
    for (auto it = std::lower_bound(index.keys.begin(), index.keys.end(), key);
         it != index.keys.end() && (*it >> 32) == (key >> 32); ++it)
        out.push_back(std::uint32_t(*it & 0xffffffffu));
    return out;
}

namespace {

void expect(bool ok, const std::string& place, const std::string& what) {
    if (!ok) throw InputError(ErrorCode::Corrupt, place, what);
}

bool in_range_or_none(std::uint32_t i, std::size_t n) {
    return i == kNone || i < n;
}

bool range_ok(std::uint64_t first, std::uint64_t count, std::size_t n) {
    return first <= n && count <= n - first;
}

}  // namespace

void validate_trace(const Trace& t, const std::string& place) {
    expect(t.header.width > 0 && t.header.height > 0 && t.header.width <= 65535 &&
               t.header.height <= 65535,
           place,
           "image size " + std::to_string(t.header.width) + "x" + std::to_string(t.header.height) +
               " is not 1..65535 per side");
    for (std::size_t i = 0; i < t.objects.size(); ++i) {
        const ObjectRecord& o = t.objects[i];
        const std::string at = place + ": objects[" + std::to_string(i) + "]";
        expect(range_ok(o.first_normal, o.normal_count, t.normals.size()), at,
               "normal range out of bounds");
        expect(range_ok(o.first_vertex, o.vertex_count, t.vertices.size()), at,
               "vertex range out of bounds");
        expect(range_ok(o.first_triangle, o.triangle_count, t.triangles.size()), at,
               "triangle range out of bounds");
        expect(o.shading <= 2, at, "shading mode " + std::to_string(o.shading) + " is unknown");
        expect(o.material < t.materials.size(), at, "material index out of bounds");
    }
    for (std::size_t i = 0; i < t.materials.size(); ++i) {
        const MaterialRecord& m = t.materials[i];
        expect(m.specular <= 1 && m.ambient <= 1 && m.transparent <= 1,
               place + ": materials[" + std::to_string(i) + "]",
               "unknown specular or ambient mode");
    }
    for (std::size_t i = 0; i < t.normals.size(); ++i)
        expect(range_ok(t.normals[i].first_contribution, t.normals[i].m, t.contributions.size()),
               place + ": normals[" + std::to_string(i) + "]", "contribution range out of bounds");
    expect(t.header.light_count <= kMaxLights, place,
           std::to_string(t.header.light_count) + " lights; at most " + std::to_string(kMaxLights) +
               " are supported");
    expect(t.lights.size() == t.header.light_count, place,
           std::to_string(t.lights.size()) + " light records for " +
               std::to_string(t.header.light_count) + " lights");
    for (std::size_t i = 0; i < t.lights.size(); ++i)
        expect(t.lights[i].type <= 1 && t.lights[i].shadows <= 1,
               place + ": lights[" + std::to_string(i) + "]", "unknown light type");
    // A clip vertex's depth: 0 for a mesh vertex, else 1 + the deeper of its edge's ends. A
    // triangle is cut by the near plane and then by at most 4 guard lines, each cutting edges
    // of the previous polygon, so a real trace never goes beyond 5; deeper chains are crafted
    // and would make every reader that follows them (vertex names) slow or deep.
    std::vector<std::uint8_t> clip_depth(t.vertices.size(), 0);
    for (std::size_t i = 0; i < t.vertices.size(); ++i) {
        const VertexRecord& v = t.vertices[i];
        const std::string at = place + ": vertices[" + std::to_string(i) + "]";
        expect(in_range_or_none(v.lighting, t.lightings.size()), at,
               "lighting index out of bounds");
        expect(in_range_or_none(v.clip_from, t.vertices.size()) &&
                   in_range_or_none(v.clip_to, t.vertices.size()),
               at, "clip edge out of bounds");
        // A clip vertex's edge ends are recorded before it, so following them always ends.
        if (v.vertex == kNone) {
            expect(v.clip_from < i && v.clip_to < i, at,
                   "a clip vertex whose edge ends are not earlier vertex records");
            clip_depth[i] =
                std::uint8_t(1 + std::max(clip_depth[v.clip_from], clip_depth[v.clip_to]));
            expect(clip_depth[i] <= kMaxClipDepth, at,
                   "a clip vertex made by more than " + std::to_string(kMaxClipDepth) +
                       " clips in a row (the near plane and 4 guard lines make at most 5)");
        }
    }
    expect(std::uint64_t(t.lightings.size()) * t.header.light_count == t.light_terms.size(),
           place + ": light_terms",
           std::to_string(t.light_terms.size()) + " records, expected " +
               std::to_string(t.header.light_count) + " for each of " +
               std::to_string(t.lightings.size()) + " lightings");
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
        const TriangleRecord& r = t.triangles[i];
        const std::string at = place + ": triangles[" + std::to_string(i) + "]";
        for (std::uint32_t v : {r.v[0], r.v[1], r.v[2], r.top, r.mid, r.bottom})
            expect(in_range_or_none(v, t.vertices.size()), at, "vertex index out of bounds");
        expect(in_range_or_none(r.lighting, t.lightings.size()), at,
               "lighting index out of bounds");
        expect(range_ok(r.first_scanline, r.scanline_count, t.scanlines.size()), at,
               "scanline range out of bounds");
        expect(r.outcome <= 3 && r.shading <= 2, at, "unknown outcome or shading mode");
    }
    // Scanlines own consecutive runs of pixels; every pixel belongs to one (locate_pixel).
    std::uint64_t next_pixel = 0, transparent = 0;
    for (std::size_t i = 0; i < t.scanlines.size(); ++i) {
        const ScanlineRecord& s = t.scanlines[i];
        const std::string at = place + ": scanlines[" + std::to_string(i) + "]";
        expect(s.triangle < t.triangles.size(), at, "triangle index out of bounds");
        const TriangleRecord& tri = t.triangles[s.triangle];
        expect(tri.top != kNone && tri.mid != kNone && tri.bottom != kNone, at,
               "its triangle has no sorted vertices");
        expect(s.half <= 1, at, "half " + std::to_string(s.half) + " is not 0 or 1");
        expect(s.first_pixel == next_pixel, at,
               "pixels start at " + std::to_string(s.first_pixel) + ", expected " +
                   std::to_string(next_pixel) + " (right after the previous scanline's)");
        expect(range_ok(s.first_pixel, s.pixel_count, t.pixels.size()), at,
               "pixel range out of bounds");
        expect(s.y < t.header.height, at, "row outside the image");
        expect(std::uint32_t(s.first_x) + s.pixel_count <= t.header.width, at,
               "pixels run past the image's right edge");
        next_pixel += s.pixel_count;
        std::uint64_t lit = 0;
        for (std::uint32_t k = s.first_pixel; k < s.first_pixel + s.pixel_count; ++k) {
            const std::uint32_t f = t.pixels[k].flags;
            expect((f & ~std::uint32_t(PixelKnownFlags)) == 0,
                   place + ": pixels[" + std::to_string(k) + "]",
                   "unknown flags " + std::to_string(f));
            lit += (f & PixelLit) ? 1 : 0;
            transparent += (f & PixelTransparent) ? 1 : 0;
        }
        if (s.first_lighting == kNone)
            expect(lit == 0, at, "lit pixels but no first_lighting");
        else
            expect(range_ok(s.first_lighting, lit, t.lightings.size()), at,
                   "lighting range out of bounds");
    }
    expect(next_pixel == t.pixels.size(), place + ": pixels",
           std::to_string(t.pixels.size() - next_pixel) + " records belong to no scanline");
    expect(transparent == t.composites.size(), place + ": composites",
           std::to_string(t.composites.size()) + " records for " + std::to_string(transparent) +
               " transparent pixels");
    for (std::size_t i = 0; i < t.composites.size(); ++i) {
        const CompositeRecord& c = t.composites[i];
        const std::string at = place + ": composites[" + std::to_string(i) + "]";
        expect(c.pixel < t.pixels.size() && (t.pixels[c.pixel].flags & PixelTransparent), at,
               "pixel " + std::to_string(c.pixel) + " is not a transparent pixel");
        expect(i == 0 || t.composites[i - 1].pixel < c.pixel, at, "out of pixel order");
    }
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

TraceRecorder::TraceRecorder(Trace& t, TraceOptions o) : trace(t), options(o) {}

void TraceRecorder::begin_render(const Scene& scene, int width, int height, ShadingMode shading) {
    // A recorder used for a second render starts with the budget unspent again.
    cut_ = false;
    object_lit_ = object_transparent_ = false;
    pending_lightings_ = 0;
    TraceHeader& h = trace.header;
    h.width = std::uint32_t(width);
    h.height = std::uint32_t(height);
    h.shading = std::uint32_t(shading);
    h.light_count = std::uint32_t(scene.lights.size());
    h.eye = scene.camera.eye;
    h.level = std::uint32_t(options.level);
    h.region[0] = options.region_x0;
    h.region[1] = options.region_y0;
    h.region[2] = options.region_x1;
    h.region[3] = options.region_y1;
    h.object_filter = options.object;
    h.triangle_filter = options.triangle;
    // A trace reused from a render with a larger budget gives its memory back first.
    if (capacity_bytes() > options.max_bytes) {
        Trace fresh;
        fresh.header = trace.header;
        trace = std::move(fresh);
    }
    // The materials and lights are always recorded (a few hundred bytes): the records refer
    // to them.
    trace.materials.reserve(scene.materials.size());
    trace.lights.reserve(scene.lights.size());
    for (const Material& m : scene.materials) trace.materials.push_back(to_record(m));
    for (const Light& l : scene.lights) trace.lights.push_back(to_record(l));
    // A full pixel-level trace holds about one pixel record per image pixel: reserving that
    // much up front saves the copies (and first touches) of growing by doubling. At most a
    // sixteenth of the budget, so that the other levels (a Phong pixel's lighting and light
    // terms are 9 times its size) have room to grow.
    if (options.level == TraceLevel::Pixels && trace.pixels.capacity() == 0) {
        const std::uint64_t used = capacity_bytes();
        const std::uint64_t share =
            used < options.max_bytes ? (options.max_bytes - used) / 16 / sizeof(PixelRecord) : 0;
        trace.pixels.reserve(std::size_t(
            std::min<std::uint64_t>(std::uint64_t(width) * std::uint64_t(height), share)));
    }
}

void TraceRecorder::end_render() {
    trace.header.truncated = full() ? 1u : 0u;
}

bool TraceRecorder::begin_object(std::uint32_t object, ShadingMode mode, std::uint32_t material) {
    object_record_ = kNone;
    if (!wants_object(object) || full() || !ensure(trace.objects, trace.objects.size() + 1))
        return false;
    object_lit_ = mode == ShadingMode::Phong;
    object_transparent_ =
        material < trace.materials.size() && trace.materials[material].transparent;
    object_record_ = std::uint32_t(trace.objects.size());
    ObjectRecord& r = trace.objects.emplace_back();
    r.object = object;
    r.shading = std::uint32_t(mode);
    r.material = material;
    r.first_normal = std::uint32_t(trace.normals.size());
    r.first_vertex = std::uint32_t(trace.vertices.size());
    r.first_triangle = std::uint32_t(trace.triangles.size());
    return true;
}

void TraceRecorder::end_object() {
    if (object_record_ == kNone) return;
    ObjectRecord& r = trace.objects[object_record_];
    r.vertex_count = std::uint32_t(trace.vertices.size()) - r.first_vertex;
    r.triangle_count = std::uint32_t(trace.triangles.size()) - r.first_triangle;
    object_record_ = kNone;
}

void TraceRecorder::normals(std::uint32_t object, const NormalAveraging& n) {
    if (object_record_ == kNone) return;
    // All of the object's normals or none (its normal_count stays 0).
    if (!ensure(trace.normals, trace.normals.size() + n.vertices.size()) ||
        !ensure(trace.contributions, trace.contributions.size() + n.contributions.size()))
        return;
    const auto base = std::uint32_t(trace.contributions.size());
    trace.contributions.insert(trace.contributions.end(), n.contributions.begin(),
                               n.contributions.end());
    for (const VertexNormalRecord& v : n.vertices) {
        trace.normals.push_back({object, v.vertex, base + v.first_contribution, v.m, v.sum,
                                 v.weight_sum, v.N_v, v.unit, std::uint32_t(v.outcome)});
    }
    trace.objects[object_record_].normal_count = std::uint32_t(n.vertices.size());
}

Slot<VertexRecord> TraceRecorder::vertex(std::uint32_t object) {
    if (object_record_ == kNone || !ensure(trace.vertices, trace.vertices.size() + 1)) return {};
    const auto index = std::uint32_t(trace.vertices.size());
    VertexRecord& r = trace.vertices.emplace_back();
    r.object = object;
    return {&r, index};
}

LightingSlot TraceRecorder::lighting(std::size_t count) {
    const std::size_t first = trace.lightings.size();
    const std::size_t lights = trace.header.light_count;
    // A lit pixel's lighting found its room when the pixel was recorded; a vertex's or a
    // face's may find none, and is then not recorded (its record says kNone).
    if (!ensure(trace.lightings, first + count) ||
        !ensure(trace.light_terms, (first + count) * lights))
        return {};
    trace.lightings.resize(first + count);
    trace.light_terms.resize((first + count) * lights);
    return {trace.lightings.data() + first, trace.light_terms.data() + first * lights,
            std::uint32_t(first)};
}

Slot<TriangleRecord> TraceRecorder::triangle(std::uint32_t object, std::uint32_t tri) {
    if (object_record_ == kNone || options.level < TraceLevel::Triangles ||
        !wants_triangle(object, tri) || full() ||
        !ensure(trace.triangles, trace.triangles.size() + 1))
        return {};
    const auto index = std::uint32_t(trace.triangles.size());
    TriangleRecord& r = trace.triangles.emplace_back();
    r.object = object;
    r.triangle = tri;
    r.first_scanline = std::uint32_t(trace.scanlines.size());
    return {&r, index};
}

Slot<TriangleRecord> TraceRecorder::triangle(std::uint32_t object, std::uint32_t tri, float x0,
                                             float y0, float x1, float y1) {
    if (!wants_box(x0, y0, x1, y1)) return {};
    return triangle(object, tri);
}

Slot<ScanlineRecord> TraceRecorder::scanline(Slot<TriangleRecord> t, int y) {
    if (!t || options.level < TraceLevel::Scanlines || !wants_scanline(y) || full() ||
        !ensure(trace.scanlines, trace.scanlines.size() + 1))
        return {};
    if (t->scanline_count == 0) t->first_y = y;
    ++t->scanline_count;
    const auto index = std::uint32_t(trace.scanlines.size());
    ScanlineRecord& r = trace.scanlines.emplace_back();
    r.triangle = t.index;
    r.y = std::uint16_t(y);
    r.first_pixel = std::uint32_t(trace.pixels.size());
    return {&r, index};
}

bool TraceRecorder::wants_object(std::uint32_t object) const {
    return options.object == kNone || options.object == object;
}
bool TraceRecorder::wants_triangle(std::uint32_t object, std::uint32_t triangle) const {
    return wants_object(object) && (options.triangle == kNone || options.triangle == triangle);
}
bool TraceRecorder::wants_box(float x0, float y0, float x1, float y1) const {
    // Pixel centres c + 0.5 in [x0, x1] touch the columns floor(x0 − 0.5) .. floor(x1 − 0.5).
    return x1 + 0.5f >= float(options.region_x0) && x0 - 0.5f < float(options.region_x1) &&
           y1 + 0.5f >= float(options.region_y0) && y0 - 0.5f < float(options.region_y1);
}
bool TraceRecorder::wants_scanline(int y) const {
    return options.level >= TraceLevel::Scanlines && y >= options.region_y0 &&
           y < options.region_y1;
}
bool TraceRecorder::full() const {
    const std::uint64_t pending =
        std::uint64_t(pending_lightings_) *
        (sizeof(LightingRecord) + trace.header.light_count * sizeof(LightTermRecord));
    return cut_ || trace.byte_size() + pending >= options.max_bytes;
}

template <class T, class A>
static std::uint64_t capacity_of(const std::vector<T, A>& v) {
    return std::uint64_t(v.capacity()) * sizeof(T);
}

std::uint64_t TraceRecorder::capacity_bytes() const {
    const Trace& t = trace;
    return sizeof(TraceHeader) + capacity_of(t.materials) + capacity_of(t.lights) +
           capacity_of(t.objects) + capacity_of(t.normals) + capacity_of(t.contributions) +
           capacity_of(t.vertices) + capacity_of(t.lightings) + capacity_of(t.light_terms) +
           capacity_of(t.triangles) + capacity_of(t.scanlines) + capacity_of(t.pixels) +
           capacity_of(t.composites);
}

template <class T, class A>
bool TraceRecorder::ensure(std::vector<T, A>& v, std::size_t need) {
    if (need <= v.capacity()) return true;
    if (cut_) return false;
    // While the vector moves, its old buffer and the new one are both held: the new one gets
    // what the budget leaves beside everything allocated now, the old buffer included.
    const std::uint64_t used = capacity_bytes();
    const std::uint64_t room =
        used < options.max_bytes ? (options.max_bytes - used) / sizeof(T) : 0;
    const std::uint64_t want = std::min<std::uint64_t>(
        std::max<std::uint64_t>({std::uint64_t(need), 2 * std::uint64_t(v.capacity()), 16}), room);
    if (want < need) {
        cut_ = true;
        return false;
    }
    v.reserve(std::size_t(want));
    return true;
}

bool TraceRecorder::grow_for_pixel() {
    Trace& t = trace;
    if (object_lit_) {
        const std::size_t lit = t.lightings.size() + std::size_t(pending_lightings_) + 1;
        if (!ensure(t.lightings, lit) || !ensure(t.light_terms, lit * t.header.light_count))
            return false;
    }
    if (object_transparent_ && !ensure(t.composites, t.composites.size() + 1)) return false;
    return ensure(t.pixels, t.pixels.size() + 1);
}

}  // namespace shadelab

namespace shadelab {

std::string to_string(const StepName& n) {
    const std::string of_object = " of object " + std::to_string(n.object);
    switch (n.kind) {
        case StepName::Kind::WholeObject:
            return "object " + std::to_string(n.object);
        case StepName::Kind::MeshVertex:
            return "vertex " + std::to_string(n.vertex) + of_object;
        case StepName::Kind::MeshTriangle:
            return "triangle " + std::to_string(n.triangle) + of_object;
        case StepName::Kind::Scanline:
            return "scanline y = " + std::to_string(n.y) + " of triangle " +
                   std::to_string(n.triangle) + of_object;
        case StepName::Kind::Pixel:
            return "pixel (" + std::to_string(n.x) + ", " + std::to_string(n.y) + ")";
    }
    return "?";
}

namespace {

// The indices as runs ("0..5, 7, 9..23"), or "none".
std::string runs_text(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    std::string out;
    for (std::size_t i = 0; i < v.size();) {
        std::size_t j = i;
        while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
        out += (out.empty() ? "" : ", ") + std::to_string(v[i]);
        if (j > i) out += ".." + std::to_string(v[j]);
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}

// Why a trace may lack a step: the filters it was recorded with.
std::string filters_text(const Trace& t) {
    const TraceHeader& h = t.header;
    std::string why;
    auto add = [&](const std::string& s) { why += (why.empty() ? " (recorded " : ", ") + s; };
    if (h.level < std::uint32_t(TraceLevel::Pixels))
        add("down to the " + std::string(to_string(TraceLevel(h.level))) + " level");
    if (h.region[0] > 0 || h.region[1] > 0 || h.region[2] < int(h.width) ||
        h.region[3] < int(h.height))
        add("in the region " + std::to_string(h.region[0]) + "," + std::to_string(h.region[1]) +
            " to " + std::to_string(h.region[2]) + "," + std::to_string(h.region[3]));
    if (h.object_filter != kNone) add("for object " + std::to_string(h.object_filter) + " only");
    if (h.triangle_filter != kNone)
        add("for triangle " + std::to_string(h.triangle_filter) + " only");
    if (h.truncated) add("and cut at its size limit");
    return why.empty() ? why : why + ")";
}

[[noreturn]] void missing(const Trace& t, const std::string& place, const StepName& n,
                          const std::string& why) {
    throw InputError(ErrorCode::BadReference, place,
                     to_string(n) + " is not in the trace; " + why + filters_text(t));
}

const ObjectRecord& find_object(const Trace& t, const StepName& n, const std::string& place) {
    std::vector<std::uint32_t> objects;
    for (const ObjectRecord& o : t.objects) {
        if (o.object == n.object) return o;
        objects.push_back(o.object);
    }
    missing(t, place, n, "it holds objects " + runs_text(objects));
}

}  // namespace

RecordRef find_step(const Trace& t, const StepName& n, const std::string& place) {
    using Kind = StepName::Kind;
    if (n.kind == Kind::Pixel) {
        if (n.x < 0 || n.y < 0 || std::uint32_t(n.x) >= t.header.width ||
            std::uint32_t(n.y) >= t.header.height)
            missing(t, place, n,
                    "it is outside the " + std::to_string(t.header.width) + "×" +
                        std::to_string(t.header.height) + " image");
        std::uint32_t last = kNone, decided = kNone;
        for (std::uint32_t s = 0; s < t.scanlines.size(); ++s) {
            const ScanlineRecord& sl = t.scanlines[s];
            if (sl.y != n.y || n.x < sl.first_x || n.x >= sl.first_x + sl.pixel_count) continue;
            last = sl.first_pixel + std::uint32_t(n.x - sl.first_x);
            if (t.pixels[last].flags & PixelDepthPass) decided = last;
        }
        if (last == kNone) missing(t, place, n, "no triangle drew there (or it was not traced)");
        return {RecordKind::Pixels, decided != kNone ? decided : last};
    }
    const ObjectRecord& o = find_object(t, n, place);
    if (n.kind == Kind::WholeObject)
        return {RecordKind::Objects, std::uint32_t(&o - t.objects.data())};
    if (n.kind == Kind::MeshVertex) {
        std::vector<std::uint32_t> held;
        for (std::uint32_t v = o.first_vertex; v < o.first_vertex + o.vertex_count; ++v) {
            const VertexRecord& r = t.vertices[v];
            if (r.vertex == kNone) continue;
            if (r.vertex == n.vertex) return {RecordKind::Vertices, v};
            held.push_back(r.vertex);
        }
        missing(t, place, n, "it holds vertices " + runs_text(held));
    }
    std::vector<std::uint32_t> held;
    std::uint32_t found = kNone;
    for (std::uint32_t k = o.first_triangle; k < o.first_triangle + o.triangle_count; ++k) {
        const TriangleRecord& r = t.triangles[k];
        if (r.triangle == n.triangle && found == kNone) found = k;
        held.push_back(r.triangle);
    }
    if (found == kNone) missing(t, place, n, "it holds triangles " + runs_text(held));
    if (n.kind == Kind::MeshTriangle) return {RecordKind::Triangles, found};
    // Scanline y of the triangle: in any of its parts (clipping may have cut it in several).
    std::vector<std::uint32_t> rows;
    for (std::uint32_t k = found; k < o.first_triangle + o.triangle_count; ++k) {
        const TriangleRecord& r = t.triangles[k];
        if (r.triangle != n.triangle) continue;
        if (const std::optional<std::uint32_t> s = seek_scanline(t, k, n.y))
            return {RecordKind::Scanlines, *s};
        for (std::uint32_t i = 0; i < r.scanline_count; ++i)
            rows.push_back(t.scanlines[r.first_scanline + i].y);
    }
    missing(t, place, n,
            rows.empty() ? std::string("the trace holds no scanline of that triangle")
                         : "it holds the triangle's rows " + runs_text(rows));
}

}  // namespace shadelab
