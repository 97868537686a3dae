#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a fuzzing campaign; with --merge folds its results back into the repository.
# Usage: fuzz/run.sh [--merge] [--cpu] TARGET|all SECONDS [JOBS]
#   --merge  afterwards merge the new inputs that add coverage into fuzz/corpus/<target>/
#            (-merge=1) and copy the minimised crashers into fuzz/crashers/<target>/; without
#            it nothing in the checkout changes (results stay under build/fuzz/campaign/)
#   --cpu    SECONDS is the fuzzer's own CPU time (user + system, read from /proc every 10 s;
#            stopped by SIGINT when reached), not wall time: a campaign's CPU-hours stay
#            the same when other work shares the machine (JOBS must be 1)
#   TARGET   a fuzz target name (orient2d, incircle, ...; see build/fuzz/fuzz/targets.txt)
#   SECONDS  campaign length per target
#   JOBS     parallel fuzzing processes (libFuzzer -fork=JOBS when > 1); default 1
# For each target: fuzz from fuzz/corpus/<target>/ into a scratch corpus
# (build/fuzz/campaign/<target>/new/), minimise every crash/leak/timeout (-minimize_crash=1)
# into build/fuzz/campaign/<target>/crashers/ and print its report. Exit 1 when a crasher was
# found.
# Env: FUZZ_BUILD (default build/fuzz), CXX (default clang++-14), FUZZ_FLAGS (extra libFuzzer
# flags, e.g. "-timeout=5 -rss_limit_mb=2048"), FUZZ_OUT (run the targets of an OSS-Fuzz build's
# out/ directory instead, e.g. build/oss-fuzz-address-libfuzzer/out from oss-fuzz/local.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
merge=0 cpu=0
while [ $# -gt 0 ]; do
  case "$1" in
    --merge) merge=1; shift ;;
    --cpu) cpu=1; shift ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || { sed -n '3,12p' "$0" >&2; exit 2; }
target=$1 seconds=$2 jobs=${3:-1}
[ "$cpu" = 0 ] || [ "$jobs" = 1 ] || { echo "run.sh: --cpu needs JOBS 1 (a forked campaign's CPU time is its children's)" >&2; exit 2; }
build=${FUZZ_BUILD:-$root/build/fuzz}

if [ -n "${FUZZ_OUT:-}" ]; then
  mapfile -t all < <(cd "$FUZZ_OUT" && for f in *_seed_corpus.zip; do echo "${f%_seed_corpus.zip}"; done)
else
  "$here/build.sh" "$build"
  mapfile -t all < "$build/fuzz/targets.txt"
fi
if [ "$target" = all ]; then targets=("${all[@]}"); else targets=("$target"); fi

kernel_targets="orient2d incircle orient3d insphere compare_distance"  # share dict/kernel.dict
found=0
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  [ -n "${FUZZ_OUT:-}" ] && bin="$FUZZ_OUT/$t"
  [ -x "$bin" ] || { echo "run.sh: no fuzz target '$t' (have: ${all[*]})" >&2; exit 2; }
  work="$build/campaign/$t"
  rm -rf "$work" && mkdir -p "$work/new" "$work/artifacts" "$work/crashers"
  dict=()
  if [ -f "$here/dict/$t.dict" ]; then dict=(-dict="$here/dict/$t.dict")
  elif [[ " $kernel_targets " == *" $t "* ]]; then dict=(-dict="$here/dict/kernel.dict"); fi
  parallel=()
  [ "$jobs" -gt 1 ] && parallel=(-fork="$jobs")
  echo "=== $t: fuzzing for ${seconds}s$([ "$cpu" = 1 ] && echo ' of CPU time') (jobs $jobs) ==="
  # The first directory receives new inputs: the scratch one, never the checked-in corpus.
  wall=$seconds
  [ "$cpu" = 1 ] && wall=$((seconds * 20))  # a cap only: the CPU budget stops it
  set +e
  "$bin" -max_total_time="$wall" -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
    "${dict[@]}" "${parallel[@]}" ${FUZZ_FLAGS:-} "$work/new" "$here/corpus/$t" > "$work/log" 2>&1 &
  pid=$!
  if [ "$cpu" = 1 ]; then
    ticks=$(getconf CLK_TCK)
    while kill -0 "$pid" 2>/dev/null; do
      # Fields 14 and 15 of /proc/PID/stat (after the parenthesised name): utime, stime.
      used=$(sed 's/.*) //' "/proc/$pid/stat" 2>/dev/null | awk -v t="$ticks" '{ print int(($12 + $13) / t) }')
      [ -n "$used" ] && [ "$used" -ge "$seconds" ] && { kill -INT "$pid"; break; }
      sleep 10
    done
    echo "$t: ${used:-0} CPU seconds"
  fi
  wait "$pid"
  grep -E '^(stat::|==[0-9]+==ERROR|sweepcircle fuzz|  point|#[0-9]+\s+DONE)' "$work/log"
  set -e
  echo "$t: $(ls "$work/new" | wc -l) new inputs in ${work#$root/}/new"
  shopt -s nullglob
  for crash in "$work"/artifacts/{crash,leak,timeout,oom,slow-unit}-*; do
    found=1
    name=$(basename "$crash")
    "$bin" -minimize_crash=1 -max_total_time=60 -exact_artifact_path="$work/crashers/$name" \
      "$crash" > "$work/minimize-$name.log" 2>&1 || true
    [ -f "$work/crashers/$name" ] || cp "$crash" "$work/crashers/$name"
    echo "$t: CRASHER ${work#$root/}/crashers/$name; its report:"
    "$bin" -runs=1 "$work/crashers/$name" 2>&1 | grep -E 'sweepcircle fuzz|  point|ERROR|SUMMARY' || true
  done
  shopt -u nullglob
  if [ "$merge" = 1 ]; then
    before=$(ls "$here/corpus/$t" | wc -l)
    "$bin" -merge=1 "$here/corpus/$t" "$work/new" > "$work/merge.log" 2>&1
    echo "$t: merged: corpus $before -> $(ls "$here/corpus/$t" | wc -l) files"
    if [ -n "$(ls "$work/crashers")" ]; then
      mkdir -p "$here/crashers/$t" && cp "$work/crashers/"* "$here/crashers/$t/"
      echo "$t: crashers copied to fuzz/crashers/$t/"
    fi
  fi
done
exit $found
