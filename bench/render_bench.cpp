// shadelab_bench: the renderer's speed, untraced and fully traced, on the shipped lesson
// scenes, and the cost of seeking in a trace. Google Benchmark reports the times; counters
// give triangles and pixels per second and trace bytes per pixel. Run:
//     build/default/bench/shadelab_bench --benchmark_repetitions=5
//     --benchmark_report_aggregates_only
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "shadelab/formats/scene_file.h"
#include "shadelab/raster.h"

using namespace shadelab;

namespace {

Scene scene_file(const char* name) {
    return load_scene(std::string(SHADELAB_SOURCE_DIR) + "/lessons/scenes/" + name);
}

// A 100k-triangle mesh: a UV sphere of 224 stacks × 224 slices (2 · 224 · 223 = 99 904
// triangles) filling most of an 800 × 800 view, one directional light.
Scene big_mesh_scene() {
    Scene s = scene_file("african_head.json");
    s.objects.resize(1);
    s.objects[0].kind = ObjectKind::Sphere;
    s.objects[0].mesh = make_uv_sphere({0, 0, 0}, 0.9f, 224, 224);
    return s;
}

void run(benchmark::State& state, const Scene& scene, ShadingMode mode, int width, int height,
         bool traced) {
    RenderOptions options;
    options.shading = mode;
    options.width = width;
    options.height = height;
    Image image;
    RenderStats stats;
    std::uint64_t trace_bytes = 0, trace_pixels = 0;
    Trace trace;
    // One untimed render first, so the trace's memory is in place: the steady state of a
    // viewer that re-traces (a first, cold trace also pays for touching fresh pages).
    if (traced) {
        TraceRecorder recorder(trace);
        render(scene, options, image, recorder);
    }
    for (auto _ : state) {
        if (traced) {
            trace.clear();  // reuse the memory, as a viewer re-tracing would
            TraceRecorder recorder(trace);
            stats = render(scene, options, image, recorder);
            trace_bytes = trace.byte_size();
            trace_pixels = trace.pixels.size();
        } else {
            stats = render(scene, options, image);
        }
        benchmark::DoNotOptimize(image.color.data());
    }
    state.counters["triangles/s"] = benchmark::Counter(
        double(stats.triangles_in), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(double(stats.pixels_tested),
                                                    benchmark::Counter::kIsIterationInvariantRate);
    state.counters["lightings"] = double(stats.lighting_evaluations);
    if (traced && trace_pixels) {
        state.counters["trace_MB"] = double(trace_bytes) / 1e6;
        state.counters["bytes/pixel"] = double(trace_bytes) / double(trace_pixels);
    }
}

const char* mode_name(ShadingMode m) {
    return m == ShadingMode::Flat ? "flat" : m == ShadingMode::Gouraud ? "gouraud" : "phong";
}

void register_all() {
    static const Scene spheres = scene_file("four_spheres.json");
    static const Scene head = scene_file("african_head.json");
    static const Scene big = big_mesh_scene();
    struct Case {
        const char* name;
        const Scene* scene;
        int w, h;
    };
    const Case cases[] = {{"four_spheres/640x480", &spheres, 640, 480},
                          {"four_spheres/1920x1080", &spheres, 1920, 1080},
                          {"african_head/800x800", &head, 800, 800},
                          {"sphere_100k/800x800", &big, 800, 800}};
    for (const Case& c : cases) {
        for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
            for (bool traced : {false, true}) {
                const std::string name =
                    std::string(c.name) + "/" + mode_name(m) + (traced ? "/traced" : "/untraced");
                benchmark::RegisterBenchmark(name.c_str(),
                                             [c, m, traced](benchmark::State& st) {
                                                 run(st, *c.scene, m, c.w, c.h, traced);
                                             })
                    ->Unit(benchmark::kMillisecond)
                    ->MeasureProcessCPUTime()
                    ->UseRealTime();
            }
        }
    }
    // Seeking in a full Gouraud trace of the head: a random step k of the pixel level, then
    // every record at its pixel (through the pixel index) and its triangle's scanline there.
    benchmark::RegisterBenchmark("seek/african_head/gouraud", [](benchmark::State& st) {
        Trace trace;
        TraceRecorder recorder(trace);
        Image image;
        RenderOptions o;
        o.shading = ShadingMode::Gouraud;
        render(head, o, image, recorder);
        const PixelIndex index = make_pixel_index(trace);
        std::mt19937 rng(1);
        for (auto _ : st) {
            const PixelPlace at = locate_pixel(trace, std::uint32_t(rng() % trace.pixels.size()));
            const ScanlineRecord& s = trace.scanlines[at.scanline];
            benchmark::DoNotOptimize(seek_pixel(trace, index, at.x, at.y));
            benchmark::DoNotOptimize(seek_scanline(trace, s.triangle, at.y));
        }
    })->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
