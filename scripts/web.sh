#!/bin/sh
# Builds ShadeLab for the browser and writes the static site to build/web/ (docs/web.md):
# the page, shadelab.js + shadelab.wasm, the packaged lessons, scenes, models and the
# Japanese font. Installs what is missing from Debian first (emscripten, node-acorn, and the
# source packages of Dear ImGui and zstd, unpacked under build/web-src/, never committed).
#   scripts/web.sh                build (incrementally) into build/web-build, then build/web/
#   scripts/web.sh --serve [PORT] build, then serve build/web/ on http://localhost:PORT (8000)
#   scripts/web.sh --no-build     with --serve: serve what was built last
# WEB_JOBS sets the build's jobs (default 1: the machine is shared).
set -eu

cd "$(dirname "$0")/.."
root=$(pwd)
serve=""
port=8000
build=1
while [ $# -gt 0 ]; do
    case "$1" in
        --serve)
            serve=1
            if [ $# -gt 1 ] && [ "${2#-}" = "$2" ]; then port=$2; shift; fi ;;
        --no-build) build="" ;;
        *) echo "web.sh: unknown option $1 (--serve [PORT], --no-build)" >&2; exit 2 ;;
    esac
    shift
done

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}
installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

# --- the toolchain from Debian ------------------------------------------------------------
missing=""
for p in emscripten node-acorn dpkg-dev xz-utils python3 python3-fonttools fonts-ipaexfont-gothic fonts-dejavu-core \
    libimgui-dev libzstd-dev; do
    installed "$p" || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "web.sh: installing$missing"
    as_root apt-get update -q
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $missing
fi
# Emscripten's optimizer (acorn-optimizer.js) finds Debian's acorn here.
export NODE_PATH=/usr/share/nodejs

# --- the sources Debian has no WebAssembly build of: the desktop's versions -----------------
src="$root/build/web-src"
mkdir -p "$src"
fetch_source() {  # package, binary package whose version to match
    version=$(dpkg-query -W -f='${source:Version}' "$2")
    stamp="$src/$1-$version.stamp"
    [ -f "$stamp" ] && return 0
    if ! grep -rqs '^Types: deb-src' /etc/apt/sources.list.d/ && ! grep -qs '^deb-src' /etc/apt/sources.list; then
        echo "web.sh: adding Debian's source packages (deb-src) to apt"
        codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
        printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: %s %s-updates\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
            "$codename" "$codename" | as_root tee /etc/apt/sources.list.d/shadelab-deb-src.sources >/dev/null
        as_root apt-get update -q
    fi
    # The installed version's source; a security update's source is not always on the mirror,
    # then the release's (the same upstream version).
    (cd "$src" && { apt-get source -q "$1=$version" 2>/dev/null || apt-get source -q "$1"; })
    touch "$stamp"
}
fetch_source imgui libimgui-dev
fetch_source libzstd libzstd-dev
imgui_dir=$(find "$src" -maxdepth 1 -type d -name 'imgui-*' | sort | tail -1)
zstd_dir=$(find "$src" -maxdepth 1 -type d -name 'libzstd-*' | sort | tail -1)

# --- the build ------------------------------------------------------------------------------
out="$root/build/web"
if [ -n "$build" ]; then
    start=$(date +%s)
    emcmake cmake -S . -B build/web-build -DCMAKE_BUILD_TYPE=Release \
        -DSHADELAB_WEB_IMGUI_DIR="$imgui_dir" -DSHADELAB_WEB_ZSTD_DIR="$zstd_dir" >/dev/null
    emmake cmake --build build/web-build --target shadelab_web -j "${WEB_JOBS:-1}"

    # --- the site: the page written by hand, the program, its data --------------------------
    rm -rf "$out"
    mkdir -p "$out"
    cp visualizer/app/web/index.html visualizer/app/web/page.js "$out/"
    mkdir -p "$out/docs"  # the guides of what needs the desktop, which the page links to
    cp docs/figures.md docs/exercises.md "$out/docs/"
    cp build/web-build/visualizer/app/shadelab.js build/web-build/visualizer/app/shadelab.wasm \
        build/web-build/visualizer/app/shadelab.data "$out/"
    echo "web.sh: built in $(($(date +%s) - start)) s; the site is $out"
    (cd "$out" && for f in *.html *.js *.wasm *.data; do
        printf '  %-16s %9d bytes, %9d gzip -9\n' "$f" "$(wc -c <"$f")" "$(gzip -9c "$f" | wc -c)"
    done)
fi

if [ -n "$serve" ]; then
    [ -f "$out/index.html" ] || { echo "web.sh: nothing built in $out" >&2; exit 1; }
    echo "web.sh: serving $out on http://localhost:$port/ (Ctrl+C stops)"
    exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$out"
fi
