#!/usr/bin/env bash
# Submits the planner benchmark as a Slurm array of SHARDS tasks, then the merge into OUT/benchmark.db once all
# succeeded. Usage: submit.sh SHARDS OUT HARNESS BENCHMARK_ARGS...   (extra sbatch options in SBATCH_EXTRA)
# e.g. benchmarks/slurm/submit.sh 8 logs build/release/benchmarks/ompl_ext_benchmark environments/*.yaml --runs 50 --time 10
# Prints the merge job's id.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shards=$1 out=$2 harness=$3
shift 3
mkdir -p "$out"
export SHARDS=$shards OUT=$out HARNESS=$harness BENCHMARK_ARGS="$*"
array=$(sbatch --parsable ${SBATCH_EXTRA:-} --array=0-$((shards - 1)) --chdir="$PWD" --export=ALL \
  --output="$out/slurm-%A_%a.out" "$here/benchmark.sbatch")
sbatch --parsable ${SBATCH_EXTRA:-} --dependency=afterok:"${array%%;*}" --chdir="$PWD" --export=ALL \
  --output="$out/slurm-%j-merge.out" "$here/merge.sbatch"
