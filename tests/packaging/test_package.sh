#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages, as a user gets them: build them with cpack, check their metadata,
# install them on this machine, run the installed programs (the command line draws a
# report with no screen; a program builds against accelcal-dev), and remove them
# again. Needs root or passwordless sudo (skipped otherwise, exit 77).
#
#   tests/packaging/test_package.sh BUILD_DIR
set -euo pipefail
build="$1"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
    if sudo -n true 2>/dev/null; then sudo=(sudo -n); else
        echo "SKIP: installing a package needs root or passwordless sudo"
        exit 77
    fi
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/package" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
# Five packages (packaging/CMakeLists.txt): what a cluster node installs (accelcal-cli and
# the library) needs no desktop stack; the desktop and the report plugin are accelcal;
# the Python module is python3-accelcal.
packages=(libaccelcal0.2 accelcal-cli accelcal accelcal-dev python3-accelcal)
declare -A deb
for p in "${packages[@]}"; do
    deb[$p]="$(ls "$work"/package/${p}_*_amd64.deb 2>/dev/null)" || fail "no package $p: $(ls "$work/package")"
    echo "package: $(basename "${deb[$p]}"), $(du -k "${deb[$p]}" | cut -f1) kB"
done
depends_of() { dpkg-deb -f "${deb[$1]}" Depends; }
needs() {  # needs PACKAGE DEPENDENCY...
    local package="$1"; shift
    for needed in "$@"; do grep -q "$needed" <<<"$(depends_of "$package")" || fail "$package's Depends lacks $needed: $(depends_of "$package")"; done
}
needs accelcal-cli "libaccelcal0.2 (= " libstdc++6
needs libaccelcal0.2 libgoogle-glog libzip4 zlib1g
needs accelcal "libaccelcal0.2 (= " "accelcal-cli (= " libqt6widgets6 libqt6charts6 libvtk9.1 libegl1 libegl-mesa0 \
    libgl1-mesa-dri qt6-qpa-plugins
needs accelcal-dev "libaccelcal0.2 (= " nlohmann-json3-dev
needs python3-accelcal "libaccelcal0.2 (= " "python3 (>= 3." "python3 (<< 3." python3-numpy
for headless in accelcal-cli libaccelcal0.2 python3-accelcal; do
    if grep -qiE "qt6|vtk|egl|mesa|libgl|libx11" <<<"$(depends_of "$headless")"; then
        fail "$headless depends on the desktop stack: $(depends_of "$headless")"
    fi
done
has() {  # has PACKAGE PATH...
    local package="$1"; shift
    local contents; contents="$(dpkg-deb -c "${deb[$package]}")"
    for path in "$@"; do grep -q " $path\$" <<<"$contents" || fail "$package lacks $path"; done
    if grep -q "test_\|bench" <<<"$contents"; then fail "test programs in $package"; fi
}
has accelcal-cli ./usr/bin/accelcal-cli ./usr/share/man/man1/accelcal-cli.1.gz \
    ./usr/share/bash-completion/completions/accelcal-cli ./usr/share/doc/accelcal-cli/copyright \
    ./usr/share/doc/accelcal-cli/changelog.gz ./usr/share/doc/accelcal-cli/docs/method.md \
    ./usr/share/doc/accelcal-cli/docs/example/calibrate_one.cpp ./usr/share/accelcal-cli/cluster/slurm-submit.sh \
    ./usr/share/accelcal-cli/cluster/Snakefile
has accelcal ./usr/bin/accelcal ./usr/lib/accelcal/accelcal-report.so ./usr/share/applications/org.accelcal.accelcal.desktop \
    ./usr/share/metainfo/org.accelcal.accelcal.metainfo.xml ./usr/share/icons/hicolor/256x256/apps/accelcal.png \
    ./usr/share/icons/hicolor/48x48/apps/accelcal.png ./usr/share/man/man1/accelcal.1.gz \
    ./usr/share/doc/accelcal/copyright ./usr/share/doc/accelcal/changelog.gz ./usr/share/mime/packages/accelcal.xml
has python3-accelcal ./usr/lib/python3/dist-packages/accelcal/__init__.py \
    "./usr/lib/python3/dist-packages/accelcal/_accelcal\.cpython-3.*-linux-gnu\.so" ./usr/share/doc/python3-accelcal/copyright
has libaccelcal0.2 ./usr/lib/libaccelcal.so.0.2.0 ./usr/share/doc/libaccelcal0.2/copyright
has accelcal-dev ./usr/include/accelcal/pipeline.h ./usr/include/accelcal/version.h \
    ./usr/lib/cmake/accelcal/accelcal-config.cmake ./usr/share/doc/accelcal-dev/copyright
for p in "${packages[@]}"; do
    grep -q "^Maintainer: .*<.*@.*>" <(dpkg-deb -f "${deb[$p]}") || fail "$p: no maintainer with an address"
    grep -qv "localhost" <<<"$(dpkg-deb -f "${deb[$p]}" Maintainer)" || fail "$p: a maintainer at localhost"
    dpkg-deb -x "${deb[$p]}" "$work/unpacked"
done
# Stripped: no symbol table left in the programs, the library and the plugin.
for binary in usr/bin/accelcal usr/bin/accelcal-cli usr/lib/libaccelcal.so.0.2.0 \
    usr/lib/accelcal/accelcal-report.so; do
    if readelf -S "$work/unpacked/$binary" | grep -q "\.symtab"; then fail "$binary is not stripped"; fi
done
# Debian's own package checker: warnings are listed, errors fail.
command -v lintian >/dev/null || fail "lintian is not installed (packaging/setup.sh installs it)"
for p in "${packages[@]}"; do
    lintian --tag-display-limit 0 "${deb[$p]}" >"$work/lintian.log" 2>&1 || true
    cat "$work/lintian.log"
    if grep -q "^E: " "$work/lintian.log"; then fail "lintian reports errors in $p"; fi
