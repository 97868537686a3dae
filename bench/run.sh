#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The paper reproduction, one command: installs what is missing, builds sweepcircle_paper (and the
# Google Benchmark program), runs every section of the paper's Section 4 and draws the plots.
#
# Usage: bench/run.sh [--quick] [sweepcircle_paper options]
#   bench/run.sh                         full run (1e5..1e6, growth to 1e7; tens of minutes)
#   bench/run.sh --quick                 seconds; results in build/bench/quick-results
#   bench/run.sh --sizes 1e5,1e6 --reps 3 --growth-max 4e6 --sections table1,growth
# Environment: BUILD_DIR (default build/bench), OUT (default bench/results, or
# build/bench/quick-results with --quick), JOBS (build parallelism, default 2).
# Output: OUT/paper.md (tables + machine description), OUT/raw.tsv (every run), OUT/*.dat, OUT/*.svg.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build=${BUILD_DIR:-build/bench}
quick=0
for a in "$@"; do [ "$a" = --quick ] && quick=1; done
if [ "$quick" = 1 ]; then out=${OUT:-$build/quick-results}; else out=${OUT:-bench/results}; fi

scripts/setup.sh
# Tests and tools are not needed here; leaving them out keeps the configure step short.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSWEEPCIRCLE_WERROR=ON \
  -DSWEEPCIRCLE_BUILD_TESTS=OFF -DSWEEPCIRCLE_BUILD_TOOLS=OFF >/dev/null
# Also the Google Benchmark program (sweepcircle vs CGAL), run by hand: see bench/results/README.md.
cmake --build "$build" --target sweepcircle_paper sweepcircle_bench_triangulation -j "${JOBS:-2}"
mkdir -p "$out"
SWEEPCIRCLE_BENCH_COMMIT=${SWEEPCIRCLE_BENCH_COMMIT:-$(git rev-parse --short HEAD 2>/dev/null || echo unknown)}
export SWEEPCIRCLE_BENCH_COMMIT
status=0
"$build/bench/paper/sweepcircle_paper" --out "$out" "$@" || status=$?
# Plots even after a failed run: they show what was measured.
gnuplot -e "dir='$out'" bench/paper/plots.gp
echo "bench/run.sh: results in $out (paper.md, raw.tsv, *.svg); status $status" >&2
exit "$status"
