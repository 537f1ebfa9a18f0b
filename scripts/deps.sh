# shellcheck shell=bash
# Sourced by the other scripts: telar_install_deps installs the Debian 12 packages that
# Telar needs to build, test and run, and does nothing when they are all there already.

TELAR_PACKAGES=(
    build-essential cmake ccache
    qt6-base-dev qt6-3d-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools linguist-qt6
    libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
    clang-14 libclang-rt-14-dev libgl-dev
    xvfb xauth ffmpeg imagemagick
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

# Configures and builds the full tree in build/.
telar_build() {
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build build -j"$TELAR_JOBS"
}
