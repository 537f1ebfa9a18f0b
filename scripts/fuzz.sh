#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++-14, ASan + UBSan) in their own build folder and runs
# each for FUZZ_SECONDS (default 60) from the seed corpus in tests/fuzz/corpus/. Fails on
# any crash, sanitizer report or leak; the input that caused it is kept in
# $FUZZ_BUILD_DIR/artifacts/ (turn it into a regression test in tests/core, see
# tests/core/FuzzRegressionTests.cpp). The recording target mutates structure-aware (a
# custom mutator edits chunks and frames and recomputes every CRC; see
# tests/fuzz/FuzzRecordingReader.cpp), so most inputs get past the checksums.
#
#   scripts/fuzz.sh                 # build + run both targets, 60 s each
#   FUZZ_SECONDS=10 scripts/fuzz.sh
#   FUZZ_TARGETS=recording scripts/fuzz.sh
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
targets=${FUZZ_TARGETS:-"recording scene_file"}
cxx=${FUZZ_CXX:-clang++-14}

if ! command -v "$cxx" >/dev/null; then
    echo "fuzz.sh: $cxx not found (apt-get install clang-14)" >&2
    exit 2
fi

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTELAR_BUILD_FUZZERS=ON -DTELAR_BUILD_APP=OFF -DTELAR_BUILD_TESTS=OFF \
    -DTELAR_USE_OPENMP=OFF >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; exit 1; }
# Everything, not only the fuzz targets: the scene fuzzer also loads the real plugins of
# this build (instrumented like the rest), so their schemas are fuzzed too.
cmake --build "$build" -j"${FUZZ_JOBS:-2}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$build/artifacts"
status=0
for t in $targets; do
    case $t in
    recording) corpus=recording dict=recording.dict ;;
    scene_file) corpus=scene dict=scene.dict ;;
    *) echo "fuzz.sh: unknown target $t" >&2; exit 2 ;;
    esac
    # New inputs go to a scratch copy: the repository's seed corpus stays small.
    work=$build/corpus-$corpus
    mkdir -p "$work"
    cp -n "$root/tests/fuzz/corpus/$corpus/"* "$work/" 2>/dev/null || true
    echo "== fuzzing $t for ${seconds}s (corpus $work)"
    if ! "$build/bin/telar_fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
        -max_len=65536 -dict="$root/tests/fuzz/$dict" -print_final_stats=1 \
        -artifact_prefix="$build/artifacts/$t-" "$work" 2>"$build/fuzz-$t.log"; then
        tail -60 "$build/fuzz-$t.log" >&2
        echo "fuzz.sh: $t FAILED; inputs in $build/artifacts/" >&2
        status=1
    else
        grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$build/fuzz-$t.log" | tail -3
        echo "fuzz.sh: $t passed"
    fi
done
exit $status
