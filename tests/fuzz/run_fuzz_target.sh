#!/usr/bin/env bash
# run_fuzz_target.sh NAME EXECUTABLE SEEDS WORK [DICT]: one libFuzzer target for
# $MITPAR_FUZZ_SECONDS seconds (3 by default), with the dictionary DICT if that file
# exists, from the seeds (read only) and its corpus in
# WORK/corpus; findings go to WORK/findings/, its output to WORK/fuzz.log, one line of
# figures to WORK/result (name, runs, seconds, executions a second, findings).
# Fails, saying why, when the target is missing, has no seeds, does not run or finds
# anything.
set -euo pipefail

name=$1 exe=$2 seeds=$3 work=$4 dict=${5:-}
seconds=${MITPAR_FUZZ_SECONDS:-3}
fail() { echo "fuzz: $name: $*" >&2; exit 1; }

[ -x "$exe" ] || fail "no executable $exe (build the fuzz preset's fuzz_targets)"
[ -n "$(find "$seeds" -maxdepth 1 -type f 2>/dev/null | head -n1)" ] || fail "no seed files in $seeds"
mkdir -p "$work/corpus" "$work/findings"
rm -f "$work/result"
log=$work/fuzz.log
started=$work/.started
touch "$started"

options=(-max_total_time="$seconds" -timeout=10 -print_final_stats=1
         -artifact_prefix="$work/findings/")
if [ -n "$dict" ] && [ -f "$dict" ]; then options+=(-dict="$dict"); fi
status=0
"$exe" "${options[@]}" "$work/corpus" "$seeds" > "$log" 2>&1 || status=$?

runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
findings=$(find "$work/findings" -type f -newer "$started" | sort)
count=$(printf '%s' "$findings" | grep -c . || true)
echo "$name ${runs:-0} $seconds ${rate:-0} $count" > "$work/result"

if [ -n "$findings" ]; then
  grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error)' "$log" | head -n 5 >&2 || true
  fail "$count finding(s), replay with '$exe FILE': $(echo $findings) (log: $log)"
fi
[ "$status" = 0 ] || { tail -n 20 "$log" >&2; fail "exited with status $status (log: $log)"; }
[ -n "$runs" ] && [ "$runs" -gt 0 ] || { tail -n 20 "$log" >&2; fail "ran no input (log: $log)"; }
echo "fuzz: $name: $runs runs in $seconds s ($rate a second), no findings"
