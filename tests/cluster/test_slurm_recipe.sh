#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/cluster/slurm-submit.sh and slurm-calibrate.sh, through a stub sbatch (no
# Slurm here): the stub reads the script's #SBATCH lines and its own options (--array,
# --parsable, --dependency, --cpus-per-task, --output, --wrap), refuses a script without
# #!, and runs a job at once when it is submitted, the array's indices one after another,
# with SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT/MIN/MAX and SLURM_CPUS_PER_TASK set as
# Slurm sets them; a job whose dependency cannot be met (afterok on a failed task) is not
# run. 13 recordings, one unreadable, in 12 tasks (indices past 9, where the old
# part-0$SLURM_ARRAY_TASK_ID broke): each readable recording gets exactly one result,
# the task with the unreadable file exits 1, the summary job still runs (afterany) and
# has a row for every readable recording.
#
#   tests/cluster/test_slurm_recipe.sh ACCELCAL_CLI SOURCE_DIR
# shellcheck disable=SC2015 # (A && B || fail: fail exits)
set -euo pipefail
cli="$(realpath "$1")" source="$(realpath "$2")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python=/usr/bin/python3 # Debian's (setup.sh installs it), not another first on PATH

mkdir -p "$work/bin" "$work/state"
cat >"$work/bin/sbatch" <<'STUB'
#!/usr/bin/env bash
# A stub sbatch for tests: runs the job when it is submitted (an array's tasks one after
# another), records it in $SBATCH_STUB_STATE/jobs.txt and its tasks' exit statuses in
# $SBATCH_STUB_STATE/JOBID.status.
set -uo pipefail
state="${SBATCH_STUB_STATE:?}"
die() { echo "sbatch: error: $*" >&2; exit 1; }
array="" dependency="" cpus="" wrap="" output="" name="" parsable=0 used=0
take() { # OPTION [VALUE]: sets its variable, and used to the number of words it took
    local option="$1" value="${2-}"
    used=2
    case "$option" in
        --*=*) value="${option#*=}" option="${option%%=*}" used=1 ;;
        --parsable) parsable=1 used=1; return ;;
    esac
    case "$option" in
        -a | --array) array="$value" ;;
        -d | --dependency) dependency="$value" ;;
        -c | --cpus-per-task) cpus="$value" ;;
        --wrap) wrap="$value" ;;
        -o | --output) output="$value" ;;
        -J | --job-name) name="$value" ;;
        --*) ;; # others (--time, --mem-per-cpu...): accepted, not used
        *) die "stub: unknown option $option" ;;
    esac
}
take_all() { # OPTION...
    local words=("$@") i=0
    while [ "$i" -lt "${#words[@]}" ]; do
        take "${words[$i]}" "${words[$((i + 1))]-}"
        i=$((i + used))
    done
}
options=()
while [ "$#" -gt 0 ] && [ "${1#-}" != "$1" ]; do
    case "$1" in
        --*=* | --parsable) options+=("$1"); shift ;;
        *) [ "$#" -ge 2 ] || die "$1 needs a value"; options+=("$1" "$2"); shift 2 ;;
    esac
done
wrapped=0
for option in "${options[@]}"; do
    case "$option" in --wrap*) wrapped=1 ;; esac
done
if [ "$wrapped" -eq 1 ]; then
    [ "$#" -eq 0 ] || die "--wrap and a script"
else
    [ "$#" -ge 1 ] || die "no batch script"
    script="$1"
    shift
    [ -r "$script" ] || die "Unable to open file $script"
    IFS= read -r first_line <"$script" || true
    [[ "$first_line" == '#!'* ]] ||
        die "This does not look like a batch script.  The first line must start with #! followed by the path to an interpreter."
    # #SBATCH lines, up to the first line that is neither a comment nor blank (as Slurm
    # reads them); the command line's options win.
    while IFS= read -r line; do
        case "$line" in
            '#SBATCH'*) read -r -a words <<<"${line#\#SBATCH}"; take_all "${words[@]}" ;;
            '#'* | '') ;;
            *) break ;;
        esac
    done <"$script"
fi
take_all "${options[@]}"

