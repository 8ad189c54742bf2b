// The rasterizer's entry points (docs/lecture.md §4.4): a render is its frame, its shadow
// maps, then its objects, opaque first, each drawn by the teaching path (raster/scanline.cpp)
// with a sink (NoTrace or a TraceRecorder) and a step policy (the reference functions or a
// table of them). The rooms and their seams: raster/internal.h, docs/architecture.md.
#include "shadelab/raster.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <utility>

#include <glm/geometric.hpp>

#include "raster/internal.h"
#include "raster/workers.h"

namespace shadelab {

std::vector<std::uint8_t> to_rgb8(const Image& image) {
    std::vector<std::uint8_t> out(image.color.size() * 3);
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        for (int c = 0; c < 3; ++c) out[3 * i + c] = to_byte(image.color[i][c]);
    }
    return out;
}

namespace {

// The threads an untraced render with the reference steps uses: RenderOptions::threads, 0
// for one per core, never more than the image has bands of rows. Every thread does the whole
// geometry (vertex lighting, triangle set-up) and its share of the rows, so a render whose
// triangles outnumber a quarter of its pixels, where the geometry is most of the work, takes
// one: more would only spend the other cores' time, and their memory, on the same vertices.
int asked_threads(const RenderOptions& options) {
    if (options.steps) return 1;  // a table's functions need not be safe to call at once
    const int n = options.threads > 0 ? options.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
    return std::min(n, kMaxRenderThreads);
}
int render_threads(const Scene& scene, const RenderOptions& options, int width, int height) {
    if (std::uint64_t(width) * std::uint64_t(height) < 4 * std::uint64_t(triangle_count(scene)))
        return 1;
    const int bands = (height + (1 << detail::kBandShift) - 1) >> detail::kBandShift;
    return std::clamp(asked_threads(options), 1, bands);
}

template <class Sink>
RenderStats render_with(const Scene& scene, const RenderOptions& options, Image& image,
                        Sink& sink) {
    using namespace detail;
    // 1. The frame: image size, camera matrices, shadow maps.
    const int width = options.width > 0 ? options.width : scene.width;
    const int height = options.height > 0 ? options.height : scene.height;
    check_scene(scene, width, height);
    image.width = width;
    image.height = height;
    // Sized only: each row is cleared when first drawn into (internal.h, clear_row).
    image.color.resize(std::size_t(width) * std::size_t(height));
    image.depth.resize(image.color.size());
    std::vector<std::uint8_t> row_cleared(std::size_t(height), 0);
    // A step table's empty entries take the reference functions.
    StepFunctions table = options.steps ? *options.steps : reference_steps();
    complete_steps(table);
    const Frame frame = make_frame(scene.camera, width, height);
    const int threads = Sink::enabled ? 1 : render_threads(scene, options, width, height);
    // The shadow maps' faces are separate work whatever the scene: as many threads as asked.
    const std::vector<ShadowMap> shadow_maps =
        make_shadow_maps(scene, options, frame, Sink::enabled ? 1 : asked_threads(options));
    sink.begin_render(scene, width, height, options.shading ? *options.shading : scene.shading);

    // 2. Opaque objects first, then transparent ones over them.
    std::vector<std::uint32_t> order;
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
            if (scene.materials[scene.objects[i].material].transparent == (pass == 1))
                order.push_back(i);
        }
    }
    // Each thread draws the whole scene into its own bands of rows (internal.h, Band); the
    // calling thread is band 0 and reports the progress.
    auto draw = [&]<class Out>(Out& out, int band) {
        Context ctx{scene,
                    options,
                    frame,
                    shadow_maps,
                    image,
                    RenderStats{},
                    Band{band, threads},
                    0,
                    TableSteps{&table},
                    {},
                    {},
                    {},
                    LocalModel{},
                    true,
                    PhongBatch{},
                    row_cleared.data()};
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == LightType::Directional)
                ctx.directional_L[i] = -glm::normalize(scene.lights[i].direction);
        ctx.needs_surface_point = !ctx.frame.orthographic;
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == LightType::Point || ctx.shadow_maps[i].active)
                ctx.needs_surface_point = true;
        for (std::size_t k = 0; k < order.size(); ++k) {
            if (options.steps)
                draw_object<Out, TableSteps>(ctx, out, order[k]);
            else
                draw_object<Out, ReferenceSteps>(ctx, out, order[k]);
            if (band == 0 && options.progress) options.progress(float(k + 1) / float(order.size()));
        }
        finish_rows(ctx);
        RenderStats stats = ctx.stats;
        stats.lighting_evaluations -= ctx.shared_lightings;  // added back once below
        return std::pair{stats, ctx.shared_lightings};
    };
    RenderStats stats;
    if (Sink::enabled || threads == 1) {
        const auto [s, shared] = draw(sink, 0);
        stats = s;
        stats.lighting_evaluations += shared;
    } else if constexpr (!Sink::enabled) {
        // Every band draws the same objects and triangles and meets the same errors; band
        // 0's is the one thrown, once all have stopped.
        std::vector<std::pair<RenderStats, std::uint64_t>> results(
            static_cast<std::size_t>(threads));
        std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
        auto run = [&](int band) {
            try {
                NoTrace none;
                results[std::size_t(band)] = draw(none, band);
            } catch (...) {
                errors[std::size_t(band)] = std::current_exception();
            }
        };
        run_parallel(threads, run);  // kept threads (workers.h)
        for (const std::exception_ptr& e : errors)
            if (e) std::rethrow_exception(e);
        // The geometry's counts are every band's (band 0's); the rows' are summed.
        stats = results[0].first;
        stats.scanlines = stats.pixels_tested = stats.pixels_written = 0;
        stats.lighting_evaluations = results[0].second;
        for (const auto& [s, shared] : results) {
            stats.scanlines += s.scanlines;
            stats.pixels_tested += s.pixels_tested;
            stats.pixels_written += s.pixels_written;
            stats.lighting_evaluations += s.lighting_evaluations;
        }
    }
    stats.threads = threads;
    sink.end_render();
    return stats;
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
