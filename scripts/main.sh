#!/usr/bin/env bash
# Installs missing dependencies, builds, runs the paper reproductions and the optimiser comparison, and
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
/usr/bin/python3 benchmarks/make_report.py results "bash scripts/main.sh"