id=$(($(cat "$state/next-id" 2>/dev/null || echo 1000) + 1))
echo "$id" >"$state/next-id"
job="$state/job-$id"
if [ -n "$wrap" ]; then
    printf '#!/bin/sh\n%s\n' "$wrap" >"$job"
else
    cp "$script" "$job"
fi
chmod +x "$job"
echo "$id array=$array dependency=$dependency cpus=$cpus name=$name" >>"$state/jobs.txt"

run=1
if [ -n "$dependency" ]; then
    kind="${dependency%%:*}"
    for after in $(tr ':' ' ' <<<"${dependency#*:}"); do
        [ -f "$state/$after.status" ] || die "stub: dependency on unknown job $after"
        case "$kind" in
            afterany) ;;
            afterok) if grep -qv ' 0$' "$state/$after.status"; then run=0; fi ;;
            *) die "stub: dependency type $kind not supported" ;;
        esac
    done
fi
if [ "$run" -eq 0 ]; then
    echo "$id never ran: DependencyNeverSatisfied" >>"$state/jobs.txt"
    : >"$state/$id.status"
else
    first=0 last=0 tasks=()
    if [ -n "$array" ]; then
        range="${array%%%*}"
        [[ "$range" =~ ^([0-9]+)(-([0-9]+))?$ ]] || die "stub: array $array not supported"
        first="${BASH_REMATCH[1]}" last="${BASH_REMATCH[3]:-${BASH_REMATCH[1]}}"
        mapfile -t tasks < <(seq "$first" "$last")
    else
        tasks=("")
    fi
    for task in "${tasks[@]}"; do
        log="${output:-$([ -n "$array" ] && echo "slurm-%A_%a.out" || echo "slurm-%j.out")}"
        log="${log//%A/$id}" log="${log//%a/$task}" log="${log//%j/$id}" log="${log//%x/${name:-job}}"
        (
            for variable in $(compgen -v SLURM_); do unset "$variable"; done
            export SLURM_JOB_ID="$id" SLURM_SUBMIT_DIR="$PWD" SLURM_JOB_NAME="${name:-job}"
            [ -z "$cpus" ] || export SLURM_CPUS_PER_TASK="$cpus"
            if [ -n "$array" ]; then
                export SLURM_ARRAY_JOB_ID="$id" SLURM_ARRAY_TASK_ID="$task" SLURM_ARRAY_TASK_MIN="$first" \
                    SLURM_ARRAY_TASK_MAX="$last" SLURM_ARRAY_TASK_COUNT="$((last - first + 1))" \
                    SLURM_ARRAY_TASK_STEP=1
            fi
            exec "$job" "$@" >"$log" 2>&1
        )
        echo "${task:-0} $?" >>"$state/$id.status"
    done
fi
if [ "$parsable" -eq 1 ]; then echo "$id"; else echo "Submitted batch job $id"; fi
STUB
chmod +x "$work/bin/sbatch"
# The program the jobs run, through a wrapper that notes each call.
cat >"$work/bin/accelcal-cli" <<EOF
#!/bin/sh
echo "\$*" >>"$work/calls.txt"
exec "$cli" "\$@"
EOF
chmod +x "$work/bin/accelcal-cli"
export PATH="$work/bin:$PATH" SBATCH_STUB_STATE="$work/state" ACCELCAL_CLI="$work/bin/accelcal-cli"

cd "$work"
# The stub refuses the README's old recipe, as sbatch does: it had no #!.
# shellcheck disable=SC2016 # (the $ is the old recipe's)
printf '#SBATCH --array=0-3 --cpus-per-task=2\naccelcal-cli calibrate --list part-0$SLURM_ARRAY_TASK_ID\n' >old.sh
if sbatch old.sh 2>err.txt; then fail "the stub ran a script without #!"; fi
grep -q "first line must start with #!" err.txt || fail "the stub said: $(cat err.txt)"
# The task script outside an array says so.
status=0
"$source/packaging/cluster/slurm-calibrate.sh" list results 2>err.txt || status=$?
[ "$status" -eq 2 ] && grep -q "not a task of a job array" err.txt || fail "outside an array: exit $status, $(cat err.txt)"

