// The instrumented scanline rasterizer, SPEC §4.4. One template, two instantiations: with
// NoTrace every `if constexpr (Sink::enabled)` block vanishes and the loop is the bare
// algorithm; with TraceRecorder the same arithmetic runs and its values are stored.
//
// Index: [SECTION] set-up  [SECTION] shadow maps  [SECTION] lighting  [SECTION] triangles
//        [SECTION] Phong spans  [SECTION] scanlines  [SECTION] objects  [SECTION] entry points
#include "shadelab/raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "shadelab/error.h"
#include "shadelab/normals.h"

namespace shadelab {

PixelRange pixel_centres_in(float lo, float hi, int limit) {
    // Centre c + 0.5 >= lo  <=>  c >= lo − 0.5; centre < hi  <=>  c < hi − 0.5.
    const float first = std::ceil(lo - 0.5f);
    const float end = std::ceil(hi - 0.5f);
    const int f = first < 0.0f ? 0 : (first > float(limit) ? limit : int(first));
    const int e = end < 0.0f ? 0 : (end > float(limit) ? limit : int(end));
    return {f, std::max(f, e)};
}

std::vector<std::uint8_t> to_rgb8(const Image& image) {
    std::vector<std::uint8_t> out(image.color.size() * 3);
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float v = std::clamp(image.color[i][c], 0.0f, 1.0f);  // NaN never reaches here
            out[3 * i + c] = std::uint8_t(std::lround(v * 255.0f));
        }
    }
    return out;
}

namespace {

// [SECTION] set-up ---------------------------------------------------------------------------

constexpr int kMaxImageSide = 8192;  // as the scene format (1 GB of colour and depth at most)
// Triangles reaching further than this beyond the image's edges (in pixels) are clipped to
// it first: float pixel coordinates stay exact enough, and nothing that could be visible is
// cut away. Scenes that stay within it (almost all) are never clipped here.
constexpr double kGuardBand = 16384.0;

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The camera as matrices: world → clip → screen (pixels, y down, origin top-left).
struct Frame {
    glm::mat4 view_proj{1.0f};
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    bool orthographic = false;
    int width = 0, height = 0;
};

Frame make_frame(const Camera& c, int width, int height) {
    const glm::vec3 dir = c.target - c.eye;
    if (!finite(c.eye) || !finite(c.target) || !finite(c.up) || glm::length(dir) == 0.0f)
        throw InputError(ErrorCode::OutOfRange, "camera",
                         "eye and target must be finite and distinct");
    if (glm::length(glm::cross(dir, c.up)) <= 1e-6f * glm::length(dir) * glm::length(c.up))
        throw InputError(ErrorCode::OutOfRange, "camera/up",
                         "must not be parallel to the view direction");
    if (!(c.near > 0.0f) || !(c.far > c.near) || !std::isfinite(c.far))
        throw InputError(ErrorCode::OutOfRange, "camera", "expected 0 < near < far");
    Frame f;
    f.eye = c.eye;
    f.forward = glm::normalize(dir);
    f.orthographic = c.projection == Projection::Orthographic;
    f.width = width;
    f.height = height;
    const float aspect = float(width) / float(height);
    glm::mat4 proj;
    if (f.orthographic) {
        if (!(c.ortho_height > 0.0f))
            throw InputError(ErrorCode::OutOfRange, "camera/ortho_height", "expected > 0");
        const float h = c.ortho_height / 2.0f;
        proj = glm::ortho(-h * aspect, h * aspect, -h, h, c.near, c.far);
    } else {
        if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
            throw InputError(ErrorCode::OutOfRange, "camera/fov_y_degrees",
                             "expected 0 < fov < 180");
        proj = glm::perspective(glm::radians(c.fov_y_degrees), aspect, c.near, c.far);
    }
    f.view_proj = proj * glm::lookAt(c.eye, c.target, c.up);
    return f;
}

void check_scene(const Scene& scene, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw InputError(ErrorCode::LimitExceeded, "image",
                         "size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
    if (scene.lights.size() > kMaxLights)
        throw InputError(ErrorCode::LimitExceeded, "lights",
                         std::to_string(scene.lights.size()) + " lights; at most " +
                             std::to_string(kMaxLights) + " are supported");
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const bool bad_dir = l.type == LightType::Directional && glm::length(l.direction) == 0.0f;
        if (!finite(l.position) || !finite(l.direction) || !finite(l.L_p) || bad_dir)
            throw InputError(ErrorCode::OutOfRange, "lights/" + std::to_string(i),
                             "position, direction and L_p must be finite (direction non-zero)");
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const std::string place = "objects/" + std::to_string(i) + " (" + o.name + ")";
        if (o.material >= scene.materials.size())
            throw InputError(ErrorCode::BadReference, place,
                             "material " + std::to_string(o.material) + " does not exist");
        validate_mesh(o.mesh, place);
    }
}

// [SECTION] shadow maps ----------------------------------------------------------------------
// Each shadow-casting light gets depth maps drawn from the light: one orthographic map over
// the scene's bounding sphere for a directional light, a cube of six 90° maps for a point
// light (so a lamp inside the scene sees every direction). A map stores the linear depth
// along its view axis, d = −(view · P).z, of the nearest opaque surface per texel.

struct ShadowFace {
    glm::mat4 view{1.0f};
    glm::mat4 view_proj{1.0f};
    std::vector<float> depth;  // linear depth per texel, +inf where nothing
};

struct ShadowMap {
    bool active = false;
    bool cube = false;  // point light: faces +x −x +y −y +z −z; else faces[0] only
    bool orthographic = false;
    int size = 0;
    float radius = 1.0f;  // the scene's bounding radius (scales the directional bias)
    glm::vec3 position{0.0f};
    std::array<ShadowFace, 6> faces;
};

// Rasterizes one triangle into a face, keeping the nearest depth per texel. Orthographic
// depth is affine in screen space; perspective depth is not, but 1/d is: interpolate that.
void draw_shadow_triangle(ShadowFace& face, int size, bool orthographic, glm::vec3 a, glm::vec3 b,
                          glm::vec3 c) {
    std::array<glm::vec3, 3> v = {a, b, c};
    if (!orthographic)
        for (glm::vec3& p : v) p.z = 1.0f / p.z;
    std::sort(v.begin(), v.end(),
              [](glm::vec3 p, glm::vec3 q) { return p.y < q.y || (p.y == q.y && p.x < q.x); });
    const glm::vec3 T = v[0], M = v[1], B = v[2];
    for (int half = 0; half < 2; ++half) {
        const glm::vec3 one = half == 0 ? T : B, two = M, three = half == 0 ? B : T;
        const PixelRange rows =
            half == 0 ? pixel_centres_in(T.y, M.y, size) : pixel_centres_in(M.y, B.y, size);
        for (int y = rows.first; y < rows.end; ++y) {
            const float y_p = float(y) + 0.5f;
            const EdgeWeights wa = edge_weights(one.y, two.y, y_p);
            const EdgeWeights wb = edge_weights(one.y, three.y, y_p);
            const float x_a = interpolate_edge(one.x, two.x, wa);
            const float x_b = interpolate_edge(one.x, three.x, wb);
            const float q_a = interpolate_edge(one.z, two.z, wa);
            const float q_b = interpolate_edge(one.z, three.z, wb);
            const PixelRange cols = pixel_centres_in(std::min(x_a, x_b), std::max(x_a, x_b), size);
            float* row = face.depth.data() + std::size_t(y) * std::size_t(size);
            const float inv_dx = span_inverse(x_a, x_b);
            for (int x = cols.first; x < cols.end; ++x) {
                const float q =
                    interpolate_span(q_a, q_b, span_weights(x_a, x_b, inv_dx, float(x) + 0.5f));
                row[x] = std::min(row[x], orthographic ? q : 1.0f / q);
            }
        }
    }
}

void draw_shadow_face(const Scene& scene, ShadowFace& face, int size, bool orthographic) {
    face.depth.assign(std::size_t(size) * std::size_t(size),
                      std::numeric_limits<float>::infinity());
    const float s = float(size);
    std::vector<glm::vec3> projected;
    std::vector<char> ok;
    for (const Object& o : scene.objects) {
        if (scene.materials[o.material].transparent) continue;  // glass casts no shadow
        projected.resize(o.mesh.positions.size());
        ok.resize(o.mesh.positions.size());
        for (std::size_t k = 0; k < projected.size(); ++k) {
            const glm::vec4 c = face.view_proj * glm::vec4(o.mesh.positions[k], 1.0f);
            const float d = -(face.view * glm::vec4(o.mesh.positions[k], 1.0f)).z;
            ok[k] = c.w > 0.0f && d > 0.0f;
            projected[k] = {(c.x / c.w + 1.0f) * 0.5f * s, (1.0f - c.y / c.w) * 0.5f * s, d};
        }
        for (const Triangle& t : o.mesh.triangles) {
            // A triangle reaching behind the light is left out of this face: the other faces
            // of the cube see it (a directional map encloses the whole scene).
            if (ok[t[0]] && ok[t[1]] && ok[t[2]])
                draw_shadow_triangle(face, size, orthographic, projected[t[0]], projected[t[1]],
                                     projected[t[2]]);
        }
    }
}

std::vector<ShadowMap> make_shadow_maps(const Scene& scene, const RenderOptions& options) {
    std::vector<ShadowMap> maps(scene.lights.size());
    if (!options.shadows) return maps;
    // The bounding sphere of everything that casts shadows (opaque objects).
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const Object& o : scene.objects) {
        if (scene.materials[o.material].transparent) continue;
        for (glm::vec3 p : o.mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            any = true;
        }
    }
    if (!any) return maps;
    const glm::vec3 centre = (lo + hi) / 2.0f;
    const float radius = std::max(glm::length(hi - lo) / 2.0f, 1e-3f);
    const int size = std::clamp(options.shadow_map_size, 16, 8192);

    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.shadows) continue;
        ShadowMap& map = maps[i];
        map.active = true;
        map.size = size;
        map.radius = radius;
        if (light.type == LightType::Directional) {
            const glm::vec3 d = glm::normalize(light.direction);
            const glm::vec3 eye = centre - d * (2.0f * radius);
            const glm::vec3 up = std::abs(d.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            ShadowFace& face = map.faces[0];
            face.view = glm::lookAt(eye, centre, up);
            face.view_proj =
                glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f) *
                face.view;
            map.orthographic = true;
            draw_shadow_face(scene, face, size, true);
            continue;
        }
        // A point light: six 90° faces round the lamp, reaching to the far side of the scene,
        // each half the side of a directional map (together 1.5 times its texels).
        map.cube = true;
        map.size = std::max(size / 2, 16);
        map.position = light.position;
        const float far = glm::length(centre - light.position) + radius * 1.01f;
        const float near = std::max(far * 1e-4f, 1e-4f);
        const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, near, far);
        const glm::vec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                  {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
        for (int f = 0; f < 6; ++f) {
            ShadowFace& face = map.faces[std::size_t(f)];
            face.view = glm::lookAt(light.position, light.position + axes[f], ups[f]);
            face.view_proj = proj * face.view;
            draw_shadow_face(scene, face, map.size, false);
        }
    }
    return maps;
}

