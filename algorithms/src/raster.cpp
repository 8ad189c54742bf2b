// The rasterizer's entry points (docs/lecture.md §4.4): a render is its frame, its shadow
// maps, then its objects, opaque first, each drawn by the teaching path (raster/scanline.cpp)
// with a sink (NoTrace or a TraceRecorder) and a step policy (the reference functions or a
// table of them). The rooms and their seams: raster/internal.h, docs/architecture.md.
#include "shadelab/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "raster/internal.h"

namespace shadelab {

PixelRange pixel_centres_in(float lo, float hi, int limit) {
    // Centre c + 0.5 >= lo  <=>  c >= lo − 0.5; centre < hi  <=>  c < hi − 0.5.
    const float first = std::ceil(lo - 0.5f);
    const float end = std::ceil(hi - 0.5f);
    // NaN (a step table's x_a may be one) gives an empty range, never an int of NaN.
    const int f = !(first >= 0.0f) ? 0 : (first > float(limit) ? limit : int(first));
    const int e = !(end >= 0.0f) ? 0 : (end > float(limit) ? limit : int(end));
    return {f, std::max(f, e)};
}

std::vector<std::uint8_t> to_rgb8(const Image& image) {
    std::vector<std::uint8_t> out(image.color.size() * 3);
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float v = std::clamp(image.color[i][c], 0.0f, 1.0f);  // NaN: only from a table
            out[3 * i + c] = std::uint8_t(std::lround(v * 255.0f));
        }
    }
    return out;
}

namespace {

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
    image.color.assign(std::size_t(width) * std::size_t(height), scene.background);
    image.depth.assign(image.color.size(), std::numeric_limits<float>::infinity());
    // A step table's empty entries take the reference functions.
    StepFunctions table = options.steps ? *options.steps : reference_steps();
    complete_steps(table);
    Context ctx{scene,
                options,
                make_frame(scene.camera, width, height),
                make_shadow_maps(scene, options),
                image,
                RenderStats{},
                TableSteps{&table},
                {},
                {},
                {},
                LocalModel{},
                true,
                PhongBatch{}};
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == LightType::Directional)
            ctx.directional_L[i] = -glm::normalize(scene.lights[i].direction);
    ctx.needs_surface_point = !ctx.frame.orthographic;
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == LightType::Point || ctx.shadow_maps[i].active)
            ctx.needs_surface_point = true;
    sink.begin_render(scene, width, height, options.shading ? *options.shading : scene.shading);

    // 2. Opaque objects first, then transparent ones over them.
    std::vector<std::uint32_t> order;
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
            if (scene.materials[scene.objects[i].material].transparent == (pass == 1))
                order.push_back(i);
        }
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (options.steps)
            draw_object<Sink, TableSteps>(ctx, sink, order[k]);
        else
            draw_object<Sink, ReferenceSteps>(ctx, sink, order[k]);
        if (options.progress) options.progress(float(k + 1) / float(order.size()));
    }
    sink.end_render();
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
