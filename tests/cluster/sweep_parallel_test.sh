#!/usr/bin/env bash
# cluster/sweep-parallel (GNU parallel, 4 shards at once) against the same sweep run
# unsharded: the merged sweep.csv and every series' files byte-identical.
#   sweep_parallel_test.sh MITPAR_SIM REPO_ROOT
set -euo pipefail
sim=$1 root=$2
source "$root/tests/cluster/small_sweep.sh"
command -v parallel > /dev/null || fail "GNU parallel is not installed (toolchain/setup installs 'parallel')"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

reference_sweep "$work/reference"
env -u SLURM_ARRAY_TASK_ID MITPAR_SIM="$sim" \
  "$root/cluster/sweep-parallel" 4 "$work/parallel" "${small_sweep[@]}" > "$work/parallel.log" 2>&1 ||
  { cat "$work/parallel.log" >&2; fail "cluster/sweep-parallel failed"; }
compare_with_reference "$work/parallel" "$work/reference"
