// What a lesson step shows, as data (shadelab/course/step_view.h): which view a step asks
// for, the three shading modes compared, a row's profile, the Monte Carlo estimate beside
// the local model.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "shadelab/course/lesson.h"
#include "shadelab/course/step_view.h"

namespace {

using namespace shadelab;
using namespace shadelab::course;

const std::filesystem::path kLessons =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons";

}  // namespace

TEST_CASE("A step shows its own view, else its target's derivation, else its render",
          "[lessons][step-view]") {
    Step step;
    CHECK(show_of(step) == Show::Image);
    step.target = StepName{};
    CHECK(show_of(step) == Show::Derivation);
    step.show = Show::RowProfile;
    CHECK(show_of(step) == Show::RowProfile);
}

TEST_CASE("A row profile holds every column of the row and says which were drawn",
          "[lessons][step-view]") {
    // A 3×2 image: row 1 is (0.2, 0.4, 0.6) at x = 0 (drawn), background at x = 1, (1, 1, 1)
    // at x = 2 (drawn).
    Image im;
    im.width = 3;
    im.height = 2;
    im.color.assign(6, glm::vec3(0.0f));
    im.depth.assign(6, std::numeric_limits<float>::infinity());
    im.color[3] = {0.2f, 0.4f, 0.6f};
    im.depth[3] = 0.5f;
    im.color[4] = {0.1f, 0.1f, 0.1f};
    im.color[5] = glm::vec3(1.0f);
    im.depth[5] = -0.25f;
    const RowProfile p = row_profile(im, 1);
    CHECK(p.y == 1);
    REQUIRE(p.columns.size() == 3);
    CHECK(p.columns[0].x == 0);
    CHECK(p.columns[0].drawn);
    CHECK(p.columns[0].I_p == glm::vec3(0.2f, 0.4f, 0.6f));
    CHECK_FALSE(p.columns[1].drawn);
    CHECK(p.columns[1].I_p == glm::vec3(0.1f));
    CHECK(p.columns[2].x == 2);
    CHECK(p.columns[2].drawn);
    SECTION("a row outside the image has no columns") {
        CHECK(row_profile(im, 2).columns.empty());
        CHECK(row_profile(im, -1).columns.empty());
    }
}

TEST_CASE("The comparison is the step's scene under flat, Gouraud and Phong, in that order",
          "[lessons][step-view]") {
    const Lesson lesson = load_lesson(kLessons / "01_what_is_shading.json", false);
    const StepState state = state_at(lesson, 3);
    const std::vector<ModeRender> modes = step_comparison(state);
    REQUIRE(modes.size() == 3);
    const ShadingMode order[3] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    for (int k = 0; k < 3; ++k) {
        INFO("mode " << k);
        CHECK(modes[std::size_t(k)].mode == order[k]);
        // Recomputed independently: the state's render with only the mode changed.
        RenderOptions o = state.options;
        o.shading = order[k];
        Image image;
        const RenderStats stats = render(state.scene, o, image);
        CHECK(modes[std::size_t(k)].stats.lighting_evaluations == stats.lighting_evaluations);
        CHECK(modes[std::size_t(k)].stats.pixels_written == stats.pixels_written);
        CHECK(modes[std::size_t(k)].image.color == image.color);
    }
    // Phong evaluates the local model at every pixel it writes.
    CHECK(modes[2].stats.lighting_evaluations >= modes[2].stats.pixels_written);
}

TEST_CASE("A step's row profile is its row of the step's render", "[lessons][step-view]") {
    const Lesson lesson = load_lesson(kLessons / "08_flat_mach_bands.json", false);
    const Step& step = lesson.steps[1];
    REQUIRE(show_of(step) == Show::RowProfile);
    const Rendered r = render_state(state_at(lesson, 1));
    const RowProfile p = step_row_profile(step, r);
    CHECK(p.y == step.row);
    REQUIRE(p.columns.size() == std::size_t(r.image.width));
    bool any = false;
    for (const RowSample& s : p.columns) {
        const std::size_t i = std::size_t(step.row) * std::size_t(r.image.width) + std::size_t(s.x);
        CHECK(s.I_p == r.image.color[i]);
        CHECK(s.drawn == std::isfinite(r.image.depth[i]));
        any = any || s.drawn;
    }
    CHECK(any);  // the row crosses the sphere
}

TEST_CASE("The path-traced view has the local render's size and the means around the target",
          "[lessons][step-view]") {
    const Lesson lesson = load_lesson(kLessons / "02_rendering_equation.json", false);
    const Step& step = lesson.steps[3];
    REQUIRE(show_of(step) == Show::PathTrace);
    REQUIRE(step.target);
    const StepState state = state_at(lesson, 3);
    const Rendered local = render_state(state);
    const PathTraceView v = step_path_trace(step, state, local);
    CHECK(v.samples == kStepPathSamples);
    CHECK(v.image.width == local.image.width);
    CHECK(v.image.height == local.image.height);
    CHECK(v.rays > 0);
    REQUIRE(v.around);
    CHECK(v.around->x == step.target->x);
    CHECK(v.around->y == step.target->y);
    // The target (103, 107) is well inside the 200×150 image: all 25 pixels count.
    glm::vec3 local_sum(0.0f), estimate_sum(0.0f);
    for (int y = step.target->y - 2; y <= step.target->y + 2; ++y)
        for (int x = step.target->x - 2; x <= step.target->x + 2; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(v.image.width) + std::size_t(x);
            local_sum += local.image.color[i];
            estimate_sum += v.image.color[i];
        }
    for (int c = 0; c < 3; ++c) {
        // The same sums in the same order: equal to float rounding.
        CHECK_THAT(v.around->local[c], Catch::Matchers::WithinAbs(local_sum[c] / 25.0f, 1e-6));
        CHECK_THAT(v.around->estimate[c],
                   Catch::Matchers::WithinAbs(estimate_sum[c] / 25.0f, 1e-6));
    }
}
