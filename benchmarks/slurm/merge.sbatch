#!/usr/bin/env bash
#SBATCH --job-name=ompl_ext_merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%j-merge.out
# After every shard (submit.sh submits it with --dependency=afterok on the array): one Planner Arena database.
set -euo pipefail
rm -f "$OUT/benchmark.db"
for log in "$OUT"/*.shard*.log; do
  ompl_benchmark_statistics -a "$log" -d "$OUT/benchmark.db"
done
