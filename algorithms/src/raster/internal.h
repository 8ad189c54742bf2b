// The rasterizer's shared internals: what its files hand each other. Private to
// algorithms/src/raster; the public interface is shadelab/raster.h.
//
//   frame.cpp         the camera as matrices, the scene's checks
//   shadow_maps.cpp   depth maps drawn from each shadow-casting light, and the shadow test
//   clipping.cpp      a triangle cut by the near plane and the guard band
//   scanline.cpp      the teaching path: objects, triangles, scanlines, pixels (flat,
//                     Gouraud, Phong), as the lecture's steps
//   phong_lanes.cpp   opaque Phong pixels lit 32 at a time (SIMD lanes)
//   ../raster.cpp     the entry points
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "../step_policy.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace shadelab::detail {

// Triangles reaching further than this beyond the image's edges (in pixels) are clipped to
// it first: float pixel coordinates stay exact enough, and nothing that could be visible is
// cut away. Scenes that stay within it (almost all) are never clipped here.
inline constexpr double kGuardBand = 16384.0;
// Opaque Phong pixels lit together, one array per component (phong_lanes.cpp).
inline constexpr int kLanes = 32;

inline bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// [SECTION] frame.cpp ------------------------------------------------------------------------

// The camera as matrices: world → clip → screen (pixels, y down, origin top-left).
struct Frame {
    glm::mat4 view_proj{1.0f};
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    bool orthographic = false;
    int width = 0, height = 0;
};
Frame make_frame(const Camera& camera, int width, int height);
// Throws InputError for what the rasterizer cannot draw (image size, lights, meshes).
void check_scene(const Scene& scene, int width, int height);

// [SECTION] shadow_maps.cpp ------------------------------------------------------------------
// Each shadow-casting light gets depth maps drawn from the light: one orthographic map for a
// directional light, a cube of six 90° maps for a point light. A map stores the linear depth
// along its view axis, d = −(view · P).z, of the nearest opaque surface per texel. Both are
// fitted to what the view sees: a directional map covers, across the light, only the part of
// the scene inside the view frustum (and in depth every caster); a map's resolution is such
// that one texel covers about one image pixel there, up to RenderOptions::shadow_map_size; a
// cube face that no visible point lies in is not drawn.

struct ShadowFace {
    glm::mat4 view{1.0f};
    glm::mat4 view_proj{1.0f};
    std::vector<float> depth;  // linear depth per texel, +inf where nothing; empty: not drawn
};

struct ShadowMap {
    bool active = false;
    bool cube = false;  // point light: faces +x −x +y −y +z −z; else faces[0] only
    bool orthographic = false;
    int size = 0;
    // The side of one texel in world units: at depth 1 for a cube face (it grows with the
    // depth, 2 d / size), everywhere for an orthographic map (its width / size).
    float texel = 0.0f;
    float normal_offset = 0.0f, depth_bias = 0.0f;  // in texels (RenderOptions)
    glm::vec3 position{0.0f};
    std::array<ShadowFace, 6> faces;
};
// The faces are drawn by up to `threads` threads, one face each at a time.
std::vector<ShadowMap> make_shadow_maps(const Scene& scene, const RenderOptions& options,
                                        const Frame& frame, int threads);

struct ShadowProbe {
    ShadowResult result = ShadowResult::NotTested;
    float depth = 0.0f, occluder = 0.0f;  // linear depths from the light, as compared
};

// The cube face whose axis is the major axis of d = P − lamp (+x −x +y −y +z −z).
inline std::size_t cube_face(glm::vec3 d) {
    const glm::vec3 a = glm::abs(d);
    return a.x >= a.y && a.x >= a.z ? (d.x >= 0 ? 0 : 1)
           : a.y >= a.z             ? (d.y >= 0 ? 2 : 3)
                                    : (d.z >= 0 ? 4 : 5);
}

