#!/bin/sh
# What the command line prints and writes, as digests: every shipped lesson at every step
# (lesson show, lesson check, in Japanese and English), the pixel, scanline and vertex
# derivations of a trace (trace show, trace stats), every figure of the set (SVG and PNG
# bytes, PDF without its creation date), a lesson's slides, every exercise's starter graded
# (text, JUnit) and one exercise solved. A change that moves code without changing behaviour
# leaves every line of the list unchanged.
#
# Usage: outputs.sh SHADELAB_EXE WORK_DIR            prints "DIGEST  NAME" lines, sorted
#        outputs.sh SHADELAB_EXE WORK_DIR --check LIST   compares with LIST, exits 1 on a
#                                                         difference and names each output
# Run from the repository root. WORK_DIR is emptied first.
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$2
mode=${3:-print}
list=${4:-}
src=$(pwd)
rm -rf "$work"
mkdir -p "$work/out" "$work/data"
XDG_DATA_HOME="$work/data"   # lesson progress of the run's own, never the user's
export XDG_DATA_HOME
unset LC_ALL LC_MESSAGES LANG
out="$work/out"
failed=0

# run NAME ARGS...: the command's standard output and error, and its exit status, to NAME.
run() {
    name=$1
    shift
    "$exe" "$@" > "$out/$name.txt" 2>&1
    echo "exit $?" >> "$out/$name.txt"
}

for l in lessons/lessons/*.json; do
    b=$(basename "$l" .json)
    run "lesson-check-$b" lesson check "$l"
    for lang in en ja; do
        run "lesson-show-$b-$lang" lesson show "$l" --lang "$lang"
        steps=$(grep -c '"narration"' "$l")
        step=1
        while [ "$step" -le "$steps" ]; do
            run "lesson-show-$b-$lang-step$step" lesson show "$l" --lang "$lang" --step "$step"
            step=$((step + 1))
        done
    done
done
# The step count above is an upper bound (a lesson's own narration counts once): the steps
# past the last one print the same refusal before and after.

"$exe" render lessons/scenes/single_triangle.json --out "$out/tri.png" \
    --trace "$out/tri.sltrace" > "$out/render-tri.txt" 2>&1
run trace-stats trace stats "$out/tri.sltrace"
for p in 20,14 9,28 25,4 40,25 0,0; do
    run "trace-show-pixel-$p" trace show "$out/tri.sltrace" --pixel "$p"
    run "trace-show-pixel-all-$p" trace show "$out/tri.sltrace" --pixel "$p" --all --precision 5
done
for s in 0,14 0,4 0,27; do run "trace-show-scanline-$s" trace show "$out/tri.sltrace" --scanline "$s"; done
for v in 0 1 2; do run "trace-show-vertex-$v" trace show "$out/tri.sltrace" --vertex "$v"; done
"$exe" render lessons/scenes/four_spheres.json --shading phong --size 96x72 \
    --out "$out/spheres.png" --trace "$out/spheres.sltrace" > "$out/render-spheres.txt" 2>&1
run trace-show-spheres-pixel trace show "$out/spheres.sltrace" --pixel 40,30 --all

mkdir -p "$out/figures"
"$exe" figures --out "$out/figures" > "$out/figures.txt" 2>&1
"$exe" figure lesson lessons/lessons/10_gouraud_triangle.json --out "$out/slides.svg" \
    > "$out/slides-svg.txt" 2>&1
"$exe" figure lesson lessons/lessons/04_lambert.json --lang en --out "$out/slides04.png" \
    > "$out/slides-png.txt" 2>&1

mkdir -p "$work/grade"
(
    cd "$work/grade" || exit 1
    for e in $("$exe" exercise list --lang en | sed -n 's/^  \([a-z_I]*\) .*/\1/p'); do
        "$exe" exercise start "$e" work --lang en > /dev/null 2>&1
    done
    "$exe" grade --dir work --lang en > "$out/grade-starters-en.txt" 2>&1
    echo "exit $?" >> "$out/grade-starters-en.txt"
    "$exe" grade --dir work --lang ja --format junit --out "$out/grade-starters.xml" \
        > "$out/grade-starters-ja.txt" 2>&1
    echo "exit $?" >> "$out/grade-starters-ja.txt"
    sed -i 's|return glm::vec3(0.0f);|return I_1 * w.w_1 + I_2 * w.w_2;|' work/edge_I.cpp
    "$exe" grade edge_I --dir work --lang en > "$out/grade-edge_I-solved.txt" 2>&1
    echo "exit $?" >> "$out/grade-edge_I-solved.txt"
)

# Paths of this run (the work directory, the repository) and durations ("12.5 ms",
# time="0.004") read the same in every run, and the score table's line on the sandbox the
# machine gave (root or not, namespaces or not) is left out; images and PDFs (but their date) are compared
# byte for byte.
digests=$(cd "$out" && find . -type f ! -name '*.sltrace' | sort | while IFS= read -r f; do
    case "$f" in
    *.pdf) d=$(grep -av '/CreationDate' "$f" | sha256sum | cut -c1-16) ;;
    *.png | *.gif) d=$(sha256sum < "$f" | cut -c1-16) ;;
    *) d=$(sed -E -e "s|$work|WORK|g" -e "s|$src|SRC|g" -e 's/ *[0-9]+(\.[0-9]+)? (ms|s)([],)<.[:space:]]|$)/ T \2\3/g' \
        -e '/^(Your code ran in a sandbox|コードはサンドボックスで実行): /d' \
        -e 's/time="[0-9.]+"/time="T"/g' "$f" | sha256sum | cut -c1-16) ;;
    esac
    echo "$d  ${f#./}"
done)

if [ "$mode" = "--check" ]; then
    printf '%s\n' "$digests" > "$work/now.sha256"
    if ! diff "$list" "$work/now.sha256" > "$work/diff.txt"; then
        echo "FAIL: outputs differ from $list (< before, > now):"
        cat "$work/diff.txt"
        failed=1
    else
        echo "ok: $(wc -l < "$list") outputs as before"
    fi
    exit $failed
fi
printf '%s\n' "$digests"
