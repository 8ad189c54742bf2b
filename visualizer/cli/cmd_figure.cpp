// `shadelab figure KIND [options] --out FILE`, `shadelab figure --spec FILE` and
// `shadelab figures --out DIR`: the lecture's figures from scenes and their traces
// (visualizer/figures, docs/figures.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/course/lesson.h"
#include "shadelab/error.h"
#include "shadelab/figures/figure.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/scene_file.h"

namespace shadelab::cli {

namespace {

const std::filesystem::path kLessons = std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons";

struct FigureArgs {
    std::string kind, lesson, scene, out, spec, format, size = "slide", lang, steps,
                                                        font = "IPAexGothic";
    std::string csv =
        (std::filesystem::path(SHADELAB_SOURCE_DIR) / "bench" / "scaling.csv").string();
    std::string over = "pixels";
    double dpi = 150;
    std::int64_t object = -1, triangle = -1, vertex = -1;
    int scanline = -1, pixel = -1, row = -1, first = -1, last = -1;
    double azimuth = 1e9, elevation = 1e9;
    bool grid = false, no_formulas = false;
};

figures::Format format_of(const std::string& out, const std::string& asked) {
    std::string ext = std::filesystem::path(out).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    std::string format = asked;
    if (format.empty()) {
        if (ext == ".pdf" || ext == ".svg" || ext == ".png")
            format = ext.substr(1);
        else if (ext == ".gif")
            format = "png";
        else
            throw InputError(ErrorCode::BadArgument, "--out",
                             "'" + out +
                                 "': cannot tell the format from the name; use a .pdf, "
                                 ".svg, .png or .gif name, or --format");
    }
    return format == "svg"   ? figures::Format::Svg
           : format == "png" ? figures::Format::Png
                             : figures::Format::Pdf;
}

// `shadelab figure scaling`: bench/scaling.sh's table as a chart (docs/performance.md).
figures::ScalingPlot scaling_plot_of(const FigureArgs& a) {
    figures::ScalingPlot p;
    if (a.out.empty())
        throw InputError(ErrorCode::BadArgument, "--out", "no output file given (--out FILE)");
    p.csv = a.csv;
    p.over = a.over == "triangles" ? figures::ScalingAxis::Triangles : figures::ScalingAxis::Pixels;
    p.out = a.out;
    p.format = format_of(a.out, a.format);
    p.size = a.size == "column" ? figures::Size::Column : figures::Size::Slide;
    p.dpi = a.dpi;
    p.language = chosen_language(a.lang);
    p.font = a.font;
    formats::note_input(a.csv, "the table (--csv)");
    formats::refuse_overwriting_input(a.out, "--out");
    return p;
}

figures::Request request_of(const FigureArgs& a) {
    figures::Request r;
    const auto kind = figures::parse_kind(a.kind);
    if (!kind)
        throw InputError(
            ErrorCode::BadArgument, "figure",
            "unknown figure kind '" + a.kind + "', expected one of: " + figures::kind_names());
    r.kind = *kind;
    r.scene = a.scene;
    // Lesson slides without --out: LESSON.pdf in the working directory.
    const std::string out = a.out.empty() && r.kind == figures::Kind::Lesson && !a.lesson.empty()
                                ? std::filesystem::path(a.lesson).stem().string() + ".pdf"
                                : a.out;
    if (out.empty())
        throw InputError(ErrorCode::BadArgument, "--out", "no output file given (--out FILE)");
    r.out = out;
    r.format = format_of(out, a.format);
    r.size = a.size == "column" ? figures::Size::Column
             : a.size == "a4"   ? figures::Size::A4
                                : figures::Size::Slide;
    if (r.kind == figures::Kind::Lesson) {
        if (a.lesson.empty())
            throw InputError(ErrorCode::BadArgument, "figure lesson",
                             "which lesson? give its file: shadelab figure lesson FILE --out "
                             "slides.pdf");
        r.lesson = a.lesson;
        if (!a.steps.empty()) r.lesson_steps = figures::parse_step_range(a.steps);
    } else if (!a.lesson.empty()) {
        throw InputError(ErrorCode::BadArgument, a.lesson,
                         "figure " + a.kind + " takes no file (only figure lesson FILE does)");
    } else if (!a.steps.empty() && a.steps != "scanlines" && a.steps != "pixels") {
        throw InputError(ErrorCode::BadArgument, "--steps",
                         "'" + a.steps + "': expected scanlines or pixels");
    }
    r.dpi = a.dpi;
    r.language = chosen_language(a.lang);
    r.grid = a.grid;
    r.formulas = !a.no_formulas;
    r.font = a.font;
    if (a.object >= 0) r.selection.object = std::uint32_t(a.object);
    if (a.triangle >= 0) r.selection.triangle = std::uint32_t(a.triangle);
    if (a.vertex >= 0) r.selection.vertex = std::uint32_t(a.vertex);
    if (a.scanline >= 0) r.selection.scanline = a.scanline;
    if (a.pixel >= 0) r.selection.pixel = a.pixel;
    if (a.row >= 0) r.selection.row = a.row;
    if (a.azimuth < 1e8) r.selection.view_azimuth = a.azimuth;
    if (a.elevation < 1e8) r.selection.view_elevation = a.elevation;
    if (!a.steps.empty() && r.kind != figures::Kind::Lesson) {
        figures::Steps s;
        s.pixels = a.steps == "pixels";
        if (a.first >= 0) s.first = a.first;
        if (a.last >= 0) s.last = a.last;
        if (s.first && s.last && *s.last < *s.first)
            throw InputError(ErrorCode::BadArgument, "--last", "expected --last >= --first");
        r.steps = s;
    } else if (a.first >= 0 || a.last >= 0) {
        throw InputError(ErrorCode::BadArgument, "--first",
                         "--first and --last choose steps: give --steps scanlines|pixels too");
    }
    return r;
}

// What a figure reads, read before anything is drawn, so that its output is refused when it
// would replace one of them (input_files.h): the lesson and the lesson's scene, or the scene
// (the kind's shipped one by default); and the OBJ files the scene names.
void refuse_overwriting_inputs(const figures::Request& r, const std::string& option) {
    if (r.kind == figures::Kind::Lesson) {
        formats::note_input(r.lesson, "the lesson file");
        (void)course::load_lesson(r.lesson, false);
    } else {
        const std::filesystem::path scene =
            r.scene.empty() ? figures::default_scene(r.kind, kLessons) : r.scene;
        formats::note_input(scene, "the scene file");
        (void)formats::load_scene(scene);
    }
    formats::refuse_overwriting_input(r.out, option);
}

void report(const figures::Written& w, double ms) {
    for (const auto& f : w.files) std::printf("%s\n", f.string().c_str());
    if (w.files.size() > 1) std::printf("%zu files, %.0f ms\n", w.files.size(), ms);
}

void run_figure(const FigureArgs& a) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    if (!a.spec.empty()) {
        if (!a.kind.empty())
            throw InputError(ErrorCode::BadArgument, "--spec",
                             "give either a KIND or --spec FILE, not both");
        const std::vector<figures::Request> requests = figures::load_spec(a.spec);
        // Every entry's output against every file the spec reads, before any is drawn.
        for (const figures::Request& r : requests) refuse_overwriting_inputs(r, "out");
        for (const figures::Request& r : requests) {
            const figures::Written w = figures::make_figure(r, kLessons);
            for (const auto& f : w.files) std::printf("%s\n", f.string().c_str());
        }
        return;
    }
    if (a.kind == "scaling") {
        report(figures::plot_scaling(scaling_plot_of(a)),
               std::chrono::duration<double, std::milli>(clock::now() - start).count());
        return;
    }
    if (a.kind.empty())
        throw InputError(
            ErrorCode::BadArgument, "figure",
            "which figure? give a KIND (" + figures::kind_names() + ") or --spec FILE");
    const figures::Request r = request_of(a);
    refuse_overwriting_inputs(r, "--out");
    const figures::Written w = figures::make_figure(r, kLessons);
    report(w, std::chrono::duration<double, std::milli>(clock::now() - start).count());
}

void run_figures(const std::string& dir, const std::string& size, double dpi) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto entries = figures::make_figure_set(
        dir, kLessons, size == "column" ? figures::Size::Column : figures::Size::Slide, dpi,
        [](const figures::SetEntry& e, int k, int total) {
            std::printf("[%2d/%d] %-18s %-2s %-3s %7.1f ms  %s\n", k, total,
                        std::string(to_string(e.request.kind)).c_str() + 0,
                        std::string(to_string(e.request.language)).c_str(),
                        e.request.out.extension().string().c_str() + 1, e.seconds * 1e3,
                        e.request.out.string().c_str());
            std::fflush(stdout);
        });
    const double s = std::chrono::duration<double>(clock::now() - start).count();
    std::size_t files = 0;
    for (const figures::SetEntry& e : entries) files += e.files.size();
    std::printf("%zu files and %s in %.2f s\n", files,
                (std::filesystem::path(dir) / "index.html").string().c_str(), s);
}

}  // namespace

