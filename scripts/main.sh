#!/usr/bin/env bash
# Installs missing dependencies, builds, runs the paper reproductions, the optimiser comparisons (open space,
# among obstacles, on terrain), the planner benchmarks, the terrain scenario and the formation simulation, and
# writes results/ (CSV, OMPL logs, Planner Arena databases, REPORT.md, PNG plots, formation.html).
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
# The rigid-body SE(2) worlds again with certified motion checks for every optimiser, on the same 20 raw paths.
./build/release/benchmarks/ompl_ext_compare_obstacles --out results/obstacle_comparison_certified.csv --runs 20 \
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
# Uneven terrain: the paper's scenario (trips from long trails), optimisers on the same raw paths, planners at
# equal time, and the cost of one geodesic solve.
./build/release/benchmarks/ompl_ext_terrain --out results environments/terrain_*.yaml
./build/release/benchmarks/ompl_ext_compare_obstacles --out results/terrain_comparison.csv --runs 10 --seed 1 \
  environments/terrain_*.yaml
rm -rf results/logs_terrain results/terrain_benchmark.db
./build/release/benchmarks/ompl_ext_benchmark environments/terrain_*.yaml --out results/logs_terrain --runs 5 --time 5 \
  --jobs "$jobs" --seed 1 --planners rrtconnect rrtstar informedrrtstar bitstar localpursuit
ompl_benchmark_statistics results/logs_terrain/*.log -d results/terrain_benchmark.db
./build/release/benchmarks/ompl_ext_terrain_distance --benchmark_out=results/terrain_distance.json \
  --benchmark_out_format=json
# The robots themselves: the paper's 3 robots and 7 trips, the Δ / N / turn-rate sweeps, a run among obstacles.
./build/release/benchmarks/ompl_ext_formation --out results
/usr/bin/python3 benchmarks/make_report.py results "bash scripts/main.sh"
