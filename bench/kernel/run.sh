#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Predicate benchmark: builds bench_predicates in build/bench-kernel, runs it with repetitions
# and prints the median ns/call table with the target ratios (bench/results/kernel.md).
# Usage: bench/kernel/run.sh [build-dir] [repetitions]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build/bench-kernel}
reps=${2:-5}
[ -f "$build/CMakeCache.txt" ] || cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target bench_predicates -j "${JOBS:-2}"
out=$(mktemp -d)
"$build/bench/kernel/bench_predicates" --benchmark_repetitions="$reps" --benchmark_min_time=0.1 \
  --benchmark_format=json --benchmark_out="$out/run.json" --benchmark_out_format=json >/dev/null
python3 "$here/bench/kernel/summarize.py" "$out/run.json"
rm -rf "$out"
