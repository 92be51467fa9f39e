# Sourced by the cluster tests: the small sweep each runs sharded, the same sweep run
# unsharded as the reference, and the comparison. Needs $sim (mitpar-sim) and $work (the
# test's temporary folder).

# 2 experiments x 2 seeds x 3 assemblies: 4 series, one per shard of 4.
small_sweep=(--experiments basic,hysteresis --seeds 1-2 --assemblies 3 --baseline 0 --no-plots)
small_sweep_series=4

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

[ -x "$sim" ] || fail "no mitpar-sim at $sim (cmake --build --preset host-release --target mitpar-sim)"

# The reference: the sweep in one run, outside any Slurm task's environment, merged.
reference_sweep() {  # reference_sweep OUT
  env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_MIN \
      -u SLURM_ARRAY_TASK_STEP "$sim" sweep "${small_sweep[@]}" --out "$1" \
    || fail "the unsharded reference sweep failed"
  "$sim" merge --no-plots "$1" > /dev/null || fail "merge of the reference sweep failed"
}

# The sharded sweep's merged sweep.csv and every series' files are the reference's bytes.
compare_with_reference() {  # compare_with_reference SHARDED REFERENCE
  local sharded=$1 reference=$2 rows folder f
  rows=$(($(wc -l < "$reference/sweep.csv") - 1))
  [ "$rows" = "$small_sweep_series" ] ||
    fail "the reference sweep.csv has $rows series, expected $small_sweep_series"
  if ! cmp "$sharded/sweep.csv" "$reference/sweep.csv"; then
    diff "$reference/sweep.csv" "$sharded/sweep.csv" >&2 || true
    fail "the sharded sweep's sweep.csv differs from the unsharded one's"
  fi
  for folder in "$reference"/*/; do
    folder=$(basename "$folder")
    for f in assemblies.csv branch_points.csv table.txt complete.json; do
      cmp "$sharded/$folder/$f" "$reference/$folder/$f" ||
        fail "$folder/$f differs between the sharded and the unsharded sweep"
    done
  done
  echo "sweep.csv and the $small_sweep_series series' files are byte-identical to the unsharded sweep's"
}

# Polls `condition` (a command) until it succeeds or `seconds` have passed.
wait_until() {  # wait_until SECONDS DESCRIPTION COMMAND...
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" > /dev/null 2>&1; do
    if [ $SECONDS -ge $deadline ]; then
      echo "FAIL: $what: not within $seconds s" >&2
      return 1
    fi
    sleep 0.1
  done
}