done

declare -A was_installed
for p in "${packages[@]}"; do was_installed[$p]="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"; done
cleanup() {
    # Leave the machine as it was: remove the packages unless they were there before.
    for p in python3-accelcal accelcal-dev accelcal accelcal-cli libaccelcal0.2; do
        if ! grep -q "install ok installed" <<<"${was_installed[$p]}"; then "${sudo[@]}" dpkg -r "$p" >/dev/null 2>&1 || true; fi
    done
    rm -rf "$work"
}
trap cleanup EXIT
install() { "${sudo[@]}" dpkg -i "$@" >"$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "dpkg -i $*"; }; }

# A cluster node: the command line alone calibrates; --report says which package it needs.
if ! grep -q "install ok installed" <<<"${was_installed[accelcal]}"; then
    "${sudo[@]}" dpkg -r python3-accelcal accelcal-dev accelcal >/dev/null 2>&1 || true
    install "${deb[libaccelcal0.2]}" "${deb[accelcal-cli]}"
    (
        cd "$work"
        /usr/bin/accelcal-cli simulate --days 1 --rate 10 --quiet node.csv
        env -u DISPLAY /usr/bin/accelcal-cli calibrate node.csv --out node --quiet || fail "accelcal-cli alone"
        status=0
        env -u DISPLAY /usr/bin/accelcal-cli calibrate node.csv --out node --report --quiet 2>err.txt || status=$?
        [ "$status" -eq 1 ] && grep -q "package (accelcal)" err.txt || fail "--report without accelcal: exit $status, $(cat err.txt)"
    )
fi
install "${deb[libaccelcal0.2]}" "${deb[accelcal-cli]}" "${deb[accelcal]}" "${deb[accelcal-dev]}" "${deb[python3-accelcal]}"

/usr/bin/accelcal-cli --version | grep -q "^accelcal-cli " || fail "accelcal-cli --version"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/accelcal --help | grep -q "Auto-calibration" ||
    fail "accelcal --help"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/accelcal --version | grep -q "accelcal" ||
    fail "accelcal --version"
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate /usr/share/applications/org.accelcal.accelcal.desktop || fail "desktop entry"
fi
grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" /usr/share/doc/accelcal-cli/copyright ||
    fail "the copyright file is not machine-readable"
grep -q "^License: GPL-3+" /usr/share/doc/accelcal-cli/copyright || fail "the copyright file names no GPL-3+"
for page in accelcal accelcal-cli; do
    man_text="$(MANWIDTH=80 man -l "/usr/share/man/man1/$page.1.gz" 2>/dev/null || zcat "/usr/share/man/man1/$page.1.gz")"
    grep -q -- "--version" <<<"$man_text" || fail "the $page man page shows no options"
done
zcat /usr/share/man/man1/accelcal-cli.1.gz | grep -q -- "--threshold" || fail "the accelcal-cli man page lacks calibrate's options"
# dpkg's trigger compiled the file types into the system's MIME database.
[ -f /usr/share/mime/application/x-axivity-cwa.xml ] || fail "the MIME database has no application/x-axivity-cwa"
# The completion, as bash runs it: commands, then a command's options and choices.
completion="$(bash -c '
    source /usr/share/bash-completion/bash_completion
    source /usr/share/bash-completion/completions/accelcal-cli
    try() { COMP_WORDS=("$@"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}
            COMPREPLY=(); _accelcal_cli; echo "${COMPREPLY[*]}"; }
    try accelcal-cli cal; try accelcal-cli calibrate --thres; try accelcal-cli calibrate --method ""')"
[ "$completion" = $'calibrate\n--threshold\nrobust converged ggir' ] || fail "bash completion gave: $completion"
if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net /usr/share/metainfo/org.accelcal.accelcal.metainfo.xml >"$work/appstream.log" 2>&1 ||
        { cat "$work/appstream.log"; fail "AppStream metadata"; }
fi
# The installed command line, on a machine without a screen: calibrate and draw a report.
cd "$work"
/usr/bin/accelcal-cli simulate --days 1 --rate 10 --quiet day.csv
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/accelcal-cli calibrate day.csv --out out --report --quiet ||
    fail "installed accelcal-cli calibrate --report"
report=(out/day.csv.*.report.png)  # <file name>.<tag of its path>.report.png
[ "$(stat -c %s "${report[0]}")" -gt 100000 ] || fail "no report"
# A program of one's own, built against the installed accelcal-dev (docs/library.md).
cmake -S /usr/share/doc/accelcal-cli/docs/example -B "$work/example" -G Ninja >"$work/example.log" 2>&1 &&
    cmake --build "$work/example" >>"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "the example against accelcal-dev"; }
"$work/example/calibrate_one" day.csv >"$work/example.txt" || fail "the example built against accelcal-dev: exit $?"
grep -q "^day.csv: accepted" "$work/example.txt" || fail "the example built against accelcal-dev: $(head -3 "$work/example.txt")"
# The installed Python module, from Debian's python3 in a clean environment: the same
# JSON as the installed command line.
(cd "$work" && env -i PATH=/usr/bin:/bin /usr/bin/python3 -c "
import accelcal, glob
result = accelcal.calibrate('day.csv')
assert accelcal.__file__.startswith('/usr/lib/python3/dist-packages/accelcal/'), accelcal.__file__
assert result.to_json() == open(glob.glob('out/day.csv.*.calibration.json')[0]).read()
") || fail "the installed Python module"
echo "installed, ran accelcal-cli (alone, then with accelcal) and accelcal from /usr/bin, drew a report headless, built the example against accelcal-dev, calibrated from the installed Python module: ok"