# 13 recordings: the 12th unreadable, so that task 11 (of 0-11) has it; task 0 has two.
mkdir recordings
{
    echo "# a study"
    for i in $(seq 1 13); do
        if [ "$i" -eq 12 ]; then
            echo "this is not a recording" >recordings/broken.csv
            echo "$work/recordings/broken.csv"
        else
            "$cli" simulate --days 1 --rate 10 --seed "$i" --offset "0.0$((i % 10)),-0.02,0.01" --quiet \
                "recordings/p$i.csv"
            echo "$work/recordings/p$i.csv"
        fi
        [ "$i" -ne 6 ] || echo ""
    done
} >all-files.txt

"$source/packaging/cluster/slurm-submit.sh" all-files.txt results 12 >submit.txt || fail "slurm-submit.sh: exit $?"
cat submit.txt
array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' submit.txt)
summary=$(sed -n 's/^summary job \([0-9]*\):.*/\1/p' submit.txt)
[ -n "$array" ] && [ -n "$summary" ] || fail "slurm-submit.sh did not print the job ids"

# The array: 12 tasks, 0 to 11, each with the #SBATCH line's 2 CPUs; only task 11 failed.
grep -q "^$array array=0-11 dependency= cpus=2 " state/jobs.txt || fail "the array job: $(tr '\n' ' ' <state/jobs.txt)"
[ "$(cut -d' ' -f1 "state/$array.status" | tr '\n' ' ')" = "0 1 2 3 4 5 6 7 8 9 10 11 " ] ||
    fail "the tasks that ran: $(tr '\n' ' ' <"state/$array.status")"
[ "$(grep -c ' 0$' "state/$array.status")" -eq 11 ] && grep -q '^11 1$' "state/$array.status" ||
    fail "task statuses (task 11 has the unreadable file): $(tr '\n' ' ' <"state/$array.status")"
grep -q "error: $work/recordings/broken.csv" "results/logs/accelcal-${array}_11.log" ||
    fail "task 11's log does not name the unreadable file: $(cat "results/logs/accelcal-${array}_11.log")"
[ "$(grep -c '^calibrate .*--jobs 2 ' calls.txt)" -eq 12 ] || fail "the calibrate calls: $(cat calls.txt)"

# The summary: after the array whatever its tasks' statuses, and it ran.
grep -q "^$summary array= dependency=afterany:$array " state/jobs.txt || fail "the summary job: $(tr '\n' ' ' <state/jobs.txt)"
grep -q '^0 0$' "state/$summary.status" || fail "the summary job did not run or failed: $(cat "state/$summary.status")"
grep -q "^summarize $work/results\$" calls.txt || fail "the summary job ran: $(grep -v ^calibrate calls.txt)"

# Every readable recording exactly once, with its own input; the tables a row each.
for i in 1 2 3 4 5 6 7 8 9 10 11 13; do
    results=(results/"p$i.csv".*.calibration.json)
    [ "${#results[@]}" -eq 1 ] && [ -f "${results[0]}" ] || fail "p$i.csv has ${#results[@]} results"
    "$python" -c 'import json,sys; sys.exit(json.load(open(sys.argv[1]))["input"]["path"] != sys.argv[2])' \
        "${results[0]}" "$work/recordings/p$i.csv" || fail "${results[0]} is not of p$i.csv"
    [ "$(grep -c "^$work/recordings/p$i.csv," results/accelcal-summary.csv)" -eq 1 ] || fail "p$i.csv in the summary"
    [ "$(grep -c "^\"p$i.csv\"," results/accelcal-ggir-coefficients.csv)" -eq 1 ] || fail "p$i.csv in the GGIR CSV"
done
[ "$(find results -maxdepth 1 -name '*.calibration.json' | wc -l)" -eq 12 ] || fail "not 12 results"
[ "$(wc -l <results/accelcal-summary.csv)" -eq 13 ] || fail "the summary has not 12 rows: $(cat results/accelcal-summary.csv)"
[ "$(wc -l <results/accelcal-ggir-coefficients.csv)" -eq 13 ] || fail "the GGIR CSV has not 12 rows"

# afterok instead would never have summarised: the stub keeps to it.
sbatch --parsable --dependency="afterok:$array" --wrap "touch never" >/dev/null
[ ! -e never ] || fail "the stub ran an afterok job after a failed task"
echo "Slurm recipe (stub sbatch, tasks run one after another): 12 tasks, 12 results, summary after all: ok"
