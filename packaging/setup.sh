#!/usr/bin/env bash
# accelcal setup: installs the Debian 12 packages the project needs, configures with
# CMake + Ninja into build/, and builds. Idempotent: a second run installs nothing and
# only rebuilds what changed. Runs as root, or through sudo.
#
#   packaging/setup.sh          set up and build
#   packaging/setup.sh run      ... then open the bundled sample recording in accelcal
#   packaging/setup.sh test     ... then run the whole test suite
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ACCELCAL_BUILD_DIR:-$root/build}"
action="${1:-build}"

# Qt 6 Widgets/Charts, VTK, Eigen, Ceres, zlib/libzip, fast_float, nlohmann-json, and
# Mesa's EGL + software rasteriser: the 3D view renders through a surfaceless EGL context
# (STACK.md), so neither the tests nor the command line's report need a display; the
# report's font; dpkg-dev, desktop-file-utils and appstream to build and check the .deb.
packages=(
    g++ cmake ninja-build
    qt6-base-dev qt6-charts-dev libvtk9-dev
    libeigen3-dev libceres-dev zlib1g-dev libzip-dev libfast-float-dev nlohmann-json3-dev
    libegl-dev libegl-mesa0 libgl1-mesa-dri fonts-dejavu-core
    dpkg-dev desktop-file-utils appstream
)

install_packages() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "setup: installing ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

configure_and_build() {
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
    fi
    cmake --build "$build"
}

case "$action" in
    build)
        install_packages
        configure_and_build
        ;;
    run)
        install_packages
        configure_and_build
        cmake --build "$build" --target sample
        sample="$build/sample/accelcal-sample.csv"
        if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
            echo "Opening $sample (its truth: ${sample%.csv}.truth.json) in accelcal"
            exec "$build/app/gui/accelcal" "$sample"
        fi
        # No screen: calibrate from the command line instead, and say where the result is.
        echo "No display (DISPLAY is unset): calibrating the sample with accelcal-cli instead."
        "$build/app/cli/accelcal-cli" calibrate "$sample" --out "$build/sample/results"
        echo "The sample recording is $sample (its truth: ${sample%.csv}.truth.json);"
        echo "its calibration result is $build/sample/results/accelcal-sample.csv.calibration.json"
        ;;
    test)
        install_packages
        configure_and_build
        ctest --test-dir "$build" --output-on-failure -j 2
        ;;
    *)
        echo "usage: $0 [build | run | test]" >&2
        exit 2
        ;;
esac
