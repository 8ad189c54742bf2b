// What a lesson step shows beside its narration, as data: computed here once, then drawn by
// the slides (`shadelab figure lesson`), printed by `shadelab lesson show` and laid out by
// the player. The comparison of the three shading modes, the profile of one pixel row, the
// Monte Carlo estimate of the rendering equation beside the local model. (The derivation of
// a step's target: derivation_text in shadelab/course/question.h.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/course/lesson.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"

namespace shadelab::course {

// A shading mode's Japanese name, as the lessons write it: フラット, グーロー, フォン.
const char* mode_name_ja(ShadingMode m);
// What a step points at, in one language ("vertex 2 of object 0", "物体 0 の頂点 2"; ja+en:
// the Japanese): the lesson panel, the player's step heading, `lesson show` and the slides.
std::string target_name(const StepName& n, Language l);

// What the step shows: its `show`, else its target's derivation when it has a target, else
// the render.
Show show_of(const Step& step);

// ------------------------------------------------------------------------------------------
// Show::Comparison
// ------------------------------------------------------------------------------------------

// One shading mode's render (untraced) with its counts.
struct ModeRender {
    ShadingMode mode = ShadingMode::Flat;
    Image image;
    RenderStats stats;
};
// The scene under flat, Gouraud and Phong shading, in that order, each with `options`
// otherwise unchanged (size, shadows).
std::vector<ModeRender> compare_modes(const Scene& scene, const RenderOptions& options);
// The same for a step's state (its scene and options).
std::vector<ModeRender> step_comparison(const StepState& state);

// ------------------------------------------------------------------------------------------
// Show::RowProfile
// ------------------------------------------------------------------------------------------

// One column of a pixel row: the image's value I_p there, and whether anything was drawn
// there (a finite depth) or it is the background.
struct RowSample {
    int x = 0;
    glm::vec3 I_p{0.0f};
    bool drawn = false;
};
struct RowProfile {
    int y = -1;
    std::vector<RowSample> columns;  // every column, left to right; none when y is outside
};
// Row y of an image (no columns when y is not a row of the image).
RowProfile row_profile(const Image& image, int y);
// The row profile a step shows: its `row` of the render of its state.
RowProfile step_row_profile(const Step& step, const Rendered& rendered);

// ------------------------------------------------------------------------------------------
// Show::PathTrace
// ------------------------------------------------------------------------------------------

inline constexpr int kStepPathSamples = 16;  // paths per pixel (3 diffuse bounces)

// The local model and the Monte Carlo estimate over the 5×5 pixels around a pixel (the
// means of the pixels inside the image: 400 paths, less noise than 16).
struct PathTraceAround {
    int x = 0, y = 0;
    glm::vec3 local{0.0f};     // the local model's render
    glm::vec3 estimate{0.0f};  // the rendering equation's estimate
};
struct PathTraceView {
    Image image;                            // the estimate, the size of the local model's render
    int samples = 0;                        // paths per pixel
    std::uint64_t rays = 0;                 // camera, bounce and shadow rays
    std::optional<PathTraceAround> around;  // when the step's target is a pixel
};
// The rendering equation estimated for a step's state (kStepPathSamples paths per pixel, the
// state's shadows) at the size of `local`, the render of that state by the local model.
PathTraceView step_path_trace(const Step& step, const StepState& state, const Rendered& local);

}  // namespace shadelab::course
