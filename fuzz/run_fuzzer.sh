#!/bin/sh
# Runs one fuzzer for a bounded time on a copy of the seed corpus.
# Usage: run_fuzzer.sh FUZZER_BINARY SEED_CORPUS_DIR WORK_DIR SECONDS
# Exit 77 (ctest SKIP_RETURN_CODE) when the fuzzer was not built (no clang++/libFuzzer); with
# CI=true that is a failure instead (tests/support/skip.hpp).
set -eu
fuzzer=$1 seeds=$2 work=$3 seconds=$4
if [ ! -x "$fuzzer" ]; then
  why="$fuzzer not built (needs clang++ and libFuzzer, Debian libfuzzer-14-dev)"
  if [ "${CI:-}" = true ]; then
    echo "missing reference: $why (CI=true: a check that cannot run fails the run)"
    exit 1
  fi
  echo "skipped: $why"
  if [ -n "${QSHAPE_SKIP_LOG:-}" ]; then printf "fuzz:%s\t%s\n" "$(basename "$fuzzer")" "$why" >> "$QSHAPE_SKIP_LOG"; fi
  exit 77
fi
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"
# -rss_limit_mb / -malloc_limit_mb turn a runaway allocation into a reported failure. A libFuzzer
# dictionary SEED_CORPUS_DIR.dict beside the corpus is used when present.
dict=
if [ -f "${seeds%/}.dict" ]; then dict="-dict=${seeds%/}.dict"; fi
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -max_len=4096 -print_final_stats=1 -artifact_prefix="$work/artifacts/" $dict "$work/corpus"
