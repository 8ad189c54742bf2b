// `shadelab render SCENE --shading MODE --out image.png [--trace FILE] [--size WxH]`:
// draws a scene with the instrumented rasterizer, optionally recording its trace.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/error.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

namespace shadelab::cli {

namespace {

struct RenderArgs {
    std::string scene, out, trace, shading, size, level = "pixels", region;
    std::int64_t object = -1, triangle = -1;
    double max_mb = 2048;
    int compression = formats::kTraceCompressionLevel;  // zstd level of the trace file
    bool no_shadows = false;
    int threads = 0;   // untraced renders: 0 is one per core
    std::string lang;  // ja | en | ja+en; empty: the locale's (lang.h)
};

// The image is a PNG whatever it is called; a name that promises another format (".svg",
// ".pdf", ".jpg") is refused rather than filled with PNG bytes. No extension is fine.
void check_image_name(const std::string& out) {
    std::string ext = std::filesystem::path(out).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!ext.empty() && ext != ".png")
        throw InputError(ErrorCode::BadArgument, "--out",
                         "'" + out + "': cannot write " + ext +
                             " images, expected a .png file name (PNG is the only image format "
                             "written)");
}

// No output may replace an input (input_files.h) or the other output: the scene and --out
// against --trace (checked before loading), and the OBJ files the scene names (after).
void check_outputs(const RenderArgs& a) {
    formats::refuse_overwriting_input(a.out, "--out");
    formats::refuse_overwriting_input(a.trace, "--trace");
    refuse_same_file(a.trace, "--trace", a.out, "also the --out image");
}

void run_render(const RenderArgs& a) {
    formats::note_input(a.scene, "the scene file");
    check_outputs(a);
    const Scene scene = load_scene(a.scene);
    check_outputs(a);  // the OBJ files it names too
    check_image_name(a.out);
    RenderOptions options = make_render_options(a.shading, a.size, a.no_shadows);
    options.threads = a.threads;
    Progress progress("render");
    options.progress = [&](float f) { progress.update(f); };

    Image image;
    RenderStats stats;
    Trace trace;
    const auto start = std::chrono::steady_clock::now();
    if (a.trace.empty()) {
        stats = render(scene, options, image);
    } else {
        TraceOptions to;
        to.level = parse_level(a.level, "--trace-level");
        if (!a.region.empty()) parse_region(a.region, "--region", to);
        if (a.object >= 0) to.object = std::uint32_t(a.object);
        if (a.triangle >= 0) to.triangle = std::uint32_t(a.triangle);
        to.max_bytes = std::uint64_t(a.max_mb * 1e6);
        TraceRecorder recorder(trace, to);
        stats = render(scene, options, image, recorder);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    formats::write_png(a.out, image);
    const Language lang = chosen_language(a.lang);
    std::printf(lang == Language::English ? "%s: %dx%d, %s shading, %.1f ms\n"
                                          : "%s: %dx%d, %s シェーディング, %.1f ms\n",
                a.out.c_str(), image.width, image.height,
                std::string(to_string(options.shading ? *options.shading : scene.shading)).c_str(),
                ms);
    const char* counts_en =
        "  triangles %llu drawn, %llu skipped, %llu clipped; %llu scanlines; pixels %llu tested, "
        "%llu written; %llu lighting evaluations\n";
    const char* counts_ja =
        "  三角形: 描画 %llu, 省略 %llu, クリップ %llu; 走査線 %llu; 画素: 判定 %llu, "
        "書き込み %llu; 照明計算 %llu 回\n";
    std::printf(lang == Language::English ? counts_en : counts_ja,
                static_cast<unsigned long long>(stats.triangles_drawn),
                static_cast<unsigned long long>(stats.triangles_skipped),
                static_cast<unsigned long long>(stats.clipped),
                static_cast<unsigned long long>(stats.scanlines),
                static_cast<unsigned long long>(stats.pixels_tested),
                static_cast<unsigned long long>(stats.pixels_written),
                static_cast<unsigned long long>(stats.lighting_evaluations));
    if (!a.trace.empty()) {
        formats::TraceWriteOptions wo;
        wo.level = a.compression;
        const std::uint64_t file_bytes = formats::write_trace(a.trace, trace, wo);
        std::printf(
            lang == Language::English
                ? "%s: %zu pixel, %zu scanline, %zu triangle records, %s (%s in the file)%s\n"
                : "%s: 記録 画素 %zu, 走査線 %zu, 三角形 %zu, %s (ファイル %s)%s\n",
            a.trace.c_str(), trace.pixels.size(), trace.scanlines.size(), trace.triangles.size(),
            format_bytes(trace.byte_size()).c_str(), format_bytes(file_bytes).c_str(),
            !trace.header.truncated ? ""
            : lang == Language::English
                ? " (TRUNCATED at --trace-max-mb: trace a --region or raise the limit)"
                : " (--trace-max-mb で打ち切り: --region で範囲を絞るか上限を上げる)");
    }
}

}  // namespace

void add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd =
        app.add_subcommand("render", "Render a scene to a PNG image, optionally with its trace");
    cmd->add_option("scene", args->scene, "Scene file (JSON)")->required();
    cmd->add_option("--out,-o", args->out, "Output PNG file")->required();
    cmd->add_option("--shading", args->shading, "flat | gouraud | phong (default: the scene's)");
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT (default: the scene's)");
    cmd->add_option("--trace", args->trace, "Record the trace into this file (.sltrace)");
    cmd->add_option("--trace-level", args->level,
                    "objects | triangles | scanlines | pixels (default)");
    cmd->add_option("--region", args->region, "Trace only pixels in x0,y0,x1,y1");
    cmd->add_option("--object", args->object, "Trace only this object (index)")
        ->check(index_validator());
    cmd->add_option("--triangle", args->triangle, "Trace only this mesh triangle (index)")
        ->check(index_validator());
    cmd->add_option("--trace-max-mb", args->max_mb,
                    "The trace's memory in MB, its vectors' spare room included: recording stops "
                    "there (default 2048)")
        ->check(finite_validator())
        ->check(CLI::Range(1.0, 1e6));
    cmd->add_option("--trace-compression", args->compression,
                    "zstd level of the trace file, 1..19 (default 3); 0 stores the records as "
                    "they are")
        ->check(CLI::Range(0, formats::kMaxTraceCompressionLevel));
    cmd->add_flag("--no-shadows", args->no_shadows, "Ignore every light's shadows");
    cmd->add_option("--threads", args->threads,
                    "Threads of an untraced render (default 0: one per core; the image is the "
                    "same with any number, a traced render takes one)")
        ->check(CLI::Range(0, kMaxRenderThreads));
    add_lang_option(cmd, args->lang);
    cmd->callback([args] { run_render(*args); });
}

}  // namespace shadelab::cli
