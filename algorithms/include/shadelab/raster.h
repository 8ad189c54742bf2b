// The instrumented scanline rasterizer, docs/lecture.md §4.4: flat, Gouraud and Phong shading
// with a depth buffer, clipping (near plane, guard band), shadow maps and transparency,
// recording every step into a trace. The per-step formulas are in steps.h; another table of
// them can be given in the options. Its files: docs/architecture.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/scene.h"
#include "shadelab/steps.h"
#include "shadelab/trace.h"

namespace shadelab {

// The first and one-past-last pixel index whose centre c + 0.5 lies in [lo, hi): the
// top-left fill rule at pixel centres (a centre on a top or left edge is inside).
struct PixelRange {
    int first, end;
};
// ceil(v) as an int, clamped to [0, limit] (NaN: 0), by integer steps on the same float.
// Without SSE4.1 (the x86-64 baseline) std::ceil is a library call; taken twice per scanline
// it was a twelfth of a Gouraud frame. For v in (−1, limit), int(v) truncates towards zero,
// and is ceil(v) unless it fell below v.
inline int clamped_ceil(float v, int limit) {
    if (!(v > -1.0f)) return 0;           // ceil(v) <= −1, or NaN (a step table's x_a may be)
    if (v >= float(limit)) return limit;  // ceil(v) >= limit
    const int t = int(v);
    return float(t) < v ? t + 1 : t;
}
// Centre c + 0.5 >= lo  <=>  c >= lo − 0.5; centre < hi  <=>  c < hi − 0.5.
inline PixelRange pixel_centres_in(float lo, float hi, int limit) {
    const int first = clamped_ceil(lo - 0.5f, limit);
    const int end = clamped_ceil(hi - 0.5f, limit);
    return {first, end > first ? end : first};
}

// --- Rendering ------------------------------------------------------------------------------

// The most threads a render takes, whatever RenderOptions::threads asks.
inline constexpr int kMaxRenderThreads = 64;

// A directional light's shadow map has this many texels per side at the most and least.
inline constexpr int kMinShadowMapSize = 16;
inline constexpr int kMaxShadowMapSize = 8192;

struct RenderOptions {
    int width = 0, height = 0;           // 0: the scene's image size
    std::optional<ShadingMode> shading;  // overrides the scene's and objects' modes
    bool shadows = true;                 // false: ignore every light's shadows flag
    // Shadow maps are fitted to what the view sees (docs/rendering.md, "Shadows"): a map's
    // texels are sized so that one covers about one pixel of the image where the view looks,
    // up to this many per side (a directional map, and each of a point light's cube faces).
    int shadow_map_size = 1024;
    // Self-shadowing margins, both in texels of the map at the point (so they follow the
    // map's resolution): the depth compared is that of P moved along its normal N by
    // shadow_normal_offset · texel · sin θ, less shadow_bias · texel.
    float shadow_bias = 0.5f;
    float shadow_normal_offset = 1.5f;
    // Threads of an untraced render with the reference steps (0: one per core). The geometry
    // is done once, shared, then the threads take bands of rows in turn; the image is the same
    // bits with any number. Traced renders, renders with a step table and renders with more
    // triangles than a quarter of their pixels (where the geometry is the work) take one.
    int threads = 1;
    // Called with 0..1 as objects (one thread) or bands of rows (several) are drawn, from the
    // calling thread, last with 1.
    std::function<void(float)> progress;
    // The per-step formulas; null: the reference ones, on the fast path. Given, the render
    // takes the plain per-pixel path and calls the table at every step (steps.h).
    const StepFunctions* steps = nullptr;
};

struct Image {
    int width = 0, height = 0;
    std::vector<glm::vec3> color;  // linear RGB, unclamped, row-major from the top-left
    std::vector<float> depth;      // NDC z of the nearest opaque surface, +inf where none
};

// Counts of the work done, for `shadelab bench` and the lessons ("Phong lights every pixel").
struct RenderStats {
    std::uint64_t triangles_in = 0, triangles_drawn = 0, triangles_skipped = 0;
    std::uint64_t clipped = 0;  // triangles cut by the near plane or the guard band and drawn
    std::uint64_t scanlines = 0;
    std::uint64_t pixels_tested = 0, pixels_written = 0;
    std::uint64_t lighting_evaluations = 0;
    int threads = 1;  // the threads that drew the rows (RenderOptions::threads)
};

// Draws the scene. Throws InputError for a scene that cannot be drawn (non-finite
// coordinates or projections, bad camera, more than kMaxLights lights, image size out of range).
// The traced and the untraced call write bit-identical images.
RenderStats render(const Scene& scene, const RenderOptions& options, Image& image);
RenderStats render(const Scene& scene, const RenderOptions& options, Image& image,
                   TraceRecorder& recorder);

// Clamps to [0, 1] and quantises to 8-bit RGB (no gamma: the lecture's values as they are).
std::vector<std::uint8_t> to_rgb8(const Image& image);
// One channel as to_rgb8 writes it: clamped to [0, 1], scaled to 255 and rounded.
inline std::uint8_t to_byte(float v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace shadelab
