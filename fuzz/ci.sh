#!/usr/bin/env bash
# CI stage of the fuzzers (run by scripts/run-tests.sh after the ctest stages, which already
# replayed the corpora in the g++ builds):
#   1. build the libFuzzer targets with clang (fuzz/build.sh, build/fuzz);
#   2. per target, replay its corpus and crashers under libFuzzer + ASan + UBSan, then fuzz it
#      for FUZZ_SECONDS (default 30); any crash fails CI;
#   3. check that fuzz/oss-fuzz/build.sh builds every target with OSS-Fuzz's libFuzzer settings.
# New inputs go to a scratch directory, never into the checked-in corpus (fuzz/run.sh merges).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
seconds=${FUZZ_SECONDS:-30}
build=${FUZZ_BUILD:-$root/build/fuzz}
kernel_targets=" orient2d incircle orient3d insphere compare_distance "

"$here/build.sh" "$build"
mapfile -t targets < "$build/fuzz/targets.txt"

# The OSS-Fuzz check builds on one core in the background while the fuzzers run on the other.
echo "=== fuzz/ci: OSS-Fuzz build.sh with OSS-Fuzz's libFuzzer environment (background) ==="
oss=$(mktemp -d)
trap '[ -n "${oss_pid:-}" ] && { kill "$oss_pid" 2>/dev/null || true; }; rm -rf "$oss"' EXIT
mkdir -p "$oss/src" "$oss/out" "$oss/work"
ln -s "$root" "$oss/src/sweepcircle"
oss_flags="-O1 -fno-omit-frame-pointer -gline-tables-only -fsanitize=address -fsanitize-address-use-after-scope -fsanitize=fuzzer-no-link"
env CC=clang CXX=clang++ CFLAGS="$oss_flags" CXXFLAGS="$oss_flags" \
  LIB_FUZZING_ENGINE=-fsanitize=fuzzer SANITIZER=address FUZZING_ENGINE=libfuzzer \
  SRC="$oss/src" OUT="$oss/out" WORK="$oss/work" JOBS=1 \
  bash -eu "$here/oss-fuzz/build.sh" > "$build/ci-oss-fuzz.log" 2>&1 &
oss_pid=$!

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

echo "=== fuzz/ci: OSS-Fuzz build: waiting for it, then running each target on its seed zip ==="
if wait "$oss_pid"; then
  for t in "${targets[@]}"; do
    [ -n "$t" ] || continue
    if [ ! -x "$oss/out/$t" ] || [ ! -s "$oss/out/${t}_seed_corpus.zip" ]; then
      echo "fuzz/ci: OSS-Fuzz build lacks $t or ${t}_seed_corpus.zip"; failed+=("oss-fuzz:$t"); continue
    fi
    # The built target must run inputs of its seed zip (the first 20 seed-* files: without GMP
    # the exact-kernel comparisons of the triangulation target are slow, and the full corpus
    # already ran above).
    mkdir -p "$oss/seeds/$t" && (cd "$oss/seeds/$t" && unzip -q "$oss/out/${t}_seed_corpus.zip")
    mapfile -t some < <(find "$oss/seeds/$t" -type f -name 'seed-*' | sort | head -20)
    ((${#some[@]})) || mapfile -t some < <(find "$oss/seeds/$t" -type f | sort | head -20)
    if ! "$oss/out/$t" "${some[@]}" > "$build/ci-oss-$t.log" 2>&1; then
      tail -20 "$build/ci-oss-$t.log"; failed+=("oss-fuzz:$t(seeds)")
    fi
  done
  echo "fuzz/ci: OSS-Fuzz build produced: $(cd "$oss/out" && ls | tr '\n' ' ')"
else
  tail -30 "$build/ci-oss-fuzz.log"; failed+=("oss-fuzz(build)")
fi

if ((${#failed[@]})); then
  echo "fuzz/ci: FAILED: ${failed[*]}"
  exit 1
fi
echo "fuzz/ci: all ${#targets[@]} targets replayed and fuzzed ${seconds}s each without a crash"
