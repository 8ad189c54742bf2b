// `shadelab bench SCENE --shading MODE [--trace] [--frames N] [--size WxH]`: loads the scene
// once and times rendering alone, frame by frame; prints the median, minimum and maximum.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/formats/scene_file.h"

namespace shadelab::cli {

namespace {

struct BenchArgs {
    std::string scene, shading, size;
    int frames = 20;
    bool trace = false, no_shadows = false;
    int threads = 0;   // untraced renders: 0 is one per core
    std::string lang;  // ja | en | ja+en; empty: the locale's (lang.h)
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

void run_bench(const BenchArgs& a) {
    const Scene scene = load_scene(a.scene);
    RenderOptions options = make_render_options(a.shading, a.size, a.no_shadows);
    options.threads = a.threads;
    using clock = std::chrono::steady_clock;
    std::vector<double> ms;
    RenderStats stats;
    Image image;
    Trace trace;
    for (int f = -1; f < a.frames; ++f) {  // frame −1 warms the caches and is not counted
        trace.clear();  // keeps its memory: the steady state of a viewer re-tracing
        const auto start = clock::now();
        if (a.trace) {
            TraceRecorder recorder(trace);
            stats = render(scene, options, image, recorder);
        } else {
            stats = render(scene, options, image);
        }
        const double t = std::chrono::duration<double, std::milli>(clock::now() - start).count();
        if (f >= 0) ms.push_back(t);
    }
    const double med = median(ms);
    // ja+en: the Japanese lines (the numbers and notation are the same in every language).
    const bool en = chosen_language(a.lang) == Language::English;
    std::printf(
        en ? "%s: %dx%d, %s shading, %s, %d frames\n"
           : "%s: %dx%d, %s シェーディング, %s, %d フレーム\n",
        a.scene.c_str(), image.width, image.height,
        std::string(to_string(options.shading ? *options.shading : scene.shading)).c_str(),
        a.trace ? (en ? "fully traced" : "すべてトレース") : (en ? "untraced" : "トレースなし"),
        a.frames);
    std::printf(en ? "  threads: %d\n" : "  スレッド: %d\n", stats.threads);
    std::printf(en ? "  ms per frame: median %.3f  min %.3f  max %.3f\n"
                   : "  1 フレームの時間 (ms): 中央値 %.3f  最小 %.3f  最大 %.3f\n",
                med, *std::min_element(ms.begin(), ms.end()),
                *std::max_element(ms.begin(), ms.end()));
    std::printf(
        en ? "  %llu triangles in, %llu drawn; %llu pixels written; %llu lighting evaluations\n"
           : "  三角形: 入力 %llu, 描画 %llu; 画素: 書き込み %llu; 照明計算 %llu 回\n",
        static_cast<unsigned long long>(stats.triangles_in),
        static_cast<unsigned long long>(stats.triangles_drawn),
        static_cast<unsigned long long>(stats.pixels_written),
        static_cast<unsigned long long>(stats.lighting_evaluations));
    std::printf(en ? "  %.2f M triangles/s, %.2f M pixels/s (median frame)\n"
                   : "  毎秒 %.2f M 三角形, 毎秒 %.2f M 画素 (中央値のフレーム)\n",
                double(stats.triangles_in) / med / 1e3, double(stats.pixels_tested) / med / 1e3);
    if (a.trace && !trace.pixels.empty()) {
        std::printf(
            en ? "  trace %s: %.1f bytes per pixel record (%zu pixel records, %zu scanlines)\n"
               : "  トレース %s: 画素記録 1 件あたり %.1f バイト (画素記録 %zu 件, 走査線 %zu "
                 "本)\n",
            format_bytes(trace.byte_size()).c_str(),
            double(trace.byte_size()) / double(trace.pixels.size()), trace.pixels.size(),
            trace.scanlines.size());
        // Seeking: build the pixel index once, then random pixels and random scanlines.
        const auto t0 = clock::now();
        const PixelIndex index = make_pixel_index(trace);
        const double index_ms =
            std::chrono::duration<double, std::milli>(clock::now() - t0).count();
        std::mt19937 rng(1);
        std::vector<double> seek_us;
        std::size_t found = 0;
        // A random step k of the pixel level: where it is (locate_pixel), every record at
        // that pixel (through the index) and the scanline of its triangle at that row.
        for (int i = 0; i < 2000; ++i) {
            const auto k = std::uint32_t(rng() % trace.pixels.size());
            const auto s0 = clock::now();
            const PixelPlace at = locate_pixel(trace, k);
            found += seek_pixel(trace, index, at.x, at.y).size();
            const auto sl = seek_scanline(trace, trace.scanlines[at.scanline].triangle, at.y);
            found += sl ? 1 : 0;
            seek_us.push_back(std::chrono::duration<double, std::micro>(clock::now() - s0).count());
        }
        std::printf(
            en ? "  seek: pixel index built in %.2f ms; step k → pixel + scanline seek median "
                 "%.3f us (%zu hits)\n"
               : "  検索: 画素の索引の構築 %.2f ms; 手順 k → 画素 + 走査線の検索 中央値 %.3f us "
                 "(%zu 件)\n",
            index_ms, median(seek_us), found);
    }
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Time the renderer on a scene (rendering alone)");
    cmd->add_option("scene", args->scene, "Scene file (JSON)")->required();
    cmd->add_option("--shading", args->shading, "flat | gouraud | phong (default: the scene's)");
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT (default: the scene's)");
    cmd->add_option("--frames", args->frames, "Frames to time (default 20)")
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--trace", args->trace, "Record a full trace every frame");
    cmd->add_flag("--no-shadows", args->no_shadows, "Ignore every light's shadows");
    cmd->add_option("--threads", args->threads,
                    "Threads of an untraced render (default 0: one per core; the image is the "
                    "same with any number, a traced render takes one)")
        ->check(CLI::Range(0, kMaxRenderThreads));
    add_lang_option(cmd, args->lang);
    cmd->callback([args] { run_bench(*args); });
}

}  // namespace shadelab::cli
