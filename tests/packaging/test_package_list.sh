#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/check-packages.sh catches a package the build uses but setup.sh does not
# install: it passes on setup.sh as it is, and fails, naming the package, on copies of
# setup.sh without each package a fresh Debian 12 once lacked: libqt6opengl6-dev (Qt
# Charts needs Qt6::OpenGL, and qt6-base-dev only recommends it), `file` (CPack's DEB
# generator runs it; lintian pulls it in too, so both go) and `llvm` (the unversioned
# llvm-symbolizer), and python3-pandas (only the Python tests import it).
#
#   tests/packaging/test_package_list.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir="$1"
build="$2"
check="$source_dir/packaging/check-packages.sh"
command -v apt-cache >/dev/null || { echo "SKIP: not a Debian system"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$check" "$build" "$source_dir/packaging/setup.sh" >"$work/ok.log" 2>&1 || { cat "$work/ok.log"; fail "setup.sh's list"; }
cat "$work/ok.log"

# "the package the check must name: the words dropped from the list"
for case in "libqt6opengl6-dev:libqt6opengl6-dev" "file:file lintian" "llvm:llvm" "python3-pandas:python3-pandas"; do
    dropped="${case%%:*}"
    mkdir -p "$work/$dropped"
    # The same script, without those words in its packages=( ... ) list.
    awk -v drop="${case#*:}" 'BEGIN { n = split(drop, words, " ") }
        /^packages=\(/ { inlist = 1 } inlist && /^\)/ { inlist = 0 }
        inlist { line = " " $0 " "; for (i = 1; i <= n; i++) gsub(" " words[i] " ", " ", line); $0 = line }
        { print }' "$source_dir/packaging/setup.sh" >"$work/$dropped/setup.sh"
    chmod +x "$work/$dropped/setup.sh"
    if "$work/$dropped/setup.sh" packages | grep -qx -- "$dropped"; then fail "could not drop $dropped"; fi
    if "$check" "$build" "$work/$dropped/setup.sh" >"$work/$dropped.log" 2>&1; then
        cat "$work/$dropped.log"
        fail "check-packages passed a setup.sh without $dropped"
    fi
    grep -q "not installed by setup.sh.*\b$dropped\b" "$work/$dropped.log" ||
        { cat "$work/$dropped.log"; fail "the failure does not name $dropped"; }
    echo "without $dropped: $(grep 'not installed' "$work/$dropped.log")"
done
