#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Does packaging/setup.sh install everything this build used? A machine that already
# has a package hides a missing install step (libqt6opengl6-dev did: qt6-base-dev only
# recommends it), so compare what the build really touched with what a fresh Debian 12
# gets from setup.sh:
#   used:      the packages owning every system header the compiler read (ninja's deps
#              log), every CMake package config it found (*_DIR in CMakeCache.txt), every
#              shared library the built programs load (ldd), and the tools the build
#              and the tests run;
#   installed: the packages setup.sh lists, with everything they pull in through
#              Depends/Pre-Depends (never Recommends: setup.sh installs without them),
#              plus what every Debian system has (Essential: yes, Priority: required).
# Prints the packages used but not installed and exits 1 when there are any.
#
#   packaging/check-packages.sh BUILD_DIR [SETUP_SH]
set -euo pipefail
build="${1:?usage: check-packages.sh BUILD_DIR [SETUP_SH]}"
setup="${2:-$(dirname "${BASH_SOURCE[0]}")/setup.sh}"
[ -f "$build/build.ninja" ] && [ -f "$build/CMakeCache.txt" ] ||
    { echo "check-packages: $build is not a configured Ninja build" >&2; exit 2; }
command -v apt-cache >/dev/null && command -v dpkg-query >/dev/null ||
    { echo "check-packages: needs apt-cache and dpkg (Debian)" >&2; exit 2; }

# The tools the build and the tests run (beyond the compiler CMake found): CPack's
# DEB generator needs dpkg-deb, dpkg-shlibdeps and `file`; the man pages come from
# help2man; the package test runs lintian and the validators; the sanitizers name the
# functions in their traces with llvm-symbolizer; clang-format checks the style; ldd and
# readelf look at the programs and the library.
tools=(cmake ninja cpack dpkg-deb dpkg-shlibdeps file help2man lintian appstreamcli
       desktop-file-validate update-mime-database llvm-symbolizer clang-format ldd readelf
       R Rscript snakemake parallel)
# Debian's python3 (not another one first on PATH) and the modules the Python tests
# import; the R packages the R tests load.
module_files() {
    if [ -x /usr/bin/python3 ]; then
        echo /usr/bin/python3
        /usr/bin/python3 -c 'import numpy, pandas, pytest, h5py; print(numpy.__file__, pandas.__file__, pytest.__file__, h5py.__file__, sep="\n")' ||
            echo "check-packages: Debian's python3 lacks numpy, pandas, pytest or h5py" >&2
    else
        echo "check-packages: /usr/bin/python3 is not on this machine" >&2
    fi
    if command -v Rscript >/dev/null; then
        Rscript -e 'cat(system.file("DESCRIPTION", package = "testthat", mustWork = TRUE), "\n", sep = "")' ||
            echo "check-packages: R lacks testthat" >&2
    fi
}

# dpkg-query -S for many paths at once: "pkg[:arch][, pkg...]: /path" lines.
query() { xargs -r -d '\n' dpkg-query -S 2>/dev/null | grep -v '^diversion ' || true; }

# The packages owning the paths on stdin. A path is looked up as given (with . and ..
# folded), then, if no package owns it, through its symlinks (a compiler or ldd may
# name /lib/x.so for the /usr/lib/x.so a package installed); what no package owns
# was installed by hand and is named on stderr.
owners() {
    local paths found unowned
    paths="$(xargs -r -d '\n' realpath -s -m | sort -u)"
    [ -n "$paths" ] || return 0
    found="$(query <<<"$paths")"
    unowned="$(comm -23 <(echo "$paths") <(sed 's/^[^/]*: \//\//' <<<"$found" | sort -u))"
    if [ -n "$unowned" ]; then
        local resolved
        resolved="$(xargs -r -d '\n' readlink -f <<<"$unowned" | sort -u)"
        found+=$'\n'"$(query <<<"$resolved")"
        comm -23 <(echo "$resolved") <(sed 's/^[^/]*: \//\//' <<<"$found" | sort -u) | grep -v '^$' |
            sed 's/^/check-packages: no package owns /' >&2 || true
    fi
    sed -n 's/^\([^/]*\): \/.*$/\1/p' <<<"$found" | tr ',' '\n' | sed 's/^ *//; s/:.*//' | grep -v '^$' || true
}

used="$(
    {
        ninja -C "$build" -t deps 2>/dev/null | sed -n 's/^ *\(\/usr\/.*\)$/\1/p'
        sed -n 's/^[A-Za-z0-9_]*_DIR:PATH=\(\/usr\/.*\)$/\1/p' "$build/CMakeCache.txt" | sort -u |
            while read -r d; do
                ls "$d"/*Config.cmake "$d"/*-config.cmake 2>/dev/null | head -n 1 || true
            done
        find "$build" -path "$build/CMakeFiles" -prune -o -type f -perm -u+x -print 2>/dev/null |
            while read -r f; do
                [ "$(head -c 4 "$f" 2>/dev/null | od -An -c | tr -d ' ')" = '177ELF' ] && echo "$f"
            done | xargs -r ldd 2>/dev/null | sed -n 's/^.*=> \(\/[^ ]*\) .*$/\1/p'
        for t in "${tools[@]}"; do command -v "$t" || echo "check-packages: the tool $t is not on this machine" >&2; done
        module_files
    } | owners | sort -u
)"

listed="$("$setup" packages)"
# shellcheck disable=SC2086 # the list is words
installed="$(
    {
        apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
            --no-replaces --no-enhances $listed 2>/dev/null | sed -n 's/^\([a-z0-9][^ :]*\).*$/\1/p'
        dpkg-query -W -f='${Package} ${Essential} ${Priority}\n' |
            awk '$2 == "yes" || $3 == "required" { print $1 }'
    } | sort -u
)"

missing="$(comm -23 <(echo "$used") <(echo "$installed") | grep -v '^$' || true)"
if [ -n "$missing" ]; then
    echo "check-packages: used by the build in $build but not installed by $(basename "$setup")" \
        "(nor pulled in by what it installs):" $missing
    echo "check-packages: add them to the packages list in $setup"
    exit 1
fi
echo "check-packages: all $(wc -l <<<"$used") packages the build in $build used are installed by" \
    "$(basename "$setup") or what it pulls in"
