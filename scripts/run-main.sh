#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job, from a fresh Debian 12 machine: installs what is missing (scripts/setup.sh),
# builds the sweepcircle program (Release) into build/main, generates 1M uniform points,
# triangulates them and verifies the result exactly, prints the paper's statistics, and draws a
# small example (2000 points) as an SVG picture at build/main/example.svg.
# Usage: scripts/run-main.sh [N]      (N points for the big run; default 1000000)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=${JOBS:-$(nproc)}
n=${1:-1000000}

scripts/setup.sh

stage() { printf '\n=== %s ===\n' "$*"; }

stage "configure and build (Release) into build/main"
cmake -S . -B build/main -DCMAKE_BUILD_TYPE=Release \
  -DSWEEPCIRCLE_BUILD_TESTS=OFF -DSWEEPCIRCLE_BUILD_BENCH=OFF
cmake --build build/main --target sweepcircle -j "$jobs"
bin=build/main/tools/sweepcircle
out=build/main/main-job
mkdir -p "$out"
"$bin" --version

stage "generate $n uniform points (seed 1) -> $out/uniform.node"
time "$bin" generate --dist uniform -n "$n" --seed 1 -o "$out/uniform.node"

stage "triangulate, verify exactly, statistics -> $out/uniform.ele"
time "$bin" triangulate "$out/uniform.node" -o "$out/uniform.ele" --verify --stats

stage "a small example as a picture -> build/main/example.svg"
"$bin" generate --dist uniform -n 2000 --seed 1 -o "$out/example.node"
"$bin" triangulate "$out/example.node" -o build/main/example.svg --verify

printf '\nmain job done.\n  triangulation of %s points: %s (Triangle .ele, with %s)\n  picture of 2000 points:     %s\n' \
  "$n" "$out/uniform.ele" "$out/uniform.node" "$here/build/main/example.svg"
