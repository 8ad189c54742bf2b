// The instrumented scanline rasterizer, SPEC §4.4: flat, Gouraud and Phong shading with a
// depth buffer, clipping (near plane, guard band), shadow maps and transparency, recording
// into a sink.
// The per-step arithmetic is in plain functions (below) that the rasterizer calls, so an
// exercise can put a student's version beside them and compare.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab {

// --- The lecture's per-step formulas (SPEC §4.4.2 step 3) ---------------------------------

// The two weights of linear interpolation along edge 1–2 at scanline y_p:
//   w_1 = (y_p − y_2)/(y_1 − y_2),  w_2 = (y_1 − y_p)/(y_1 − y_2).
// Symmetric in the edge's ends (swapping 1 and 2 swaps w_1 and w_2 bit for bit), which is
// what makes a shared edge cross every scanline at the same x from both triangles.
struct EdgeWeights {
    float w_1, w_2;
};
inline EdgeWeights edge_weights(float y_1, float y_2, float y_p) {
    return {(y_p - y_2) / (y_1 - y_2), (y_1 - y_p) / (y_1 - y_2)};
}
// I_a = I_1 w_1 + I_2 w_2 (and x_a, z_a, N_a with the same weights).
template <class T>
inline T interpolate_edge(T v_1, T v_2, EdgeWeights w) {
    return v_1 * w.w_1 + v_2 * w.w_2;
}
// The span weights at x_p: (x_b − x_p)/(x_b − x_a) for I_a and (x_p − x_a)/(x_b − x_a) for I_b.
// The division by x_b − x_a is done once per scanline: `inv_dx` = 1/(x_b − x_a).
struct SpanWeights {
    float w_a, w_b;
};
inline float span_inverse(float x_a, float x_b) {
    return 1.0f / (x_b - x_a);
}
inline SpanWeights span_weights(float x_a, float x_b, float inv_dx, float x_p) {
    return {(x_b - x_p) * inv_dx, (x_p - x_a) * inv_dx};
}
inline SpanWeights span_weights(float x_a, float x_b, float x_p) {
    return span_weights(x_a, x_b, span_inverse(x_a, x_b), x_p);
}
// I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a).
template <class T>
inline T interpolate_span(T I_a, T I_b, SpanWeights w) {
    return I_a * w.w_a + I_b * w.w_b;
}

// The first and one-past-last pixel index whose centre c + 0.5 lies in [lo, hi): the
// top-left fill rule at pixel centres (a centre on a top or left edge is inside).
struct PixelRange {
    int first, end;
};
PixelRange pixel_centres_in(float lo, float hi, int limit);

// --- Rendering ------------------------------------------------------------------------------

struct RenderOptions {
    int width = 0, height = 0;            // 0: the scene's image size
    std::optional<ShadingMode> shading;   // overrides the scene's and objects' modes
    bool shadows = true;                  // false: ignore every light's shadows flag
    int shadow_map_size = 1024;           // texels per side of a directional light's map;
                                          // a point light's six cube faces get half each
    float shadow_bias = 0.01f;            // self-shadowing margin: a fraction of the depth
                                          // (point lights) or of the scene radius (directional)
    std::function<void(float)> progress;  // called with 0..1 as objects are drawn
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
};

// Draws the scene. Throws InputError for a scene that cannot be drawn (non-finite
// coordinates or projections, bad camera, more than kMaxLights lights, image size out of range).
// The traced and the untraced call write bit-identical images.
RenderStats render(const Scene& scene, const RenderOptions& options, Image& image);
RenderStats render(const Scene& scene, const RenderOptions& options, Image& image,
                   TraceRecorder& recorder);

// Clamps to [0, 1] and quantises to 8-bit RGB (no gamma: the lecture's values as they are).
std::vector<std::uint8_t> to_rgb8(const Image& image);

}  // namespace shadelab
