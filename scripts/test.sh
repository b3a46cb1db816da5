#!/usr/bin/env bash
# Installs missing dependencies, builds everything (library, tests, benchmarks) with -Werror under ASan + UBSan
# (optimised: Eigen-heavy terrain tests take minutes each in a Debug build), runs every test, then fuzzes the
# file readers for 60 s per target. CI (.ci/run) adds a build and test run without sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh slurm-wlm munge   # slurm: the sharding test runs a single-node Slurm
jobs=${JOBS:-2}

cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_EXT_WERROR=ON -DOMPL_EXT_SANITIZE=ON
cmake --build build/sanitize -j"$jobs"
(cd build/sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs")

# libFuzzer targets (clang 14, ASan + UBSan), 60 s each: loaders and readers of files users write.
bash scripts/fuzz.sh 60
