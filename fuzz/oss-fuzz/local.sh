#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the fuzz targets as OSS-Fuzz does (its compiler flags for SANITIZER and ENGINE, exactly
# as the base-builder image sets them; fuzz/oss-fuzz/build.sh), then replays every target's seed
# zip through the built target. Exit 1 when a build fails or an input crashes, leaks or times out.
# Usage: fuzz/oss-fuzz/local.sh SANITIZER ENGINE [WORK_DIR]
#   SANITIZER  address | undefined    (the ones project.yaml lists)
#   ENGINE     libfuzzer | afl        (afl: Debian's afl++ package, afl-clang-fast++ and libAFLDriver.a)
#   WORK_DIR   default build/oss-fuzz-SANITIZER-ENGINE (out/ holds the targets, seed zips, dicts)
# Env: JOBS (build parallelism, default 2), TIMEOUT (seconds per input, default 5, as ClusterFuzz).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
[ $# -ge 2 ] || { sed -n '5,9p' "$0" >&2; exit 2; }
sanitizer=$1 engine=$2
work=${3:-$root/build/oss-fuzz-$sanitizer-$engine}
timeout=${TIMEOUT:-5}

# OSS-Fuzz's flags (infra/base-images/base-clang; SANITIZER_FLAGS_* and COVERAGE_FLAGS).
case "$sanitizer" in
  address) sanitizer_flags="-fsanitize=address -fsanitize-address-use-after-scope" ;;
  undefined)
    checks=array-bounds,bool,builtin,enum,float-divide-by-zero,function,integer-divide-by-zero,null,object-size,return,returns-nonnull-attribute,shift,signed-integer-overflow
    checks_end=unreachable,vla-bound,vptr
    sanitizer_flags="-fsanitize=$checks,unsigned-integer-overflow,$checks_end -fno-sanitize-recover=$checks,$checks_end" ;;
  *) echo "local.sh: sanitizer '$sanitizer' is not one project.yaml lists (address, undefined)" >&2; exit 2 ;;
esac
case "$engine" in
  # OSS-Fuzz compiles C++ with -stdlib=libc++, and its libFuzzer carries a private libc++. Debian's
  # libFuzzer is built against libstdc++, so with libfuzzer the targets use libstdc++ here; the
  # AFL driver is C, so the afl build uses libc++ exactly as OSS-Fuzz does.
  libfuzzer)
    cc=clang cxx=clang++ coverage_flags="-fsanitize=fuzzer-no-link" engine_lib="-fsanitize=fuzzer"
    stdlib="" ;;
  afl)
    command -v afl-clang-fast++ > /dev/null || { echo "local.sh: afl-clang-fast++ missing (apt-get install afl++)" >&2; exit 2; }
    cc=afl-clang-fast cxx=afl-clang-fast++ coverage_flags="" engine_lib=/usr/lib/afl/libAFLDriver.a
    stdlib="-stdlib=libc++" ;;
  *) echo "local.sh: engine '$engine' is not one project.yaml lists (libfuzzer, afl)" >&2; exit 2 ;;
esac
cflags="-O1 -fno-omit-frame-pointer -gline-tables-only -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION $sanitizer_flags $coverage_flags"

# $work/work keeps the build tree, so a second run rebuilds only what changed.
rm -rf "$work/out" "$work/src" && mkdir -p "$work/out" "$work/work" "$work/src"
ln -s "$root" "$work/src/sweepcircle"
echo "=== oss-fuzz local: building ($sanitizer, $engine) into ${work#$root/}/out (log: build.log) ==="
if ! env CC="$cc" CXX="$cxx" CFLAGS="$cflags" CXXFLAGS="$cflags $stdlib" \
    LIB_FUZZING_ENGINE="$engine_lib" SANITIZER="$sanitizer" FUZZING_ENGINE="$engine" \
    ARCHITECTURE=x86_64 SRC="$work/src" OUT="$work/out" WORK="$work/work" JOBS="${JOBS:-2}" \
    AFL_QUIET=1 bash -eu "$here/build.sh" > "$work/build.log" 2>&1; then
  tail -30 "$work/build.log"; exit 1
fi

# ClusterFuzz's runtime options (the parts that decide what counts as a crash).
export ASAN_OPTIONS=alloc_dealloc_mismatch=0:allocator_may_return_null=1:check_malloc_usable_size=0:detect_leaks=1:detect_stack_use_after_return=1:handle_abort=1:handle_segv=1:handle_sigill=1:max_uar_stack_size_log=16:strict_memcmp=0:symbolize=1:use_sigaltstack=1:dedup_token_length=3
export UBSAN_OPTIONS=print_stacktrace=1:print_summary=1:silence_unsigned_overflow=1:halt_on_error=1:symbolize=1:dedup_token_length=3

failed=()
for bin in "$work"/out/*; do
  [ -f "$bin" ] && [ -x "$bin" ] || continue
  t=$(basename "$bin")
  seeds="$work/seeds/$t"
  rm -rf "$seeds" && mkdir -p "$seeds" && (cd "$seeds" && unzip -q "$work/out/${t}_seed_corpus.zip")
  count=$(find "$seeds" -type f | wc -l)
  log="$work/replay-$t.log"
  # CPU time, not wall time: the machine may be shared.
  if [ "$engine" = libfuzzer ]; then
    # -runs=0: run every input once, then stop; slowest_unit_time_sec is the slowest of them.
    /usr/bin/time -f '%U %S' -o "$work/time-$t" "$bin" -runs=0 -timeout="$timeout" -rss_limit_mb=2560 \
      -print_final_stats=1 -artifact_prefix="$work/artifact-$t-" "$seeds" > "$log" 2>&1 && ok=1 || ok=0
  else
    # The AFL driver runs the files named on its command line, one after another.
    find "$seeds" -type f -print0 | xargs -0 /usr/bin/time -f '%U %S' -o "$work/time-$t" \
      timeout $((timeout * count + 60)) "$bin" > "$log" 2>&1 && ok=1 || ok=0
  fi
  cpu=$(awk '{ s = $1 + $2 } END { print s }' "$work/time-$t")
  slowest=$(grep -o 'stat::slowest_unit_time_sec: *[0-9.]*' "$log" | grep -o '[0-9.]*$' || true)
  printf '%-18s %5d inputs  %7.2f s CPU  %6.3f ms/input  %s\n' "$t" "$count" "$cpu" \
    "$(awk -v c="$cpu" -v n="$count" 'BEGIN { print 1000 * c / n }')" \
    "${slowest:+slowest ${slowest} s}$([ "$ok" = 1 ] || echo '  FAILED')"
  if [ "$ok" != 1 ]; then
    grep -E -m5 -A12 'sweepcircle fuzz|==ERROR|runtime error|deadly signal|ALARM|Timeout' "$log" | head -40
    failed+=("$t")
  fi
done
if ((${#failed[@]})); then
  echo "oss-fuzz local ($sanitizer, $engine): FAILED: ${failed[*]} (logs: ${work#$root/}/replay-*.log)"
  exit 1
fi
echo "oss-fuzz local ($sanitizer, $engine): every target built and replayed its seed corpus cleanly"
