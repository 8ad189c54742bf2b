// The Monte Carlo estimate of the rendering equation (path_trace.h): a BVH over the scene's
// triangles, camera rays matching the rasterizer's camera, and one diffuse path per sample.
#include "shadelab/path_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "shadelab/error.h"
#include "shadelab/normals.h"
#include "shadelab/random.h"

namespace shadelab {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Tri {
    glm::vec3 p0, e1, e2;  // p0 and the edges p1 − p0, p2 − p0
    glm::vec3 n0, n1, n2;  // the unit vertex normals (averaged, or the mesh's own)
    glm::vec3 centroid;
    std::uint32_t material;
};

struct Node {
    glm::vec3 lo{kInf}, hi{-kInf};
    std::uint32_t first = 0, count = 0;  // leaf: triangles [first, first + count)
    std::uint32_t right = 0;             // inner: the right child (the left is the next node)
};

struct Hit {
    float t = kInf;
    std::uint32_t tri = 0;
    float u = 0.0f, v = 0.0f;
};

// The generator is seeded from the sample's coordinates: the same numbers in any order of
// evaluation.
using Rng = SplitMix64;

}  // namespace

struct PathTracer::Impl {
    const Scene& scene;
    std::vector<Tri> tris;
    std::vector<Node> nodes;
    int width = 0, height = 0;
    glm::vec3 eye, forward, right, up;
    float half_w = 0.0f, half_h = 0.0f;  // perspective: tan(fov/2)·aspect, tan(fov/2); ortho: world
    bool ortho = false;
    float epsilon = 1e-4f;  // the offset off a surface, scaled to the scene

    Impl(const Scene& s, int w, int h) : scene(s), width(w), height(h) {
        for (std::uint32_t o = 0; o < s.objects.size(); ++o) {
            const Mesh& mesh = s.objects[o].mesh;
            const NormalAveraging avg = average_vertex_normals(mesh, s.normal_weighting);
            for (const Triangle& t : mesh.triangles) {
                const glm::vec3 p0 = mesh.positions[t[0]], p1 = mesh.positions[t[1]],
                                p2 = mesh.positions[t[2]];
                if (glm::length(glm::cross(p1 - p0, p2 - p0)) == 0.0f) continue;
                tris.push_back({p0, p1 - p0, p2 - p0, avg.vertices[t[0]].unit,
                                avg.vertices[t[1]].unit, avg.vertices[t[2]].unit,
                                (p0 + p1 + p2) / 3.0f, s.objects[o].material});
            }
        }
        glm::vec3 lo(kInf), hi(-kInf);
        for (const Tri& t : tris) {
            lo = glm::min(lo, t.p0);
            hi = glm::max(hi, t.p0);
        }
        if (!tris.empty()) epsilon = 1e-4f * std::max(1.0f, glm::length(hi - lo));
        if (!tris.empty()) build(0, std::uint32_t(tris.size()));
        const Camera& c = s.camera;
        eye = c.eye;
        forward = glm::normalize(c.target - c.eye);
        right = glm::normalize(glm::cross(forward, c.up));
        up = glm::cross(right, forward);
        const float aspect = float(w) / float(h);
        ortho = c.projection == Projection::Orthographic;
        if (ortho) {
            half_h = c.ortho_height / 2.0f;
        } else {
            if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
                throw InputError(ErrorCode::OutOfRange, "camera/fov_y_degrees",
                                 "expected 0 < fov < 180");
            half_h = std::tan(glm::radians(c.fov_y_degrees) / 2.0f);
        }
        half_w = half_h * aspect;
    }

