#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Calibrates a study on Slurm: a job array of TASKS tasks (slurm-calibrate.sh, next to
# this script), each taking every TASKS-th recording of LIST, all writing into OUTDIR,
# then one summary job (accelcal-cli summarize OUTDIR) that starts when every task has
# ended, however it ended (--dependency=afterany: a task with an unreadable file exits 1).
#
#   slurm-submit.sh LIST OUTDIR [TASKS]
#
# TASKS defaults to 10 and is never more than the recordings in LIST. Each task asks for
# the CPUs of slurm-calibrate.sh's #SBATCH lines (2) and runs accelcal-cli --jobs with
# them. Other sbatch options through sbatch's own variables, e.g.
#   SBATCH_ACCOUNT=lab SBATCH_PARTITION=short slurm-submit.sh all-files.txt results 50
# The logs go to OUTDIR/logs/ (accelcal-ARRAYJOB_TASK.log, accelcal-summary-JOB.log).
# LIST and OUTDIR are made absolute here, so the jobs find them wherever they start;
# paths in LIST should be absolute (relative ones are relative to this folder).
# ACCELCAL_CLI names the program (default: accelcal-cli on PATH); it is passed to the
# jobs in their environment, which sbatch exports (--export=ALL is its default).
# Prints the two job ids. `sacct -j ARRAY_JOB_ID` then tells which tasks failed.
set -euo pipefail
if [ "$#" -lt 2 ] || [ "$#" -gt 3 ]; then
    echo "usage: slurm-submit.sh LIST OUTDIR [TASKS]" >&2
    exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
list="$(realpath "$1")"
out="$(realpath -m "$2")"
tasks="${3:-10}"
cli="${ACCELCAL_CLI:-accelcal-cli}"
[ -r "$list" ] || { echo "slurm-submit.sh: cannot read $1" >&2; exit 2; }
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || { echo "slurm-submit.sh: TASKS must be a positive number" >&2; exit 2; }

recordings=$(awk '!/^[[:space:]]*(#|$)/ { n++ } END { print n + 0 }' "$list")
[ "$recordings" -gt 0 ] || { echo "slurm-submit.sh: no recordings in $list" >&2; exit 2; }
[ "$tasks" -le "$recordings" ] || tasks="$recordings"

# Slurm does not make the folder of --output: without it the jobs die before starting.
mkdir -p "$out/logs"

# --parsable prints "JOBID" or "JOBID;CLUSTER".
array=$(sbatch --parsable --array="0-$((tasks - 1))" --output="$out/logs/accelcal-%A_%a.log" \
    "$here/slurm-calibrate.sh" "$list" "$out")
array="${array%%;*}"

# The summary as a one-line shell (sh) script: quote for sh, ' as '\''.
quote() { printf "'%s'" "${1//\'/\'\\\'\'}"; }
summary=$(sbatch --parsable --dependency="afterany:$array" --job-name=accelcal-summary \
    --cpus-per-task=1 --time=00:30:00 --output="$out/logs/accelcal-summary-%j.log" \
    --wrap="$(quote "$cli") summarize $(quote "$out")")
summary="${summary%%;*}"

echo "array job $array: $tasks tasks, $recordings recordings of $list into $out"
echo "summary job $summary: after the array (afterany)"