struct ShadowProbe {
    ShadowResult result = ShadowResult::NotTested;
    float depth = 0.0f, occluder = 0.0f;  // linear depths from the light
};

// Is P hidden from the light? The bias keeps a surface from shadowing itself: relative to
// the depth for a point light, to the scene's size for a directional one.
ShadowProbe probe_shadow(const ShadowMap& map, glm::vec3 P, float bias) {
    std::size_t f = 0;
    if (map.cube) {  // the face of the cube whose axis is the major axis of P − lamp
        const glm::vec3 d = P - map.position;
        const glm::vec3 a = glm::abs(d);
        f = a.x >= a.y && a.x >= a.z ? (d.x >= 0 ? 0 : 1)
            : a.y >= a.z             ? (d.y >= 0 ? 2 : 3)
                                     : (d.z >= 0 ? 4 : 5);
    }
    const ShadowFace& face = map.faces[f];
    const glm::vec4 c = face.view_proj * glm::vec4(P, 1.0f);
    ShadowProbe probe;
    probe.depth = -(face.view * glm::vec4(P, 1.0f)).z;
    if (!(c.w > 0.0f)) return {ShadowResult::OutsideMap, probe.depth, 0.0f};
    const float s = float(map.size);
    const float u = (c.x / c.w + 1.0f) * 0.5f * s;
    const float v = (1.0f - c.y / c.w) * 0.5f * s;
    if (!(u >= 0.0f && v >= 0.0f && u <= s && v <= s))
        return {ShadowResult::OutsideMap, probe.depth, 0.0f};
    const auto ui = std::min(std::size_t(u), std::size_t(map.size - 1));
    const auto vi = std::min(std::size_t(v), std::size_t(map.size - 1));
    probe.occluder = face.depth[vi * std::size_t(map.size) + ui];
    const float margin = bias * (map.orthographic ? map.radius : probe.depth);
    probe.result =
        probe.depth - margin > probe.occluder ? ShadowResult::Blocked : ShadowResult::Lit;
    return probe;
}

// [SECTION] lighting -------------------------------------------------------------------------

// Pixels of opaque Phong spans waiting to be lit together (see phong_span).
constexpr int kLanes = 32;
struct PhongBatch {
    int count = 0;
    int recorded = 0;              // traced: lanes whose lighting is recorded
    std::size_t pixel[kLanes];     // index into Image::color
    std::uint32_t record[kLanes];  // traced: the lane's PixelRecord, or kNone
    float Nx[kLanes], Ny[kLanes], Nz[kLanes];
    float Px[kLanes], Py[kLanes], Pz[kLanes];
};

struct Context {
    const Scene& scene;
    const RenderOptions& options;
    Frame frame;
    std::vector<ShadowMap> shadow_maps;
    Image& image;
    RenderStats stats;
    // Per light, the constant part of each lighting: L for a directional light.
    std::array<glm::vec3, kMaxLights> directional_L{};
    // Scratch reused by every lighting (no clearing of kMaxLights entries per pixel).
    std::array<LightSample, kMaxLights> samples{};
    std::array<ShadowProbe, kMaxLights> probes{};
    LocalModel model;
    // Does lighting depend on the surface point P (a point light, a shadow map, a
    // perspective view vector)? If not, untraced Phong shading need not interpolate it.
    // (Traced, P is recorded, so it is always interpolated.)
    bool needs_surface_point = true;
    PhongBatch phong;  // filled across spans and triangles of one object, lit when full
};

