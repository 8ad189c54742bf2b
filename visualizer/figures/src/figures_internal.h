// What the figure files share: the loaded scene, its traced render, the page frame, and the
// "prepare, then draw" split (every error is thrown while preparing, before any file is
// opened).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "canvas.h"
#include "shadelab/figures/figure.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab::figures {

// A figure ready to draw: `pages` pages (1 unless a step sequence), drawn by `draw`.
struct Drawing {
    int pages = 1;
    std::function<void(Canvas&, int)> draw;
};

// The scene a request draws, and the name it goes by in captions and messages.
struct SceneInput {
    Scene scene;
    std::string label;  // the file name as given ("lessons/scenes/single_triangle.json")
    std::string name;   // its file name without directories
};

// A render with its full trace (or the trace of one object / triangle).
struct Traced {
    Image image;
    Trace trace;
    RenderStats stats;
};
Traced render_traced(const Scene& scene, const RenderOptions& options, TraceOptions trace = {});
Image render_plain(const Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);
std::vector<std::uint8_t> to_rgb(const Image& image);  // 8-bit RGB, clamped

// The page's title (top left), the caption (bottom, grey: what it was made from); returns the
// content box between them.
Box frame(Canvas& c, const std::string& title_en, const std::string& title_ja,
          const std::string& caption);
// Pushes the sorted positions apart to at least `gap`, keeping them within [lo, hi]
// (labels along an axis); returns the new positions in the input order.
std::vector<double> spread(const std::vector<double>& at, double gap, double lo, double hi);
// "(0.941, 0.632, 0.322)" or "0.613", as the derivations print it (format_rgb).
std::string rgb_text(glm::vec3 v);
// A colour of the figure for an intensity (clamped linear RGB).
Rgb to_colour(glm::vec3 v);

Drawing prepare_scanline(const Request& r, const SceneInput& in);
Drawing prepare_averaging(const Request& r, const SceneInput& in);
Drawing prepare_reflection(const Request& r, const SceneInput& in);
Drawing prepare_transparency(const Request& r, const SceneInput& in);
Drawing prepare_reflection_sequence(const Request& r, const SceneInput& in);
Drawing prepare_shadings(const Request& r, const SceneInput& in);
Drawing prepare_mach_bands(const Request& r, const SceneInput& in);
Drawing prepare_flagship(const Request& r, const SceneInput& in);
Drawing prepare_rendering_equation(const Request& r, const SceneInput& in);
Drawing prepare_gouraud_phong(const Request& r, const SceneInput& in);
// One image row's intensity per column from a trace of that row (the last pixel record written
// at a column wins, as in the image), the channels' mean; -1 where nothing was drawn. `edges`:
// the columns where a span starts.
std::vector<float> row_profile(const Trace& t, int width, std::vector<int>* edges);
// The lesson's slides (fig_lesson.cpp): loads the lesson, poses its questions, renders each
// step's state; throws the lessons module's located errors and a bad range's.
Drawing prepare_lesson(const Request& r);

// DIR/index.html: every figure of the set with its PNG, links to its PDF and SVG, and the
// command that makes it (index.cpp).
void write_index(const std::filesystem::path& dir, const std::vector<SetEntry>& entries);

// An animated GIF of frames (BGRA as Cairo draws them), `delay_cs` hundredths of a second
// each; throws InputError naming the file if it cannot be written.
void write_gif(const std::filesystem::path& out,
               const std::vector<std::vector<std::uint8_t>>& frames, int width, int height,
               int delay_cs);

}  // namespace shadelab::figures
