#!/bin/sh
# The n_k sweep: builds qfilter_nk_bench (Release), runs it with JSON output and turns the
# JSON into a CSV table, a log-log plot (PNG + SVG) and a markdown ratio table.
# Usage: bench/run_qfilter_nk.sh [BUILD_DIR] [OUTPUT_DIR] [extra qfilter_nk_bench flags...]
#   BUILD_DIR   default build/bench (configured Release with QSHAPE_BUILD_BENCH=ON)
#   OUTPUT_DIR  default BUILD_DIR/qfilter_nk; gets qfilter_nk.json (Google Benchmark),
#               qfilter_nk.csv, qfilter_nk_ratios.md, qfilter_nk.png, qfilter_nk.svg, machine.txt
#               and files/ (the SDPA files and the CSDP/SDPA outputs)
#   JOBS        environment: build parallelism (default 1)
# Quick run: bench/run_qfilter_nk.sh build/bench /tmp/qnk --nk=4,8,16,32 --max_nk_generic_p=16
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/bench}
out=${2:-$build/qfilter_nk}
[ $# -ge 2 ] && shift 2 || shift $#
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DQSHAPE_BUILD_BENCH=ON \
      -DQSHAPE_BUILD_TESTS=OFF -DQSHAPE_BUILD_EXPERIMENTS=OFF >/dev/null
cmake --build "$build" --target qfilter_nk_bench -j"${JOBS:-1}"
mkdir -p "$out/files"
model=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)
machine="$model, $(nproc) cores, $(uname -sr), run $(date -u '+%Y-%m-%d %H:%M UTC')"
load_before=$(uptime | sed 's/.*load average: //')
"$build/bench/qfilter_nk_bench" --work_dir="$out/files" \
  --benchmark_out="$out/qfilter_nk.json" --benchmark_out_format=json "$@"
load_after=$(uptime | sed 's/.*load average: //')
load="load average (1, 5, 15 min) $load_before before and $load_after after the run"
printf '%s\n%s\n' "$machine" "$load" >"$out/machine.txt"
/usr/bin/python3 "$root/bench/qfilter_nk_report.py" "$out/qfilter_nk.json" "$out/qfilter_nk" \
  --machine "$machine" --load "$load"
if command -v gnuplot >/dev/null 2>&1; then
  (cd "$out" && gnuplot qfilter_nk.gp)
  echo "wrote $out/qfilter_nk.png and $out/qfilter_nk.svg"
else
  echo "gnuplot not found: no figure (the data is in $out/qfilter_nk_time.dat)"
fi
echo "wrote $out/qfilter_nk.csv and $out/qfilter_nk_ratios.md"