// The local model at world point P with unit normal N: the light and view vectors are taken
// at P (SPEC conventions), and each shadow-casting light's map is probed at P. Recorded, it
// keeps every term; untraced, it computes the same two results by the same steps.
template <class Sink>
[[gnu::flatten]] SurfaceLight light_point(Context& ctx, Sink& sink, const Material& material,
                                          glm::vec3 P, glm::vec3 N, std::uint32_t* record) {
    const Scene& scene = ctx.scene;
    auto& samples = ctx.samples;
    auto& probes = ctx.probes;
    const std::size_t n = scene.lights.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Light& light = scene.lights[i];
        LightSample& s = samples[i];
        s.L = light.type == LightType::Directional ? ctx.directional_L[i]
                                                   : glm::normalize(light.position - P);
        s.L_p = light.L_p;
        s.in_shadow = false;
        if constexpr (Sink::enabled) probes[i] = ShadowProbe{};  // only the trace reads it
        // Only a point the light would reach needs the shadow test.
        if (ctx.shadow_maps[i].active && glm::dot(N, s.L) > 0.0f) {
            probes[i] = probe_shadow(ctx.shadow_maps[i], P, ctx.options.shadow_bias);
            s.in_shadow = probes[i].result == ShadowResult::Blocked;
        }
    }
    const glm::vec3 V =
        ctx.frame.orthographic ? -ctx.frame.forward : glm::normalize(ctx.frame.eye - P);
    ++ctx.stats.lighting_evaluations;
    const std::span<const LightSample> lights{samples.data(), n};
    if constexpr (!Sink::enabled) {
        return evaluate_surface_light(material, N, V, lights);
    } else {
        LocalModel& m = ctx.model;
        evaluate_local_model(material, N, V, lights, glm::vec3(0.0f), m);
        if (record) {
            // Gouraud vertices, flat faces and transparent Phong pixels (opaque Phong pixels
            // are recorded by their lanes, light_phong_batch). Filled in place.
            Trace& tr = sink.trace;
            *record = std::uint32_t(tr.lightings.size());
            fill_record(m, P, tr.lightings.emplace_back());
            for (std::size_t i = 0; i < n; ++i)
                fill_record(m.lights[i], probes[i].result, probes[i].depth, probes[i].occluder,
                            tr.light_terms.emplace_back());
        }
        return {m.L_surface, m.K_t};
    }
}

// [SECTION] triangles ------------------------------------------------------------------------

// A vertex on its way to the screen, with everything that is interpolated across a triangle.
struct WorkVertex {
    glm::vec4 clip{0.0f};
    glm::vec3 P{0.0f}, N{0.0f}, I{0.0f};
    float K_t = 0.0f;
    std::uint32_t record = kNone;  // its VertexRecord when traced
    std::uint32_t key = 0;         // canonical order for clipping (mesh index, clip after)
    float x = 0.0f, y = 0.0f, z = 0.0f;
};

// The point where edge a–b crosses the near plane (clip z = −w), always interpolated from
// the vertex with the smaller key so both triangles sharing the edge get the same bits.
WorkVertex clip_edge(const WorkVertex& a0, const WorkVertex& b0, float& t_out) {
    const bool swap = b0.key < a0.key;
    const WorkVertex& a = swap ? b0 : a0;
    const WorkVertex& b = swap ? a0 : b0;
    const float da = a.clip.z + a.clip.w, db = b.clip.z + b.clip.w;
    const float t = da / (da - db);
    WorkVertex v;
    v.clip = a.clip + t * (b.clip - a.clip);
    v.P = a.P + t * (b.P - a.P);
    v.N = a.N + t * (b.N - a.N);
    v.I = a.I + t * (b.I - a.I);
    v.K_t = a.K_t + t * (b.K_t - a.K_t);
    v.key = kNone;
    t_out = swap ? 1.0f - t : t;
    return v;
}

// Guard-band clipping, in screen space: the polygon left after the near clip is cut by the
// four lines x = −G, x = W + G, y = −G, y = H + G. A new vertex takes every attribute at the
// screen-space parameter s of its edge, which is how the scanlines interpolate them anyway,
// so the visible pixels keep the values the unclipped triangle would give. Coordinates are
// computed in double from the clip coordinates; an edge is always cut from its canonical
// first end (lower key, then lower x, y), so two triangles sharing it get the same bits.
struct GuardVertex {
    WorkVertex v;
    double x = 0.0, y = 0.0;                 // screen position, pixels
    std::uint32_t from = kNone, to = kNone;  // a new vertex: its edge's records, and s
    float s = 0.0f;
    bool made = false;
};

bool before(const GuardVertex& a, const GuardVertex& b) {
    if (a.v.key != b.v.key) return a.v.key < b.v.key;
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// Clips `in` (n vertices) to one guard line: keeps coordinate `axis` (0 x, 1 y) on the side
// `sign` · (c − limit) <= 0. Returns the vertex count of `out`.
int clip_to_line(const GuardVertex* in, int n, GuardVertex* out, int axis, double limit,
                 double sign) {
    int m = 0;
    auto coord = [axis](const GuardVertex& g) { return axis == 0 ? g.x : g.y; };
    auto side = [&](const GuardVertex& g) { return sign * (coord(g) - limit); };  // <= 0: in
    for (int k = 0; k < n; ++k) {
        const GuardVertex& a0 = in[k];
        const GuardVertex& b0 = in[(k + 1) % n];
        const double da = side(a0), db = side(b0);
        if (da <= 0.0) out[m++] = a0;
        // Cut only an edge whose ends lie strictly on opposite sides: an end on the line is
        // kept as it is, and no second vertex is made in its place.
        if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) continue;
        const bool swap = before(b0, a0);
        const GuardVertex& a = swap ? b0 : a0;
        const GuardVertex& b = swap ? a0 : b0;
        const double s = (limit - coord(a)) / (coord(b) - coord(a));
        const float t = float(s);
        GuardVertex g;
        g.v = a.v;
        g.v.P = a.v.P + t * (b.v.P - a.v.P);
        g.v.N = a.v.N + t * (b.v.N - a.v.N);
        g.v.I = a.v.I + t * (b.v.I - a.v.I);
        g.v.K_t = a.v.K_t + t * (b.v.K_t - a.v.K_t);
        g.v.z = a.v.z + t * (b.v.z - a.v.z);
        g.v.key = kNone;
        g.v.record = kNone;
        g.x = axis == 0 ? limit : a.x + s * (b.x - a.x);
        g.y = axis == 1 ? limit : a.y + s * (b.y - a.y);
        g.v.x = float(g.x);
        g.v.y = float(g.y);
        g.from = a.v.record;
        g.to = b.v.record;
        g.s = t;
        g.made = true;
        out[m++] = g;
    }
    return m;
}

struct ObjectContext {
    std::uint32_t object = 0;
    const Material* material = nullptr;
    ShadingMode mode = ShadingMode::Gouraud;
    bool transparent = false;
    bool traced = false;  // the sink wants this object
};

// Flat shading's one lighting of a face: I = L_p' and K_t at its centroid, and its record.
struct FlatFace {
    glm::vec3 I{0.0f};
    float K_t = 0.0f;
    std::uint32_t lighting = kNone;
};

template <ShadingMode Mode, bool Transparent, class Sink>
void scan_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, const WorkVertex* wv[3],
                   glm::vec3 face_N, const FlatFace& flat, std::uint32_t triangle_record);

// Sets up one screen triangle: sorts its vertices, skips it when it has no area, and scans.
template <class Sink>
void draw_screen_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, std::uint32_t tri,
                          std::uint32_t clip_part, const WorkVertex* wv[3], glm::vec3 face_N,
                          const FlatFace& flat) {
    // Twice the signed screen area; zero means every pixel centre misses it.
    const float area2 = (wv[1]->x - wv[0]->x) * (wv[2]->y - wv[0]->y) -
                        (wv[2]->x - wv[0]->x) * (wv[1]->y - wv[0]->y);
    std::uint32_t record = kNone;
    if constexpr (Sink::enabled) {
        if (oc.traced && sink.options.level >= TraceLevel::Triangles &&
            sink.wants_triangle(oc.object, tri) && !sink.full() &&
            sink.wants_box(std::min({wv[0]->x, wv[1]->x, wv[2]->x}),
                           std::min({wv[0]->y, wv[1]->y, wv[2]->y}),
                           std::max({wv[0]->x, wv[1]->x, wv[2]->x}),
                           std::max({wv[0]->y, wv[1]->y, wv[2]->y}))) {
            Trace& tr = sink.trace;
            record = std::uint32_t(tr.triangles.size());
            TriangleRecord r;
            r.object = oc.object;
            r.triangle = tri;
            r.clip_part = clip_part;
            r.shading = std::uint32_t(oc.mode);
            r.outcome =
                std::uint32_t(area2 == 0.0f ? TriangleOutcome::ZeroArea : TriangleOutcome::Drawn);
            for (int k = 0; k < 3; ++k) r.v[k] = wv[k]->record;
            r.lighting = flat.lighting;
            r.I_flat = flat.I;
            r.transparent = oc.transparent;
            r.first_scanline = std::uint32_t(tr.scanlines.size());
            tr.triangles.push_back(r);
        }
    }
    if (area2 == 0.0f) {
        ++ctx.stats.triangles_skipped;
        return;
    }
    ++ctx.stats.triangles_drawn;
    switch (oc.mode) {
        case ShadingMode::Flat:
            oc.transparent
                ? scan_triangle<ShadingMode::Flat, true>(ctx, sink, oc, wv, face_N, flat, record)
                : scan_triangle<ShadingMode::Flat, false>(ctx, sink, oc, wv, face_N, flat, record);
            break;
        case ShadingMode::Gouraud:
            oc.transparent
                ? scan_triangle<ShadingMode::Gouraud, true>(ctx, sink, oc, wv, face_N, flat, record)
                : scan_triangle<ShadingMode::Gouraud, false>(ctx, sink, oc, wv, face_N, flat,
                                                             record);
            break;
        case ShadingMode::Phong:
            oc.transparent
                ? scan_triangle<ShadingMode::Phong, true>(ctx, sink, oc, wv, face_N, flat, record)
                : scan_triangle<ShadingMode::Phong, false>(ctx, sink, oc, wv, face_N, flat, record);
            break;
    }
}

