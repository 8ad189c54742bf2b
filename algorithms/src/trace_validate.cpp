// Validation of a trace read from outside: every cross-reference checked, the first bad one
// reported with its place (InputError, Corrupt).
#include <algorithm>

#include "shadelab/error.h"
#include "shadelab/trace.h"

namespace shadelab {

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

}  // namespace shadelab