// Is P, with unit normal N facing the light at cos θ = N·L > 0, hidden from the light?
// A map holds the depth at each texel's centre, and P's ray passes up to r = (√2/2) w from
// it (w: the texel's side at P); on P's own surface, tilted by θ, the depth there is nearer
// by up to r tan θ, so P would shadow itself (acne, worst at grazing light). The probe looks
// up Q = P + δ N instead (normal offset): Q is nearer the light than P by δ cos θ and across
// its ray by δ sin θ, so a plane point within r across Q's ray is nearer than Q only by
// (r − δ sin θ) tan θ − δ cos θ, which is <= 0 for δ >= r sin θ. δ = k_n w sin θ with
// k_n = 1.5 (against √2/2) leaves a margin for curved meshes and interpolated normals, and
// stays bounded at grazing light where a slope-scaled depth bias (tan θ) would not. A constant
// k_b w (k_b = 0.5) is taken off Q's depth for the rounding of the two rasterizations. Both
// scale with w, so they follow the map's resolution; shadow edges move by about a texel
// (peter-panning), tested. Asked per pixel in Phong shading: inline.
inline ShadowProbe probe_shadow(const ShadowMap& map, glm::vec3 P, glm::vec3 N, float cos_theta) {
    float w = map.texel;  // the texel's side at P
    if (map.cube) {
        const glm::vec3 a = glm::abs(P - map.position);
        w *= std::max(a.x, std::max(a.y, a.z));
    }
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    const glm::vec3 Q = P + (map.normal_offset * w * sin_theta) * N;
    const ShadowFace& face = map.faces[map.cube ? cube_face(Q - map.position) : 0];
    ShadowProbe probe;
    probe.depth = -(face.view * glm::vec4(Q, 1.0f)).z - map.depth_bias * w;
    const glm::vec4 c = face.view_proj * glm::vec4(Q, 1.0f);
    if (!(c.w > 0.0f) || face.depth.empty()) return {ShadowResult::OutsideMap, probe.depth, 0.0f};
    const float s = float(map.size);
    const float u = (c.x / c.w + 1.0f) * 0.5f * s;
    const float v = (1.0f - c.y / c.w) * 0.5f * s;
    if (!(u >= 0.0f && v >= 0.0f && u <= s && v <= s))
        return {ShadowResult::OutsideMap, probe.depth, 0.0f};
    const auto ui = std::min(std::size_t(u), std::size_t(map.size - 1));
    const auto vi = std::min(std::size_t(v), std::size_t(map.size - 1));
    probe.occluder = face.depth[vi * std::size_t(map.size) + ui];
    probe.result = probe.depth > probe.occluder ? ShadowResult::Blocked : ShadowResult::Lit;
    return probe;
}

// [SECTION] clipping.cpp ---------------------------------------------------------------------

// A vertex on its way to the screen, with everything that is interpolated across a triangle.
struct WorkVertex {
    glm::vec4 clip{0.0f};
    glm::vec3 P{0.0f}, N{0.0f}, I{0.0f};
    float K_t = 0.0f;
    std::uint32_t record = kNone;  // its VertexRecord when traced
    std::uint32_t key = 0;         // canonical order for clipping (mesh index, clip after)
    float x = 0.0f, y = 0.0f, z = 0.0f;
};

inline bool in_front(const WorkVertex& v) {  // of the near plane (clip z >= −w)
    return v.clip.z + v.clip.w >= 0.0f;
}
inline bool in_guard_band(const WorkVertex& v, float W, float H) {
    return v.x >= -kGuardBand && v.x <= W + kGuardBand && v.y >= -kGuardBand &&
           v.y <= H + kGuardBand;
}

// A callable passed by reference without allocating (clipping's callbacks).
template <class Signature>
class FunctionRef;
template <class R, class... A>
class FunctionRef<R(A...)> {
public:
    template <class F>
    FunctionRef(F& f)  // NOLINT: implicit, like a reference
        : object_(&f), call_([](void* o, A... a) -> R { return (*static_cast<F*>(o))(a...); }) {}
    R operator()(A... a) const { return call_(object_, a...); }

private:
    void* object_;
    R (*call_)(void*, A...);
};

// How a clip vertex came about, for its record: the edge's vertex records and the
// parameter t along it (in space for the near plane, in screen space for the guard band).
struct ClipOrigin {
    std::uint32_t from = kNone, to = kNone;
    float t = 0.0f;
};

// The part of a triangle in front of the near plane and inside the guard band, as a convex
// polygon of up to 8 vertices (count < 3: nothing left). `made` is told of every new vertex
// as it is made (the trace records it and names it in v.record; a near-plane vertex's screen
// position follows from `project`, which updates its record). Two triangles sharing an edge
// get the same bits for its new vertex, as each cut starts from an end both agree on (the
// near plane: the canonical first end; a guard line: the end nearer the line).
struct ClipPolygon {
    std::array<WorkVertex, 8> v;
    int count = 0;
};
ClipPolygon clip_triangle(const WorkVertex& a, const WorkVertex& b, const WorkVertex& c, float W,
                          float H, FunctionRef<void(WorkVertex&)> project,
                          FunctionRef<void(WorkVertex&, const ClipOrigin&)> made);

