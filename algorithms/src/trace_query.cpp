// Seeking in a trace by index arithmetic or a binary search, never a replay: a triangle's
// scanline at row y, the vertices' roles on a scanline, where a pixel record sits, and every
// pixel record at (x, y).
#include <algorithm>

#include "shadelab/trace.h"

namespace shadelab {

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

glm::vec3 written_colour(const Trace& t, std::uint32_t pixel) {
    const PixelRecord& p = t.pixels[pixel];
    if (p.flags & PixelTransparent) {
        // std::lower_bound, not std::ranges': the web build's libc++ 14 has no ranges
        // algorithms yet (docs/web.md).
        const auto it =
            std::lower_bound(t.composites.begin(), t.composites.end(), pixel,
                             [](const CompositeRecord& c, std::uint32_t v) { return c.pixel < v; });
        if (it != t.composites.end() && it->pixel == pixel) return it->L_t;
    }
    return p.I_p;
}

}  // namespace shadelab
