#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package, as a user gets it: build it with cpack, check its metadata,
# install it on this machine, run the installed programs (the command line draws a
# report with no screen), and remove it again. Needs root or passwordless sudo
# (skipped otherwise, exit 77).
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
deb="$(ls "$work"/package/accelcal_*_amd64.deb)"
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB"
depends="$(dpkg-deb -f "$deb" Depends)"
for needed in libqt6widgets6 libqt6charts6 libvtk9.1 libegl1 libegl-mesa0 libgl1-mesa-dri qt6-qpa-plugins libzip4; do
    grep -q "$needed" <<<"$depends" || fail "Depends lacks $needed: $depends"
done
contents="$(dpkg-deb -c "$deb")"
for path in ./usr/bin/accelcal ./usr/bin/accelcal-cli ./usr/share/applications/org.accelcal.accelcal.desktop \
    ./usr/share/metainfo/org.accelcal.accelcal.metainfo.xml ./usr/share/icons/hicolor/256x256/apps/accelcal.png \
    ./usr/share/icons/hicolor/48x48/apps/accelcal.png ./usr/share/man/man1/accelcal.1.gz \
    ./usr/share/man/man1/accelcal-cli.1.gz ./usr/share/doc/accelcal/copyright ./usr/share/doc/accelcal/changelog.gz \
    ./usr/share/doc/accelcal/docs/method.md ./usr/share/bash-completion/completions/accelcal-cli \
    ./usr/share/mime/packages/accelcal.xml; do
    grep -q " $path\$" <<<"$contents" || fail "the package lacks $path"
done
if grep -q "test_\|bench" <<<"$contents"; then fail "test programs in the package"; fi
grep -q "^Maintainer: .*<.*@.*>" <(dpkg-deb -f "$deb") || fail "no maintainer with an address"
grep -qv "localhost" <<<"$(dpkg-deb -f "$deb" Maintainer)" || fail "a maintainer at localhost"
# Stripped: no symbol table left in the programs.
dpkg-deb -x "$deb" "$work/unpacked"
for program in accelcal accelcal-cli; do
    if readelf -S "$work/unpacked/usr/bin/$program" | grep -q "\.symtab"; then fail "$program is not stripped"; fi
done
# Debian's own package checker: warnings are listed, errors fail.
if command -v lintian >/dev/null; then
    lintian --tag-display-limit 0 "$deb" >"$work/lintian.log" 2>&1 || true
    cat "$work/lintian.log"
    if grep -q "^E: " "$work/lintian.log"; then fail "lintian reports errors"; fi
else
    fail "lintian is not installed (packaging/setup.sh installs it)"
fi

was_installed="$(dpkg-query -W -f='${Status}' accelcal 2>/dev/null || true)"
"${sudo[@]}" dpkg -i "$deb" >"$work/dpkg.log" 2>&1 || { cat "$work/dpkg.log"; fail "dpkg -i"; }
cleanup() {
    # Leave the machine as it was: remove the package unless it was there before.
    if ! grep -q "install ok installed" <<<"$was_installed"; then "${sudo[@]}" dpkg -r accelcal >/dev/null 2>&1 || true; fi
    rm -rf "$work"
}
trap cleanup EXIT

/usr/bin/accelcal-cli --version | grep -q "^accelcal-cli " || fail "accelcal-cli --version"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/accelcal --help | grep -q "Auto-calibration" ||
    fail "accelcal --help"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM /usr/bin/accelcal --version | grep -q "accelcal" ||
    fail "accelcal --version"
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate /usr/share/applications/org.accelcal.accelcal.desktop || fail "desktop entry"
fi
grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" /usr/share/doc/accelcal/copyright ||
    fail "the copyright file is not machine-readable"
grep -q "^License: GPL-3+" /usr/share/doc/accelcal/copyright || fail "the copyright file names no GPL-3+"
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
    try accelcal-cli cal; try accelcal-cli calibrate --thr; try accelcal-cli calibrate --method ""')"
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
echo "installed, ran accelcal-cli and accelcal from /usr/bin, drew a report headless: ok"
