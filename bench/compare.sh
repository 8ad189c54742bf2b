#!/bin/sh
# Side by side: `shadelab bench` of two builds on the same scene, in interleaved rounds
# (A B A B …), so a drifting machine shifts both alike. Prints, per case, the median over
# the rounds of each build's median frame time and of the per-round ratio NEW/OLD.
#   bench/compare.sh OLD_SHADELAB NEW_SHADELAB [ROUNDS] [SCENE] [THREADS]
# Cases: the head in Gouraud and Phong shading, untraced and fully traced, on THREADS threads
# (default 0: one per core; a traced render takes one).
set -eu
old=$1
new=$2
rounds=${3:-7}
scene=${4:-"$(dirname "$0")/../lessons/scenes/african_head.json"}
threads=${5:-0}
# The English report in every locale (older builds have no --lang).
median_of() {
    v=$(LC_ALL=C LANG=C "$@" | awk '/ms per frame/ { print $5 }')
    [ -n "$v" ] || { echo "compare: no 'ms per frame' from: $*" >&2; exit 1; }
    echo "$v"
}
for shading in gouraud phong; do
    for trace in "" --trace; do
        frames=50
        [ -n "$trace" ] && frames=10
        label="$shading ${trace:-untraced}"
        rows=""
        r=0
        while [ "$r" -lt "$rounds" ]; do
            a=$(median_of "$old" bench "$scene" --shading "$shading" --frames "$frames" \
                --threads "$threads" $trace)
            b=$(median_of "$new" bench "$scene" --shading "$shading" --frames "$frames" \
                --threads "$threads" $trace)
            rows="$rows$a $b
"
            r=$((r + 1))
        done
        printf '%s' "$rows" | awk -v label="$label" '
            { a[NR] = $1; b[NR] = $2; q[NR] = $2 / $1 }
            function median(v, n,   i, j, t) {
                for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
                    if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
                return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
            }
            END {
                n = NR
                printf "%-16s old %7.3f ms  new %7.3f ms  new/old %.3f  (rounds: %d)\n",
                       label, median(a, n), median(b, n), median(q, n), n
            }'
    done
done
