// The shadow maps: each shadow-casting light's view of the opaque surfaces, as depth maps
// (internal.h says what a map holds; probe_shadow is there too, inline, for the pixels).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "internal.h"
#include "workers.h"

namespace shadelab::detail {

namespace {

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

}  // namespace

namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void add(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    glm::vec3 corner(int k) const {
        return {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    }
};

// What the view sees, for fitting the maps: the corners of its frustum, cut at the far side
// of the scene, and the size of one image pixel in world units where it looks.
struct ViewFit {
    std::array<glm::vec3, 8> corners;
    Box box;             // the frustum's box, met with the scene's
    glm::vec3 focus;     // the scene's centre, brought inside the visible depths
    float pixel = 0.0f;  // the side of one image pixel at the focus, world units
};

ViewFit fit_view(const Camera& camera, const Frame& frame, const Box& scene) {
    const glm::vec3 f = frame.forward;
    const glm::vec3 r = glm::normalize(glm::cross(f, camera.up));
    const glm::vec3 u = glm::cross(r, f);
    float far = camera.near;  // the scene's farthest corner along the view, within [near, far]
    for (int k = 0; k < 8; ++k) far = std::max(far, glm::dot(scene.corner(k) - frame.eye, f));
    far = std::min(far, camera.far);
    const float aspect = float(frame.width) / float(frame.height);
    const float tan_y = std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
    ViewFit fit;
    for (int k = 0; k < 8; ++k) {
        const float d = k & 4 ? far : camera.near;
        const float hy = frame.orthographic ? camera.ortho_height / 2.0f : d * tan_y;
        fit.corners[std::size_t(k)] = frame.eye + d * f + (k & 1 ? 1.0f : -1.0f) * hy * aspect * r +
                                      (k & 2 ? 1.0f : -1.0f) * hy * u;
        fit.box.add(fit.corners[std::size_t(k)]);
    }
    fit.box.lo = glm::max(fit.box.lo, scene.lo);
    fit.box.hi = glm::min(fit.box.hi, scene.hi);
    if (fit.box.empty()) fit.box = scene;  // nothing of the scene in view: fit to all of it
    const float d =
        std::clamp(glm::dot((scene.lo + scene.hi) / 2.0f - frame.eye, f), camera.near, far);
    fit.focus = frame.eye + d * f;
    fit.pixel = (frame.orthographic ? camera.ortho_height : 2.0f * d * tan_y) / float(frame.height);
    return fit;
}

// Texels per side so that one covers about `pixel` when the map spans `width` there.
int fitted_size(float width, float pixel, const RenderOptions& options) {
    const int most = std::clamp(options.shadow_map_size, kMinShadowMapSize, kMaxShadowMapSize);
    const double want = std::ceil(double(width) / double(pixel));
    return want >= double(most) ? most : std::max(kMinShadowMapSize, int(want));
}

}  // namespace

std::vector<ShadowMap> make_shadow_maps(const Scene& scene, const RenderOptions& options,
                                        const Frame& frame, int threads) {
    std::vector<ShadowMap> maps(scene.lights.size());
    struct Job {
        ShadowFace* face;
        int size;
        bool orthographic;
    };
    std::vector<Job> jobs;  // the faces to draw, drawn at the end by `threads` threads
    if (!options.shadows) return maps;
    // The box of everything that casts shadows (opaque objects).
    Box casters;
    for (const Object& o : scene.objects) {
        if (scene.materials[o.material].transparent) continue;
        for (glm::vec3 p : o.mesh.positions) casters.add(p);
    }
    if (casters.empty()) return maps;
    const glm::vec3 centre = (casters.lo + casters.hi) / 2.0f;
    const float radius = std::max(glm::length(casters.hi - casters.lo) / 2.0f, 1e-3f);
    const ViewFit view = fit_view(scene.camera, frame, casters);

    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.shadows) continue;
        ShadowMap& map = maps[i];
        map.active = true;
        map.normal_offset = options.shadow_normal_offset;
        map.depth_bias = options.shadow_bias;
        if (light.type == LightType::Directional) {
            // Across the light: the visible part of the scene (the frustum's corners met with
            // the casters' box, in the light's frame); along it: every caster, so that what
            // lies outside the view still shadows what is in it.
            const glm::vec3 d = glm::normalize(light.direction);
            const glm::vec3 eye = centre - d * (2.0f * radius);
            const glm::vec3 up = std::abs(d.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            ShadowFace& face = map.faces[0];
            face.view = glm::lookAt(eye, centre, up);
            Box all, seen;
            for (int k = 0; k < 8; ++k) {
                all.add(glm::vec3(face.view * glm::vec4(casters.corner(k), 1.0f)));
                seen.add(glm::vec3(face.view * glm::vec4(view.corners[std::size_t(k)], 1.0f)));
            }
            Box fit = all;
            fit.lo = glm::max(fit.lo, glm::vec3(seen.lo.x, seen.lo.y, all.lo.z));
            fit.hi = glm::min(fit.hi, glm::vec3(seen.hi.x, seen.hi.y, all.hi.z));
            if (fit.empty()) fit = all;
            // Square texels: the longer side, centred; a hair wider for the edges' rounding.
            const float half =
                std::max(fit.hi.x - fit.lo.x, fit.hi.y - fit.lo.y) * 0.5f * 1.001f + 1e-6f * radius;
            const glm::vec2 mid((fit.lo.x + fit.hi.x) / 2.0f, (fit.lo.y + fit.hi.y) / 2.0f);
            // View z is negative in front: depths −hi.z .. −lo.z, with a margin.
            const float margin = 0.01f * radius;
            face.view_proj = glm::ortho(mid.x - half, mid.x + half, mid.y - half, mid.y + half,
                                        -fit.hi.z - margin, -fit.lo.z + margin) *
                             face.view;
            map.orthographic = true;
            map.size = fitted_size(2.0f * half, view.pixel, options);
            map.texel = 2.0f * half / float(map.size);
            jobs.push_back({&face, map.size, true});
            continue;
        }
        // A point light: six 90° faces round the lamp, reaching to the far side of the scene.
        // A texel at depth d is 2 d / size wide: sized for one pixel at the view's focus.
        map.cube = true;
        map.position = light.position;
        const glm::vec3 to_focus = glm::abs(view.focus - light.position);
        const float focus_depth = std::max({to_focus.x, to_focus.y, to_focus.z, 1e-6f});
        map.size = fitted_size(2.0f * focus_depth, view.pixel, options);
        map.texel = 2.0f / float(map.size);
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
            // A face is drawn only when some of the visible box lies on its side of the lamp:
            // every point it could shadow is seen through it, along the ray to the lamp.
            bool seen = false;
            for (int k = 0; k < 8; ++k)
                seen = seen || glm::dot(view.box.corner(k) - light.position, axes[f]) > 0.0f;
            if (seen) jobs.push_back({&face, map.size, false});
        }
    }
    // Each face is drawn by one thread alone, so the maps are the same with any number.
    std::atomic<std::size_t> next{0};
    auto work = [&](int /*part*/) {
        for (std::size_t k; (k = next++) < jobs.size();)
            draw_shadow_face(scene, *jobs[k].face, jobs[k].size, jobs[k].orthographic);
    };
    run_parallel(std::min<int>(threads, int(jobs.size())), work);  // kept threads (workers.h)
    return maps;
}

}  // namespace shadelab::detail
