#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The R package over accelcal-cli (bindings/r/accelcal): installed with R CMD INSTALL
# into a scratch library, its testthat tests run against this accelcal-cli, and R CMD
# check --no-manual of it. R and testthat (Debian: r-base-core, r-cran-testthat) are
# installed by packaging/setup.sh: without them the test fails, it is not skipped.
#
#   tests/r/test_r_package.sh ACCELCAL_CLI SOURCE_DIR
set -euo pipefail
if [ $# -ne 2 ]; then
    echo "usage: $0 ACCELCAL_CLI SOURCE_DIR" >&2
    exit 2
fi
cli="$1" source="$2"
package="$source/bindings/r/accelcal"
fail() { echo "FAIL: $*"; exit 1; }

[ -x "$cli" ] || fail "$cli is not an executable program"
[ -f "$package/DESCRIPTION" ] || fail "no R package in $package"
command -v Rscript >/dev/null 2>&1 || fail "no Rscript (packaging/setup.sh installs r-base-core)"
Rscript -e 'quit(status = if (requireNamespace("testthat", quietly = TRUE)) 0 else 1)' >/dev/null 2>&1 ||
    fail "the R package testthat is not installed (packaging/setup.sh installs r-cran-testthat)"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/lib" "$work/tmp"
# R's temporary files (the tests' recordings and results) under $work, removed with it.
export TMPDIR="$work/tmp"
export ACCELCAL_CLI="$cli"
export R_LIBS="$work/lib"
export LC_ALL=C.UTF-8

# The package version is the project's.
project_version="$(sed -n 's/^project(accelcal VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt")"
package_version="$(sed -n 's/^Version: *//p' "$package/DESCRIPTION")"
[ "$project_version" = "$package_version" ] ||
    fail "the R package's Version $package_version is not the project's $project_version"

R CMD INSTALL --no-multiarch -l "$work/lib" "$package" >"$work/install.log" 2>&1 ||
    { cat "$work/install.log"; fail "R CMD INSTALL"; }

# From a copy: testthat may write beside the tests, the source tree stays as it is.
# A failure stops test_dir; a test skipped (none may be, with ACCELCAL_CLI set) or a
# warning no test expected fails the run too.
cp -r "$package/tests/testthat" "$work/testthat"
# shellcheck disable=SC2016 # R code, $ is R's
Rscript -e 'r <- as.data.frame(testthat::test_dir(commandArgs(TRUE)[1], package = "accelcal",
                                                 load_package = "installed",
                                                 reporter = "summary", stop_on_failure = TRUE))
            bad <- r[r$skipped | r$warning > 0 | r$error | r$failed > 0, c("file", "test")]
            if (nrow(bad)) { print(bad); quit(status = 1) }' "$work/testthat" ||
    fail "the R package's tests"
# File names are bytes: the same in the C locale.
LC_ALL=C Rscript -e 'testthat::test_dir(commandArgs(TRUE)[1], package = "accelcal",
                                        load_package = "installed", filter = "names",
                                        reporter = "summary", stop_on_failure = TRUE)' \
    "$work/testthat" || fail "the R package's tests of file names in the C locale"

# R CMD check of the built source package (its tests once more, its documentation against
# its code): about 30 s. NOTEs are shown; a WARNING or an ERROR fails.
(cd "$work" && R CMD build --no-manual "$package" >"$work/build.log" 2>&1) ||
    { cat "$work/build.log"; fail "R CMD build"; }
(cd "$work" && R CMD check --no-manual accelcal_*.tar.gz >"$work/check.log" 2>&1) ||
    { cat "$work/check.log"; fail "R CMD check"; }
status="$(sed -n 's/^Status: //p' "$work/check.log")"
case "$status" in
    OK) ;;
    *WARNING* | *ERROR* | "") cat "$work/check.log"; fail "R CMD check: ${status:-no status}" ;;
    *) grep -B1 -A6 "NOTE" "$work/check.log" || true ;;
esac
echo "PASS: the R package installs, its tests pass and R CMD check is clean"
