#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Calibrates a study with GNU parallel, on this machine or spread over several, then
# builds the tables once:
#
#   parallel-calibrate.sh LIST OUTDIR [--sshloginfile FILE]
#
# LIST: one recording a line (blank lines and # comments skipped). The recordings go
# FILES_PER_JOB at a time (default 20) to `accelcal-cli calibrate --out OUTDIR`; GNU
# parallel runs as many such jobs at once on each machine as it has cores (JOBS, default
# 100%: one a core), each calibrating its files one after another. Every job writes into
# the one OUTDIR, which is safe: each result is renamed into place whole and the tables
# are rebuilt under a lock. At the end `accelcal-cli summarize OUTDIR` builds them once
# more, from every result.
#
# With --sshloginfile FILE (GNU parallel's: a host a line, "8/host" for 8 jobs there,
# ":" for this machine) the jobs run over ssh, and need:
#   * a shared file system (NFS...) holding the recordings, LIST's paths and OUTDIR at the
#     same path on every host: nothing is copied. --workdir . makes each remote job start
#     in this folder (so relative paths mean the same there; GNU parallel takes a folder
#     under your home as relative to the remote home);
#   * accelcal-cli on every host, at the same path (ACCELCAL_CLI, default accelcal-cli
#     on the remote PATH);
#   * ssh to each host without a password prompt.
# A job log (GNU parallel's --joblog) is kept in OUTDIR/logs/parallel-joblog.txt; an
# unreadable file is named on stderr by accelcal-cli.
# Exit status: 0 when every job succeeded, 1 when some job failed (e.g. a file could not
# be read: the other files and the tables are done all the same), 2 bad command line;
# the summary's own exit status when it fails.
set -euo pipefail
usage() { echo "usage: parallel-calibrate.sh LIST OUTDIR [--sshloginfile FILE]" >&2; exit 2; }
[ "$#" -eq 2 ] || [ "$#" -eq 4 ] || usage
list="$1" out="$2"
hosts=()
if [ "$#" -eq 4 ]; then
    [ "$3" = "--sshloginfile" ] || usage
    hosts=(--sshloginfile "$4" --workdir .)
fi
cli="${ACCELCAL_CLI:-accelcal-cli}"
per_job="${FILES_PER_JOB:-20}"
[ -r "$list" ] || { echo "parallel-calibrate.sh: cannot read $list" >&2; exit 2; }
command -v parallel >/dev/null || { echo "parallel-calibrate.sh: needs GNU parallel" >&2; exit 2; }
mkdir -p "$out/logs"

# -q quotes the command and each file name, for the local and the remote shell alike;
# the files come last, after --, whatever their names look like.
status=0
awk '!/^[[:space:]]*(#|$)/' "$list" |
    parallel "${hosts[@]}" --jobs "${JOBS:-100%}" -N "$per_job" --joblog "$out/logs/parallel-joblog.txt" -q \
        "$cli" calibrate --out "$out" --quiet -- || status=$?
# parallel's status is the number of failed jobs (101 for more than 100), 255 for its own errors.
if [ "$status" -ge 255 ]; then
    echo "parallel-calibrate.sh: GNU parallel failed (exit $status)" >&2
elif [ "$status" -ne 0 ]; then
    echo "parallel-calibrate.sh: $status jobs failed (see the lines above and $out/logs/parallel-joblog.txt)" >&2
fi

"$cli" summarize "$out" || exit $?
[ "$status" -eq 0 ] || exit 1
