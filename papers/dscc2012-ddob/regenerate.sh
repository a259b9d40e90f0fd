#!/usr/bin/env bash
# Regenerates the figures and numbers of this report.
#   papers/dscc2012-ddob/regenerate.sh
# 1. the main job (scripts/run-main.sh: builds qshape, runs the built-in paper.toml) into
#    papers/dscc2012-ddob/results/ (summary.json, CSV, gnuplot scripts, PNG + SVG);
# 2. the extended Fig. 6 sweep (experiments/sweeps/fig6.toml) into results/fig6-sweep/;
# 3. the IEEJ benchmark case (experiments/configs/ieej-benchmark.toml) into results/ieej-benchmark/;
# 4. the band-bound variants (experiments/configs/paper-band.toml, ieej-benchmark-band.toml) into
#    results/paper-band/ and results/ieej-benchmark-band/, and band_bounds.py (/usr/bin/python3 with
#    numpy and scipy, gnuplot): max |Q| between the bound points, into band_bounds.csv and
#    figures/band_bounds_q.png (+ .svg);
# 5. copies the PNGs into papers/dscc2012-ddob/figures/.
# Set QSHAPE=/path/to/qshape to use an already-built binary and skip the build.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
results="$here/results"
cd "$repo"
if [[ -n "${QSHAPE:-}" ]]; then
  "$QSHAPE" run --out "$results"
else
  scripts/run-main.sh "$results"
  QSHAPE="$repo/build/app/experiments/qshape"
fi
sweep="$results/fig6-sweep"
rm -rf "$sweep"
"$QSHAPE" sweep experiments/sweeps/fig6.toml --out "$sweep" --jobs "${JOBS:-1}"
"$QSHAPE" sweep plot "$sweep" --x f0_hz --y depth_db --by m
"$QSHAPE" sweep plot "$sweep" --x f0_hz --y peak_db --by m
ieej="$results/ieej-benchmark"
"$QSHAPE" run experiments/configs/ieej-benchmark.toml --out "$ieej"
"$QSHAPE" run experiments/configs/paper-band.toml --out "$results/paper-band"
"$QSHAPE" run experiments/configs/ieej-benchmark-band.toml --out "$results/ieej-benchmark-band"
/usr/bin/python3 "$here/band_bounds.py" --qshape "$QSHAPE" --results "$results" \
  --csv "$here/band_bounds.csv" --figures "$here/figures"
mkdir -p "$here/figures"
cp "$results"/*.png "$here/figures/"
cp "$ieej"/ieej_*.png "$here/figures/"
cp "$sweep/plot_depth_db_vs_f0_hz_by_m.png" "$here/figures/fig6_sweep_depth.png"
cp "$sweep/plot_peak_db_vs_f0_hz_by_m.png" "$here/figures/fig6_sweep_peak.png"
echo "figures in $here/figures, summaries in $results/summary.json and $ieej/summary.json," \
  "band bounds in $here/band_bounds.csv"