// [SECTION] Phong spans ----------------------------------------------------------------------
// The opaque Phong pixel loop, lighting the pixels that pass the depth test kLanes (32) at a
// time with one array per component, so the compiler can use SIMD lanes. Every lane runs
// the operations of evaluate_local_model (lighting.cpp) in the same order — dot products
// as glm sums them, std::max, cos^n α by squaring — so each pixel gets the same bits as the
// plain function would give it; the test "Phong lanes record what evaluate_local_model
// computes" holds the two to that, term by term. Traced, each recorded lane's terms go
// straight into its LightingRecord and LightTermRecords.

// Per lane and light, the steps of light_terms: cos^n α as used (0 when cos α <= 0 or the
// light is behind), and K_r of channel c. Shared by the lighting loop and the trace's.
inline float lane_cos_n_alpha(float cos_theta, float cos_alpha, float power) {
    const float spec = cos_alpha > 0.0f ? power : 0.0f;
    return cos_theta > 0.0f ? spec : 0.0f;
}
// Schlick's (1 − cos θ)^5, then K_r of channel c (constant, or Schlick's K_r(θ)).
inline float lane_schlick(float cos_theta) {
    const float s = 1.0f - glm::clamp(cos_theta, 0.0f, 1.0f);
    return s * s * s * s * s;
}
inline float lane_K_r(float K_r0, bool schlick, float c5) {
    return schlick ? K_r0 + (1.0f - K_r0) * c5 : K_r0;
}

template <class Sink>
void light_phong_batch(Context& ctx, Sink& sink, const Material& m) {
    PhongBatch& b = ctx.phong;
    const int n = b.count;
    for (int k = n; k < kLanes; ++k) {  // idle lanes repeat lane 0 (never written back)
        b.Nx[k] = b.Nx[0], b.Ny[k] = b.Ny[0], b.Nz[k] = b.Nz[0];
        b.Px[k] = b.Px[0], b.Py[k] = b.Py[0], b.Pz[k] = b.Pz[0];
    }
    // V: towards the viewer, at each pixel's surface point (orthographic: one direction).
    float Vx[kLanes], Vy[kLanes], Vz[kLanes];
    for (int k = 0; k < kLanes; ++k) {
        glm::vec3 V = -ctx.frame.forward;
        if (!ctx.frame.orthographic)
            V = glm::normalize(ctx.frame.eye - glm::vec3(b.Px[k], b.Py[k], b.Pz[k]));
        Vx[k] = V.x, Vy[k] = V.y, Vz[k] = V.z;
    }
    // Per light and lane: L, the shadow test, cos θ, cos α and the power of cos α.
    const std::size_t light_count = ctx.scene.lights.size();
    struct Lanes {  // no initialisers: filled lane by lane, for the lights there are
        float Lx[kLanes], Ly[kLanes], Lz[kLanes];
        bool shadow[kLanes];
        ShadowResult result[kLanes];  // the shadow test as the trace records it
        float depth[kLanes], occluder[kLanes];
        float cos_theta[kLanes], cos_alpha[kLanes], power[kLanes];
    };
    std::array<Lanes, kMaxLights> lanes;
    float Ld[3][kLanes] = {}, Lr[3][kLanes] = {};
    const bool whole_n = m.n >= 0.0f && m.n <= 128.0f && m.n == std::floor(m.n);
    const bool schlick = m.specular == SpecularModel::Schlick;
    for (std::size_t i = 0; i < light_count; ++i) {
        const Light& light = ctx.scene.lights[i];
        const glm::vec3 L_p = light.L_p;
        Lanes& l = lanes[i];
        for (int k = 0; k < kLanes; ++k) {
            glm::vec3 L = ctx.directional_L[i];
            if (light.type != LightType::Directional)
                L = glm::normalize(light.position - glm::vec3(b.Px[k], b.Py[k], b.Pz[k]));
            l.Lx[k] = L.x, l.Ly[k] = L.y, l.Lz[k] = L.z;
            l.shadow[k] = false;
            if constexpr (Sink::enabled) {
                l.result[k] = ShadowResult::NotTested;
                l.depth[k] = l.occluder[k] = 0.0f;
            }
        }
        if (ctx.shadow_maps[i].active) {
            for (int k = 0; k < n; ++k) {
                const glm::vec3 N(b.Nx[k], b.Ny[k], b.Nz[k]), L(l.Lx[k], l.Ly[k], l.Lz[k]);
                if (glm::dot(N, L) > 0.0f) {
                    const ShadowProbe p = probe_shadow(
                        ctx.shadow_maps[i], {b.Px[k], b.Py[k], b.Pz[k]}, ctx.options.shadow_bias);
                    l.shadow[k] = p.result == ShadowResult::Blocked;
                    if constexpr (Sink::enabled)
                        l.result[k] = p.result, l.depth[k] = p.depth, l.occluder[k] = p.occluder;
                }
            }
        }
        for (int k = 0; k < kLanes; ++k) {
            // cos θ = N·L, R = 2(N·L)N − L, cos α = R·V.
            l.cos_theta[k] = b.Nx[k] * l.Lx[k] + b.Ny[k] * l.Ly[k] + b.Nz[k] * l.Lz[k];
            const float twice = 2.0f * l.cos_theta[k];
            const float Rx = twice * b.Nx[k] - l.Lx[k], Ry = twice * b.Ny[k] - l.Ly[k],
                        Rz = twice * b.Nz[k] - l.Lz[k];
            l.cos_alpha[k] = Rx * Vx[k] + Ry * Vy[k] + Rz * Vz[k];
        }
        // cos^n α (0 when cos α <= 0), as specular_power computes it.
        if (whole_n) {
            float base[kLanes];
            for (int k = 0; k < kLanes; ++k) l.power[k] = 1.0f, base[k] = l.cos_alpha[k];
            for (auto e = unsigned(m.n); e; e >>= 1) {
                if (e & 1u)
                    for (int k = 0; k < kLanes; ++k) l.power[k] *= base[k];
                for (int k = 0; k < kLanes; ++k) base[k] *= base[k];
            }
        } else {
            for (int k = 0; k < kLanes; ++k) l.power[k] = std::pow(l.cos_alpha[k], m.n);
        }
        // Per lane the factors of L_d and L_r, then per channel the sums: loops over the
        // lanes alone, so each is one run of SIMD operations.
        float lambert[kLanes], cos_n[kLanes], c5[kLanes];
        for (int k = 0; k < kLanes; ++k) {
            cos_n[k] = lane_cos_n_alpha(l.cos_theta[k], l.cos_alpha[k], l.power[k]);
            lambert[k] = std::max(l.cos_theta[k], 0.0f);
            c5[k] = schlick ? lane_schlick(l.cos_theta[k]) : 0.0f;
        }
        const float K_d_L_p[3] = {m.K_d.x * L_p.x, m.K_d.y * L_p.y, m.K_d.z * L_p.z};
        const float K_r0[3] = {m.K_r.x, m.K_r.y, m.K_r.z}, L_pc[3] = {L_p.x, L_p.y, L_p.z};
        for (int c = 0; c < 3; ++c) {
            for (int k = 0; k < kLanes; ++k) {
                // (K_d · L_p) · cos θ and (K_r · L_p) · cos^n α, grouped as glm does.
                const float d = K_d_L_p[c] * lambert[k];
                const float K_r = lane_K_r(K_r0[c], schlick, c5[k]);
                const float r = K_r * L_pc[c] * cos_n[k];
                Ld[c][k] += l.shadow[k] ? 0.0f : d;
                Lr[c][k] += l.shadow[k] ? 0.0f : r;
            }
        }
    }
    // Traced: the recorded lanes' records, appended in lane order. Grown once and filled
    // field by field in place (a record built aside and copied in stalls on every copy).
    [[maybe_unused]] LightingRecord* lighting = nullptr;
    [[maybe_unused]] LightTermRecord* term = nullptr;
    if constexpr (Sink::enabled) {
        Trace& tr = sink.trace;
        const std::size_t first = tr.lightings.size();
        tr.lightings.resize(first + std::size_t(b.recorded));
        tr.light_terms.resize((first + std::size_t(b.recorded)) * light_count);
        lighting = tr.lightings.data() + first;
        term = tr.light_terms.data() + first * light_count;
    }
    // L_c and L_p' = L_d + L_r + L_c, written back for the lanes in use.
    for (int k = 0; k < n; ++k) {
        const glm::vec3 L_d(Ld[0][k], Ld[1][k], Ld[2][k]), L_r(Lr[0][k], Lr[1][k], Lr[2][k]);
        const glm::vec3 L_c = ambient_term(m, L_d, L_r);
        const glm::vec3 L_surface = L_d + L_r + L_c;
        ctx.image.color[b.pixel[k]] = L_surface;
        if constexpr (Sink::enabled) {
            if (b.record[k] == kNone) continue;
            // The lighting, then the steps of light_terms for each light once more, kept
            // term by term (the loops above stay free of stores the lanes do not need).
            Trace& tr = sink.trace;
            const glm::vec3 N(b.Nx[k], b.Ny[k], b.Nz[k]), V(Vx[k], Vy[k], Vz[k]);
            LightingRecord& r = *lighting++;
            r.P = {b.Px[k], b.Py[k], b.Pz[k]};
            r.N = N;
            r.V = V;
            r.L_d = L_d;
            r.L_r = L_r;
            r.L_c = L_c;
            r.L_surface = L_surface;
            r.cos_beta = std::min(std::abs(glm::dot(N, V)), 1.0f);
            r.K_t = 0.0f;
            for (std::size_t i = 0; i < light_count; ++i) {
                const Lanes& l = lanes[i];
                const glm::vec3 L(l.Lx[k], l.Ly[k], l.Lz[k]), L_p = ctx.scene.lights[i].L_p;
                const float cos_theta = l.cos_theta[k];
                const float c5 = schlick ? lane_schlick(cos_theta) : 0.0f;
                LightTermRecord& t = *term++;
                t.L = L;
                t.R = 2.0f * cos_theta * N - L;
                t.cos_theta = cos_theta;
                t.cos_alpha = l.cos_alpha[k];
                t.K_r = {lane_K_r(m.K_r.x, schlick, c5), lane_K_r(m.K_r.y, schlick, c5),
                         lane_K_r(m.K_r.z, schlick, c5)};
                // A shadowed light adds nothing: cos^n α, L_d and L_r are 0, as in light_terms.
                const bool lit = !l.shadow[k];
                t.cos_n_alpha =
                    lit ? lane_cos_n_alpha(cos_theta, l.cos_alpha[k], l.power[k]) : 0.0f;
                t.L_d = lit ? m.K_d * L_p * std::max(cos_theta, 0.0f) : glm::vec3(0.0f);
                t.L_r = lit ? t.K_r * L_p * t.cos_n_alpha : glm::vec3(0.0f);
                t.shadow = std::uint32_t(l.result[k]);
                t.shadow_depth = l.depth[k];
                t.occluder_depth = l.occluder[k];
            }
            tr.pixels[b.record[k]].I_p = L_surface;
        }
    }
    ctx.stats.lighting_evaluations += std::uint64_t(n);
    ctx.stats.pixels_written += std::uint64_t(n);
    b.count = 0;
    b.recorded = 0;
}

