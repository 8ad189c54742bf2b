// What a lesson step shows beside its narration, as data (shadelab/course/step_view.h): the
// three shading modes compared, one row's profile, the Monte Carlo estimate of the rendering
// equation beside the local model.
#include "shadelab/course/step_view.h"

#include <cmath>

#include "shadelab/path_trace.h"

namespace shadelab::course {

const char* mode_name_ja(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat:
            return "フラット";
        case ShadingMode::Gouraud:
            return "グーロー";
        case ShadingMode::Phong:
            return "フォン";
    }
    return "?";
}

std::string target_name(const StepName& n, Language l) {
    if (l == Language::English) return to_string(n);
    const std::string object = "物体 " + std::to_string(n.object);
    switch (n.kind) {
        case StepName::Kind::WholeObject:
            return object;
        case StepName::Kind::MeshVertex:
            return object + " の頂点 " + std::to_string(n.vertex);
        case StepName::Kind::MeshTriangle:
            return object + " の三角形 " + std::to_string(n.triangle);
        case StepName::Kind::Scanline:
            return object + " の三角形 " + std::to_string(n.triangle) +
                   " の走査線 y = " + std::to_string(n.y);
        case StepName::Kind::Pixel:
            return "画素 (" + std::to_string(n.x) + ", " + std::to_string(n.y) + ")";
    }
    return to_string(n);
}

Show show_of(const Step& step) {
    return step.show.value_or(step.target ? Show::Derivation : Show::Image);
}

std::vector<ModeRender> compare_modes(const Scene& scene, const RenderOptions& options) {
    std::vector<ModeRender> out;
    for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        RenderOptions o = options;
        o.shading = m;
        ModeRender r;
        r.mode = m;
        r.stats = render(scene, o, r.image);
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<ModeRender> step_comparison(const StepState& state) {
    return compare_modes(state.scene, state.options);
}

RowProfile row_profile(const Image& image, int y) {
    RowProfile p;
    p.y = y;
    if (y < 0 || y >= image.height) return p;
    const int w = image.width;
    p.columns.reserve(std::size_t(w));
    for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        p.columns.push_back({x, image.color[i], std::isfinite(image.depth[i])});
    }
    return p;
}

RowProfile step_row_profile(const Step& step, const Rendered& rendered) {
    return row_profile(rendered.image, step.row);
}

PathTraceView step_path_trace(const Step& step, const StepState& state, const Rendered& local) {
    PathTraceOptions o;
    o.width = local.image.width;
    o.height = local.image.height;
    o.shadows = state.options.shadows;
    PathTracer tracer(state.scene, o);
    PathTraceView v;
    v.samples = kStepPathSamples;
    tracer.add_samples(v.samples);
    v.image = tracer.image();
    v.rays = tracer.stats().rays;
    if (step.target && step.target->kind == StepName::Kind::Pixel) {
        // The mean over the 5×5 pixels around the target: 400 paths, less noise than 16.
        const Image& gi = v.image;
        glm::vec3 g(0.0f), c(0.0f);
        int n = 0;
        for (int y = step.target->y - 2; y <= step.target->y + 2; ++y)
            for (int x = step.target->x - 2; x <= step.target->x + 2; ++x) {
                if (x < 0 || y < 0 || x >= gi.width || y >= gi.height) continue;
                const std::size_t i = std::size_t(y) * std::size_t(gi.width) + std::size_t(x);
                g += gi.color[i];
                c += local.image.color[i];
                ++n;
            }
        g /= float(n);
        c /= float(n);
        v.around = PathTraceAround{step.target->x, step.target->y, c, g};
    }
    return v;
}

}  // namespace shadelab::course
