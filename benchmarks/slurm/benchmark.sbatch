#!/usr/bin/env bash
#SBATCH --job-name=ompl_ext_benchmark
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
# One shard of the planner benchmark per array task: submit with --array=0-(N-1) and SHARDS=N (submit.sh does).
# Environment: HARNESS (the ompl_ext_benchmark binary), SHARDS, OUT (log directory), BENCHMARK_ARGS (the
# environment files and options, as for an unsharded run).
set -euo pipefail
exec "$HARNESS" $BENCHMARK_ARGS --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --out "$OUT"
