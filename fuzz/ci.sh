#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage of the fuzzers (run by scripts/run-tests.sh after the ctest stages, which already
# replayed the corpora in the g++ builds):
#   1. build the libFuzzer targets with clang (fuzz/build.sh, build/fuzz);
#   2. per target, replay its corpus and crashers under libFuzzer + ASan + UBSan, then fuzz it
#      for FUZZ_SECONDS (default 30); any crash fails CI;
#   3. build every target with OSS-Fuzz's exact UBSan + libFuzzer flags (fuzz/oss-fuzz/local.sh)
#      and replay each one's whole seed zip through it.
# New inputs go to a scratch directory, never into the checked-in corpus (fuzz/run.sh merges).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
seconds=${FUZZ_SECONDS:-30}
build=${FUZZ_BUILD:-$root/build/fuzz}
kernel_targets=" orient2d incircle orient3d insphere compare_distance "

"$here/build.sh" "$build"
mapfile -t targets < "$build/fuzz/targets.txt"

# The OSS-Fuzz check (oss-fuzz/local.sh: OSS-Fuzz's exact UBSan flags and libc++, no GMP; then
# every target replays its whole seed zip) builds on one core in the background while the
# fuzzers run on the other. ASan is covered by the build above; local.sh address runs by hand.
echo "=== fuzz/ci: OSS-Fuzz build (undefined, libfuzzer) and seed replay (background) ==="
oss=$build/ci-oss-fuzz
JOBS=1 "$here/oss-fuzz/local.sh" undefined libfuzzer "$oss" > "$build/ci-oss-fuzz.log" 2>&1 &
oss_pid=$!
trap '[ -n "${oss_pid:-}" ] && { kill "$oss_pid" 2>/dev/null || true; }' EXIT

failed=()
for t in "${targets[@]}"; do
  [ -n "$t" ] || continue
  bin="$build/fuzz/fuzz_$t"
  inputs=("$here/corpus/$t")
  [ -d "$here/crashers/$t" ] && inputs+=("$here/crashers/$t")
  scratch="$build/ci-scratch/$t"
  rm -rf "$scratch" && mkdir -p "$scratch/new" "$scratch/artifacts"
  dict=()
  if [ -f "$here/dict/$t.dict" ]; then dict=(-dict="$here/dict/$t.dict")
  elif [[ "$kernel_targets" == *" $t "* ]]; then dict=(-dict="$here/dict/kernel.dict"); fi
  # libFuzzer first runs every given input (corpus and crashers: the regression replay), then
  # fuzzes; a failing input of either kind fails CI.
  echo "=== fuzz/ci: $t: replay ${inputs[*]#$root/}, then fuzz ${seconds}s ==="
  if ! "$bin" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$scratch/artifacts/" \
      "${dict[@]}" "$scratch/new" "${inputs[@]}" > "$build/ci-$t-fuzz.log" 2>&1; then
    grep -E -A30 'sweepcircle fuzz|==ERROR|runtime error|deadly signal' "$build/ci-$t-fuzz.log" | head -60
    echo "fuzz/ci: $t crashed; input kept in ${scratch#$root/}/artifacts/ (reproduce: $bin FILE)"
    failed+=("$t")
    continue
  fi
  grep -E 'stat::(number_of_executed_units|average_exec_per_sec)' "$build/ci-$t-fuzz.log" | tr '\n' ' '
  echo
done

echo "=== fuzz/ci: OSS-Fuzz build: waiting for it and its seed replay ==="
if wait "$oss_pid"; then
  grep -E 'inputs|every target' "$build/ci-oss-fuzz.log"
else
  tail -40 "$build/ci-oss-fuzz.log"; failed+=("oss-fuzz(undefined)")
fi
oss_pid=

if ((${#failed[@]})); then
  echo "fuzz/ci: FAILED: ${failed[*]}"
  exit 1
fi
echo "fuzz/ci: all ${#targets[@]} targets replayed and fuzzed ${seconds}s each without a crash"
