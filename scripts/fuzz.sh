#!/bin/sh
# Fuzzes one reader with libFuzzer: scripts/fuzz.sh TARGET SECONDS [extra libFuzzer flags]
#   TARGET   fuzz_scene | fuzz_obj | fuzz_trace | fuzz_lesson | fuzz_progress | fuzz_spec
#   SECONDS  how long to run (-max_total_time)
# Configures a clang build with AddressSanitizer and UBSan in build/fuzz (once), builds the
# target, and runs it on the committed seeds (tests/fuzz/corpus/TARGET) with the format's
# dictionary (tests/fuzz/TARGET.dict). New inputs go to build/fuzz/corpus/TARGET, crashes,
# hangs and huge allocations to build/fuzz/artifacts/TARGET/. Needs Debian's clang and
# libclang-rt-14-dev (not part of scripts/setup.sh: fuzzing is opt-in). See docs/fuzzing.md.
set -eu

usage() {
    echo "usage: scripts/fuzz.sh fuzz_scene|fuzz_obj|fuzz_trace|fuzz_lesson|fuzz_progress|fuzz_spec SECONDS [libFuzzer flags]" >&2
    exit 2
}
[ $# -ge 2 ] || usage
target=$1
seconds=$2
shift 2
case $target in fuzz_scene | fuzz_obj | fuzz_trace | fuzz_lesson | fuzz_progress | fuzz_spec) ;; *) usage ;; esac
case $seconds in '' | *[!0-9]*) usage ;; esac

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=build/fuzz
for tool in clang clang++; do
    command -v $tool >/dev/null 2>&1 ||
        { echo "fuzz: $tool not found; install it with: apt-get install clang libclang-rt-14-dev" >&2; exit 1; }
done

if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DSHADELAB_BUILD_FUZZERS=ON -DSHADELAB_BUILD_APP=OFF -DSHADELAB_BUILD_TESTS=OFF \
        -DSHADELAB_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" -j2 --target "$target"

corpus="$build/corpus/$target"      # grows as the fuzzer finds new paths (not committed)
artifacts="$build/artifacts/$target"
mkdir -p "$corpus" "$artifacts"
seeds="tests/fuzz/corpus/$target"

if [ "$target" = fuzz_trace ]; then
    # Trace seeds are rendered now rather than committed: the one-triangle lesson at every
    # trace level, and tests/fuzz/trace_seed.json (two lights, shadows, transparency, a coarse
    # sphere), at 12x9 pixels, so that each section holds a few records; compressed (the
    # default) and stored as they are.
    cmake --build "$build" -j2 --target shadelab
    cli="$build/visualizer/cli/shadelab"
    seeds="$build/seeds/fuzz_trace"
    mkdir -p "$seeds" "$build/seeds/png"
    png="$build/seeds/png/seed.png"
    for shading in flat gouraud phong; do
        for level in objects triangles scanlines pixels; do
            "$cli" render lessons/scenes/single_triangle.json --size 12x9 --shading $shading \
                --trace-level $level --out "$png" --trace "$seeds/triangle-$shading-$level.sltrace" >/dev/null
        done
        "$cli" render tests/fuzz/trace_seed.json --shading $shading --out "$png" \
            --trace "$seeds/mixed-$shading.sltrace" >/dev/null
        # The same with every section stored as it is (--trace-compression 0), so that
        # mutations of the records reach validate_trace, not only zstd's checksum.
        "$cli" render tests/fuzz/trace_seed.json --shading $shading --out "$png" \
            --trace-compression 0 --trace "$seeds/mixed-$shading-raw.sltrace" >/dev/null
        "$cli" render lessons/scenes/single_triangle.json --size 12x9 --shading $shading \
            --trace-compression 0 --out "$png" --trace "$seeds/triangle-$shading-raw.sltrace" >/dev/null
    done
fi

# The trace seeds reach 30 KB: mutating inputs that long is slow (each is parsed twice and
# derived); 8 KiB keeps the fuzzer in the small traces, where it runs ten times faster.
max_len=""
[ "$target" = fuzz_trace ] && max_len=-max_len=8192

echo "fuzz: running $target for $seconds s; crashes, hangs and huge allocations go to $artifacts/"
status=0
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$build/tests/fuzz/$target" "$corpus" "$seeds" \
    -dict="tests/fuzz/$target.dict" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -malloc_limit_mb=2048 -artifact_prefix="$artifacts/" -print_final_stats=1 $max_len "$@" || status=$?
if [ $status -ne 0 ]; then
    echo "fuzz: $target found a problem (exit $status); the input is in $artifacts/:" >&2
    ls -t "$artifacts" | head -5 >&2
    echo "fuzz: reproduce with: $build/tests/fuzz/$target $artifacts/FILE" >&2
fi
exit $status
