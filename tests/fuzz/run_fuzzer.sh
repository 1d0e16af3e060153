#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzes one target for SECONDS, for CTest and for `packaging/setup.sh fuzz`: the one
# place that says how. New inputs go to DIR/corpus/FORMAT, a crash to DIR/crashes/FORMAT/;
# it starts from the seeds (DIR/seeds/FORMAT) and the kept regressions.
#   run_fuzzer.sh FUZZER FORMAT SECONDS DIR
set -eu
fuzzer=$1 format=$2 seconds=$3 dir=$4
regressions="$(dirname "$0")/regressions/$format"
mkdir -p "$dir/corpus/$format" "$dir/crashes/$format"
exec "$fuzzer" "$dir/corpus/$format" "$dir/seeds/$format" "$regressions" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$dir/crashes/$format/"