// One span of an opaque Phong triangle: the depth test and N_p (and P_p) per pixel as in
// scan_triangle; the visible pixels join the batch, which is lit whenever it is full and at
// the end of the object. Lanes are written back in the order they joined, so a nearer
// surface joining later still writes last: the image is as if lit one by one. Traced, every
// pixel of the span in the region gets its record now and its I_p when its batch is lit.
template <class Sink>
void phong_span(Context& ctx, Sink& sink, const Material& m, int y, PixelRange cols, float x_a,
                float x_b, float z_a, float z_b, glm::vec3 N_a, glm::vec3 N_b, glm::vec3 P_a,
                glm::vec3 P_b, glm::vec3 face_N, [[maybe_unused]] std::uint32_t scan_record) {
    PhongBatch& b = ctx.phong;
    const std::size_t row = std::size_t(y) * std::size_t(ctx.frame.width);
    float* depth_row = ctx.image.depth.data() + row;
    const float inv_dx = span_inverse(x_a, x_b);
    for (int x = cols.first; x < cols.end; ++x) {
        const SpanWeights w = span_weights(x_a, x_b, inv_dx, float(x) + 0.5f);
        const float z_p = interpolate_span(z_a, z_b, w);
        const bool beyond_far = z_p > 1.0f;
        const bool pass = !beyond_far && z_p < depth_row[x];
        [[maybe_unused]] std::uint32_t record = kNone;
        if constexpr (Sink::enabled) {
            if (scan_record != kNone && sink.wants_pixel(x, y)) {
                Trace& tr = sink.trace;
                ScanlineRecord& sl = tr.scanlines[scan_record];
                if (sl.pixel_count == 0) sl.first_x = std::uint16_t(x);  // region's edge
                ++sl.pixel_count;
                record = std::uint32_t(tr.pixels.size());
                // A hidden pixel keeps N_a as its placeholder I_p; a lit one gets L_p'.
                const std::uint32_t flags = pass         ? PixelDepthPass | PixelLit
                                            : beyond_far ? PixelBeyondFar
                                                         : 0u;
                PixelRecord& p = tr.pixels.emplace_back();  // in place, see scan_triangle
                p.flags = flags;
                p.z_p = z_p;
                p.I_p = N_a;
            }
        }
        if (!pass) continue;
        depth_row[x] = z_p;
        glm::vec3 N_p = interpolate_span(N_a, N_b, w);
        const float len = glm::length(N_p);
        N_p = len > 0.0f ? N_p * (1.0f / len) : face_N;  // cancelling: the face's
        glm::vec3 P_p{0.0f};
        if (Sink::enabled || ctx.needs_surface_point) P_p = interpolate_span(P_a, P_b, w);
        const int k = b.count++;
        b.pixel[k] = row + std::size_t(x);
        b.record[k] = record;
        if constexpr (Sink::enabled) b.recorded += record != kNone ? 1 : 0;
        b.Nx[k] = N_p.x, b.Ny[k] = N_p.y, b.Nz[k] = N_p.z;
        b.Px[k] = P_p.x, b.Py[k] = P_p.y, b.Pz[k] = P_p.z;
        if (b.count == kLanes) light_phong_batch(ctx, sink, m);
    }
}

// [SECTION] scanlines ------------------------------------------------------------------------

