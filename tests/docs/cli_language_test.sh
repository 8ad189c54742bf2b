#!/bin/sh
# The command line's human-readable output in Japanese and English (--lang ja|en|ja+en, and
# the locale by default), and the messages of `trace show --pixel` outside the image.
# Usage: cli_language_test.sh SHADELAB_EXE SOURCE_DIR. Exits non-zero on the first failure.
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
failures=0

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
# has TEXT FILE / lacks TEXT FILE: a fixed string is / is not in the output.
has() { grep -qF -- "$1" "$2" || fail "'$1' missing from $3"; }
lacks() { if grep -qF -- "$1" "$2"; then fail "'$1' should not be in $3"; fi; }
# run NAME EXPECTED_STATUS ARGS...: the output (stdout and stderr) goes to NAME.out.
run() {
    name=$1
    want=$2
    shift 2
    "$exe" "$@" > "$name.out" 2>&1
    got=$?
    [ "$got" -eq "$want" ] || fail "$name: exit status $got, expected $want ($*)"
}
# Every number of the formula lines (from the third line on, each without its note in
# parentheses at the end), in order: the numbers must not change with the language.
numbers() {
    tail -n +3 "$1" | sed -E 's/ \([^()]*(\([^()]*\)[^()]*)*\)$//' | grep -o '[0-9][0-9.]*' |
        tr '\n' ' '
}

unset LC_ALL LC_MESSAGES LANG

# --- shade: headers, the Material line and the notes --------------------------------------
run shade_en 0 shade --theta 120 --lang en
run shade_ja 0 shade --theta 120 --lang ja
has "Local model" shade_en.out "shade --lang en"
has "Material: K_d 0.8" shade_en.out "shade --lang en"
has "(faces away from the light)" shade_en.out "shade --lang en"
has "局所照明モデル" shade_ja.out "shade --lang ja"
has "光源 1 つ" shade_ja.out "shade --lang ja"
has "材質: K_d 0.8, K_r 0.5 (定数), n = 10, 環境光 fraction:0.1, 不透明" shade_ja.out "shade --lang ja"
has "cos θ = N·L = cos 120.0° = −0.500 (面が光源と反対向き)" shade_ja.out "shade --lang ja"
lacks "Material" shade_ja.out "shade --lang ja"
lacks "Local model" shade_ja.out "shade --lang ja"
lacks "faces away" shade_ja.out "shade --lang ja"
[ "$(numbers shade_en.out)" = "$(numbers shade_ja.out)" ] ||
    fail "shade: the numbers differ between en and ja"
run shade_both 0 shade --theta 120 --lang ja+en
has "局所照明モデル (Local model)" shade_both.out "shade --lang ja+en"
has "(面が光源と反対向き / faces away from the light)" shade_both.out "shade --lang ja+en"

# θ = 90°: grazing light, cos θ = 0 (float cos 90° is −4e-8), not a face turned away.
run graze_en 0 shade --theta 90
has "cos θ = N·L = cos 90.0° = 0.000 (grazing: cos θ = 0)" graze_en.out "shade --theta 90"
has "L_d = K_d · L_p · cos θ = 0.800 · 1.000 · 0.000 = 0.000 (grazing: cos θ = 0)" graze_en.out \
    "shade --theta 90"
lacks "faces away" graze_en.out "shade --theta 90"
run graze_ja 0 shade --theta 90 --lang ja
has "(かすめる光: cos θ = 0)" graze_ja.out "shade --theta 90 --lang ja"
run graze_near 0 shade --theta 90.5
has "(faces away from the light)" graze_near.out "shade --theta 90.5"

# The locale decides without --lang: LC_ALL before LC_MESSAGES before LANG.
LANG=ja_JP.UTF-8 "$exe" shade > locale_ja.out 2>&1 || fail "LANG=ja_JP.UTF-8 shade failed"
has "局所照明モデル" locale_ja.out "LANG=ja_JP.UTF-8 shade"
LC_ALL=C LANG=ja_JP.UTF-8 "$exe" shade > locale_c.out 2>&1 || fail "LC_ALL=C shade failed"
has "Local model" locale_c.out "LC_ALL=C LANG=ja_JP.UTF-8 shade"
LANG=ja_JP.UTF-8 "$exe" shade --lang en > locale_en.out 2>&1 || fail "shade --lang en failed"
has "Local model" locale_en.out "LANG=ja_JP.UTF-8 shade --lang en"
run bad_lang 105 shade --lang fr

