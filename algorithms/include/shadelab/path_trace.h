// A small Monte Carlo estimate of the rendering equation (docs/lecture.md §4.2), for the
// rendering-equation lesson: diffuse interreflection with a few bounces, progressive, beside
// the local model's image, so the light the ambient term L_c stands in for can be seen.
//
//     L(x) = ε + L_direct(x) + ∫ ρ(x) / π · L(x') cos θ' dω'
//
// Every surface is Lambertian with ρ = K_d (specular, ambient and transparency are left out:
// the integral replaces the ambient term). The direct light is the local model's own L_d =
// K_d · L_p · cos θ, with the same shadow rule (a blocked light gives nothing), so a surface
// that sees no other surface gets exactly the rasterizer's L_d. ε is a uniform emission
// (0 by default; the furnace test uses it). One path per sample: at each hit the direct light
// by a shadow ray to every light, then one cosine-weighted bounce (its weight ρ), up to
// `bounces` bounces; no Russian roulette, so a closed white furnace converges to
// ε (1 − ρ^(B+1)) / (1 − ρ) with no variance at all. Deterministic: sample k of pixel (x, y)
// draws from (seed, x, y, k) alone, whatever the order or the number of passes.
// Cost: one BVH over the scene's triangles (built once, O(n log n)); per sample
// (1 + lights) · (bounces + 1) rays at most. docs/rendering.md gives measured times.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/raster.h"
#include "shadelab/scene.h"

namespace shadelab {

struct PathTraceOptions {
    int width = 0, height = 0;      // 0: the scene's image size
    int bounces = 3;                // indirect bounces after the first hit (0: direct light only)
    std::uint64_t seed = 1;         // the random numbers' seed
    bool shadows = true;            // false: lights reach every point that faces them
    glm::vec3 emission{0.0f};       // ε: emitted by every surface (the furnace test)
    bool background_light = false;  // rays that escape see the scene's background as light
};

struct PathTraceStats {
    std::uint64_t samples = 0;         // paths traced (pixels × samples per pixel)
    std::uint64_t rays = 0;            // camera, bounce and shadow rays
    std::uint64_t triangle_tests = 0;  // ray-triangle intersection tests
    std::uint64_t bvh_nodes = 0;
};

// A progressive render: add passes of samples, read the mean at any time.
class PathTracer {
public:
    // Throws InputError for a scene the rasterizer would refuse (bad camera, sizes). The
    // tracer reads the scene's materials as it samples: the scene must outlive it, so a
    // temporary is refused at compile time.
    PathTracer(const Scene& scene, const PathTraceOptions& options);
    PathTracer(Scene&&, const PathTraceOptions&) = delete;
    ~PathTracer();
    PathTracer(const PathTracer&) = delete;
    PathTracer& operator=(const PathTracer&) = delete;

    // `samples` more paths through every pixel.
    void add_samples(int samples);
    int samples_per_pixel() const { return samples_; }
    // The mean so far (linear RGB, unclamped); `depth` holds the distance to the first hit
    // along the pixel's camera rays (+inf where they hit nothing), not NDC z.
    Image image() const;
    const PathTraceStats& stats() const { return stats_; }

    // One path through pixel (x, y), sample k: its radiance. The estimate at a pixel is the
    // mean over k.
    glm::vec3 sample(int x, int y, std::uint64_t k);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    PathTraceOptions options_;
    std::vector<glm::vec3> sum_;
    std::vector<float> depth_;
    int samples_ = 0;
    PathTraceStats stats_;
};

}  // namespace shadelab
