#!/bin/sh
# Times qshape against CSDP and SDPA on ../shared/sdplib and writes the ratio table.
# Usage: bench/run_sdplib_compare.sh [BUILD_DIR] [OUTPUT_PREFIX] [extra sdplib_bench flags...]
# Builds the benchmark in BUILD_DIR (default build/bench, Release) and writes OUTPUT_PREFIX.json
# and OUTPUT_PREFIX.csv (default BUILD_DIR/sdplib_compare) plus Google Benchmark's JSON. The extra
# flags go to sdplib_bench (--set=sdplib-large, --problems=, --timeout_s=, --benchmark_filter=).
# QSHAPE_PROCESS=1 also builds the qshape command line and times it as a child process
# (--qshape_binary=BUILD_DIR/experiments/qshape).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/bench}
prefix=${2:-$build/sdplib_compare}
[ $# -ge 2 ] && shift 2 || shift $#
experiments=OFF
targets=sdplib_bench
if [ "${QSHAPE_PROCESS:-0}" = 1 ]; then
  experiments=ON
  targets="sdplib_bench qshape"
  set -- --qshape_binary="$build/experiments/qshape" "$@"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DQSHAPE_BUILD_BENCH=ON \
      -DQSHAPE_BUILD_TESTS=OFF -DQSHAPE_BUILD_EXPERIMENTS=$experiments >/dev/null
# shellcheck disable=SC2086  # two target names
cmake --build "$build" --target $targets -j2
"$build/bench/sdplib_bench" --table_out="$prefix" --benchmark_out="$prefix.benchmark.json" \
  --benchmark_out_format=json "$@"
