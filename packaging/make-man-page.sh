#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A man page made from a program's own --help and --version (help2man), so the page
# says what the program says; with COMMANDs, each command's --help becomes a section.
#
#   packaging/make-man-page.sh PROGRAM "WHAT IT IS" OUT.1.gz [COMMAND...]
set -euo pipefail
program="$1"
name="$2"
out="$3"
shift 3
include="$(mktemp)"
trap 'rm -f "$include" "$out.tmp"' EXIT
roff_text() { sed 's/\\/\\e/g; s/^\([.'"'"']\)/\\\&\1/'; }
{
    for command in "$@"; do
        echo "[${command^^}]"
        echo ".nf"
        "$program" "$command" --help | roff_text
        echo ".fi"
    done
    echo "[SEE ALSO]"
    echo ".BR accelcal (1),"
    echo ".BR accelcal-cli (1);"
    echo "/usr/share/doc/accelcal-cli/README.md, and the method, the file formats, the coefficient forms and the library in /usr/share/doc/accelcal-cli/docs/."
    echo "[COPYRIGHT]"
    echo "Copyright 2026 The accelcal developers. License GPL-3.0-or-later: the GNU General Public License, version 3 or later <https://www.gnu.org/licenses/gpl.html>."
    echo "This is free software: you are free to change and redistribute it. There is NO WARRANTY, to the extent permitted by law."
} >"$include"
# The desktop application answers --help and --version without a screen.
env -u DISPLAY -u WAYLAND_DISPLAY help2man --no-info --section 1 --name "$name" --include "$include" \
    --output "$out.tmp" "$program"
gzip -9n <"$out.tmp" >"$out"
