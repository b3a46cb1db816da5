#!/usr/bin/env bash
# Installs missing dependencies, builds, runs the paper reproductions and the optimiser comparisons (open space
# and among obstacles), and
# writes results/ (CSV, REPORT.md, PNG plots).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=${JOBS:-2}
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOMPL_EXT_BUILD_TESTS=OFF
cmake --build build/release -j"$jobs"
mkdir -p results
./build/release/benchmarks/ompl_ext_paper --out results
./build/release/benchmarks/ompl_ext_compare --out results --runs 20 --seed 1
./build/release/benchmarks/ompl_ext_compare_obstacles --out results/obstacle_comparison.csv --runs 20 --seed 1 \
  environments/boxes_r2.yaml environments/maze_se2.yaml environments/bugtrap_se2.yaml \
  environments/random_polygons_se2.yaml environments/barriers_se2.yaml environments/dubins_barriers.yaml \
  environments/s2_caps.yaml
# The rigid-body SE(2) worlds again with certified motion checks for every optimiser (slower: fewer paths).
./build/release/benchmarks/ompl_ext_compare_obstacles --out results/obstacle_comparison_certified.csv --runs 5 \
  --seed 1 --time 5 --motion-check certified environments/maze_se2.yaml environments/bugtrap_se2.yaml \
  environments/random_polygons_se2.yaml environments/barriers_se2.yaml
# Planners at equal time budgets, all under each problem's strictest motion check: one .log per problem, then
# the Planner Arena database.
rm -rf results/logs results/benchmark.db
./build/release/benchmarks/ompl_ext_benchmark --out results/logs --runs 5 --time 10 --jobs "$jobs" --seed 1 \
  --motion-check strict \
  environments/boxes_r2.yaml environments/maze_se2.yaml environments/bugtrap_se2.yaml \
  environments/random_polygons_se2.yaml environments/barriers_se2.yaml environments/dubins_barriers.yaml
ompl_benchmark_statistics results/logs/*.log -d results/benchmark.db
/usr/bin/python3 benchmarks/make_report.py results "bash scripts/main.sh"
