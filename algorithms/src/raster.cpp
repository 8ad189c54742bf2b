// The rasterizer's entry points (docs/lecture.md §4.4): a render is its frame, its shadow
// maps, then its objects, opaque first, each drawn by the teaching path (raster/scanline.cpp)
// with a sink (NoTrace or a TraceRecorder) and a step policy (the reference functions or a
// table of them). Its files and their seams: raster/internal.h, docs/architecture.md.
#include "shadelab/raster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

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
// for one per core, never more than the image has bands of rows. The geometry is done once,
// on the calling thread, and kept for the bands (internal.h, PreparedScene): a render whose
// triangles outnumber a quarter of its pixels, where the geometry is most of the work and
// what is kept would outweigh the image, takes one thread and keeps nothing.
int asked_threads(const RenderOptions& options) {
    if (options.steps) return 1;  // a table's functions need not be safe to call at once
    const int n = options.threads > 0 ? options.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
    return std::min(n, kMaxRenderThreads);
}
int render_threads(const Scene& scene, const RenderOptions& options, int width, int height) {
    if (std::uint64_t(width) * std::uint64_t(height) < 4 * std::uint64_t(triangle_count(scene)))
        return 1;
    const int bands = (height + detail::kMinBandRows - 1) / detail::kMinBandRows;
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
    // A drawing's state: the whole image, or (several threads) one band at a time.
    auto make_context = [&]() {
        Context ctx{.scene = scene,
                    .options = options,
                    .frame = frame,
                    .shadow_maps = shadow_maps,
                    .image = image};
        ctx.table = TableSteps{&table};
        ctx.row_cleared.assign(std::size_t(height), 0);
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == LightType::Directional)
                ctx.directional_L[i] = -glm::normalize(scene.lights[i].direction);
        ctx.needs_surface_point = !ctx.frame.orthographic;
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == LightType::Point || ctx.shadow_maps[i].active)
                ctx.needs_surface_point = true;
        return ctx;
    };
    RenderStats stats;
    if (Sink::enabled || threads == 1) {
        Context ctx = make_context();
        for (std::size_t k = 0; k < order.size(); ++k) {
            if (options.steps)
                draw_object<Sink, TableSteps>(ctx, sink, order[k]);
            else
                draw_object<Sink, ReferenceSteps>(ctx, sink, order[k]);
            if (options.progress) options.progress(float(k + 1) / float(order.size()));
        }
        finish_rows(ctx);
        stats = ctx.stats;
    } else if constexpr (!Sink::enabled) {
        // The geometry once, here (its errors and counts are one thread's), then the bands
        // of rows, each thread taking the next band as it finishes one, so a thread on a
        // busier core takes fewer. The calling thread reports the progress.
        Context geometry = make_context();
        PreparedScene prepared;
        prepare_scene(geometry, order, band_rows(height, threads), prepared);
        stats = geometry.stats;
        const int bands = int(prepared.band_start.size()) - 1;
        std::atomic<int> next_band{0}, bands_done{0};
        std::vector<RenderStats> results(static_cast<std::size_t>(threads));
        auto run = [&](int part) {
            Context ctx = make_context();
            for (int b; (b = next_band.fetch_add(1, std::memory_order_relaxed)) < bands;) {
                draw_band(ctx, prepared, b);
                const int done = bands_done.fetch_add(1, std::memory_order_relaxed) + 1;
                if (part == 0 && options.progress) options.progress(float(done) / float(bands));
            }
            results[std::size_t(part)] = ctx.stats;
        };
        run_parallel(threads, run);  // kept threads (workers.h); rethrows the first error
        if (options.progress) options.progress(1.0f);  // the last band may be another's
        for (const RenderStats& s : results) {
            stats.scanlines += s.scanlines;
            stats.pixels_tested += s.pixels_tested;
            stats.pixels_written += s.pixels_written;
            stats.lighting_evaluations += s.lighting_evaluations;  // Phong's pixels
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