// [SECTION] the render's state (scanline.cpp, phong_lanes.cpp) ------------------------------

// Pixels of opaque Phong spans waiting to be lit together (phong_lanes.cpp).
struct PhongBatch {
    int count = 0;
    int recorded = 0;              // traced: lanes whose lighting is recorded
    std::size_t pixel[kLanes];     // index into Image::color
    std::uint32_t record[kLanes];  // traced: the lane's PixelRecord, or kNone
    float Nx[kLanes], Ny[kLanes], Nz[kLanes];
    float Px[kLanes], Py[kLanes], Pz[kLanes];
};

// The rows a drawing fills: all of them (one thread, or traced), or one band of rows of an
// untraced render on several threads, whose threads take the bands in turn as they finish the
// last (raster.cpp). Each band draws every triangle that reaches its rows, in the scene's
// order: each pixel sees the same writes in the same order as with one thread, so the image
// is the same bits. A band is a multiple of kMinBandRows rows, about a quarter of a thread's
// share of the image (band_rows): a triangle reaching two bands is set up in each, so bands
// of 16 rows made the head's frame on two threads a fifth slower than bands of 100.
inline constexpr int kMinBandRows = 8, kMaxBandRows = 128;
inline int band_rows(int height, int threads) {
    const int rows = (height / (4 * threads) + kMinBandRows - 1) / kMinBandRows * kMinBandRows;
    return std::clamp(rows, kMinBandRows, kMaxBandRows);
}
struct RowWindow {
    int first = 0, end = std::numeric_limits<int>::max();
};

// What the rasterizer knows of the object it draws.
struct ObjectContext {
    std::uint32_t object = 0;
    const Material* material = nullptr;
    ShadingMode mode = ShadingMode::Gouraud;
    bool transparent = false;
    bool traced = false;  // the sink records this object
};

// Flat shading's one lighting of a face: I = L_p' and K_t at its centroid, and its record.
struct FlatFace {
    glm::vec3 I{0.0f};
    float K_t = 0.0f;
    std::uint32_t lighting = kNone;
};

struct Context {
    const Scene& scene;
    const RenderOptions& options;
    Frame frame;
    const std::vector<ShadowMap>& shadow_maps;
    Image& image;
    RenderStats stats{};
    RowWindow rows{};
    TableSteps table{};  // the steps given in the options (TableSteps paths only)
    // Per light, the constant part of each lighting: L for a directional light.
    std::array<glm::vec3, kMaxLights> directional_L{};
    // Scratch reused by every lighting (no clearing of kMaxLights entries per pixel).
    std::array<LightSample, kMaxLights> samples{};
    std::array<ShadowProbe, kMaxLights> probes{};
    LocalModel model{};
    // Does lighting depend on the surface point P (a point light, a shadow map, a
    // perspective view vector)? If not, untraced Phong shading need not interpolate it.
    // (Traced, P is recorded, so it is always interpolated.)
    bool needs_surface_point = true;
    PhongBatch phong{};  // filled across spans and triangles of one object, lit when full
    // Rows are cleared to the background (and depth +inf) when first drawn into, so a row is
    // in the cache when its pixels are tested; clearing the whole 10 MB image first (at
    // 800 × 800) had it back from memory at every depth test. One flag per row; rows nothing
    // touched are cleared at the end (finish_rows). Each thread has its own flags: flags of
    // neighbouring bands in one cache line, written by two threads, made them a fifth slower.
    std::vector<std::uint8_t> row_cleared{};
};

