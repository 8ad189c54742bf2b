// The recording sink (TraceRecorder): the rasterizer's hooks append records to a Trace as
// TraceOptions filter them (level, region, object, triangle), within a budget of bytes.
#include <algorithm>

#include "shadelab/trace.h"

namespace shadelab {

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
