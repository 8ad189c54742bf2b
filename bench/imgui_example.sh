#!/bin/sh
# The player's frame time side by side with Dear ImGui's own SDL2 + OpenGL3 example (its
# demo windows), both at the same window size under the same X server, in interleaved
# rounds (example, player, example, player …) so that a busy machine slows both alike.
#   bench/imgui_example.sh SHADELAB [SCENE] [ROUNDS] [FRAMES] [WxH]
# Run it under Xvfb, e.g.
#   xvfb-run -a -s '-screen 0 1600x1000x24' bench/imgui_example.sh build/default/visualizer/cli/shadelab
# The example is built from the Debian package's copy (libimgui-dev:
# /usr/share/doc/libimgui-dev/examples/example_sdl_opengl3/main.cpp), changed only to open a
# WxH window without vsync, to time each frame from its start to the end of its drawing
# (glFinish after the swap, as `shadelab app --bench-frames` does), and to stop after FRAMES
# frames and print the median and the 99th percentile. Prints, per round, both medians and
# p99s, and at the end the medians over the rounds and of the per-round ratio.
set -eu
shadelab=$1
scene=${2:-"$(dirname "$0")/../lessons/scenes/single_triangle.json"}
rounds=${3:-5}
frames=${4:-200}
size=${5:-1600x1000}
w=${size%x*}
h=${size#*x}
src=/usr/share/doc/libimgui-dev/examples/example_sdl_opengl3/main.cpp
[ -f "$src" ] || { echo "imgui_example: $src not found (install libimgui-dev)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The changes, each on a line the example has once: the window size, vsync off, the clock
# at the top of the loop, the measurement after the swap.
sed -e "s/1280, 720, window_flags/$w, $h, window_flags/" \
    -e 's/SDL_GL_SetSwapInterval(1);/SDL_GL_SetSwapInterval(0);/' \
    -e 's/^    while (!done)$/    std::vector<double> bench_ms; while (!done)/' \
    -e 's/^        SDL_Event event;$/        const auto bench_t0 = std::chrono::steady_clock::now(); SDL_Event event;/' \
    -e 's/^        SDL_GL_SwapWindow(window);$/        SDL_GL_SwapWindow(window); glFinish(); bench_frame(bench_ms, bench_t0, done);/' \
    "$src" > "$work/main.cpp"
cat > "$work/bench.h" <<'HDR'
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
inline void bench_frame(std::vector<double>& ms, std::chrono::steady_clock::time_point t0,
                        bool& done) {
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    static const std::size_t n = std::size_t(std::atoi(std::getenv("BENCH_FRAMES")));
    if (ms.size() < n) return;
    std::vector<double> v(ms.begin() + 3, ms.end());  // the first frames build the atlas
    std::sort(v.begin(), v.end());
    const auto q = [&](double f) { return v[std::min(v.size() - 1, std::size_t(f * double(v.size() - 1) + 0.5))]; };
    std::printf("example: %zu frames: median %.2f ms, p99 %.2f ms\n", v.size(), q(0.5), q(0.99));
    done = true;
}
HDR
[ "$(grep -c 'bench_' "$work/main.cpp")" -eq 3 ] ||
    { echo "imgui_example: the example's main.cpp is not the one this script knows" >&2; exit 1; }
# shellcheck disable=SC2046
c++ -O2 -std=c++17 -include "$work/bench.h" "$work/main.cpp" -o "$work/example" \
    $(pkg-config --cflags imgui sdl2) -I/usr/include/imgui/backends \
    $(pkg-config --libs imgui sdl2) -lGL -lfreetype -ldl
echo "window ${w}x${h}, $frames frames a run, $rounds rounds; scene $scene"
rows=""
r=0
while [ "$r" -lt "$rounds" ]; do
    e=$(cd "$work" && BENCH_FRAMES=$frames ./example | awk '/^example:/ { print $5, $8 }')
    p=$(LC_ALL=C "$shadelab" app "$scene" --bench-frames "$frames" --width "$w" --height "$h" 2>/dev/null |
        awk '/scrubbing/ { print $5, $8 }')
    [ -n "$e" ] && [ -n "$p" ] || { echo "imgui_example: a run printed no times" >&2; exit 1; }
    echo "round $((r + 1)): example median/p99 $e ms; player median/p99 $p ms"
    rows="$rows$e $p
"
    r=$((r + 1))
done
printf '%s' "$rows" | awk '
    { e[NR] = $1; ep[NR] = $2; p[NR] = $3; pp[NR] = $4; q[NR] = $3 / $1 }
    function median(v, n,   i, j, t) {
        for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
            if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
        return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    END {
        printf "over %d rounds: example median %.2f ms (p99 %.2f); player median %.2f ms (p99 %.2f); player / example %.2f\n",
            NR, median(e, NR), median(ep, NR), median(p, NR), median(pp, NR), median(q, NR)
    }'
