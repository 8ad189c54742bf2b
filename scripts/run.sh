#!/bin/sh
# Sets everything up, builds, and opens the visualizer on the default lesson.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default
cmake --build --preset default --target shadelab
exec ./build/default/visualizer/cli/shadelab app "$@"
