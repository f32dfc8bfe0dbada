#!/bin/bash
# One `uavmarl sweep` as a Slurm job array: array task I of N runs the cells whose
# index % N == I (`--shard I/N`). Submit it from the folder the results go under, with the
# sweep's arguments after the script's name:
#   sbatch --array=0-15 --cpus-per-task=8 experiments/slurm/sweep-array.sbatch \
#          --config experiments/paper/paper.ini \
#          --config experiments/paper-quick/fleet-sizes.ini
# --threads comes from --cpus-per-task, --shard from the array; UAVMARL names the binary
# (default: uavmarl on PATH). Preempted or requeued, a task gets SIGTERM: uavmarl writes
# its learning cells' checkpoints and exits 130, and the requeued task reruns this same
# command, which skips the finished cells and resumes the interrupted ones.
# Afterwards, once: uavmarl sweep --config experiments/paper/paper.ini \
#   --config experiments/paper-quick/fleet-sizes.ini --summarise
#SBATCH --array=0-15
#SBATCH --cpus-per-task=8
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep-array.sbatch: not an array task; submit it with sbatch --array=0-<N-1>" >&2
  exit 2
fi
# --shard I/N needs the task ids 0..N-1: an array such as 1-16 or 0-30:2 would skip cells.
if [ "$SLURM_ARRAY_TASK_MIN" -ne 0 ] ||
   [ "$((SLURM_ARRAY_TASK_MAX + 1))" -ne "$SLURM_ARRAY_TASK_COUNT" ]; then
  echo "sweep-array.sbatch: --array must be 0-<N-1> with step 1 (here" \
       "$SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX, $SLURM_ARRAY_TASK_COUNT tasks)" >&2
  exit 2
fi
shard="$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
echo "sweep-array.sbatch: job ${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID, shard $shard," \
     "on $(hostname), restart ${SLURM_RESTART_COUNT:-0}"
# exec: Slurm's signals reach uavmarl itself, and the task ends when it does.
exec "${UAVMARL:-uavmarl}" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard"
