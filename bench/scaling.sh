#!/bin/sh
# How the cost grows: `shadelab bench` over image sizes (the flagship, 320×240 … 3840×2160)
# and triangle counts (one sphere of 100 … 1M triangles at 640×480), per shading mode,
# untraced on 1 and 2 threads and fully traced, with the peak resident set of each run
# (/usr/bin/time -v). Rounds are interleaved (every case once, then again …) so a drifting
# machine shifts all cases alike; each cell is the median over the rounds of the run's median
# frame time. Writes OUT/scaling.csv and prints it as a Markdown table.
#   bench/scaling.sh [SHADELAB] [ROUNDS] [OUT]
#   SCALING_QUICK=1: two sizes and two triangle counts only (a smoke test of the script)
set -eu
exe=${1:-"$(dirname "$0")/../build/default/visualizer/cli/shadelab"}
rounds=${2:-3}
out=${3:-out/scaling}
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
raw="$out/raw.txt"
: >"$raw"

sizes="320x240 640x480 1280x720 1920x1080 3840x2160"
# stacks slices: 2 · slices · (stacks − 1) triangles (make_uv_sphere).
spheres="6:10 17:32 51:100 159:316 501:1000"
if [ "${SCALING_QUICK:-}" = 1 ]; then
    sizes="320x240 640x480"
    spheres="6:10 17:32"
fi
for sp in $spheres; do
    st=${sp%:*}
    sl=${sp#*:}
    cat >"$out/sphere_$st.json" <<EOF
{ "format": "shadelab-scene", "version": 1, "name": "sphere $st x $sl",
  "image": { "width": 640, "height": 480 },
  "camera": { "eye": [0, 1.5, 4], "target": [0, 0, 0], "fov_y_degrees": 40 },
  "lights": [ { "type": "point", "position": [-3, 4, 3], "shadows": true } ],
  "materials": [ { "name": "m", "K_d": [0.7, 0.5, 0.3], "K_r": 0.4, "n": 20 } ],
  "objects": [ { "type": "sphere", "radius": 1.2, "stacks": $st, "slices": $sl, "material": "m" } ] }
EOF
done

# One run: prints "median_ms rss_kb bytes_per_pixel_record triangles".
run_one() {
    LC_ALL=C LANG=C /usr/bin/time -v "$exe" bench "$@" --lang en 2>"$out/time.txt" >"$out/bench.txt" ||
        { echo "scaling: failed: $exe bench $*" >&2; cat "$out/time.txt" >&2; exit 1; }
    ms=$(awk '/ms per frame/ { print $5 }' "$out/bench.txt")
    rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$out/time.txt")
    bpp=$(awk '/bytes per pixel record/ { for (i = 1; i <= NF; i++) if ($i == "bytes") print $(i - 1) }' "$out/bench.txt")
    tri=$(awk '/triangles in/ { print $1 }' "$out/bench.txt")
    echo "$ms $rss ${bpp:--} $tri"
}

# Frames per run: fewer for the big cases, so that each run stays short.
frames_for() {  # pixels traced
    if [ "$1" -ge 2000000 ] || [ "$2" = traced ]; then echo 3; else echo 10; fi
}

r=0
while [ "$r" -lt "$rounds" ]; do
    for mode in flat gouraud phong; do
        for size in $sizes; do
            px=$(( ${size%x*} * ${size#*x} ))
            for v in 1 2 traced; do
                f=$(frames_for "$px" "$v")
                if [ "$v" = traced ]; then set -- --trace; else set -- --threads "$v"; fi
                res=$(run_one "$root/lessons/scenes/four_spheres.json" --shading "$mode" --size "$size" --frames "$f" "$@")
                echo "size four_spheres $size $mode $v $res" >>"$raw"
            done
        done
        for sp in $spheres; do
            st=${sp%:*}
            for v in 1 2 traced; do
                f=$(frames_for 0 "$v")
                if [ "$v" = traced ]; then set -- --trace; else set -- --threads "$v"; fi
                res=$(run_one "$out/sphere_$st.json" --shading "$mode" --frames "$f" "$@")
                echo "triangles sphere_$st 640x480 $mode $v $res" >>"$raw"
            done
        done
    done
    r=$((r + 1))
done

# Medians over the rounds, per case (in the order of the first round): CSV, Markdown table.
awk -v csv="$out/scaling.csv" '
    function median(v, n,   i, j, t) {
        for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
            if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
        return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    {
        key = $1 " " $2 " " $3 " " $4 " " $5
        if (!(key in count)) { order[++keys] = key; count[key] = 0 }
        i = ++count[key]
        ms[key, i] = $6; rss[key, i] = $7; bpp[key] = $8; tris[key] = $9
    }
    END {
        print "sweep,scene,size,triangles,mode,threads,median_ms,peak_rss_mb,trace_bytes_per_pixel,rounds" > csv
        print "| sweep | size | triangles | mode | run | median ms | peak RSS MB | trace B/pixel |"
        print "|---|---|---:|---|---|---:|---:|---:|"
        for (o = 1; o <= keys; o++) {
            key = order[o]; n = count[key]
            for (i = 1; i <= n; i++) { a[i] = ms[key, i]; b[i] = rss[key, i] }
            m = median(a, n); q = median(b, n)
            split(key, k, " ")
            run = k[5] == "traced" ? "traced, 1 thread" : "untraced, " k[5] " thread" (k[5] > 1 ? "s" : "")
            printf "%s,%s,%s,%s,%s,%s,%.3f,%.1f,%s,%d\n", k[1], k[2], k[3], tris[key], k[4], k[5], m, q / 1024, bpp[key], n > csv
            printf "| %s | %s | %s | %s | %s | %.2f | %.0f | %s |\n", k[1], k[3], tris[key], k[4], run, m, q / 1024, bpp[key]
        }
    }' "$raw"