    // A node over tris[first, first + count): split at the median centroid of its longest
    // axis until at most 4 triangles remain.
    std::uint32_t build(std::uint32_t first, std::uint32_t count) {
        const auto index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        Node n;
        for (std::uint32_t i = first; i < first + count; ++i) {
            const Tri& t = tris[i];
            for (const glm::vec3 p : {t.p0, t.p0 + t.e1, t.p0 + t.e2}) {
                n.lo = glm::min(n.lo, p);
                n.hi = glm::max(n.hi, p);
            }
        }
        if (count <= 4) {
            n.first = first;
            n.count = count;
            nodes[index] = n;
            return index;
        }
        const glm::vec3 size = n.hi - n.lo;
        const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
        const std::uint32_t half = count / 2;
        std::nth_element(
            tris.begin() + first, tris.begin() + first + half, tris.begin() + first + count,
            [axis](const Tri& a, const Tri& b) { return a.centroid[axis] < b.centroid[axis]; });
        build(first, half);
        n.right = build(first + half, count - half);
        nodes[index] = n;
        return index;
    }

    static bool box_hit(const Node& n, glm::vec3 o, glm::vec3 inv, float t_max) {
        float t0 = 0.0f, t1 = t_max;
        for (int a = 0; a < 3; ++a) {
            float near = (n.lo[a] - o[a]) * inv[a], far = (n.hi[a] - o[a]) * inv[a];
            if (near > far) std::swap(near, far);
            t0 = std::max(t0, near);
            t1 = std::min(t1, far);
            if (t0 > t1) return false;
        }
        return true;
    }

    // The nearest hit within (0, t_max) (any hit, when `any`), Möller–Trumbore, two-sided.
    Hit intersect(glm::vec3 o, glm::vec3 d, float t_max, bool any, PathTraceStats& stats) const {
        Hit hit;
        hit.t = t_max;
        if (nodes.empty()) return hit;
        const glm::vec3 inv(1.0f / d.x, 1.0f / d.y, 1.0f / d.z);
        std::uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes[stack[--top]];
            if (!box_hit(n, o, inv, hit.t)) continue;
            if (n.count == 0) {
                stack[top++] = n.right;
                stack[top++] = std::uint32_t(&n - nodes.data()) + 1;
                continue;
            }
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                ++stats.triangle_tests;
                const Tri& t = tris[i];
                const glm::vec3 p = glm::cross(d, t.e2);
                const float det = glm::dot(t.e1, p);
                if (det == 0.0f) continue;
                const float inv_det = 1.0f / det;
                const glm::vec3 s = o - t.p0;
                const float u = glm::dot(s, p) * inv_det;
                if (u < 0.0f || u > 1.0f) continue;
                const glm::vec3 q = glm::cross(s, t.e1);
                const float v = glm::dot(d, q) * inv_det;
                if (v < 0.0f || u + v > 1.0f) continue;
                const float dist = glm::dot(t.e2, q) * inv_det;
                if (dist > epsilon && dist < hit.t) {
                    hit = {dist, i, u, v};
                    if (any) return hit;
                }
            }
        }
        return hit;
    }

    void camera_ray(float px, float py, glm::vec3& o, glm::vec3& d) const {
        const float sx = (2.0f * px / float(width) - 1.0f), sy = (1.0f - 2.0f * py / float(height));
        if (ortho) {
            o = eye + right * (sx * half_w) + up * (sy * half_h);
            d = forward;
        } else {
            o = eye;
            d = glm::normalize(forward + right * (sx * half_w) + up * (sy * half_h));
        }
    }
};

PathTracer::PathTracer(const Scene& scene, const PathTraceOptions& options) : options_(options) {
    const int w = options.width > 0 ? options.width : scene.width;
    const int h = options.height > 0 ? options.height : scene.height;
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
        throw InputError(ErrorCode::OutOfRange, "image size",
                         "expected 1.." + std::to_string(kMaxImageSide) + " pixels a side");
    if (options.bounces < 0 || options.bounces > 64)
        throw InputError(ErrorCode::OutOfRange, "bounces", "expected 0..64");
    impl_ = std::make_unique<Impl>(scene, w, h);
    options_.width = w;
    options_.height = h;
    sum_.assign(std::size_t(w) * std::size_t(h), glm::vec3(0.0f));
    depth_.assign(sum_.size(), kInf);
    stats_.bvh_nodes = impl_->nodes.size();
}

PathTracer::~PathTracer() = default;

