#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/cluster/Snakefile, run locally (snakemake --cores 2; its Slurm executor is not
# tried here) on a folder of 20 simulated one-day 10 Hz recordings of different seeds and
# offsets, one too noisy to calibrate (refused: a result all the same). Every
# results/{id}.calibration.json must be there and say its own input and whether it was
# accepted; the summary and the GGIR CSV a row each. Run again: nothing is redone; a
# recording touched: it alone (and the tables). An unreadable file fails its job after
# the retries, the others are done (--keep-going), the tables are not made with it
# missing; left out by the config (exclude), the study is complete again.
#
#   tests/cluster/test_snakemake.sh ACCELCAL_CLI SOURCE_DIR
# shellcheck disable=SC2015 # (A && B || fail: fail exits)
set -euo pipefail
cli="$(realpath "$1")" source="$(realpath "$2")"
snakemake="${SNAKEMAKE:-snakemake}"
command -v "$snakemake" >/dev/null || { echo "FAIL: no snakemake (packaging/setup.sh installs it)"; exit 1; }
python=/usr/bin/python3 # Debian's (setup.sh installs it), not another first on PATH
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export ACCELCAL_CLI="$cli"

cd "$work"
mkdir recordings
refused=7
name() { if [ "$1" -eq 3 ]; then echo "p3 it's"; else echo "p$1"; fi; } # a space and a quote too
for i in $(seq 1 20); do
    noise=()
    [ "$i" -ne "$refused" ] || noise=(--noise 20) # SD 20 mg: no window is still (13 mg)
    "$cli" simulate --days 1 --rate 10 --seed "$i" --offset "-0.0$((i % 4)),0.0$((i % 7)),0.0$((i % 3))" \
        "${noise[@]}" --quiet "recordings/$(name "$i").csv"
done
cat >study.yaml <<EOF
recordings: recordings
out: results
retries: 1
EOF
run() { # LOG SNAKEMAKE-ARG...: snakemake's status
    local log="$1" status=0
    shift
    "$snakemake" -s "$source/packaging/cluster/Snakefile" --configfile study.yaml --cores 2 "$@" >"$log" 2>&1 ||
        status=$?
    return "$status"
}
check() { # The 20 results and the tables.
    "$python" - "$work" "$refused" <<'EOF' || fail "the results (above)"
import csv, json, os, sys
work, refused = sys.argv[1], int(sys.argv[2])
names = {i: "p3 it's" if i == 3 else f"p{i}" for i in range(1, 21)}
errors = []
for i, name in names.items():
    result = os.path.join(work, "results", f"{name}.calibration.json")
    if not os.path.isfile(result):
        errors.append(f"no {result}")
        continue
    data = json.load(open(result))
    if data["input"]["path"] != os.path.join(work, "recordings", f"{name}.csv"):
        errors.append(f"{result} is of {data['input']['path']}")
    if data["accepted"] != (i != refused):
        errors.append(f"{result}: accepted {data['accepted']}")
summary = list(csv.DictReader(open(os.path.join(work, "results", "accelcal-summary.csv"))))
if sorted(row["file"] for row in summary) != sorted(os.path.join(work, "recordings", f"{n}.csv") for n in names.values()):
    errors.append(f"the summary's rows: {[row['file'] for row in summary]}")
for row in summary:
    if row["status"] != ("refused" if row["file"].endswith(f"/p{refused}.csv") else "calibrated"):
        errors.append(f"summary: {row['file']} {row['status']}")
ggir = list(csv.DictReader(open(os.path.join(work, "results", "accelcal-ggir-coefficients.csv"))))
if sorted(row["filename"] for row in ggir) != sorted(f"{n}.csv" for n in names.values()):
    errors.append(f"the GGIR CSV's rows: {[row['filename'] for row in ggir]}")
results = [n for n in os.listdir(os.path.join(work, "results")) if n.endswith(".calibration.json")]
if len(results) != 20 or os.path.exists(os.path.join(work, "results", "work")):
    errors.append(f"results/ holds {sorted(os.listdir(os.path.join(work, 'results')))}")
for error in errors:
    print(error)
sys.exit(1 if errors else 0)
EOF
}
stamps() { stat -c '%n %y' results/*.calibration.json results/*.csv; }

start=$SECONDS
run first.log || { status=$?; tail -40 first.log; fail "snakemake: exit $status"; }
echo "20 recordings through snakemake --cores 2: $((SECONDS - start)) s"
check
[ "$(grep -c '^rule calibrate:' first.log)" -eq 20 ] || fail "not 20 calibrate jobs: $(grep -c '^rule calibrate:' first.log)"
grep -q "^localrule summary:" first.log || fail "no summary job"

# Again: nothing to do, nothing touched.
stamps >before.txt
run again.log || { status=$?; cat again.log; fail "snakemake again: exit $status"; }
grep -q "Nothing to be done" again.log || fail "the second run did something: $(grep -E '^(local)?rule' again.log)"
stamps >after.txt
cmp -s before.txt after.txt || fail "the second run changed results"
# A recording replaced: it alone, then the tables.
touch "recordings/p3 it's.csv"
run touched.log || { status=$?; cat touched.log; fail "snakemake after touch: exit $status"; }
[ "$(grep -c '^rule calibrate:' touched.log)" -eq 1 ] && grep -q "wildcards: id=p3 it's$" touched.log &&
    grep -q "^localrule summary:" touched.log || fail "after touching p3 it's.csv: $(grep -E '^(local)?rule|wildcards' touched.log)"
check

# An unreadable recording: its job fails, is retried once (mem_mb doubled), the others are
# done; the tables are not made without it.
echo "not a recording" >recordings/broken.csv
touch recordings/p5.csv
cp results/accelcal-summary.csv summary-before.csv
status=0
run broken.log --keep-going || status=$?
[ "$status" -ne 0 ] || fail "snakemake succeeded with an unreadable recording"
[ ! -e results/broken.calibration.json ] || fail "a result for the unreadable recording"
grep -q "error: recordings/broken.csv: not a recording" results/logs/broken.log ||
    fail "the unreadable recording's log: $(cat results/logs/broken.log)"
grep -q "(mem_mb=1024)" results/logs/broken.log || fail "not retried with more memory: $(cat results/logs/broken.log)"
[ "$(grep -c '^Trying to restart job' broken.log)" -eq 1 ] || fail "not retried once"
[ "$(grep -c '^rule calibrate:' broken.log)" -eq 3 ] || fail "p5 and broken (twice) were not the jobs"
[ results/p5.calibration.json -nt recordings/p5.csv ] || fail "p5 was not redone with --keep-going"
! grep -q "^localrule summary:" broken.log || fail "the tables were made without the unreadable recording"
cmp -s results/accelcal-summary.csv summary-before.csv || fail "the summary changed"
# ... left out: the study is complete (and p5's new result is in the tables).
run excluded.log --config 'exclude=[broken]' || { status=$?; cat excluded.log; fail "snakemake with exclude: exit $status"; }
grep -q "^localrule summary:" excluded.log || fail "the tables were not made again"
check
echo "Snakemake workflow: 20 results (one refused), tables, reruns, an unreadable file: ok ($((SECONDS - start)) s)"
