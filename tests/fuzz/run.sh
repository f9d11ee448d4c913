#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) and runs each one in turn.
#
#   tests/fuzz/run.sh [-m] [seconds per target (default 60; 0 = do not fuzz)] [target ...]
#
#   targets   fuzz_coff fuzz_decode fuzz_encode fuzz_asm fuzz_trace (default: every one that was built)
#   -m        afterwards merge-minimise what was found into tests/fuzz/corpus/<target>
#   env       FUZZ_BUILD  build directory (default /tmp/fuzz-build)
#             FUZZ_WORK   scratch directory for new corpus units and logs (default /tmp/fuzz-work)
#             FUZZ_FLAGS  extra libFuzzer flags, e.g. "-seed=1"
#             C30_FUZZ_SKIP_KNOWN  0 (default): report everything; 1: step over the (now
#                         fixed) known issues K1 and A1 of docs/reliability.md
#
# One target at a time, one job, one worker (-jobs=1 -workers=1). The checked-in
# corpus is only read; new units go to $FUZZ_WORK/corpus/<target>. A crash, leak,
# timeout or OOM input is copied to tests/fuzz/crashes/ and the script exits 1.
# Each run's last status line (execs, exec/s, cov, corpus) is printed and kept
# in $FUZZ_WORK/<target>.log. See docs/reliability.md.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${FUZZ_BUILD:-/tmp/fuzz-build}
work=${FUZZ_WORK:-/tmp/fuzz-work}
merge=0
export C30_FUZZ_SKIP_KNOWN=${C30_FUZZ_SKIP_KNOWN:-0}
if [[ ${1:-} == -m ]]; then merge=1; shift; fi
seconds=${1:-60}
shift || true
if ! [[ $seconds =~ ^[0-9]+$ ]]; then
  echo "usage: $0 [-m] [seconds] [target ...]" >&2
  exit 2
fi

if [[ ! -f $build/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DC30_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" --target fuzz -j "${FUZZ_BUILD_JOBS:-2}"

if [[ $# -eq 0 ]]; then
  set --
  for t in fuzz_coff fuzz_decode fuzz_encode fuzz_asm fuzz_trace; do
    [[ -x $build/bin/$t ]] && set -- "$@" "$t"
  done
fi

status=0
mkdir -p "$work"
for target in "$@"; do
  name=${target#fuzz_}
  bin=$build/bin/$target
  seeds=$here/corpus/$name
  [[ -x $bin ]] || { echo "$target: not built (see tests/fuzz/CMakeLists.txt)" >&2; status=1; continue; }
  mkdir -p "$work/corpus/$name" "$work/artifacts/$name" "$seeds"
  find "$work/artifacts/$name" -maxdepth 1 -type f -delete   # artifacts of an earlier run
  dict=()
  [[ -f $here/$name.dict ]] && dict=(-dict="$here/$name.dict")
  # Word-driven targets gain nothing from long inputs (fuzz_encode reads at most 58 bytes).
  case $target in
    fuzz_decode | fuzz_encode) dict+=(-max_len=64) ;;
  esac
  if [[ $seconds -gt 0 ]]; then   # 0: no fuzzing (with -m: only merge what an earlier run found)
    echo "== $target: ${seconds}s ($(date -u +%Y-%m-%dT%H:%M:%SZ))"
    # -jobs=1 runs the fuzzer as one child process that logs to fuzz-0.log in the cwd.
    (cd "$work/artifacts/$name" && rm -f fuzz-0.log &&
      "$bin" -jobs=1 -workers=1 -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$work/artifacts/$name/" "${dict[@]}" ${FUZZ_FLAGS:-} \
        "$work/corpus/$name" "$seeds" >/dev/null 2>&1 || true)
    cp "$work/artifacts/$name/fuzz-0.log" "$work/$target.log"
    grep -E '^#[0-9]+' "$work/$target.log" | tail -1 || true
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$work/$target.log" || true
  fi
  found=$(find "$work/artifacts/$name" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) | sort)
  if [[ -n $found ]]; then
    mkdir -p "$here/crashes"
    for f in $found; do
      cp "$f" "$here/crashes/$target-$(basename "$f")"
      echo "!! $target: $(basename "$f") -> tests/fuzz/crashes/$target-$(basename "$f")"
      xxd -p "$f" | head -c 400; echo
    done
    grep -m1 -A25 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|FUZZ_CHECK failed' "$work/$target.log" || true
    status=1
  fi
  if [[ $merge == 1 ]]; then
    # The hand-made seeds (every file not named by a SHA-1) are always kept; of the
    # fuzzer's units only those adding coverage to them are (libFuzzer -merge=1
    # into a directory that already holds the seeds).
    fresh=$work/merged/$name
    rm -rf "$fresh" && mkdir -p "$fresh"
    find "$seeds" -maxdepth 1 -type f ! -regex '.*/[0-9a-f]\{40\}' -exec cp {} "$fresh"/ \;
    "$bin" -merge=1 -timeout=20 "${dict[@]}" "$fresh" "$seeds" "$work/corpus/$name" >"$work/$target.merge.log" 2>&1
    find "$seeds" -maxdepth 1 -type f -delete
    cp "$fresh"/* "$seeds"/
    echo "   merged: $(find "$seeds" -type f | wc -l) files, $(cat "$seeds"/* | wc -c) bytes in tests/fuzz/corpus/$name"
  fi
done
exit $status
