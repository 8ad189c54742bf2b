// `shadelab pathtrace SCENE --out image.png`: the Monte Carlo estimate of the rendering
// equation (path_trace.h), progressive, beside the local model's image (--local FILE).
#include <chrono>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/error.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/path_trace.h"

namespace shadelab::cli {

namespace {

struct PathArgs {
    std::string scene, out, local, size, lang;
    int spp = 16, pass = 4, bounces = 3;
    std::uint64_t seed = 1;
    bool no_shadows = false;
};

void run_pathtrace(const PathArgs& a) {
    const Language l = chosen_language(a.lang);
    // No output may replace the scene or an OBJ file it names (input_files.h).
    formats::note_input(a.scene, "the scene file");
    const Scene scene = formats::load_scene(a.scene);
    formats::refuse_overwriting_input(a.out, "--out");
    formats::refuse_overwriting_input(a.local, "--local");
    PathTraceOptions o;
    if (!a.size.empty()) parse_size(a.size, "--size", o.width, o.height);
    o.bounces = a.bounces;
    o.seed = a.seed;
    o.shadows = !a.no_shadows;
    const auto start = std::chrono::steady_clock::now();
    PathTracer tracer(scene, o);
    const double build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    // Progressive: passes of --pass samples per pixel, each written over the last.
    while (tracer.samples_per_pixel() < a.spp) {
        tracer.add_samples(std::min(a.pass, a.spp - tracer.samples_per_pixel()));
        formats::write_png(a.out, tracer.image());
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%s\n", pick(l,
                                 std::to_string(tracer.samples_per_pixel()) +
                                     " samples per pixel, " + std::to_string(tracer.stats().rays) +
                                     " rays, " + std::to_string(int(s * 1000.0)) + " ms",
                                 "画素あたり " + std::to_string(tracer.samples_per_pixel()) +
                                     " サンプル, 光線 " + std::to_string(tracer.stats().rays) +
                                     " 本, " + std::to_string(int(s * 1000.0)) + " ms")
                                .c_str());
        std::fflush(stdout);
    }
    const PathTraceStats& st = tracer.stats();
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%s: %s\n", a.out.c_str(),
        pick(l,
             std::to_string(st.samples) + " paths of up to " + std::to_string(a.bounces) +
                 " bounces, " + std::to_string(st.rays) + " rays (" +
                 std::to_string(std::uint64_t(double(st.rays) / std::max(total, 1e-9))) +
                 " per second), " + std::to_string(st.triangle_tests) + " triangle tests, BVH of " +
                 std::to_string(st.bvh_nodes) + " nodes built in " + std::to_string(int(build_ms)) +
                 " ms",
             "経路 " + std::to_string(st.samples) + " 本（最大 " + std::to_string(a.bounces) +
                 " 回反射）, 光線 " + std::to_string(st.rays) + " 本（毎秒 " +
                 std::to_string(std::uint64_t(double(st.rays) / std::max(total, 1e-9))) +
                 "）, 三角形との交差判定 " + std::to_string(st.triangle_tests) + " 回, BVH " +
                 std::to_string(st.bvh_nodes) + " 節点（構築 " + std::to_string(int(build_ms)) +
                 " ms）")
            .c_str());
    if (!a.local.empty()) {
        RenderOptions ro;
        ro.width = tracer.image().width;
        ro.height = tracer.image().height;
        ro.shadows = o.shadows;
        Image image;
        render(scene, ro, image);
        formats::write_png(a.local, image);
        std::printf("%s: %s\n", a.local.c_str(),
                    pick(l, "the local model's image (the rasterizer, the same size)",
                         "局所照明モデルの画像（ラスタライザ、同じ大きさ）")
                        .c_str());
    }
}

}  // namespace

void add_pathtrace_command(CLI::App& app) {
    auto args = std::make_shared<PathArgs>();
    CLI::App* cmd = app.add_subcommand(
        "pathtrace", "Estimate the rendering equation (diffuse interreflection) by Monte Carlo");
    cmd->add_option("scene", args->scene, "Scene file (JSON)")->required();
    cmd->add_option("--out,-o", args->out, "Output PNG, rewritten after every pass")->required();
    cmd->add_option("--spp", args->spp, "Samples per pixel (default 16)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--pass", args->pass, "Samples per pixel per pass (default 4)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--bounces", args->bounces, "Indirect bounces (default 3)")
        ->check(CLI::Range(0, 64));
    cmd->add_option("--seed", args->seed, "Random seed (default 1)");
    cmd->add_option("--size", args->size, "WxH instead of the scene's image size");
    cmd->add_flag("--no-shadows", args->no_shadows, "Lights reach every point that faces them");
    cmd->add_option("--local", args->local, "Also write the local model's image here");
    add_lang_option(cmd, args->lang);
    cmd->callback([args] { run_pathtrace(*args); });
}

}  // namespace shadelab::cli