// Clears row y of the image to the background and depth +inf, unless it was already.
inline void clear_row(Context& ctx, int y) {
    if (ctx.row_cleared[y]) return;
    ctx.row_cleared[y] = 1;
    const std::size_t row = std::size_t(y) * std::size_t(ctx.frame.width);
    // Four pixels (48 bytes) at a time, copied whole: filling 12-byte colours one by one
    // was a tenth of a Gouraud frame.
    const glm::vec3 bg = ctx.scene.background;
    const glm::vec3 four[4] = {bg, bg, bg, bg};
    glm::vec3* color = ctx.image.color.data() + row;
    const int width = ctx.frame.width;
    int x = 0;
    for (; x + 4 <= width; x += 4) std::memcpy(color + x, four, sizeof four);
    for (; x < width; ++x) color[x] = bg;
    std::fill_n(ctx.image.depth.data() + row, width, std::numeric_limits<float>::infinity());
}
// Clears the rows of the window that nothing was drawn into.
inline void finish_rows(Context& ctx) {
    const int end = std::min(ctx.rows.end, ctx.frame.height);
    for (int y = ctx.rows.first; y < end; ++y) clear_row(ctx, y);
}

// The steps a render runs with: the reference policy, or the table the options gave.
template <class Steps>
inline Steps steps_of(const Context& ctx) {
    if constexpr (Steps::kTable)
        return ctx.table;
    else
        return Steps{};
}

// L at surface point P with unit normal N for a point light at `position`: the unit vector
// towards it. A light exactly at the point (a lamp on a vertex) has no direction: it is
// taken as head-on, L = N, so that the point is lit fully and nothing becomes NaN.
inline glm::vec3 towards_point_light(glm::vec3 position, glm::vec3 P, glm::vec3 N) {
    const glm::vec3 d = position - P;
    return glm::dot(d, d) > 0.0f ? glm::normalize(d) : N;
}

// L, the shadow test and V at surface point P: the light samples of one lighting, filled
// into ctx.samples (and, traced, ctx.probes). Returns V.
template <bool Traced>
inline glm::vec3 sample_lights(Context& ctx, glm::vec3 P, glm::vec3 N) {
    const Scene& scene = ctx.scene;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        LightSample& s = ctx.samples[i];
        s.L = light.type == LightType::Directional ? ctx.directional_L[i]
                                                   : towards_point_light(light.position, P, N);
        s.L_p = light.L_p;
        s.in_shadow = false;
        if constexpr (Traced) ctx.probes[i] = ShadowProbe{};  // only the trace reads it
        // Only a point the light would reach needs the shadow test.
        const float cos_theta = glm::dot(N, s.L);
        if (ctx.shadow_maps[i].active && cos_theta > 0.0f) {
            ctx.probes[i] = probe_shadow(ctx.shadow_maps[i], P, N, cos_theta);
            s.in_shadow = ctx.probes[i].result == ShadowResult::Blocked;
        }
    }
    return ctx.frame.orthographic ? -ctx.frame.forward : glm::normalize(ctx.frame.eye - P);
}

// Draws one object of the scene (scanline.cpp), for each sink and step policy.
template <class Sink, class Steps>
void draw_object(Context& ctx, Sink& sink, std::uint32_t object);

// An untraced render on several threads does the geometry once (scanline.cpp,
// prepare_scene): every object's vertices lit and projected and its triangles set up (and
// clipped) in drawing order, on the calling thread, with the errors and counts of one thread.
// Then each band of rows draws the triangles that reach it (draw_band).
struct PreparedObject {
    ObjectContext oc;
    std::vector<WorkVertex> vertices;  // the mesh's, then those made by clipping
};
struct PreparedTriangle {
    std::uint32_t object = 0;  // in PreparedScene::objects
    std::uint32_t v[3] = {};   // in its vertices
    glm::vec3 face_N{0.0f};
    FlatFace flat;
};
struct PreparedScene {
    std::vector<PreparedObject> objects;
    std::vector<PreparedTriangle> triangles;  // in drawing order, every object's
    // The triangles reaching each band of `band_rows` rows: band b's are
    // band_triangles[band_start[b] … band_start[b + 1]), in drawing order.
    int band_rows = kMinBandRows;
    std::vector<std::uint32_t> band_start, band_triangles;
};
// The geometry, in `ctx.stats` (triangles, lightings of vertices and faces).
void prepare_scene(Context& ctx, const std::vector<std::uint32_t>& order, int band_rows,
                   PreparedScene& out);
// Band `band`'s rows (ctx.rows): its triangles scanned, its untouched rows cleared.
void draw_band(Context& ctx, const PreparedScene& scene, int band);

// Phong's opaque pixels lit in lanes (phong_lanes.cpp), reference steps only; their spans
// (phong_span in scanline.cpp) fill the batch.
template <class Sink>
void light_phong_batch(Context& ctx, Sink& sink, const Material& m);

}  // namespace shadelab::detail