# --- scene check -------------------------------------------------------------------------
run scene_ja 0 scene check "$src/lessons/scenes/four_spheres.json" --lang ja
has "  シーン         four spheres" scene_ja.out "scene check --lang ja"
has "800 x 600 画素" scene_ja.out "scene check --lang ja"
has "透視投影, fov_y 40 度" scene_ja.out "scene check --lang ja"
has "物体 5, 三角形 13440, 頂点 6825, 光源 1, 材質 5" scene_ja.out "scene check --lang ja"
has "点光源" scene_ja.out "scene check --lang ja"
lacks "objects" scene_ja.out "scene check --lang ja"
run scene_en 0 scene check "$src/lessons/scenes/four_spheres.json" --lang en
has "  totals     5 objects, 13440 triangles, 6825 vertices, 1 light, 5 materials" scene_en.out \
    "scene check --lang en"
# The Japanese table is aligned by display width: "名前" (2 wide characters) pads like "name".
has "  #  名前         種類    三角形  頂点  材質    シェーディング  法線" scene_ja.out \
    "scene check --lang ja (table header)"

# --- render -------------------------------------------------------------------------------
run render_ja 0 render "$src/lessons/scenes/single_triangle.json" --out t.png --trace t.sltrace \
    --lang ja
has "t.png: 48x36, gouraud シェーディング" render_ja.out "render --lang ja"
has "  三角形: 描画 1, 省略 0, クリップ 0; 走査線 25; 画素: 判定 355, 書き込み 355; 照明計算 3 回" \
    render_ja.out "render --lang ja"
has "t.sltrace: 記録 画素 355, 走査線 25, 三角形 1" render_ja.out "render --lang ja"
run render_en 0 render "$src/lessons/scenes/single_triangle.json" --out t2.png --lang en
has "triangles 1 drawn, 0 skipped, 0 clipped; 25 scanlines; pixels 355 tested, 355 written" \
    render_en.out "render --lang en"

# --- trace show: outside the image, and nothing drawn ---------------------------------------
run outside_en 1 trace show t.sltrace --pixel 60,3 --lang en
has "shadelab: --pixel: pixel (60, 3) is outside the 48×36 image" outside_en.out \
    "trace show --pixel 60,3"
lacks "nothing drawn" outside_en.out "trace show --pixel 60,3"
run outside_edge 1 trace show t.sltrace --pixel 0,36 --lang en
has "pixel (0, 36) is outside the 48×36 image" outside_edge.out "trace show --pixel 0,36"
run outside_ja 1 trace show t.sltrace --pixel 60,3 --lang ja
has "画素 (60, 3) は 48×36 の画像の外にある" outside_ja.out "trace show --pixel 60,3 --lang ja"
run empty_en 1 trace show t.sltrace --pixel 0,0 --lang en
has "no pixel record at (0, 0): nothing drawn there" empty_en.out "trace show --pixel 0,0"
run inside 0 trace show t.sltrace --pixel 20,14 --lang ja
has "I_p = I_a (x_b − x_p)/(x_b − x_a)" inside.out "trace show --pixel 20,14"
has "走査線 y_p = 14.5" inside.out "trace show --pixel 20,14 --lang ja"
has "深度: z_p = " inside.out "trace show --pixel 20,14 --lang ja"
lacks "scanline" inside.out "trace show --pixel 20,14 --lang ja"
run inside_both 0 trace show t.sltrace --pixel 20,14 --lang ja+en
has "画素 (20, 14): 中心 (x_p, y_p) = (20.5, 14.5)  (pixel (20, 14): centre (x_p, y_p) = (20.5, 14.5))" \
    inside_both.out "trace show --pixel 20,14 --lang ja+en"

# --- trace stats --------------------------------------------------------------------------
run stats_ja 0 trace stats t.sltrace --lang ja
has "48x36, gouraud シェーディング, 光源 1 個, pixels まで記録" stats_ja.out "trace stats --lang ja"
has "画素: 書き込み 355, 深度テストで隠れる 0" stats_ja.out "trace stats --lang ja"
lacks "records" stats_ja.out "trace stats --lang ja"
run stats_en 0 trace stats t.sltrace --lang en
has "pixels: 355 written, 0 hidden by the depth test" stats_en.out "trace stats --lang en"

# --- bench --------------------------------------------------------------------------------
run bench_ja 0 bench "$src/lessons/scenes/single_triangle.json" --frames 2 --lang ja
has "gouraud シェーディング, トレースなし, 2 フレーム" bench_ja.out "bench --lang ja"
has "1 フレームの時間 (ms): 中央値" bench_ja.out "bench --lang ja"
has "三角形: 入力 1, 描画 1; 画素: 書き込み 355; 照明計算 3 回" bench_ja.out "bench --lang ja"
lacks "ms per frame" bench_ja.out "bench --lang ja"

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "CLI-LANGUAGE-PASSED"