// Scans one triangle whose vertices have screen positions, SPEC §4.4.2 step 3. Split at the
// middle vertex: above it the crossed edges share the top vertex, below it the bottom one.
template <ShadingMode Mode, bool Transparent, class Sink>
void scan_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, const WorkVertex* wv[3],
                   glm::vec3 face_N, const FlatFace& flat, std::uint32_t triangle_record) {
    // Sort by screen y (ties by x, so the order is deterministic): top, middle, bottom.
    std::array<const WorkVertex*, 3> s = {wv[0], wv[1], wv[2]};
    std::sort(s.begin(), s.end(), [](const WorkVertex* a, const WorkVertex* b) {
        return a->y < b->y || (a->y == b->y && a->x < b->x);
    });
    const WorkVertex& T = *s[0];
    const WorkVertex& M = *s[1];
    const WorkVertex& B = *s[2];
    const int W = ctx.frame.width;
    const int H = ctx.frame.height;
    Image& img = ctx.image;
    [[maybe_unused]] bool tracing = false;
    if constexpr (Sink::enabled) {
        tracing = triangle_record != kNone && sink.options.level >= TraceLevel::Scanlines;
        if (triangle_record != kNone) {
            TriangleRecord& r = sink.trace.triangles[triangle_record];
            r.top = T.record;
            r.mid = M.record;
            r.bottom = B.record;
        }
    }

    for (int half = 0; half < 2; ++half) {
        // Roles: vertex 1 is shared by both crossed edges (edge a = 1–2, edge b = 1–3).
        const WorkVertex& v1 = half == 0 ? T : B;
        const WorkVertex& v2 = M;
        const WorkVertex& v3 = half == 0 ? B : T;
        const PixelRange rows =
            half == 0 ? pixel_centres_in(T.y, M.y, H) : pixel_centres_in(M.y, B.y, H);
        for (int y = rows.first; y < rows.end; ++y) {
            const float y_p = float(y) + 0.5f;
            // The scanline crosses edge 1–2 at a and edge 1–3 at b.
            const EdgeWeights wa = edge_weights(v1.y, v2.y, y_p);
            const EdgeWeights wb = edge_weights(v1.y, v3.y, y_p);
            const float x_a = interpolate_edge(v1.x, v2.x, wa);
            const float x_b = interpolate_edge(v1.x, v3.x, wb);
            const float z_a = interpolate_edge(v1.z, v2.z, wa);
            const float z_b = interpolate_edge(v1.z, v3.z, wb);
            // I_a, I_b (Gouraud); N_a, N_b and the surface points P_a, P_b (Phong).
            glm::vec3 I_a = flat.I, I_b = flat.I, P_a{0.0f}, P_b{0.0f};
            float K_t_a = flat.K_t, K_t_b = flat.K_t;  // flat: the face's, as its I
            if constexpr (Mode == ShadingMode::Gouraud) {
                I_a = interpolate_edge(v1.I, v2.I, wa);
                I_b = interpolate_edge(v1.I, v3.I, wb);
            }
            if constexpr (Mode == ShadingMode::Phong) {
                I_a = interpolate_edge(v1.N, v2.N, wa);
                I_b = interpolate_edge(v1.N, v3.N, wb);
                if (Sink::enabled || ctx.needs_surface_point) {
                    P_a = interpolate_edge(v1.P, v2.P, wa);
                    P_b = interpolate_edge(v1.P, v3.P, wb);
                }
            }
            if constexpr (Transparent && Mode == ShadingMode::Gouraud) {
                K_t_a = interpolate_edge(v1.K_t, v2.K_t, wa);
                K_t_b = interpolate_edge(v1.K_t, v3.K_t, wb);
            }
            const PixelRange cols = pixel_centres_in(std::min(x_a, x_b), std::max(x_a, x_b), W);
            ++ctx.stats.scanlines;
            ctx.stats.pixels_tested += std::uint64_t(cols.end - cols.first);

            [[maybe_unused]] std::uint32_t scan_record = kNone;
            if constexpr (Sink::enabled) {
                if (tracing && sink.wants_scanline(y) && !sink.full()) {
                    Trace& tr = sink.trace;
                    scan_record = std::uint32_t(tr.scanlines.size());
                    TriangleRecord& t = tr.triangles[triangle_record];
                    if (t.scanline_count == 0) t.first_y = y;
                    ++t.scanline_count;
                    // Records are filled in place: one built aside and copied in costs a
                    // store-forwarding stall per copy, which at a record per pixel adds up.
                    ScanlineRecord& r = tr.scanlines.emplace_back();
                    r.triangle = triangle_record;
                    r.y = std::uint16_t(y);
                    r.half = std::uint16_t(half);
                    r.w_a1 = wa.w_1;
                    r.w_a2 = wa.w_2;
                    r.w_b1 = wb.w_1;
                    r.w_b3 = wb.w_2;
                    r.x_a = x_a;
                    r.x_b = x_b;
                    r.z_a = z_a;
                    r.z_b = z_b;
                    r.I_a = I_a;
                    r.I_b = I_b;
                    r.K_t_a = K_t_a;
                    r.K_t_b = K_t_b;
                    r.first_pixel = std::uint32_t(tr.pixels.size());
                    r.first_x = std::uint16_t(std::max(cols.first, 0));
                    if constexpr (Mode == ShadingMode::Phong)  // after the pending lanes'
                        r.first_lighting =
                            std::uint32_t(tr.lightings.size()) + std::uint32_t(ctx.phong.recorded);
                }
            }

            glm::vec3* color_row = img.color.data() + std::size_t(y) * std::size_t(W);
            float* depth_row = img.depth.data() + std::size_t(y) * std::size_t(W);
            if constexpr (Mode == ShadingMode::Phong && !Transparent) {
                phong_span(ctx, sink, *oc.material, y, cols, x_a, x_b, z_a, z_b, I_a, I_b, P_a, P_b,
                           face_N, scan_record);
                continue;
            }
            const float inv_dx = span_inverse(x_a, x_b);
            for (int x = cols.first; x < cols.end; ++x) {
                const float x_p = float(x) + 0.5f;
                const SpanWeights w = span_weights(x_a, x_b, inv_dx, x_p);
                const float z_p = interpolate_span(z_a, z_b, w);
                std::uint32_t flags = 0;
                const bool beyond_far = z_p > 1.0f;
                const bool pass = !beyond_far && z_p < depth_row[x];
                glm::vec3 I_p = I_a;
                std::uint32_t lighting = kNone;
                [[maybe_unused]] bool record_pixel = false;
                if constexpr (Sink::enabled)
                    record_pixel = scan_record != kNone && sink.wants_pixel(x, y);
                if (pass) {
                    float K_t = 0.0f;
                    if constexpr (Mode == ShadingMode::Phong) {
                        // N_p interpolated like I_p, renormalised, and lit at the pixel.
                        glm::vec3 N_p = interpolate_span(I_a, I_b, w);
                        const float len = glm::length(N_p);
                        N_p = len > 0.0f ? N_p * (1.0f / len) : face_N;  // cancelling: the face's
                        glm::vec3 P_p{0.0f};
                        if (Sink::enabled || ctx.needs_surface_point)
                            P_p = interpolate_span(P_a, P_b, w);
                        const SurfaceLight m = light_point(ctx, sink, *oc.material, P_p, N_p,
                                                           record_pixel ? &lighting : nullptr);
                        I_p = m.L_surface;
                        K_t = m.K_t;
                        if (lighting != kNone) flags |= PixelLit;
                    } else if constexpr (Mode == ShadingMode::Gouraud) {
                        I_p = interpolate_span(I_a, I_b, w);
                    }
                    if constexpr (Transparent) {
                        if constexpr (Mode == ShadingMode::Gouraud)
                            K_t = interpolate_span(K_t_a, K_t_b, w);
                        if constexpr (Mode == ShadingMode::Flat) K_t = K_t_a;  // the face's
                        // L_t = K_t · L_b + (1 − K_t) · L_p': over what is already drawn.
                        const glm::vec3 L_b = color_row[x];
                        color_row[x] = K_t * L_b + (1.0f - K_t) * I_p;
                        flags |= PixelTransparent;
                        if constexpr (Sink::enabled) {
                            if (record_pixel)  // its pixel record comes next
                                sink.trace.composites.push_back(
                                    {std::uint32_t(sink.trace.pixels.size()), L_b, K_t,
                                     color_row[x]});
                        }
                    } else {
                        color_row[x] = I_p;
                        depth_row[x] = z_p;
                    }
                    flags |= PixelDepthPass;
                    ++ctx.stats.pixels_written;
                } else if (beyond_far) {
                    flags |= PixelBeyondFar;
                }
                if constexpr (Sink::enabled) {
                    if (record_pixel) {
                        Trace& tr = sink.trace;
                        ScanlineRecord& sl = tr.scanlines[scan_record];
                        if (sl.pixel_count == 0) sl.first_x = std::uint16_t(x);  // region's edge
                        ++sl.pixel_count;
                        PixelRecord& p = tr.pixels.emplace_back();
                        p.flags = flags;
                        p.z_p = z_p;
                        p.I_p = I_p;
                    }
                }
            }
        }
    }
}

