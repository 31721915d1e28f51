#!/usr/bin/env bash
# A Slurm job array for a campaign: each array task flies one shard, chosen by SLURM_ARRAY_TASK_ID.
#   sbatch --array=0-15 tools/slurm_mc.sh SCENE CASES OUTROOT [STRATEGIES]
# then, when all tasks have finished:
#   chutesim merge OUTROOT/shard_* --out OUTROOT/merged --cases CASES
# A task that is killed or preempted can simply be resubmitted: --resume keeps what it finished.
#SBATCH --job-name=chutesim-mc
#SBATCH --cpus-per-task=2
set -euo pipefail
scene="$1"
cases="$2"
root="$3"
strategies="${4:-time,baseline,modified,predictor}"
chutesim="${CHUTESIM:-./build/chutesim}"
k="${SLURM_ARRAY_TASK_ID:?run under Slurm (sbatch --array=...) or set SLURM_ARRAY_TASK_ID}"
shards="${SLURM_ARRAY_TASK_COUNT:?run under Slurm (sbatch --array=...) or set SLURM_ARRAY_TASK_COUNT}"
exec "$chutesim" mc "$scene" --cases "$cases" --strategies "$strategies" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$shards" --out "$root/shard_$k" --resume
