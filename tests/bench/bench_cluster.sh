#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What the Snakemake workflow (packaging/cluster/Snakefile) costs over accelcal-cli alone
# on one machine: N simulated one-day recordings (10 Hz, as .csv.gz: ~10 MB each, 36 MB
# as plain .csv) made once, then calibrated twice into fresh folders, by
#   snakemake --cores 2 (a job a recording)   and   accelcal-cli calibrate --jobs 2;
# prints the recordings per minute of each and their ratio. Both runs read the files from
# the page cache when the machine's memory holds them (they were just written).
#
#   tests/bench/bench_cluster.sh ACCELCAL_CLI SOURCE_DIR [N]      (N: default 1000)
# BENCH_WORK=DIR keeps the recordings (and results) in DIR, to run again without making
# them anew; BENCH_EXT=csv writes plain CSV instead.
set -euo pipefail
cli="$(realpath "$1")" source="$(realpath "$2")" count="${3:-1000}"
extension="${BENCH_EXT:-csv.gz}"
snakemake="${SNAKEMAKE:-snakemake}"
command -v "$snakemake" >/dev/null || { echo "bench_cluster: needs snakemake" >&2; exit 2; }
if [ -n "${BENCH_WORK:-}" ]; then
    work="$BENCH_WORK"
    mkdir -p "$work"
else
    work="$(mktemp -d)"
    trap 'rm -rf "$work"' EXIT
fi
work="$(realpath "$work")"
cd "$work"
mkdir -p recordings
now() { date +%s.%N; }
since() { awk -v from="$1" -v to="$(now)" 'BEGIN { print to - from }'; }

made=$(find recordings -name "r*.$extension" | wc -l)
if [ "$made" -ne "$count" ]; then
    per_file=$([ "$extension" = csv ] && echo 36 || echo 10)
    free_mb=$(df -Pm . | awk 'NR == 2 { print $4 }')
    [ "$free_mb" -gt $((count * per_file * 11 / 10 + 500)) ] ||
        { echo "bench_cluster: $count recordings need ~$((count * per_file)) MB, $free_mb MB free here" >&2; exit 2; }
    rm -rf recordings && mkdir recordings
    start=$(now)
    seq 1 "$count" | xargs -P 2 -I{} "$cli" simulate --days 1 --rate 10 --seed {} --quiet "recordings/r{}.$extension"
    rm -f recordings/*.truth.json
    echo "made $count one-day 10 Hz recordings (.$extension) in $(printf '%.0f' "$(since "$start")") s"
fi

load=$(cut -d" " -f1-3 /proc/loadavg)
rm -rf snakemake-run direct
mkdir snakemake-run
start=$(now)
ACCELCAL_CLI="$cli" "$snakemake" -s "$source/packaging/cluster/Snakefile" -d snakemake-run --cores 2 \
    --config recordings="$work/recordings" out=results >snakemake.log 2>&1 ||
    { tail -30 snakemake.log; echo "bench_cluster: snakemake failed" >&2; exit 1; }
snakemake_s=$(since "$start")

start=$(now)
"$cli" calibrate recordings --jobs 2 --out direct --quiet
direct_s=$(since "$start")

for table in snakemake-run/results/accelcal-summary.csv direct/accelcal-summary.csv; do
    [ "$(($(wc -l <"$table") - 1))" -eq "$count" ] || { echo "bench_cluster: $table has not $count rows" >&2; exit 1; }
done
echo "load average before the runs: $load ($(nproc) cores)"
awk -v n="$count" -v s="$snakemake_s" -v d="$direct_s" 'BEGIN {
    printf "%d one-day 10 Hz recordings, 2 at once\n", n
    printf "  snakemake --cores 2 (a job each): %7.1f s  %7.1f recordings/min\n", s, n * 60 / s
    printf "  accelcal-cli calibrate --jobs 2:  %7.1f s  %7.1f recordings/min\n", d, n * 60 / d
    printf "  accelcal-cli alone is %.2f times as fast; Snakemake adds %.2f s of a core a recording\n", s / d, (s - d) * 2 / n
}'
