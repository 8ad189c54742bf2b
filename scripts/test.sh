#!/bin/sh
# Sets everything up on a fresh Debian 12 machine, builds (2 jobs) and runs every test.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default
cmake --build --preset default
ctest --preset default
