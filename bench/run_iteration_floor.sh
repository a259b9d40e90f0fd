#!/bin/sh
# The floor under the structured solve: builds iteration_floor_bench (Release),
# runs it with JSON output and turns the JSON into a markdown table and a log-log plot.
# Usage: bench/run_iteration_floor.sh [BUILD_DIR] [OUTPUT_DIR] [extra iteration_floor_bench flags...]
#   BUILD_DIR   default build/bench (configured Release with QSHAPE_BUILD_BENCH=ON)
#   OUTPUT_DIR  default BUILD_DIR/iteration_floor; gets iteration_floor.json (Google Benchmark),
#               iteration_floor.md, iteration_floor.png, iteration_floor.svg and machine.txt
#   JOBS        environment: build parallelism (default 1)
# Quick run: bench/run_iteration_floor.sh build/bench /tmp/floor --nk=32,128
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/bench}
out=${2:-$build/iteration_floor}
[ $# -ge 2 ] && shift 2 || shift $#
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DQSHAPE_BUILD_BENCH=ON \
      -DQSHAPE_BUILD_TESTS=OFF -DQSHAPE_BUILD_EXPERIMENTS=OFF >/dev/null
cmake --build "$build" --target iteration_floor_bench -j"${JOBS:-1}"
mkdir -p "$out"
model=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)
load_before=$(uptime | sed 's/.*load average: //')
"$build/bench/iteration_floor_bench" \
  --benchmark_out="$out/iteration_floor.json" --benchmark_out_format=json "$@"
load_after=$(uptime | sed 's/.*load average: //')
printf '%s, %s cores, %s, run %s\nload average (1, 5, 15 min) %s before and %s after the run\n' \
  "$model" "$(nproc)" "$(uname -sr)" "$(date -u '+%Y-%m-%d %H:%M UTC')" \
  "$load_before" "$load_after" >"$out/machine.txt"
/usr/bin/python3 "$root/bench/iteration_floor_report.py" "$out/iteration_floor.json" \
  "$out/iteration_floor"
if command -v gnuplot >/dev/null 2>&1; then
  (cd "$out" && gnuplot iteration_floor.gp)
  echo "wrote $out/iteration_floor.png and $out/iteration_floor.svg"
else
  echo "gnuplot not found: no figure (the data is in $out/iteration_floor.dat)"
fi
echo "wrote $out/iteration_floor.md"
