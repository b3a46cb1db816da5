#!/usr/bin/env bash
# Installs missing dependencies, builds, runs the paper reproductions, the optimiser comparisons (open space,
# among obstacles, on SE(3), on terrain, on the Panda), the planner benchmarks (planar, SE(3), terrain, the Panda:
# the arm parts in the full job only), the terrain scenario
# and the formation simulation, and writes a report (CSV, OMPL logs, Planner Arena databases, REPORT.md, PNG
# plots, formation.html).
#
#   bash scripts/main.sh          quick: fewer runs and shorter budgets, into build/results-quick/
#   bash scripts/main.sh --full   the full campaign, into results/ (what the repository holds)
#   FUZZ=0 bash scripts/main.sh --full   the same without the fuzzing (about an hour less); results/fuzz.csv is
#                                        kept, and each of its rows names the commit it ran at
set -euo pipefail
cd "$(dirname "$0")/.."
mode=quick
case "${1:-}" in
  "") ;;
  --full) mode=full ;;
  *) echo "usage: bash scripts/main.sh [--full]" >&2; exit 2 ;;
esac
if [ "$mode" = full ]; then
  out=results command="bash scripts/main.sh --full"
  [ "${FUZZ:-1}" = 0 ] && command="FUZZ=0 $command"
  compare_runs=20 obstacle_runs=20 certified_runs=20 terrain_runs=10 optimal_class_worlds=20
  bench_runs=5 bench_time=10 terrain_bench_runs=5 terrain_bench_time=5
  terrain_bench_worlds=(environments/terrain_*.yaml)
  stress_runs=100000
  user_checker_runs=10
  user_checker_problems=(circles balls_r3 balls_r7 chain10 chain20 hypercube6 hypercube8 arm_r2_so2_r)
  # AORRTC (this project's, after Wilson et al. 2025) joins every planner benchmark of the full job.
  extra_planners=(aorrtc)
else
  out=build/results-quick command="bash scripts/main.sh"
  compare_runs=5 obstacle_runs=5 certified_runs=5 terrain_runs=3 optimal_class_worlds=5
  bench_runs=2 bench_time=1 terrain_bench_runs=2 terrain_bench_time=1
  # One terrain world: ompl::tools::Benchmark's state-space property estimates (SpaceInformation::printProperties
  # samples motions, each a geodesic solve) take about 4 s of every run there, 20 s on the height map.
  terrain_bench_worlds=(environments/terrain_corrugated.yaml)
  stress_runs=2000
  user_checker_runs=3 user_checker_problems=(circles balls_r3 balls_r7 chain10)
  extra_planners=()
fi
planners=(rrtconnect rrtstar informedrrtstar bitstar abitstar aitstar "${extra_planners[@]}" localpursuit
          localpursuit_rrtconnect localpursuit_simplify)
bash scripts/install-deps.sh
jobs=${JOBS:-2}
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DOMPL_EXT_BUILD_TESTS=OFF
# The quick job builds only the programs it runs; the full job builds everything.
quick_targets=(ompl_ext_paper ompl_ext_compare ompl_ext_user_checker ompl_ext_compare_obstacles ompl_ext_optimal_class
               ompl_ext_benchmark ompl_ext_terrain ompl_ext_terrain_distance ompl_ext_formation ompl_ext_stress)
if [ "$mode" = full ]; then
  cmake --build build/release -j"$jobs"
else
  cmake --build build/release -j"$jobs" --target "${quick_targets[@]}"
fi
mkdir -p "$out"
./build/release/experiments/ompl_ext_paper --out "$out"
./build/release/experiments/ompl_ext_compare --out "$out" --runs "$compare_runs" --seed 1
# On the user's own checker: problems set up as OMPL's tests and demos set them up (their checker, OMPL's discrete
# motion check, no margin), every output re-checked independently.
./build/release/experiments/ompl_ext_user_checker --out "$out/user_checker_comparison.csv" --runs "$user_checker_runs" \
  --seed 1 --data experiments/data --problems "${user_checker_problems[@]}"
