#!/bin/bash
# One shard of a hector sweep per Slurm array task (issue #18, docs/sweeps.md). Task I of an
# array 0..N-1 runs the trials K with K % N == I into $OUT/shard_I; merge them afterwards:
#   export HECTOR=$PWD/build/hector SWEEP=$PWD/sweeps/push_standing.yaml OUT=$PWD/out/push_standing
#   sbatch --array=0-15 --cpus-per-task=2 --wait tools/slurm/sweep.sbatch
#   build/hector sweep merge out/push_standing/shard_* --out out/push_standing/merged
# Environment: HECTOR (the binary), SWEEP (the sweep file), OUT (the folder for the shards),
# SHARDS (default: the array's highest index + 1). --cpus-per-task sets the workers per task.
#SBATCH --job-name=hector-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=hector-sweep-%A_%a.out
set -euo pipefail
: "${HECTOR:?set HECTOR to the hector binary}"
: "${SWEEP:?set SWEEP to the sweep file}"
: "${OUT:?set OUT to the output folder}"
: "${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=0-N}"
shards="${SHARDS:-$((SLURM_ARRAY_TASK_MAX + 1))}"
exec "$HECTOR" sweep "$SWEEP" --out "$OUT/shard_$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
