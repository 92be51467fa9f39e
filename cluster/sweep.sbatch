#!/usr/bin/env bash
# A sweep as a Slurm job array: every array task runs its shard of the same grid into the
# same --out (a folder every node sees); mitpar-sim sweep takes the shard from the task's
# SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT. Merge when every task has ended:
#
#   job=$(sbatch --parsable --array=1-8 cluster/sweep.sbatch --seeds 1-10 --out results/sweep)
#   sbatch --dependency=afterok:$job --wrap 'build/host-release/host_sim/cli/mitpar-sim merge results/sweep'
#
# The arguments are mitpar-sim sweep's. MITPAR_SIM names the mitpar-sim to run (default: the
# host-release build under the folder sbatch was called from). A task that was killed leaves
# its unfinished series without their completion marker: the same sbatch again runs those
# and skips the rest.
#SBATCH --job-name=mitpar-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=mitpar-sweep-%A_%a.log
set -euo pipefail

sim=${MITPAR_SIM:-${SLURM_SUBMIT_DIR:-.}/build/host-release/host_sim/cli/mitpar-sim}
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep.sbatch: not a job-array task; submit it with sbatch --array=1-N" >&2
  exit 2
fi
if [ ! -x "$sim" ]; then
  echo "sweep.sbatch: no mitpar-sim at $sim (cmake --preset host-release && cmake --build" \
       "--preset host-release --target mitpar-sim, or set MITPAR_SIM)" >&2
  exit 2
fi
exec "$sim" sweep "$@"
