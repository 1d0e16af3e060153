#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# libaccelcal as another program uses it: install the library and its development files
# (cmake --install, components library and development) into a scratch prefix, build
# docs/example against them with find_package(accelcal) alone, run it on a simulated
# recording, and check it gives the same coefficients as accelcal-cli. The package test
# (test_package.sh) builds the same example against the installed accelcal-dev.
#
#   tests/packaging/test_library_example.sh BUILD_DIR SOURCE_DIR ACCELCAL_CLI [CMAKE_ARG...]
# (CMAKE_ARGs configure the example: the compiler, and the sanitizers of a sanitizer build)
set -euo pipefail
build="$1" source="$2" cli="$3"
shift 3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for component in library development; do
    cmake --install "$build" --prefix "$work/prefix" --component "$component" >/dev/null
done
# The development files are headers of the public API only, and the CMake package.
[ -f "$work/prefix/include/accelcal/pipeline.h" ] || fail "no public headers installed"
[ -f "$work/prefix/include/accelcal/version.h" ] || fail "the generated version.h is not installed"
if [ -n "$(find "$work/prefix/include" -name "csv_fields.h" -o -name "byte_source.h")" ]; then
    fail "private helpers' headers are installed"
fi
[ -n "$(find "$work/prefix" -name "accelcal-config.cmake")" ] || fail "no CMake package"

# The example knows only find_package(accelcal): no -lceres, no include paths.
cmake -S "$source/docs/example" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" "$@" \
    >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configuring the example"; }
cmake --build "$work/example" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building the example"; }
# (ldd's output in a variable first: grep -q ending a pipe early fails it under pipefail)
linked="$(ldd "$work/example/calibrate_one")"
grep -q "libaccelcal.so.* => $work/prefix" <<<"$linked" ||
    fail "the example does not use the installed library: $(grep accelcal <<<"$linked")"

cd "$work"
"$cli" simulate --days 2 --rate 10 --quiet day.csv
"$work/example/calibrate_one" day.csv >example.txt || fail "calibrate_one: exit $? $(cat example.txt)"
grep -q "^day.csv: accepted" example.txt || fail "calibrate_one said: $(head -3 example.txt)"
"$cli" calibrate day.csv --out out --quiet
# The same fit: the JSON's "applied" object is the same, digit for digit.
applied() { sed -n '/^  "applied": {/,/^  }/p' "$1"; }
sed -n '/^{/,$p' example.txt >example.json
[ -n "$(applied example.json)" ] || fail "no applied coefficients in the example's JSON"
[ "$(applied example.json)" = "$(applied out/day.csv.*.calibration.json)" ] ||
    fail "the example applies $(applied example.json), accelcal-cli $(applied out/day.csv.*.calibration.json)"
echo "libaccelcal installed, the example built with find_package(accelcal) and calibrated as accelcal-cli: ok"
