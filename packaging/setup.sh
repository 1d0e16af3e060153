#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# accelcal setup: installs the Debian 12 packages the project needs, configures with
# CMake + Ninja into build/, and builds. Idempotent: a second run installs nothing and
# only rebuilds what changed. Runs as root, or through sudo.
#
#   packaging/setup.sh          set up and build
#   packaging/setup.sh run      ... then open the bundled sample recording in accelcal
#   packaging/setup.sh test     ... then run the whole test suite, in this build and in a
#                               clang build with AddressSanitizer + UndefinedBehaviorSanitizer
#                               (build-sanitize/), which also fuzzes each reader briefly
#   packaging/setup.sh sanitize ... only the sanitizer build and its tests
#   packaging/setup.sh fuzz [S] ... fuzz each reader for S seconds (default 600)
#   packaging/setup.sh packages     print the Debian packages it installs, one per line
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ACCELCAL_BUILD_DIR:-$root/build}"
sanitize_build="${ACCELCAL_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
action="${1:-build}"

# Qt 6 Widgets/Charts (Charts needs Qt6::OpenGL, which qt6-base-dev only recommends),
# VTK, Eigen, Ceres, zlib/libzip, libdeflate (the exports' gzip), libhdf5 (the .h5 export), fast_float,
# nlohmann-json, and Mesa's EGL + software rasteriser: the 3D view renders through a
# surfaceless EGL context (docs/building.md), so neither the tests nor the command
# line's report need a display; the report's font;
# to build and check the .deb: dpkg-dev, `file` (CPack's DEB generator runs it), help2man
# (the man pages), desktop-file-utils, appstream, shared-mime-info, bash-completion and
# lintian; clang with its sanitizer and libFuzzer runtimes, and `llvm` for the
# unversioned llvm-symbolizer the sanitizers look for (llvm-14 has only a versioned one);
# clang-format, whose style every C++ file follows (the test source_format); the Python
# module's pybind11 and Debian's python3 headers, numpy (its arrays; h5py reads the .h5 export back), pytest and pandas
# (its tests); R and testthat (the R package, bindings/r); Snakemake and GNU parallel
# (the cluster recipes' tests, packaging/cluster).
# packaging/check-packages.sh proves after each build that nothing else was used.
packages=(
    g++ cmake ninja-build
    qt6-base-dev qt6-charts-dev libqt6opengl6-dev libvtk9-dev
    libeigen3-dev libceres-dev zlib1g-dev libzip-dev libdeflate-dev libhdf5-dev libfast-float-dev nlohmann-json3-dev
    libegl-dev libegl-mesa0 libgl1-mesa-dri fonts-dejavu-core
    dpkg-dev file help2man desktop-file-utils appstream shared-mime-info bash-completion lintian
    clang libclang-rt-14-dev llvm-14 llvm clang-format
    pybind11-dev python3-dev python3-numpy python3-h5py python3-pytest python3-pandas
    r-base-core r-cran-testthat snakemake parallel
)

install_packages() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "setup: installing ${missing[*]}"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null || {
            echo "setup: these packages are missing and installing them needs root: run as root, or install sudo" >&2
            exit 1
        }
        sudo=(sudo)
    fi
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

# The same project built by clang with ASan + UBSan (every test, every program) and the
# readers' libFuzzer targets; the sanitizers' settings are in tests/sanitizers/.
configure_and_build_sanitized() {
    if [ ! -f "$sanitize_build/build.ninja" ]; then
        cmake -S "$root" -B "$sanitize_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
            -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
            -DACCELCAL_SANITIZE=ON -DACCELCAL_FUZZ=ON -DACCELCAL_FUZZ_SECONDS="${ACCELCAL_FUZZ_SECONDS:-30}"
    fi
    cmake --build "$sanitize_build"
}

sanitizer_environment() {
    local settings="$root/tests/sanitizers"
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$settings/ubsan.supp"
    export LSAN_OPTIONS="suppressions=$settings/lsan.supp:print_suppressions=0"
}

test_sanitized() {
    configure_and_build_sanitized
    "$root/packaging/check-packages.sh" "$sanitize_build"
    sanitizer_environment
    # The package test ran in the normal build; a package of sanitized programs is no use.
    ctest --test-dir "$sanitize_build" --output-on-failure -j 2 -E '^package_installs$'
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
        "$root/packaging/check-packages.sh" "$build"
        ctest --test-dir "$build" --output-on-failure -j 2
        test_sanitized
        ;;
    sanitize)
        install_packages
        test_sanitized
        ;;
    fuzz)
        install_packages
        configure_and_build_sanitized
        sanitizer_environment
        seconds="${2:-600}"
        ctest --test-dir "$sanitize_build" -R '^fuzz_seeds$' --output-on-failure
        failed=0
        for target in csv cwa bin gt3x actilife detect; do
            log="$sanitize_build/tests/fuzz/fuzz_$target.log"
            echo "fuzz_$target: $seconds s (log: $log)"
            if sh "$root/tests/fuzz/run_fuzzer.sh" "$sanitize_build/tests/fuzz/fuzz_$target" "$target" "$seconds" \
                "$sanitize_build/tests/fuzz" >"$log" 2>&1; then
                grep -E "^stat::(number_of_executed_units|average_exec_per_sec)|DONE" "$log" | sed 's/^/  /'
            else
                failed=1
                grep -E "SUMMARY|Test unit written" "$log" | sed 's/^/  /'
            fi
        done
        [ "$failed" -eq 0 ] || { echo "fuzzing found a crash: fix it, and keep its input in tests/fuzz/regressions/" >&2; exit 1; }
        ;;
    packages)
        printf '%s\n' "${packages[@]}"
        ;;
    *)
        echo "usage: $0 [build | run | test | sanitize | fuzz [SECONDS] | packages]" >&2
        exit 2
        ;;
esac
