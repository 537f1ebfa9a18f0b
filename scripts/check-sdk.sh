#!/usr/bin/env bash
# check-sdk.sh PREFIX EXAMPLES WORK: builds the two example plugins of EXAMPLES (examples/
# of the source tree, or /usr/share/doc/telar/examples of the package) in WORK against the
# Telar installed under PREFIX (its CMake package, find_package(Telar)), loads them into that
# prefix's telar-cli through TELAR_PLUGIN_PATH and runs them: the example scene alone and
# with its action, the example scene file (example scene, example force, gravity) with the
# force on and off, and the force's refusal of a bad value. Exits non-zero at the first
# failure, naming it. Needs cmake, a C++20 compiler, Qt 6 Core's and Eigen's development
# files. CI runs it on the installed Debian package (scripts/check-package.sh); the ctest
# sdk.examples runs it on `cmake --install` into a scratch prefix.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: check-sdk.sh PREFIX EXAMPLES WORK" >&2; exit 2; }
prefix=$(realpath "$1")
examples=$(realpath "$2")
work=$3
fail() {
    echo "check-sdk: $*" >&2
    exit 1
}
cli=$prefix/bin/telar-cli
[ -x "$cli" ] || fail "$cli is missing"
[ -f "$prefix/lib/cmake/Telar/TelarConfig.cmake" ] || fail "no CMake package under $prefix/lib/cmake/Telar"
[ -f "$prefix/include/telar/sdk/ScenePlugin.h" ] || fail "no SDK headers under $prefix/include/telar"
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
for ex in force-plugin scene-plugin; do
    t=$SECONDS
    # Our own examples build without a warning (the SDK's headers are not -isystem'd away
    # from the plugin's own code).
    cmake -S "$examples/$ex" -B "$work/$ex" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
        -DCMAKE_CXX_FLAGS="-Wall -Wextra -Wpedantic -Wshadow -Werror" >"$work/$ex.log" 2>&1 &&
        cmake --build "$work/$ex" -j"${TELAR_JOBS:-2}" >>"$work/$ex.log" 2>&1 ||
        { tail -30 "$work/$ex.log" >&2; fail "$ex: the build against $prefix failed"; }
    found=$(sed -n 's/^Telar_DIR:PATH=//p' "$work/$ex/CMakeCache.txt")
    [ "$(realpath "$found")" = "$prefix/lib/cmake/Telar" ] ||
        fail "$ex: found Telar in $found, not in $prefix/lib/cmake/Telar"
    echo "check-sdk: built $ex against $found in $((SECONDS - t)) s"
done
vortex=$work/force-plugin/plugins/forces/libtelar_example_vortex.so
banner=$work/scene-plugin/plugins/scenes/libtelar_example_banner.so
for so in "$vortex" "$banner"; do
    [ -s "$so" ] || fail "$so was not built"
    # Telar::sdk is the installed libtelar_sdk in Telar's private folder, lib/telar/.
    sdk=$(ldd "$so" | sed -n 's/^[[:space:]]*libtelar_sdk\.so => \([^ ]*\) .*/\1/p')
    [ -n "$sdk" ] && [ "$(realpath "$sdk")" = "$(realpath "$prefix/lib/telar/libtelar_sdk.so")" ] ||
        fail "$(basename "$so") links libtelar_sdk from '${sdk:-nowhere}', not $prefix/lib/telar"
done

export TELAR_PLUGIN_PATH=$work/force-plugin/plugins:$work/scene-plugin/plugins
plugins=$("$cli" plugins)
grep -qxF "  banner  1.0.0  Banner  $banner" <<<"$plugins" ||
    { echo "$plugins"; fail "telar-cli plugins does not list the banner scene"; }
grep -qxF "  vortex  1.0.0  Vortex  $vortex" <<<"$plugins" ||
    { echo "$plugins"; fail "telar-cli plugins does not list the vortex force"; }
! grep -q '^failures (' <<<"$plugins" || { echo "$plugins"; fail "a plugin failed to load"; }
echo "check-sdk: telar-cli plugins lists banner ($banner) and vortex ($vortex)"

cd "$work"
# run.json without the figures that change from run to run (wall time, speed).
run() { # run OUT ARGS...: telar-cli run ARGS --json into OUT; fails unless it ran healthy
    local out=$1
    shift
    "$cli" run "$@" --json >"$out.full" 2>"$out.err" ||
        fail "telar-cli run $* exited $?: $(cat "$out.err")"
    grep -q '"healthy": *true' "$out.full" || fail "telar-cli run $*: not healthy: $(cat "$out.full")"
    grep -v -e '"wall"' -e '"stepsPerSecond"' "$out.full" >"$out"
}
run banner.json banner --duration 1
run banner-release.json banner --duration 1 --action 0.2:release
! cmp -s banner.json banner-release.json || fail "the banner's release action changed nothing"
scene=$examples/banner-vortex.telar
run vortex.json "$scene" --duration 1
grep -q '"scene": *"banner"' vortex.json || fail "$scene did not run the banner scene"
run vortex-off.json "$scene" --duration 1 --set force.2.enabled=false
! cmp -s vortex.json vortex-off.json || fail "the vortex force in $scene changed nothing"
# A plugin refuses a value with a message, not an exception: exit 2 and the force named.
status=0
"$cli" run "$scene" --duration 0.1 --set force.2.axis=0,0,0 >/dev/null 2>refusal.txt || status=$?
[ "$status" -eq 2 ] && grep -q 'force\.2 (vortex): axis' refusal.txt ||
    fail "a zero vortex axis was not refused with exit 2 (exit $status: $(cat refusal.txt))"
echo "check-sdk: telar-cli ran banner (with and without its action) and $(basename "$scene") (vortex on and off); refusal: $(cat refusal.txt)"
