#!/usr/bin/env bash
# Installs missing dependencies, builds everything (library, tests, benchmarks) with -Werror, runs every test, then
# fuzzes the file readers for 60 s per target. CI (.ci/run) then runs the tests again under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
# A single-node Slurm for the sharding test; clang-format for the style test; Doxygen for the API documentation.
bash scripts/install-deps.sh slurm-wlm munge clang-format doxygen
bash scripts/plannerarena.sh --install   # Planner Arena, R and Chromium, for the test that opens results/benchmark.db
jobs=${JOBS:-2}

cmake -S . -B build/werror -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_EXT_WERROR=ON
cmake --build build/werror -j"$jobs"
(cd build/werror && ctest --output-on-failure -j"$jobs")

# libFuzzer targets (clang 14, ASan + UBSan), 60 s each: loaders and readers of files users write.
bash scripts/fuzz.sh 60
