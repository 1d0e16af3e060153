#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One task of a Slurm job array calibrating a study: task k of N takes the k-th, (k+N)-th,
# (k+2N)-th ... recording of the one LIST (blank lines and # comments skipped, as
# accelcal-cli --list does), so no part files are made and any number of tasks works.
# Every task writes into the one OUTDIR (safe at once: accelcal-cli renames each result
# into place whole and rebuilds the tables under a lock). Submit it with slurm-submit.sh,
# which also queues the summary after the array, or by hand:
#
#   sbatch --array=0-99 slurm-calibrate.sh LIST OUTDIR [CALIBRATE-OPTION...]
#   sbatch --dependency=afterany:ARRAY_JOB_ID --wrap "accelcal-cli summarize OUTDIR"
#
# (afterany, not afterok: a task with one unreadable file exits 1, and the summary must
# still be made.) The task runs in the folder sbatch was called from, so relative paths
# in LIST and OUTDIR are relative to it; absolute paths are safer (a result's tag comes
# from the absolute path). OUTDIR must be on a file system every node sees.
# ACCELCAL_CLI names the program (default: accelcal-cli on PATH).
# Exit status: accelcal-cli's (0 all done, refused calibrations included; 1 a file could
# not be read: the task's log names it), 2 when the task cannot start.
#
# The #SBATCH lines are defaults; options on the sbatch command line win.
#SBATCH --job-name=accelcal
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=500M
#SBATCH --time=04:00:00
#SBATCH --output=accelcal-%A_%a.log
set -uo pipefail

if [ "$#" -lt 2 ]; then
    echo "usage: sbatch --array=0-N slurm-calibrate.sh LIST OUTDIR [CALIBRATE-OPTION...]" >&2
    exit 2
fi
list="$1" out="$2"
shift 2
cli="${ACCELCAL_CLI:-accelcal-cli}"

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_MIN:-}" ] || [ -z "${SLURM_ARRAY_TASK_MAX:-}" ]; then
    echo "slurm-calibrate.sh: not a task of a job array (submit it with sbatch --array=0-N)" >&2
    exit 2
fi
# The task's rank among the array's: the array must be one range (0-99, 1-50, 0-99%10).
first="$SLURM_ARRAY_TASK_MIN" last="$SLURM_ARRAY_TASK_MAX"
rank=$((SLURM_ARRAY_TASK_ID - first))
tasks="${SLURM_ARRAY_TASK_COUNT:-$((last - first + 1))}"
if [ "$((last - first + 1))" -ne "$tasks" ] || [ "${SLURM_ARRAY_TASK_STEP:-1}" -ne 1 ] ||
    [ "$rank" -lt 0 ] || [ "$rank" -ge "$tasks" ]; then
    echo "slurm-calibrate.sh: the array must be one range without steps (--array=0-$((tasks - 1)))," \
        "not $first-$last with $tasks tasks" >&2
    exit 2
fi
if [ ! -r "$list" ]; then
    echo "slurm-calibrate.sh: cannot read the list $list" >&2
    exit 2
fi

part="$(mktemp "${TMPDIR:-/tmp}/accelcal-part.XXXXXX")" || exit 2
trap 'rm -f "$part"' EXIT
awk -v tasks="$tasks" -v rank="$rank" '
    /^[[:space:]]*(#|$)/ { next }
    { if (n++ % tasks == rank) print }' "$list" >"$part" || exit 2
files=$(wc -l <"$part")
echo "accelcal task $rank of $tasks (array task ${SLURM_ARRAY_TASK_ID}): $files recordings of $list," \
    "--jobs ${SLURM_CPUS_PER_TASK:-1}, into $out"
if [ "$files" -eq 0 ]; then
    exit 0 # more tasks than recordings
fi

status=0
"$cli" calibrate --list "$part" --out "$out" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@" || status=$?
echo "accelcal task $rank of $tasks: exit $status"
exit "$status"
