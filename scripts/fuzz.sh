#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan + UBSan; tests/fuzz/) and runs each for SECONDS (default 60) or,
# if RUNS is given, until it has executed RUNS inputs (SECONDS then caps it), two at a time, from corpora seeded
# with the repository's own files. A crash, a hang, or an error that does not name its file (and, for
# environment files, line and key) fails the run and leaves the input in build/fuzz/artifacts/. Writes
# build/fuzz/summary.csv: target, seconds it ran, executions, corpus size, failed, and the commit it ran at,
# and its settings beside it (summary.settings.json).
# FUZZ_TARGETS="A B" runs only those targets (default: all four).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
runs=${2:--1}
# libclang-rt-14-dev has libclang_rt.fuzzer (only recommended by clang-14, and install-deps.sh installs no
# recommends).
bash scripts/install-deps.sh clang-14 libfuzzer-14-dev libclang-rt-14-dev
jobs=${JOBS:-2}
hang_seconds=20 rss_limit_mb=4096   # an input that runs longer, or a process that grows larger, fails the target
all_targets=(FuzzEnvironmentYaml FuzzOmplAppConfig FuzzInitialPath FuzzHeightMap)
read -r -a targets <<< "${FUZZ_TARGETS:-${all_targets[*]}}"
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
CXX=clang++-14 cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_EXT_BUILD_FUZZERS=ON \
  -DOMPL_EXT_BUILD_TESTS=OFF -DOMPL_EXT_BUILD_BENCHMARKS=OFF
# One build of every target (CMake builds a --target list one make run at a time, re-reading the tree between
# them), so all the targets come from the same sources.
cmake --build build/fuzz -j"$jobs"

corpus=build/fuzz/corpus
mkdir -p build/fuzz/artifacts "${all_targets[@]/#/$corpus/}"
cp environments/*.yaml "$corpus/FuzzEnvironmentYaml/"
cp tests/data/*.cfg "$corpus/FuzzOmplAppConfig/"
cp environments/*.path "$corpus/FuzzInitialPath/"
# Height maps: the first byte chooses the format (even: CSV, odd: PGM).
for f in environments/*.csv; do { printf 0; cat "$f"; } > "$corpus/FuzzHeightMap/$(basename "$f")"; done
printf '1P2\n4 4\n255\n0 10 20 30\n10 20 30 40\n20 30 40 50\n30 40 50 60\n' > "$corpus/FuzzHeightMap/ascii.pgm"
{ printf '1P5\n4 4\n255\n'; printf '\x00\x10\x20\x30\x10\x20\x30\x40\x20\x30\x40\x50\x30\x40\x50\x60'; } \
  > "$corpus/FuzzHeightMap/binary.pgm"

run() {
  local target=$1 log=build/fuzz/$1.log status=0 start=$SECONDS
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 "build/fuzz/tests/fuzz/$target" \
    -max_total_time="$seconds" -runs="$runs" -timeout="$hang_seconds" -rss_limit_mb="$rss_limit_mb" -print_final_stats=1 \
    -artifact_prefix="build/fuzz/artifacts/$target-" "$corpus/$target" > "$log" 2>&1 || status=$?
  local executions
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  echo "$target,$((SECONDS - start)),$executions,$(ls "$corpus/$target" | wc -l),$([ "$status" = 0 ] && echo 0 || echo 1),$commit" \
    > "build/fuzz/$target.summary"
  if [ "$status" != 0 ]; then
    echo "fuzz: $target failed (status $status); see $log"
    # What a CI log needs to reproduce it: the seed, the error, and the input itself (base64, if small).
    grep -a -m1 '^INFO: Seed:' "$log" || true
    grep -a -m3 'error escaped\|ERROR: \|runtime error' "$log" || true
    tail -30 "$log"
    local artifact
    artifact=$(grep -a -o 'Test unit written to [^ ]*' "$log" | tail -1 | sed 's/^Test unit written to //')
    if [ -n "$artifact" ] && [ -f "$artifact" ] && [ "$(stat -c %s "$artifact")" -le 65536 ]; then
      echo "fuzz: the input ($artifact), base64:"
      base64 "$artifact"
    fi
  fi
  return "$status"
}
failed=0
for target in "${targets[@]}"; do   # the next target starts as soon as any running one ends
  if [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; then wait -n || failed=1; fi
  run "$target" &
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || failed=1; done
{ echo "target,seconds,executions,corpus,failed,commit"; for t in "${targets[@]}"; do cat "build/fuzz/$t.summary"; done; } > build/fuzz/summary.csv
printf '{"program": "scripts/fuzz.sh", "options": {"seconds": %s, "runs": %s}, "fixed": {"hang_seconds": %s, "rss_limit_mb": %s, "jobs": %s}}\n' \
  "$seconds" "$runs" "$hang_seconds" "$rss_limit_mb" "$jobs" > build/fuzz/summary.settings.json
cat build/fuzz/summary.csv
exit "$failed"
