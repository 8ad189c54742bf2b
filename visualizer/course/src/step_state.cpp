// The state of a lesson's scene at a step (every `set` of the steps up to it applied, in the
// shading mode then in force, with the lesson's trace options) and its traced render.
#include "shadelab/course/lesson.h"

#include <atomic>

#include "shadelab/error.h"

namespace shadelab::course {

void apply(const Parameters& p, Scene& scene, RenderOptions& options, const std::string& place) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (p.material && *p.material != i) continue;
        Material& m = scene.materials[i];
        if (p.n) m.n = *p.n;
        if (p.K_d) m.K_d = *p.K_d;
        if (p.K_r) {
            m.K_r = *p.K_r;
            m.specular = SpecularModel::Constant;
        }
        if (p.ambient) m.ambient = *p.ambient;
        if (p.ambient_fraction) m.ambient_fraction = *p.ambient_fraction;
        if (p.ambient_constant) m.ambient_constant = *p.ambient_constant;
        if (p.transparent) m.transparent = *p.transparent;
        if (p.K_0) m.K_0 = *p.K_0;
        if (p.K_1) m.K_1 = *p.K_1;
        if (p.p) m.p = *p.p;
    }
    if (p.light_position || p.L_p) {
        const std::uint32_t l = p.light.value_or(0);
        if (l >= scene.lights.size())
            throw InputError(ErrorCode::BadReference, place,
                             "light " + std::to_string(l) + " does not exist; the scene has " +
                                 std::to_string(scene.lights.size()));
        if (p.light_position) {
            scene.lights[l].position = *p.light_position;
            scene.lights[l].type = LightType::Point;
        }
        if (p.L_p) scene.lights[l].L_p = *p.L_p;
    }
    if (p.shadows) options.shadows = *p.shadows;
}

StepState state_at(const Lesson& lesson, std::size_t step) {
    StepState st;
    st.scene = lesson.scene;
    st.options.shadows = lesson.shadows;
    if (lesson.shading) st.options.shading = *lesson.shading;
    if (lesson.image) {
        st.scene.width = (*lesson.image)[0];
        st.scene.height = (*lesson.image)[1];
    }
    for (std::size_t k = 0; k <= step && k < lesson.steps.size(); ++k) {
        const Step& s = lesson.steps[k];
        apply(s.set, st.scene, st.options, lesson.file + ": /steps/" + std::to_string(k) + "/set");
        if (s.shading) st.options.shading = *s.shading;
    }
    st.trace.level = lesson.trace.level;
    if (lesson.trace.region) {
        st.trace.region_x0 = (*lesson.trace.region)[0];
        st.trace.region_y0 = (*lesson.trace.region)[1];
        st.trace.region_x1 = (*lesson.trace.region)[2];
        st.trace.region_y1 = (*lesson.trace.region)[3];
    }
    if (lesson.trace.object) st.trace.object = *lesson.trace.object;
    return st;
}

namespace {
std::atomic<std::uint64_t> renders{0};
}  // namespace

std::size_t state_origin(const Lesson& lesson, std::size_t step) {
    while (step > 0 && step < lesson.steps.size() && lesson.steps[step].set == Parameters{} &&
           !lesson.steps[step].shading)
        --step;
    return step;
}

std::uint64_t render_state_count() {
    return renders.load();
}

Rendered render_state(const StepState& state) {
    renders.fetch_add(1);
    Rendered r;
    TraceRecorder recorder(r.trace, state.trace);
    r.stats = render(state.scene, state.options, r.image, recorder);
    return r;
}

}  // namespace shadelab::course
