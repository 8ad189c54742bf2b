// The clock of --bench-frames (app_run.h): frame times while scrubbing and after a
// parameter change, the traced render's share, the resident memory; the report it prints.
#include <algorithm>
#include <cinttypes>
#include <cstdio>

#include "app_run.h"
#include "gpu_opengl.h"

namespace shadelab::app::run {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// VmRSS of this process, in bytes (0 when /proc is not there).
std::uint64_t resident_bytes() {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0;
    char line[256];
    std::uint64_t kb = 0;
    while (std::fgets(line, sizeof line, f))
        if (std::sscanf(line, "VmRSS: %" SCNu64 " kB", &kb) == 1) break;
    std::fclose(f);
    return kb * 1024;
}

void BenchClock::ui_built() {
    if (build_ms.size() < scrub_ms.size() + 1) build_ms.push_back(ms_since(t0));
}

void BenchClock::before_frame(AppState& s, int frame, int frames) {
    Player& p = *s.player.player;
    t0 = std::chrono::steady_clock::now();
    if (p.empty()) return;
    if (frame <= frames) {
        const std::uint64_t last = p.step_count() - 1;
        p.seek(frames > 1 ? last * std::uint64_t(frame - 1) / std::uint64_t(frames - 1) : last);
    } else if (p.has_scene() && !p.scene().materials.empty()) {
        float& n = p.scene().materials[0].n;  // n: 10 → 11 → 10 …, a re-trace each time
        n = (frame % 2) ? n + 1.0f : n - 1.0f;
        s.player.retrace_requested = true;
    }
}

bool BenchClock::after_frame(const AppState& s, int frame, int frames) {
    gl::finish();
    const double ms = ms_since(t0);
    if (frame <= frames)
        scrub_ms.push_back(ms);
    else {
        change_ms.push_back(ms);
        trace_ms.push_back(s.player.player->last_trace_ms());
    }
    const bool can_change = s.player.player->has_scene();
    return frame >= frames + (can_change ? kRetraces : 0);
}

double BenchClock::quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

void BenchClock::report(const AppState& s, const RunOptions& o) const {
    const Player& p = *s.player.player;
    std::printf("bench: %s at %dx%d, %llu steps, trace %.1f MB\n", o.open.c_str(), p.width(),
                p.height(), static_cast<unsigned long long>(p.step_count()),
                p.empty() ? 0.0 : double(p.trace().byte_size()) / 1e6);
    std::printf("  open (read or trace, index, final image): %.1f ms\n", open_ms);
    // The first frames build the font atlas and the textures: left out.
    std::vector<double> scrub(scrub_ms.begin() + (scrub_ms.size() > 3 ? 3 : 0), scrub_ms.end());
    std::vector<double> built(build_ms.begin() + (build_ms.size() > 3 ? 3 : 0), build_ms.end());
    std::printf(
        "  scrubbing, %zu frames: median %.2f ms, p99 %.2f ms (seek and UI built on the CPU: "
        "median %.2f ms, p99 %.2f ms; the rest is drawing)\n",
        scrub.size(), quantile(scrub, 0.5), quantile(scrub, 0.99), quantile(built, 0.5),
        quantile(built, 0.99));
    if (!change_ms.empty())
        std::printf(
            "  parameter change (n) to redrawn frame, %zu times: median %.1f ms, max %.1f ms\n",
            change_ms.size(), quantile(change_ms, 0.5), quantile(change_ms, 1.0));
    if (!trace_ms.empty())
        std::printf("    of which the traced render: median %.1f ms\n", quantile(trace_ms, 0.5));
    const double beyond =
        double(rss_after) - double(rss_before) - (p.empty() ? 0.0 : double(p.trace().byte_size()));
    std::printf(
        "  resident memory: +%.1f MB on opening, of which %.1f MB beyond the trace's records\n",
        double(rss_after - rss_before) / 1e6, beyond / 1e6);
}

}  // namespace shadelab::app::run
