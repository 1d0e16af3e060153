#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# accelcal-cli is what a cluster node installs: it must link no Qt, VTK, EGL/OpenGL or X
# library (ldd), calibrate without them, and draw --report only through the report
# plugin, refusing plainly when the plugin is missing or is not one.
#
#   tests/cli/test_cli_without_desktop.sh ACCELCAL_CLI PLUGIN LIBACCELCAL
set -euo pipefail
cli="$1" plugin="$2" library="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

libraries="$(ldd "$cli")"
echo "accelcal-cli links $(wc -l <<<"$libraries") libraries"
if desktop="$(grep -E 'libQt|libvtk|libEGL|libGL|libOpenGL|libX11|libxcb|libwayland' <<<"$libraries")"; then
    fail "accelcal-cli links a desktop library: $desktop"
fi
# ... while the plugin is where the report's stack is.
grep -q "libQt6Gui" <(ldd "$plugin") || fail "the report plugin does not link Qt Gui: is $plugin the plugin?"

cd "$work"
"$cli" simulate --days 1 --rate 10 --quiet day.csv
"$cli" calibrate day.csv --out plain --quiet || fail "calibrate without --report"
ls plain/day.csv.*.calibration.json >/dev/null || fail "no result"

# --report without its plugin: exit 1 before any work, naming the file and the package.
for missing in "$work/none.so" "$library"; do
    status=0
    ACCELCAL_REPORT_PLUGIN="$missing" "$cli" calibrate day.csv --out refused --report --quiet 2>err.txt || status=$?
    [ "$status" -eq 1 ] || fail "--report with plugin $missing: exit $status, not 1"
    grep -q "^accelcal-cli: error: $missing: --report needs the report plugin.*package (accelcal)" err.txt ||
        fail "--report with plugin $missing said: $(cat err.txt)"
    if ls refused/*.calibration.json >/dev/null 2>&1; then fail "a result was written although --report cannot work"; fi
done

env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$cli" calibrate day.csv --out drawn --report --quiet ||
    fail "calibrate --report"
[ "$(stat -c %s drawn/day.csv.*.report.png)" -gt 100000 ] || fail "no report drawn"
echo "accelcal-cli: no desktop libraries; --report through the plugin, refused plainly without it: ok"