// [SECTION] objects --------------------------------------------------------------------------

template <class Sink>
void draw_object(Context& ctx, Sink& sink, std::uint32_t object_index) {
    const Scene& scene = ctx.scene;
    const Object& object = scene.objects[object_index];
    const Mesh& mesh = object.mesh;
    ObjectContext oc;
    oc.object = object_index;
    oc.material = &scene.materials[object.material];
    oc.mode = ctx.options.shading ? *ctx.options.shading : shading_of(scene, object);
    oc.transparent = oc.material->transparent;
    if constexpr (Sink::enabled) oc.traced = sink.wants_object(object_index) && !sink.full();

    [[maybe_unused]] std::uint32_t object_record = kNone;
    if constexpr (Sink::enabled) {
        if (oc.traced) {
            Trace& tr = sink.trace;
            object_record = std::uint32_t(tr.objects.size());
            ObjectRecord r;
            r.object = object_index;
            r.shading = std::uint32_t(oc.mode);
            r.material = object.material;
            r.first_normal = std::uint32_t(tr.normals.size());
            r.first_vertex = std::uint32_t(tr.vertices.size());
            r.first_triangle = std::uint32_t(tr.triangles.size());
            tr.objects.push_back(r);
        }
    }

    // 1. Vertex normals: the averaged N_v of SPEC §4.4.2 step 1 (not needed by flat shading).
    NormalAveraging normals;
    if (oc.mode != ShadingMode::Flat) {
        normals = average_vertex_normals(mesh, scene.normal_weighting);
        if constexpr (Sink::enabled) {
            if (oc.traced) {
                Trace& tr = sink.trace;
                const auto base = std::uint32_t(tr.contributions.size());
                tr.contributions.insert(tr.contributions.end(), normals.contributions.begin(),
                                        normals.contributions.end());
                for (const VertexNormalRecord& v : normals.vertices) {
                    tr.normals.push_back({object_index, v.vertex, base + v.first_contribution, v.m,
                                          v.sum, v.weight_sum, v.N_v, v.unit,
                                          std::uint32_t(v.outcome)});
                }
                tr.objects[object_record].normal_count = std::uint32_t(normals.vertices.size());
            }
        }
    }

    // 2. Every vertex to clip space; Gouraud lights it here (I_1, I_2, I_3 of the lecture).
    const float W = float(ctx.frame.width), H = float(ctx.frame.height);
    std::vector<WorkVertex> work(mesh.positions.size());
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) {
        WorkVertex& v = work[i];
        v.P = mesh.positions[i];
        v.N = oc.mode != ShadingMode::Flat ? normals.vertices[i].unit : glm::vec3(0.0f);
        v.clip = ctx.frame.view_proj * glm::vec4(v.P, 1.0f);
        v.key = i;
        std::uint32_t lighting = kNone;
        if (oc.mode == ShadingMode::Gouraud) {
            const SurfaceLight m =
                light_point(ctx, sink, *oc.material, v.P, v.N, oc.traced ? &lighting : nullptr);
            v.I = m.L_surface;
            v.K_t = m.K_t;
        }
        if constexpr (Sink::enabled) {
            if (oc.traced) {
                v.record = std::uint32_t(sink.trace.vertices.size());
                VertexRecord r;
                r.object = object_index;
                r.vertex = i;
                r.P = v.P;
                r.N = v.N;
                r.I = v.I;
                r.K_t = v.K_t;
                r.lighting = lighting;
                sink.trace.vertices.push_back(r);
            }
        }
    }
    // `index` names the vertex in the error: a mesh vertex, or (clip) the triangle it cuts.
    auto to_screen = [&](WorkVertex& v, std::uint32_t index, bool clip) {
        const glm::vec3 ndc = glm::vec3(v.clip) / v.clip.w;
        v.x = (ndc.x + 1.0f) * 0.5f * W;
        v.y = (1.0f - ndc.y) * 0.5f * H;
        v.z = ndc.z;
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
            throw InputError(ErrorCode::BadGeometry,
                             "objects/" + std::to_string(object_index) + " (" + object.name + ")",
                             (clip ? "a near-clipped vertex of triangle " : "vertex ") +
                                 std::to_string(index) + " projects to (" + std::to_string(v.x) +
                                 ", " + std::to_string(v.y) +
                                 "), which is not a finite point; scale the scene down");
        if constexpr (Sink::enabled) {
            if (v.record != kNone) {
                VertexRecord& r = sink.trace.vertices[v.record];
                r.x = v.x;
                r.y = v.y;
                r.z = v.z;
            }
        }
    };
    auto in_front = [](const WorkVertex& v) { return v.clip.z + v.clip.w >= 0.0f; };
    auto in_guard = [&](const WorkVertex& v) {
        return v.x >= -kGuardBand && v.x <= W + kGuardBand && v.y >= -kGuardBand &&
               v.y <= H + kGuardBand;
    };
    for (std::uint32_t i = 0; i < work.size(); ++i) {
        if (in_front(work[i])) to_screen(work[i], i, false);
    }

    // 3. Triangles (transparent ones back to front, so each composites over what is behind).
    std::vector<std::uint32_t> order(mesh.triangles.size());
    std::iota(order.begin(), order.end(), 0u);
    if (oc.transparent) {
        std::vector<float> depth(mesh.triangles.size());
        for (std::uint32_t t = 0; t < depth.size(); ++t) {
            const Triangle& tri = mesh.triangles[t];
            depth[t] = work[tri[0]].clip.w + work[tri[1]].clip.w + work[tri[2]].clip.w;
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return depth[a] > depth[b]; });
    }
    ctx.stats.triangles_in += mesh.triangles.size();
    for (std::uint32_t t : order) {
        const Triangle& tri = mesh.triangles[t];
        const FaceNormal face = face_normal(mesh, t);
        const glm::vec3 face_N = face.unit ? *face.unit : glm::vec3(0.0f, 0.0f, 1.0f);
        // Flat: one lighting for the whole face, at its centroid, with its unit normal.
        FlatFace flat;
        if (oc.mode == ShadingMode::Flat) {
            const glm::vec3 centroid =
                (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0f;
            const bool traced = Sink::enabled && oc.traced;
            const SurfaceLight m = light_point(ctx, sink, *oc.material, centroid, face_N,
                                               traced ? &flat.lighting : nullptr);
            flat.I = m.L_surface;
            flat.K_t = m.K_t;
        }
        const bool f0 = in_front(work[tri[0]]), f1 = in_front(work[tri[1]]),
                   f2 = in_front(work[tri[2]]);
        if (f0 && f1 && f2 && in_guard(work[tri[0]]) && in_guard(work[tri[1]]) &&
            in_guard(work[tri[2]])) {
            const WorkVertex* wv[3] = {&work[tri[0]], &work[tri[1]], &work[tri[2]]};
            draw_screen_triangle(ctx, sink, oc, t, 0, wv, face_N, flat);
            continue;
        }
        auto skipped = [&](TriangleOutcome outcome) {
            ++ctx.stats.triangles_skipped;
            if constexpr (Sink::enabled) {
                if (oc.traced && sink.options.level >= TraceLevel::Triangles &&
                    sink.wants_triangle(object_index, t) && !sink.full()) {
                    TriangleRecord r;
                    r.object = object_index;
                    r.triangle = t;
                    r.outcome = std::uint32_t(outcome);
                    r.shading = std::uint32_t(oc.mode);
                    for (int k = 0; k < 3; ++k) r.v[k] = work[tri[k]].record;
                    r.first_scanline = std::uint32_t(sink.trace.scanlines.size());
                    sink.trace.triangles.push_back(r);
                }
            }
        };
        if (!f0 && !f1 && !f2) {
            skipped(TriangleOutcome::BehindCamera);
            continue;
        }
        // Clip against the near plane: keep the part in front (a triangle or a quad).
        std::array<GuardVertex, 8> poly, next;
        int count = 0;
        for (int k = 0; k < 3; ++k) {
            const WorkVertex& a = work[tri[k]];
            const WorkVertex& b = work[tri[(k + 1) % 3]];
            if (in_front(a)) poly[count++].v = a;
            if (in_front(a) != in_front(b)) {
                float t_clip = 0.0f;
                WorkVertex c = clip_edge(a, b, t_clip);
                if constexpr (Sink::enabled) {
                    if (oc.traced) {
                        c.record = std::uint32_t(sink.trace.vertices.size());
                        VertexRecord r;
                        r.object = object_index;
                        r.P = c.P;
                        r.N = c.N;
                        r.I = c.I;
                        r.K_t = c.K_t;
                        r.clip_from = a.record;
                        r.clip_to = b.record;
                        r.clip_t = t_clip;
                        sink.trace.vertices.push_back(r);
                    }
                }
                to_screen(c, t, true);
                poly[count++].v = c;
            }
        }
        // Then against the guard band, in double screen coordinates from the clip ones.
        bool guard = false;
        for (int k = 0; k < count; ++k) {
            const glm::vec4& c = poly[k].v.clip;
            poly[k].x = (double(c.x) / double(c.w) + 1.0) * 0.5 * double(W);
            poly[k].y = (1.0 - double(c.y) / double(c.w)) * 0.5 * double(H);
            guard = guard || !in_guard(poly[k].v);
        }
        if (guard) {
            const struct {
                int axis;
                double limit, sign;
            } lines[4] = {{0, -kGuardBand, -1.0},
                          {0, double(W) + kGuardBand, 1.0},
                          {1, -kGuardBand, -1.0},
                          {1, double(H) + kGuardBand, 1.0}};
            for (const auto& line : lines) {
                count =
                    clip_to_line(poly.data(), count, next.data(), line.axis, line.limit, line.sign);
                poly = next;
                // Record the vertices this line made, before the next line may cut their edges.
                for (int k = 0; k < count; ++k) {
                    GuardVertex& g = poly[k];
                    if (!g.made) continue;
                    g.made = false;
                    if constexpr (Sink::enabled) {
                        if (!oc.traced) continue;
                        g.v.record = std::uint32_t(sink.trace.vertices.size());
                        VertexRecord& r = sink.trace.vertices.emplace_back();
                        r.object = object_index;
                        r.P = g.v.P;
                        r.N = g.v.N;
                        r.I = g.v.I;
                        r.K_t = g.v.K_t;
                        r.x = g.v.x;
                        r.y = g.v.y;
                        r.z = g.v.z;
                        r.clip_from = g.from;
                        r.clip_to = g.to;
                        r.clip_t = g.s;
                    }
                }
            }
            if (count < 3) {
                skipped(TriangleOutcome::OffScreen);
                continue;
            }
        }
        ++ctx.stats.clipped;
        // The polygon as a fan from its first vertex: parts 0, 1, … of the triangle.
        for (int k = 1; k + 1 < count; ++k) {
            const WorkVertex* part[3] = {&poly[0].v, &poly[k].v, &poly[k + 1].v};
            draw_screen_triangle(ctx, sink, oc, t, std::uint32_t(k - 1), part, face_N, flat);
        }
    }
    if (ctx.phong.count) light_phong_batch(ctx, sink, *oc.material);  // the object's last pixels
    if constexpr (Sink::enabled) {
        if (oc.traced) {
            Trace& tr = sink.trace;
            ObjectRecord& r = tr.objects[object_record];
            r.vertex_count = std::uint32_t(tr.vertices.size()) - r.first_vertex;
            r.triangle_count = std::uint32_t(tr.triangles.size()) - r.first_triangle;
        }
    }
}

