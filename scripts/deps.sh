# shellcheck shell=bash
# Sourced by the other scripts: telar_install_deps installs the Debian 12 packages that
# Telar needs to build, test and run, and does nothing when they are all there already.

# Installed with --no-install-recommends, so everything the build, the tests, the app and
# the exports use is named here, Recommends included (qt6-3d-dev only recommends the
# libqt6opengl6-dev that Qt3DRender's CMake package needs). CI proves the list complete
# in a fresh debootstrap root (.ci/run, scripts/fresh-root.sh).
TELAR_PACKAGES=(
    # toolchain and build
    build-essential cmake ccache file dpkg-dev
    # Qt 6.4: Widgets, Qt3D (with its OpenGL dependency), Charts, translations
    qt6-base-dev qt6-3d-dev libqt6opengl6-dev qt6-charts-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools linguist-qt6 libgl-dev
    # physics and tests
    libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
    # fuzzing (libFuzzer) and sanitizers
    clang-14 libclang-rt-14-dev
    # the viewport and its captures without a screen: X server, Mesa's llvmpipe, a font
    xvfb xauth libgl1-mesa-dri fonts-dejavu-core
    # xwininfo: the tests see the windows of a telar process they started
    x11-utils
    # exports (MP4) and image checks
    ffmpeg imagemagick
)

telar_install_deps() {
    local missing=() p
    for p in "${TELAR_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' ||
            missing+=("$p")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        echo "deps: all ${#TELAR_PACKAGES[@]} packages present"
        return 0
    fi
    echo "deps: installing ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -q
    "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Parallel build jobs: the build machines have 2 cores shared with others.
TELAR_JOBS=${TELAR_JOBS:-2}

# Configures and builds the full tree in build/. ccache (when there) sees paths relative
# to the checkout, so a clone elsewhere (CI, a fresh root) reuses the same cache.
telar_build() {
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
    # The compiler by its content, not its file date: the same gcc installed at another
    # time (a fresh root sharing this cache) is the same compiler.
    export CCACHE_COMPILERCHECK=${CCACHE_COMPILERCHECK:-content}
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build build -j"$TELAR_JOBS"
}