# How far past their time budgets the optimiser's entry points return, and optimisations per second at 1 and 2
# threads (the full job only).
if [ "$mode" = full ]; then
  ./build/release/experiments/ompl_ext_deadlines environments/*.yaml --runs 1000 --seed 1 --out "$out/deadlines.csv"
  ./build/release/experiments/ompl_ext_throughput environments/*.yaml --optimizations 200 --seed 1 \
    --out "$out/throughput.csv"
fi
./build/release/experiments/ompl_ext_compare_obstacles --out "$out/obstacle_comparison.csv" --runs "$obstacle_runs" \
  --seed 1 environments/boxes_r2.yaml environments/maze_se2.yaml environments/bugtrap_se2.yaml \
  environments/random_polygons_se2.yaml environments/barriers_se2.yaml environments/dubins_barriers.yaml \
  environments/s2_caps.yaml
# The rigid-body SE(2) worlds again with certified motion checks for every optimiser, on the same raw paths.
./build/release/experiments/ompl_ext_compare_obstacles --out "$out/obstacle_comparison_certified.csv" \
  --runs "$certified_runs" --seed 1 --time 5 --motion-check certified environments/maze_se2.yaml \
  environments/bugtrap_se2.yaml environments/random_polygons_se2.yaml environments/barriers_se2.yaml
# From the optimal homotopy class: how close pursuit ends to the visibility-graph optimum on box worlds.
./build/release/experiments/ompl_ext_optimal_class environments/boxes_r2.yaml --out "$out/optimal_class.csv" \
  --worlds "$optimal_class_worlds" --seed 1
# Planners at equal time budgets, all under each problem's strictest motion check: one .log per problem, then
# the Planner Arena database.
rm -rf "$out/logs" "$out/benchmark.db"
# (--planners takes every word after it: the problems come first.)
./build/release/benchmarks/ompl_ext_benchmark \
  environments/boxes_r2.yaml environments/maze_se2.yaml environments/bugtrap_se2.yaml \
  environments/random_polygons_se2.yaml environments/barriers_se2.yaml environments/dubins_barriers.yaml \
  --out "$out/logs" --runs "$bench_runs" --time "$bench_time" --jobs "$jobs" --seed 1 --motion-check strict \
  --planners "${planners[@]}"
ompl_benchmark_statistics "$out"/logs/*.log -d "$out/benchmark.db"
# SE(3) rigid bodies: the optimisers on the same raw paths and the planners at equal time, all certified.
se3_worlds=(environments/office_se3.yaml environments/twisting_passage_se3.yaml environments/apartment_se3.yaml)
./build/release/experiments/ompl_ext_compare_obstacles --out "$out/obstacle_comparison_se3.csv" --runs "$obstacle_runs" \
  --seed 1 "${se3_worlds[@]}"
rm -rf "$out/logs_se3" "$out/se3_benchmark.db"
./build/release/benchmarks/ompl_ext_benchmark "${se3_worlds[@]}" --out "$out/logs_se3" --runs "$bench_runs" \
  --time "$bench_time" --jobs "$jobs" --seed 1 --motion-check strict --planners "${planners[@]}"
ompl_benchmark_statistics "$out"/logs_se3/*.log -d "$out/se3_benchmark.db"
# Arms (the full job only): MotionBenchMaker's Panda problems, the optimisers under the certified and the discrete
# check, every output re-checked by the FCL reference; the cost of one state check; the planners on each scene's
# first problem.
if [ "$mode" = full ]; then
  ./build/release/experiments/ompl_ext_arm_compare --out "$out/arm_comparison.csv" --seed 1
  ./build/release/experiments/ompl_ext_arm_checks --benchmark_out="$out/arm_checks.json" --benchmark_out_format=json
  rm -rf "$out/logs_arm" "$out/arm_benchmark.db"
  ./build/release/benchmarks/ompl_ext_benchmark environments/motionbenchmaker/panda/*/request0001.yaml \
    --out "$out/logs_arm" --runs "$bench_runs" --time "$bench_time" --jobs "$jobs" --seed 1 \
    --planners "${planners[@]}"
  ompl_benchmark_statistics "$out"/logs_arm/*.log -d "$out/arm_benchmark.db"
fi
# Uneven terrain: the paper's scenario (trips from long trails), optimisers on the same raw paths, planners at
# equal time, and the cost of one geodesic solve.
./build/release/experiments/ompl_ext_terrain --out "$out" environments/terrain_*.yaml
./build/release/experiments/ompl_ext_compare_obstacles --out "$out/terrain_comparison.csv" --runs "$terrain_runs" \
  --seed 1 environments/terrain_*.yaml
rm -rf "$out/logs_terrain" "$out/terrain_benchmark.db"
./build/release/benchmarks/ompl_ext_benchmark "${terrain_bench_worlds[@]}" --out "$out/logs_terrain" \
  --runs "$terrain_bench_runs" --time "$terrain_bench_time" --jobs "$jobs" --seed 1 \
  --planners rrtconnect rrtstar informedrrtstar bitstar abitstar aitstar "${extra_planners[@]}" localpursuit \
  localpursuit_rrtconnect
ompl_benchmark_statistics "$out"/logs_terrain/*.log -d "$out/terrain_benchmark.db"
./build/release/experiments/ompl_ext_terrain_distance --benchmark_out="$out/terrain_distance.json" \
  --benchmark_out_format=json
# The robots themselves: the paper's 3 robots and 7 trips, the Δ / N / turn-rate sweeps, a run among obstacles.
./build/release/experiments/ompl_ext_formation --out "$out"
# The guarantees at scale: randomised runs on every kind of space, each output re-checked independently.
# A failure there, or in the fuzzing, still writes the report, then fails the job.
failed=()
./build/release/experiments/ompl_ext_stress --runs "$stress_runs" --jobs "$jobs" --seed 1 --out "$out/stress.csv" \
  || failed+=("ompl_ext_stress (see $out/stress.csv and the report)")
# The full campaign also fuzzes the file readers (libFuzzer, clang 14; see scripts/fuzz.sh) for the report:
# 10^6 inputs per target, at most 60 minutes each (FUZZ=0 skips it).
if [ "$mode" = full ] && [ "${FUZZ:-1}" != 0 ]; then
  bash scripts/fuzz.sh 3600 1000000 || failed+=("fuzzing (see build/fuzz/ and the report)")
  cp build/fuzz/summary.csv "$out/fuzz.csv"
  cp build/fuzz/summary.settings.json "$out/fuzz.settings.json"
fi
/usr/bin/python3 report/make_report.py "$out" "$command" "$SECONDS"
if [ "${#failed[@]}" -gt 0 ]; then
  printf 'main job (%s) FAILED: %s\n' "$mode" "${failed[*]}" >&2
  exit 1
fi
echo "main job ($mode) done: the report is $out/REPORT.md"