// [SECTION] entry points ---------------------------------------------------------------------

template <class Sink>
RenderStats render_with(const Scene& scene, const RenderOptions& options, Image& image,
                        Sink& sink) {
    const int width = options.width > 0 ? options.width : scene.width;
    const int height = options.height > 0 ? options.height : scene.height;
    check_scene(scene, width, height);
    image.width = width;
    image.height = height;
    image.color.assign(std::size_t(width) * std::size_t(height), scene.background);
    image.depth.assign(image.color.size(), std::numeric_limits<float>::infinity());

    Context ctx{scene,
                options,
                make_frame(scene.camera, width, height),
                make_shadow_maps(scene, options),
                image,
                {},
                {},
                {},
                {},
                {},
                true,
                {}};
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == LightType::Directional)
            ctx.directional_L[i] = -glm::normalize(scene.lights[i].direction);
    ctx.needs_surface_point = !ctx.frame.orthographic;
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == LightType::Point || ctx.shadow_maps[i].active)
            ctx.needs_surface_point = true;
    if constexpr (Sink::enabled) {
        TraceHeader& h = sink.trace.header;
        h.width = std::uint32_t(width);
        h.height = std::uint32_t(height);
        h.shading = std::uint32_t(options.shading ? *options.shading : scene.shading);
        h.light_count = std::uint32_t(scene.lights.size());
        h.eye = scene.camera.eye;
        h.level = std::uint32_t(sink.options.level);
        h.region[0] = sink.options.region_x0;
        h.region[1] = sink.options.region_y0;
        h.region[2] = sink.options.region_x1;
        h.region[3] = sink.options.region_y1;
        h.object_filter = sink.options.object;
        h.triangle_filter = sink.options.triangle;
        for (const Material& m : scene.materials) sink.trace.materials.push_back(to_record(m));
        for (const Light& l : scene.lights) sink.trace.lights.push_back(to_record(l));
        // A full pixel-level trace holds about one pixel record per image pixel: reserving
        // that much up front saves the copies (and first touches) of growing by doubling.
        if (sink.options.level == TraceLevel::Pixels && sink.trace.pixels.capacity() == 0)
            sink.trace.pixels.reserve(std::size_t(width) * std::size_t(height));
    }
    // Opaque objects first, then transparent ones over them.
    std::vector<std::uint32_t> order;
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
            if (scene.materials[scene.objects[i].material].transparent == (pass == 1))
                order.push_back(i);
        }
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        draw_object(ctx, sink, order[k]);
        if (options.progress) options.progress(float(k + 1) / float(order.size()));
    }
    if constexpr (Sink::enabled) sink.trace.header.truncated = sink.full() ? 1u : 0u;
    return ctx.stats;
}

}  // namespace

RenderStats render(const Scene& scene, const RenderOptions& options, Image& image) {
    NoTrace none;
    return render_with(scene, options, image, none);
}

RenderStats render(const Scene& scene, const RenderOptions& options, Image& image,
                   TraceRecorder& recorder) {
    return render_with(scene, options, image, recorder);
}

}  // namespace shadelab
