#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configures and builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined).
# Usage: fuzz/build.sh [BUILD_DIR]   (default build/fuzz; CXX defaults to clang++-14)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/fuzz}
cxx=${CXX:-$(command -v clang++-14 || command -v clang++)}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWEEPCIRCLE_FUZZ=ON -DSWEEPCIRCLE_WERROR=ON -DSWEEPCIRCLE_BUILD_TESTS=OFF \
  -DSWEEPCIRCLE_BUILD_TOOLS=ON -DSWEEPCIRCLE_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzzers -j "${JOBS:-2}"
