#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for SECONDS each (the ctests run 20 s) on a copy of its
# seed corpus, and prints one line per target: executions per second, corpus size at the end and
# whether it found anything (saved under WORK/<target>/artifacts).
# Usage: bench/run_fuzzers.sh [SECONDS] [BUILD_DIR] [WORK]   (defaults 600, build/release, /tmp)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
build="${2:-build/release}"
work="${3:-${TMPDIR:-/tmp}/qshape-fuzz}"
status=0
printf '%-14s %8s %10s %12s %s\n' target seconds execs/s corpus result
for fuzzer in "$build"/fuzz/*_fuzzer; do
  [ -x "$fuzzer" ] || continue
  name="$(basename "$fuzzer" _fuzzer)"
  log="$work/$name.log"
  mkdir -p "$work"
  result=clean
  if ! fuzz/run_fuzzer.sh "$fuzzer" "fuzz/corpus/$name" "$work/$name" "$seconds" > "$log" 2>&1; then
    result="FOUND (see $log)"
    status=1
  fi
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  corpus="$(find "$work/$name/corpus" -type f | wc -l)"
  printf '%-14s %8s %10s %12s %s\n' "$name" "$seconds" "${rate:-?}" "$corpus" "$result"
done
exit "$status"
