#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/cluster/parallel-calibrate.sh with GNU parallel, on this machine only (no ssh
# here): once as is, once through --sshloginfile with ":" (this machine, by GNU
# parallel's login machinery; --workdir . then has nothing to do). 10 recordings, one
# unreadable, names with a space and a quote, 2 to a job: every readable recording gets
# exactly one result and a row in the tables, which are built although a job failed, and
# the exit status says that one did; the same list without the unreadable file: exit 0.
#
#   tests/cluster/test_parallel_recipe.sh ACCELCAL_CLI SOURCE_DIR
# shellcheck disable=SC2015 # (A && B || fail: fail exits)
set -euo pipefail
cli="$(realpath "$1")" source="$(realpath "$2")"
command -v parallel >/dev/null || { echo "FAIL: no GNU parallel (packaging/setup.sh installs it)"; exit 1; }
python=/usr/bin/python3 # Debian's (setup.sh installs it), not another first on PATH
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat >"$work/accelcal-cli" <<EOF
#!/bin/sh
echo "\$1" >>"$work/calls.txt"
exec "$cli" "\$@"
EOF
chmod +x "$work/accelcal-cli"
export ACCELCAL_CLI="$work/accelcal-cli" FILES_PER_JOB=2
recipe="$source/packaging/cluster/parallel-calibrate.sh"

cd "$work"
mkdir recordings
names=(p1 p2 "p 3" "it's" p5 broken p7 p8 p9 p10)
{
    echo "# a study"
    for i in "${!names[@]}"; do
        file="$work/recordings/${names[$i]}.csv"
        if [ "${names[$i]}" = broken ]; then
            echo "not a recording" >"$file"
        else
            "$cli" simulate --days 1 --rate 10 --seed "$((i + 1))" --quiet "$file"
        fi
        echo "$file"
        [ "$i" -ne 4 ] || echo
    done
} >all-files.txt
grep -v broken all-files.txt >readable-files.txt

check() { # OUTDIR
    "$python" - "$work" "$1" "${names[@]}" <<'EOF' || fail "the results in $1 (above)"
import csv, glob, json, os, sys
work, out, names = sys.argv[1], sys.argv[2], [n for n in sys.argv[3:] if n != "broken"]
errors = []
for name in names:
    results = glob.glob(os.path.join(work, out, glob.escape(name) + ".csv.*.calibration.json"))
    if len(results) != 1:
        errors.append(f"{name}.csv: {len(results)} results")
    elif json.load(open(results[0]))["input"]["path"] != os.path.join(work, "recordings", name + ".csv"):
        errors.append(f"{results[0]} is not of {name}.csv")
if len(glob.glob(os.path.join(work, out, "*.calibration.json"))) != len(names):
    errors.append(f"{out} holds {sorted(os.listdir(os.path.join(work, out)))}")
summary = [row["file"] for row in csv.DictReader(open(os.path.join(work, out, "accelcal-summary.csv")))]
if sorted(summary) != sorted(os.path.join(work, "recordings", n + ".csv") for n in names):
    errors.append(f"the summary's rows: {summary}")
ggir = [row["filename"] for row in csv.DictReader(open(os.path.join(work, out, "accelcal-ggir-coefficients.csv")))]
if sorted(ggir) != sorted(n + ".csv" for n in names):
    errors.append(f"the GGIR CSV's rows: {ggir}")
for error in errors:
    print(error)
sys.exit(1 if errors else 0)
EOF
}

echo 2/: >logins
for how in local sshloginfile; do
    out="results $how" extra=()
    [ "$how" = local ] || extra=(--sshloginfile logins)
    : >calls.txt
    status=0
    "$recipe" all-files.txt "$out" "${extra[@]}" 2>err.txt || status=$?
    [ "$status" -eq 1 ] || fail "$how: exit $status, not 1: $(cat err.txt)"
    grep -q "error: $work/recordings/broken.csv: not a recording" err.txt || fail "$how: $(cat err.txt)"
    grep -q "1 jobs failed" err.txt || fail "$how: $(cat err.txt)"
    check "$out"
    # 10 recordings 2 a job: 5 jobs, then one summary.
    [ "$(grep -c '^calibrate$' calls.txt)" -eq 5 ] && [ "$(grep -c '^summarize$' calls.txt)" -eq 1 ] ||
        fail "$how: the calls: $(tr '\n' ' ' <calls.txt)"
    [ "$(awk -F'\t' 'NR > 1 && $7 != 0' "$out/logs/parallel-joblog.txt" | wc -l)" -eq 1 ] ||
        fail "$how: the job log: $(cat "$out/logs/parallel-joblog.txt")"
    # Without the unreadable file: all done already, exit 0.
    "$recipe" readable-files.txt "$out" "${extra[@]}" >/dev/null || fail "$how: the readable files: exit $?"
    check "$out"
done
status=0
"$recipe" all-files.txt results-x --sshloginfile 2>/dev/null || status=$?
[ "$status" -eq 2 ] || fail "a bad command line: exit $status"
echo "GNU parallel recipe (this machine only, no ssh): 9 results, tables despite a failed job, exit 1: ok"