glm::vec3 PathTracer::sample(int x, int y, std::uint64_t k) {
    const Impl& m = *impl_;
    Rng rng{options_.seed * 0x9E3779B97F4A7C15ull ^
            ((std::uint64_t(y) * 65536u + std::uint64_t(x)) << 20) ^ (k * 0xD1B54A32D192ED03ull)};
    glm::vec3 o, d;
    m.camera_ray(float(x) + rng.uniform(), float(y) + rng.uniform(), o, d);
    glm::vec3 radiance(0.0f), throughput(1.0f);
    ++stats_.samples;
    for (int bounce = 0; bounce <= options_.bounces; ++bounce) {
        ++stats_.rays;
        const Hit hit = m.intersect(o, d, kInf, false, stats_);
        if (hit.t == kInf) {
            if (options_.background_light) radiance += throughput * m.scene.background;
            break;
        }
        if (bounce == 0) {
            float& z = depth_[std::size_t(y) * std::size_t(options_.width) + std::size_t(x)];
            z = std::min(z, hit.t);
        }
        const Tri& t = m.tris[hit.tri];
        const Material& mat = m.scene.materials[t.material];
        const glm::vec3 P = o + d * hit.t;
        glm::vec3 N = glm::normalize(t.n0 * (1.0f - hit.u - hit.v) + t.n1 * hit.u + t.n2 * hit.v);
        glm::vec3 face = glm::normalize(glm::cross(t.e1, t.e2));
        if (glm::dot(face, d) > 0.0f) face = -face;  // two-sided: the side the ray came from
        if (glm::dot(N, face) < 0.0f) N = -N;
        const glm::vec3 from = P + face * m.epsilon;
        radiance += throughput * options_.emission;
        // Direct light: the local model's L_d = K_d · L_p · cos θ, with its shadow test.
        for (const Light& l : m.scene.lights) {
            const glm::vec3 to = l.type == LightType::Point ? l.position - P : -l.direction;
            const float dist = l.type == LightType::Point ? glm::length(to) : kInf;
            const glm::vec3 L = glm::normalize(to);
            const float cos_theta = glm::dot(N, L);
            if (cos_theta <= 0.0f) continue;
            if (options_.shadows && l.shadows) {
                ++stats_.rays;
                if (m.intersect(from, L, dist, true, stats_).t < dist) continue;
            }
            radiance += throughput * lambert_diffuse(mat.K_d, l.L_p, cos_theta);
        }
        // One cosine-weighted bounce: pdf cos θ'/π against ρ/π · cos θ' leaves the weight ρ.
        const float r1 = rng.uniform(), r2 = rng.uniform();
        const float phi = 2.0f * std::numbers::pi_v<float> * r1, s = std::sqrt(r2);
        const glm::vec3 a = std::fabs(N.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 tx = glm::normalize(glm::cross(a, N)), ty = glm::cross(N, tx);
        d = glm::normalize(tx * (std::cos(phi) * s) + ty * (std::sin(phi) * s) +
                           N * std::sqrt(std::max(0.0f, 1.0f - r2)));
        o = from;
        throughput *= mat.K_d;
    }
    return radiance;
}

void PathTracer::add_samples(int samples) {
    for (int s = 0; s < samples; ++s) {
        const auto k = std::uint64_t(samples_ + s);
        for (int y = 0; y < options_.height; ++y)
            for (int x = 0; x < options_.width; ++x)
                sum_[std::size_t(y) * std::size_t(options_.width) + std::size_t(x)] +=
                    sample(x, y, k);
    }
    samples_ += std::max(samples, 0);
}

Image PathTracer::image() const {
    Image out;
    out.width = options_.width;
    out.height = options_.height;
    out.color.resize(sum_.size());
    const float inv = samples_ > 0 ? 1.0f / float(samples_) : 0.0f;
    for (std::size_t i = 0; i < sum_.size(); ++i) out.color[i] = sum_[i] * inv;
    out.depth = depth_;
    return out;
}

}  // namespace shadelab