void add_figure_command(CLI::App& app) {
    auto a = std::make_shared<FigureArgs>();
    CLI::App* cmd = app.add_subcommand(
        "figure", "Draw one of the lecture's figures from a scene and its trace (PDF, SVG, PNG)");
    cmd->add_option("kind", a->kind,
                    "The figure: " + figures::kind_names() +
                        "; or scaling (bench/scaling.sh's table as a chart)");
    cmd->add_option("file", a->lesson, "lesson: the lesson file (lessons/lessons/*.json)");
    cmd->add_option("--spec", a->spec, "Draw the figures a figure spec (JSON) names");
    cmd->add_option("--scene", a->scene, "Scene file (default: the kind's lesson scene)");
    cmd->add_option("--out,-o", a->out, "Output file: .pdf, .svg, .png (or .gif for --steps)");
    cmd->add_option("--format", a->format, "pdf | svg | png (default: from the --out name)")
        ->check(CLI::IsMember({"pdf", "svg", "png"}));
    cmd->add_option("--size", a->size,
                    "slide (16:9, default) | column (A4 column, 85 mm) | a4 (lesson: A4 landscape)")
        ->check(CLI::IsMember({"slide", "column", "a4"}));
    cmd->add_option("--dpi", a->dpi, "PNG resolution (default 150)")
        ->check(finite_validator())
        ->check(CLI::Range(10.0, 1200.0));
    cmd->add_option("--object", a->object, "Object index (default 0)")->check(index_validator());
    cmd->add_option("--triangle", a->triangle, "Mesh triangle of the object (default 0)")
        ->check(index_validator());
    cmd->add_option("--scanline", a->scanline, "Pixel row y (default: the triangle's middle row)")
        ->check(CLI::Range(0, 8191));
    cmd->add_option("--pixel", a->pixel, "Pixel column x on that row (default: the span's middle)")
        ->check(CLI::Range(0, 8191));
    cmd->add_option("--vertex", a->vertex,
                    "Mesh vertex (averaging; default: one facing the camera)")
        ->check(index_validator());
    cmd->add_option("--row", a->row, "Image row (mach-bands; default: the middle row)")
        ->check(CLI::Range(0, 8191));
    cmd->add_option("--azimuth", a->azimuth, "Averaging: the 3-D view's azimuth, degrees (30)")
        ->check(CLI::Range(-360.0, 360.0));
    cmd->add_option("--elevation", a->elevation, "Averaging: the 3-D view's elevation (35)")
        ->check(CLI::Range(-90.0, 90.0));
    cmd->add_flag("--grid", a->grid, "Scanline: the pixel grid with the pixels written so far");
    cmd->add_flag("--no-formulas", a->no_formulas, "Scanline: leave out the formulas");
    cmd->add_option("--steps", a->steps,
                    "scanline: scanlines|pixels, a step sequence (PDF: one page each, PNG: "
                    "numbered frames, .gif: an animation); lesson: the steps A-B drawn");
    cmd->add_option("--first", a->first, "First step (row or column)")->check(CLI::Range(0, 8191));
    cmd->add_option("--last", a->last, "Last step (row or column)")->check(CLI::Range(0, 8191));
    cmd->add_option("--font", a->font, "Text font family (default IPAexGothic)");
    cmd->add_option("--csv", a->csv,
                    "Scaling: the table bench/scaling.sh wrote (default bench/scaling.csv)");
    cmd->add_option("--over", a->over, "Scaling: pixels (the size sweep) or triangles")
        ->check(CLI::IsMember({"pixels", "triangles"}));
    add_lang_option(cmd, a->lang);
    cmd->callback([a] { run_figure(*a); });

    auto dir = std::make_shared<std::string>();
    auto size = std::make_shared<std::string>("slide");
    auto dpi = std::make_shared<double>(150);
    CLI::App* set = app.add_subcommand(
        "figures",
        "Write every figure in Japanese and English as PDF, SVG and PNG, with index.html");
    set->add_option("--out,-o", *dir, "Directory to write into (made when it does not exist)")
        ->required();
    set->add_option("--size", *size, "slide | column")->check(CLI::IsMember({"slide", "column"}));
    set->add_option("--dpi", *dpi, "PNG resolution (default 150)")
        ->check(finite_validator())
        ->check(CLI::Range(10.0, 1200.0));
    set->callback([dir, size, dpi] { run_figures(*dir, *size, *dpi); });
}

}  // namespace shadelab::cli
