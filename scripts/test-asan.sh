#!/bin/sh
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (the `asan`
# preset, a Debug build at -O1 in build/asan: assertions on, and about three times as fast as
# -O0; debug information is line tables only, which is all a sanitizer's stack needs and
# builds faster): sets up, configures, builds with 2 jobs, runs ctest.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
# Stop at the first report, with a stack, and fail the test that made it.
asan="halt_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# What system libraries keep until exit is not ShadeLab's leak (tests/lsan.supp says which).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0}"
cmake --preset asan
cmake --build --preset asan

# The tests that run the real application under Xvfb: at exit, memory still held by system
# libraries (SDL's D-Bus connection, fontconfig's cache, a GL driver already unloaded, which
# LeakSanitizer cannot even name) is reported as leaked. None of it is ShadeLab's, and it
# cannot be suppressed by library name, so these run with every ASan check but the leak check.
xvfb='under Xvfb|every shadelab command in '
ASAN_OPTIONS="${ASAN_OPTIONS:-$asan:detect_leaks=1}" ctest --preset asan -E "$xvfb"
ASAN_OPTIONS="${ASAN_OPTIONS:-$asan}:detect_leaks=0" ctest --preset asan -R "$xvfb"
