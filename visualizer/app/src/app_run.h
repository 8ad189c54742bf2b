// What the frame loops (app.cpp on SDL2, app_web.cpp in the browser) take from the files
// beside it, private to the app: the keys that repeat (app_keys.cpp), the launch as the
// command line asks (app_launch.cpp), and the clock of --bench-frames (app_bench.cpp); the
// font atlas they build is in fonts.h. Nothing here knows the platform.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "shadelab/app/app.h"
#include "shadelab/app/fonts.h"

namespace shadelab::app::run {

// --- keys (app_keys.cpp) ---------------------------------------------------------------------
// Arrow keys step again while held; the other shortcuts act once per press.
bool repeats(Shortcut k);

// --- the bench clock (app_bench.cpp) ---------------------------------------------------------
double ms_since(std::chrono::steady_clock::time_point t0);
std::uint64_t resident_bytes();  // VmRSS of this process, in bytes (0 when /proc is not there)

// --bench-frames: scrub the whole trace one frame at a time, then change a parameter a few
// times; frame times from the start of a frame's work to the end of its drawing (glFinish).
struct BenchClock {
    static constexpr int kRetraces = 9;
    double open_ms = 0.0;
    std::uint64_t rss_before = 0, rss_after = 0;
    std::vector<double> scrub_ms, change_ms;
    std::vector<double> trace_ms;  // of change_ms: the render with its trace recorder
    std::vector<double> build_ms;  // of scrub_ms: the step's work and building the UI (CPU)
    std::chrono::steady_clock::time_point t0;
    void ui_built();
    void before_frame(AppState& s, int frame, int frames);
    bool after_frame(const AppState& s, int frame, int frames);  // true: the last frame
    static double quantile(std::vector<double> v, double q);
    void report(const AppState& s, const RunOptions& o) const;
};

// --- the launch (app_launch.cpp) -------------------------------------------------------------
// The player as the command line asks, once the window is up: open the file (or two side by
// side) with the render options, the lesson (unless `driving` opened it already), then the
// grain, the step, the inspected pixel, the view, the zoom. Each failure is shown in the
// window (and printed); the player keeps what it had. `bench` gets the opening's time and
// memory.
void launch(AppState& s, const RunOptions& o, bool driving, BenchClock& bench);

}  // namespace shadelab::app::run
