// The shadow maps: each shadow-casting light's view of the opaque surfaces, as depth maps
// (internal.h says what a map holds; probe_shadow is there too, inline, for the pixels).
#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "internal.h"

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
    const int size = std::clamp(options.shadow_map_size, kMinShadowMapSize, kMaxShadowMapSize);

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
        map.size = std::max(size / 2, kMinShadowMapSize);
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

}  // namespace shadelab::detail
