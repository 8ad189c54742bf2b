#!/bin/sh
# Installs the Debian 12 packages ShadeLab needs, skipping those already present.
# Runs apt-get as root, or through sudo when not root. Safe to run again.
set -eu

packages="g++ make cmake pkg-config
libglm-dev catch2 libbenchmark-dev libstb-dev
nlohmann-json3-dev libtinyobjloader-dev libcli11-dev libzstd-dev
libsdl2-dev libimgui-dev libgl-dev libfreetype-dev
libcairo2-dev libpango1.0-dev fontconfig fonts-ipaexfont-gothic libgif-dev
xvfb xauth
clang-format"

missing=""
for p in $packages; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done

if [ -z "$missing" ]; then
    echo "setup: all packages present"
    exit 0
fi

echo "setup: installing$missing"
if [ "$(id -u)" -eq 0 ]; then
    sudo=""
elif command -v sudo >/dev/null 2>&1; then
    sudo="sudo"
else
    echo "setup: these packages are missing and this user is not root (and has no sudo):$missing" >&2
    echo "setup: install them as root with: apt-get install$missing" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# shellcheck disable=SC2086
$sudo apt-get install -y -qq --no-install-recommends $missing
