// The lecture's figures, drawn with Cairo (shapes) and Pango (text) from a scene and the trace
// of its render: every number printed on a figure is a record of that trace. docs/figures.md.
// Outputs: PDF (fonts embedded), SVG (drawn glyphs plus the text as <text>), PNG at a DPI;
// a 16:9 slide or an A4 column; Japanese, English or both; a lesson's steps as slides.
// Depends on algorithms, formats and lessons.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/language.h"

namespace shadelab::figures {

enum class Kind {
    Scanline,            // 1: the scanline through P: a, b, I_a, I_b, I_p (§4.4.2 step 3)
    Averaging,           // 2: N_v = Σ N_i / m at one vertex (3-D view and flattened fan)
    Reflection,          // 3: Lambert (N, L, θ), Phong (N, L, R, V, α), cos^n α against α
    Transparency,        // 4: K_t against β for several p, K_0 and K_1
    ReflectionSequence,  // 5: diffuse → + specular → + ambient → + transparency
    Shadings,            // 6: flat / Gouraud / Phong at two tessellations, lighting counts
    MachBands,           // 7: a row's intensity under flat and Gouraud, under the strip
    Flagship,            // 8: the plane with four spheres and shadows
    RenderingEquation,   // 9: x, x′, x″ with g, ε, ρ, I beside the local model
    GouraudPhong,        // 10: one pixel and one row under Gouraud and Phong (lesson 15)
    Lesson,              // a lesson's steps as slides (Request::lesson); not in the set's loop
};
inline constexpr Kind kAllKinds[] = {
    Kind::Scanline,           Kind::Averaging,   Kind::Reflection, Kind::Transparency,
    Kind::ReflectionSequence, Kind::Shadings,    Kind::MachBands,  Kind::Flagship,
    Kind::RenderingEquation,  Kind::GouraudPhong};
std::string_view to_string(Kind k);  // "scanline", "averaging", ..., "lesson"
// The kind named `name`, or nullopt.
std::optional<Kind> parse_kind(std::string_view name);
// The kinds' names, "scanline, averaging, …", for messages and --help.
std::string kind_names();

enum class Format { Pdf, Svg, Png };
std::string_view to_string(Format f);  // "pdf", "svg", "png"
// 16:9 slide (254 × 142.9 mm), A4 column (85 × 64 mm), A4 landscape page (297 × 210 mm: the
// lesson slides as a handout).
enum class Size { Slide, Column, A4 };
std::string_view to_string(Size s);

// What to draw. Empty scene: the kind's shipped scene under lessons/scenes/ (default_scene).
// The selection picks records of the trace; unset members take the kind's defaults (the
// middle scanline of the triangle, the middle pixel of the span, the vertex with most faces).
struct Selection {
    std::optional<std::uint32_t> object;    // scene object index
    std::optional<std::uint32_t> triangle;  // mesh triangle index of that object
    std::optional<int> scanline;            // pixel row y
    std::optional<int> pixel;               // pixel column x on that row
    std::optional<std::uint32_t> vertex;    // mesh vertex index (averaging)
    std::optional<int> row;                 // image row (Mach bands)
    std::optional<double> view_azimuth;     // averaging: the 3-D view's azimuth and
    std::optional<double> view_elevation;   // elevation about the vertex normal, degrees
};

// A range of steps for a step sequence: the scanlines of the selected triangle from
// `first` to `last` (pixel rows), or the pixels of the selected scanline (`pixels`).
struct Steps {
    bool pixels = false;  // false: scanlines; true: the pixels of one scanline
    std::optional<int> first, last;
};

struct Request {
    Kind kind = Kind::Scanline;
    std::filesystem::path scene;  // empty: default_scene(kind)
    Selection selection;
    Language language = Language::English;
    Size size = Size::Slide;
    Format format = Format::Pdf;
    double dpi = 150;                  // PNG only
    bool formulas = true;              // scanline: the three formulas with the numbers substituted
    bool grid = false;                 // scanline: the pixel grid with the pixels written so far
    std::string font = "IPAexGothic";  // the text face (must hold Japanese for ja)
    std::optional<Steps> steps;        // scanline: a sequence (PDF pages, PNG frames, or a GIF)
    std::filesystem::path out;
    // Kind::Lesson: the lesson file (lessons/lessons/*.json) and the steps drawn, 1-based and
    // inclusive (unset: every step). The slides: a title page, then one slide per step; a
    // step with a question gives the question's slide and its answer's slide.
    std::filesystem::path lesson;
    std::optional<std::array<int, 2>> lesson_steps;
};

// "3-5" or "4" as a 1-based inclusive range of lesson steps; throws InputError(BadArgument,
// "--steps") for anything else. The range is checked against the lesson when it is drawn.
std::array<int, 2> parse_step_range(std::string_view text);

// The shipped scene a kind draws by default, relative to the source tree's lessons/.
std::filesystem::path default_scene(Kind k, const std::filesystem::path& lessons_dir);

// One text as laid out on its page: its plain text and its box in points from the page's
// top-left corner (what the layout tests measure: inside the page, apart from the others).
struct TextBox {
    std::string text;
    double x = 0, y = 0, w = 0, h = 0;
    int page = 0;  // the page (or frame) it was drawn on, 0-based
};

// What a call wrote.
struct Written {
    std::vector<std::filesystem::path> files;
    std::vector<std::string> texts;          // every text drawn (plain, without markup), in order
    std::vector<TextBox> boxes;              // the same texts with their boxes (PDF, SVG, PNG)
    double page_width = 0, page_height = 0;  // the page in points
};

// Draws the figure and writes it to request.out (for steps with PNG: out_001.png, …; with
// a .gif name: one animated GIF). Throws InputError for an unknown selection, a scene that
// lacks what the kind needs, a missing font or an unwritable path; nothing is left half-
// written (every file goes through a temporary file and a rename).
Written make_figure(const Request& request, const std::filesystem::path& lessons_dir);

// The `shadelab figure …` command that makes this request (scene paths as given).
std::string command_line(const Request& request);

// `shadelab figures --out DIR`: every kind in Japanese and English, as PDF, SVG and PNG, plus
// the scanline sweep as a multi-page PDF and a GIF, and DIR/index.html showing them all with
// the command that makes each. Each kind is prepared (rendered, traced) once for its six
// files. `progress` is told of every file written with the seconds it took.
struct SetEntry {
    Request request;
    double seconds = 0;  // preparing (shared by a kind's files, counted on its first) + drawing
    std::vector<std::filesystem::path> files;  // what it wrote (several for numbered pages)
};
// The set's folder: made (with its parents) when it does not exist yet; InputError naming it
// when it cannot be made or is not a folder.
void prepare_set_directory(const std::filesystem::path& dir);
std::vector<SetEntry> make_figure_set(
    const std::filesystem::path& dir, const std::filesystem::path& lessons_dir, Size size,
    double dpi, const std::function<void(const SetEntry&, int index, int total)>& progress);

// How the cost grows (docs/performance.md): bench/scaling.sh's CSV as a chart of the median
// frame time against the image's pixels (its size sweep) or the sphere's triangles (its
// triangle sweep), both axes logarithmic, one line per mode and run (untraced on 1 and 2
// threads, traced). Errors name the CSV's line.
enum class ScalingAxis { Pixels, Triangles };
struct ScalingRow {
    bool over_triangles = false;             // the sweep: sizes (false) or triangle counts (true)
    std::string scene, size, mode, threads;  // size "640x480"; threads "1", "2", … or "traced"
    double pixels = 0, triangles = 0, median_ms = 0, peak_rss_mb = 0;
};
std::vector<ScalingRow> read_scaling_csv(const std::filesystem::path& file);
struct ScalingPlot {
    std::filesystem::path csv;
    ScalingAxis over = ScalingAxis::Pixels;
    Language language = Language::English;
    Size size = Size::Slide;
    Format format = Format::Svg;
    double dpi = 150;
    std::string font = "IPAexGothic";
    std::filesystem::path out;
};
Written plot_scaling(const ScalingPlot& plot);

// A figure request from a spec file (JSON, docs/figures.md); relative paths are resolved
// against the spec's directory. Errors read "FILE: /json/pointer: problem".
std::vector<Request> load_spec(const std::filesystem::path& file);
// What load_spec does once the file is read: the spec `text`, with `label` naming it in errors
// and relative paths resolved against `base_dir` (what tests/fuzz/fuzz_spec.cpp calls).
std::vector<Request> parse_spec(std::string_view text, const std::string& label,
                                const std::filesystem::path& base_dir);
inline constexpr std::size_t kMaxSpecFileBytes = std::size_t(1) << 20;  // 1 MiB of JSON
inline constexpr std::size_t kMaxSpecJsonDepth = 8;                     // a spec needs 4

}  // namespace shadelab::figures
