#!/usr/bin/env bash
# Runs a fuzzing campaign and folds its results back into the repository.
# Usage: fuzz/run.sh TARGET|all SECONDS [JOBS]
#   TARGET   a fuzz target name (orient2d, incircle, ...; see build/fuzz/fuzz/targets.txt)
#   SECONDS  campaign length per target
#   JOBS     parallel fuzzing processes (libFuzzer -fork=JOBS when > 1); default 1
# For each target: fuzz from fuzz/corpus/<target>/ into a scratch corpus, merge the inputs that
# add coverage into fuzz/corpus/<target>/ (-merge=1), minimise every crasher (-minimize_crash=1)
# into fuzz/crashers/<target>/ (replayed by ctest from then on). Exit 1 when a crasher was found.
# Env: FUZZ_BUILD (default build/fuzz), CXX (default clang++-14), FUZZ_FLAGS (extra libFuzzer flags).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
[ $# -ge 2 ] || { sed -n '3,6p' "$0" >&2; exit 2; }
target=$1 seconds=$2 jobs=${3:-1}
build=${FUZZ_BUILD:-$root/build/fuzz}

"$here/build.sh" "$build"
mapfile -t all < "$build/fuzz/targets.txt"
if [ "$target" = all ]; then targets=("${all[@]}"); else targets=("$target"); fi

kernel_targets="orient2d incircle orient3d insphere compare_distance"  # share dict/kernel.dict
found=0
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  [ -x "$bin" ] || { echo "run.sh: no fuzz target '$t' (have: ${all[*]})" >&2; exit 2; }
  work="$build/campaign/$t"
  rm -rf "$work" && mkdir -p "$work/new" "$work/artifacts" "$here/corpus/$t"
  dict=()
  if [ -f "$here/dict/$t.dict" ]; then dict=(-dict="$here/dict/$t.dict")
  elif [[ " $kernel_targets " == *" $t "* ]]; then dict=(-dict="$here/dict/kernel.dict"); fi
  parallel=()
  [ "$jobs" -gt 1 ] && parallel=(-fork="$jobs")
  echo "=== $t: fuzzing for ${seconds}s (jobs $jobs) ==="
  # The first directory receives new inputs: the scratch one, never the checked-in corpus.
  set +e
  "$bin" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
    "${dict[@]}" "${parallel[@]}" ${FUZZ_FLAGS:-} "$work/new" "$here/corpus/$t" 2>&1 | tee "$work/log" |
    grep -E '^(stat::|==[0-9]+==ERROR|sweepcircle fuzz|  point|#[0-9]+\s+DONE)'
  set -e
  before=$(ls "$here/corpus/$t" | wc -l)
  "$bin" -merge=1 "$here/corpus/$t" "$work/new" > "$work/merge.log" 2>&1
  echo "$t: corpus $before -> $(ls "$here/corpus/$t" | wc -l) files"
  shopt -s nullglob
  for crash in "$work"/artifacts/{crash,leak,timeout,oom}-*; do
    found=1
    mkdir -p "$here/crashers/$t"
    name=$(basename "$crash")
    "$bin" -minimize_crash=1 -max_total_time=60 -exact_artifact_path="$here/crashers/$t/$name" \
      "$crash" > "$work/minimize-$name.log" 2>&1 || true
    [ -f "$here/crashers/$t/$name" ] || cp "$crash" "$here/crashers/$t/$name"
    echo "$t: CRASHER kept as fuzz/crashers/$t/$name; its report:"
    "$bin" -runs=1 "$here/crashers/$t/$name" 2>&1 | grep -E 'sweepcircle fuzz|  point|ERROR|SUMMARY' || true
  done
  shopt -u nullglob
done
exit $found
