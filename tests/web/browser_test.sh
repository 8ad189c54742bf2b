#!/bin/sh
# The page's test in a real browser (browser_test.mjs): builds the site when asked, installs
# Debian's chromium, npm and puppeteer-core (npm, into build/web-test/) when missing, and runs the
# test (which serves build/web/ itself, on a free localhost port).
#   tests/web/browser_test.sh [--build] [--measure] [SHADELAB_CLI]
# SHADELAB_CLI (default build/default/visualizer/cli/shadelab) prints the steps the page is
# checked against. Screenshots go to build/web-test/screens/.
set -eu
cd "$(dirname "$0")/../.."
root=$(pwd)
build="" measure="" cli="$root/build/default/visualizer/cli/shadelab"
for a in "$@"; do
    case "$a" in
        --build) build=1 ;;
        --measure) measure=--measure ;;
        *) cli=$a ;;
    esac
done
[ -n "$build" ] && scripts/web.sh
[ -f build/web/index.html ] || { echo "browser_test: build/web/ is not built (scripts/web.sh)"; exit 1; }
[ -x "$cli" ] || { echo "browser_test: $cli is not built"; exit 1; }

# Debian's browser, and Node's package manager for puppeteer-core.
missing=""
[ -x /usr/bin/chromium ] || missing="$missing chromium"
command -v npm >/dev/null 2>&1 || missing="$missing npm"
if [ -n "$missing" ]; then
    if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo=sudo; fi
    echo "browser_test: installing$missing"
    $sudo apt-get update -q
    # shellcheck disable=SC2086
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
fi
work="$root/build/web-test"
mkdir -p "$work/screens"
cp tests/web/package.json tests/web/package-lock.json tests/web/browser_test.mjs "$work/"
if [ ! -d "$work/node_modules/puppeteer-core" ]; then
    (cd "$work" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi

start=$(date +%s)
node "$work/browser_test.mjs" "$root/build/web" "$cli" "$root/lessons/lessons" "$work/screens" $measure
echo "browser_test: $(($(date +%s) - start)) s"
