#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Breaks the code one line at a time (tests/mutation/breakages.txt), rebuilds, runs the
# tests the breakage names and restores the file, then prints caught / survived and the
# score. Not in CI: each breakage costs an incremental build (a minute or two).
#
#   tests/mutation/run.sh [BUILD_DIR] [PATTERN]
#
# BUILD_DIR: a configured build of this tree (default: build). PATTERN: only the
# breakages whose line matches it. The files it breaks must have no uncommitted changes
# (each is restored with git checkout); a scratch clone keeps the work tree free:
#   git clone . /tmp/mutants && cmake -S /tmp/mutants -B /tmp/mutants/build -G Ninja ...
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
pattern=${2:-}
list=tests/mutation/breakages.txt
export ACCELCAL_SHARED_DIR=${ACCELCAL_SHARED_DIR:-$(cd .. && pwd)/shared}
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen}
[[ -f $build/build.ninja ]] || { echo "run.sh: $build is not a configured Ninja build" >&2; exit 2; }

broken=""
restore() { [[ -n $broken ]] && git checkout -q -- "$broken"; broken=""; }
trap restore EXIT INT TERM

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }
caught=0 survived=0 invalid=0
survivors=()
while IFS= read -r line; do
    [[ -z $line || $line == \#* ]] && continue
    [[ -n $pattern && $line != *"$pattern"* ]] && continue
    IFS='|' read -r file text replacement tests what <<<"$line"
    file=$(trim "$file") text=$(trim "$text") replacement=$(trim "$replacement")
    tests=$(trim "$tests") what=$(trim "$what")
    tests=${tests//,/|}
    if ! git diff --quiet -- "$file"; then
        echo "run.sh: $file has uncommitted changes: commit them or use a scratch clone" >&2
        exit 2
    fi
    # "\n" in TEXT and REPLACEMENT stands for a line break (a breakage of two lines).
    broken=$file
    if ! TEXT=$text REPLACEMENT=$replacement python3 -c '
import os, sys
p = sys.argv[1]
text = os.environ["TEXT"].replace("\\n", "\n")
s = open(p).read()
if s.count(text) != 1:
    sys.exit("the text is in %s %d times" % (p, s.count(text)))
open(p, "w").write(s.replace(text, os.environ["REPLACEMENT"].replace("\\n", "\n"), 1))' "$file"; then
        echo "INVALID  $what"
        invalid=$((invalid + 1))
        restore
        continue
    fi
    if ! ninja -C "$build" >/tmp/mutation-build.log 2>&1; then
        echo "INVALID  $what: it does not build (/tmp/mutation-build.log)"
        invalid=$((invalid + 1))
    elif (cd "$build" && ctest ${tests:+-R "$tests"} --timeout 600 >/tmp/mutation-tests.log 2>&1); then
        echo "SURVIVED $what ($file)"
        survived=$((survived + 1))
        survivors+=("$what")
    else
        failed=$(grep -oE '[0-9]+ - [A-Za-z0-9_]+' /tmp/mutation-tests.log | awk '{print $3}' | paste -sd, -)
        echo "CAUGHT   $what (by ${failed:-a test})"
        caught=$((caught + 1))
    fi
    restore
done <"$list"
ninja -C "$build" >/dev/null  # the tree as it was
total=$((caught + survived))
echo "caught $caught, survived $survived, invalid $invalid; score $((total ? 100 * caught / total : 0)) %"
for s in "${survivors[@]}"; do echo "  survived: $s"; done
