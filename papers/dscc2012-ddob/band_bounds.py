#!/usr/bin/python3
"""|Q| between the bound points: point-list designs against band designs.

For each pair of case-study runs (points config, band config) this redesigns both Q filters of
each run with `qshape qfilter --json` from the run's own specification (the centres and orders in
its summary.json, the bounds of its config on top of the built-in paper.toml), checks that the
redesign is the run's design (gamma to 1e-9 relative, |Q| equal to the run's Q-filter CSV), and
measures max |Q| over the band of the band config on a uniform grid of 2^16 + 1 points, refined
by a bounded scalar search around the grid maximum.

Writes papers/dscc2012-ddob/band_bounds.csv, the data and gnuplot script of the figure under
results/band-bounds/, and figures/band_bounds_q.png (+ .svg).

  QSHAPE=/path/to/qshape /usr/bin/python3 papers/dscc2012-ddob/band_bounds.py
Needs numpy and scipy (Debian python3-numpy, python3-scipy) and gnuplot.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
from scipy.optimize import minimize_scalar

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
CONFIGS = REPO / "experiments" / "configs"
GRID_POINTS = 2**16 + 1

# (case, design, config file (None: the built-in paper.toml), results subdirectory, Q-filter CSV)
RUNS = [
    ("paper", "points", None, ".", "q_filters.csv"),
    ("paper", "band", "paper-band.toml", "paper-band", "q_filters.csv"),
    ("ieej", "points", "ieej-benchmark.toml", "ieej-benchmark", "ieej_q_filters.csv"),
    ("ieej", "band", "ieej-benchmark-band.toml", "ieej-benchmark-band", "ieej_q_filters.csv"),
]


def fail(msg):
    sys.exit(f"band_bounds.py: {msg}")


def load_config(name):
    """The config as `qshape run` sees it: the file's keys over the built-in paper.toml."""
    with open(CONFIGS / "paper.toml", "rb") as f:
        cfg = tomllib.load(f)
    if name is not None:
        with open(CONFIGS / name, "rb") as f:
            variant = tomllib.load(f)
        for table, keys in variant.items():
            if isinstance(keys, dict):
                cfg.setdefault(table, {}).update(keys)
            else:
                cfg[table] = keys
    return cfg


def bound_text(entry, where):
    """One constraints.extra entry as the text of `qshape qfilter --constraint`."""
    if isinstance(entry, str):
        return entry
    if isinstance(entry, dict) and "hz" in entry and "db" in entry:
        kind = entry.get("kind", "q")
        return f"{kind}:{entry['hz']:g}:{entry['db']:g}"
    fail(f"{where}: constraints.extra entry {entry!r} is neither a string nor a {{hz, db}} table")


def band_of(texts, where):
    """(lo, hi, db) of the single q-band bound among the texts."""
    bands = [t for t in texts if t.startswith("q-band:")]
    if len(bands) != 1:
        fail(f"{where}: expected exactly one q-band bound in constraints.extra, got {bands}")
    _, edges, db = bands[0].split(":")
    lo, hi = edges.split("-")
    return float(lo), float(hi), float(db)


def point_bounds(texts):
    """(hz, db) of the |Q| point bounds among the texts ("HZ:DB" or "q:HZ:DB")."""
    out = []
    for t in texts:
        parts = t.split(":")
        if len(parts) == 2:
            out.append((float(parts[0]), float(parts[1])))
        elif len(parts) == 3 and parts[0] == "q":
            out.append((float(parts[1]), float(parts[2])))
    return out


def q_specs(summary, cfg):
    """Both Q filters of a run: (name, centre, bandwidth, delay, n_k, gamma, CSV column, other)."""
    if "vcm_ddob" in summary:
        q1, q2 = summary["vcm_ddob"], summary["pzt_ddob"]
        g1, g2 = q1["gamma"], q2["gamma"]
    else:
        q1, q2 = summary["q1"], summary["q2"]
        g1, g2 = q1["gamma"], q2["gamma"]
    both = cfg["q1"].get("enabled", True) and cfg["q2"].get("enabled", True)
    return [
        ("Q1", q1, g1, "q1_db", q2["center_hz"] if both else None),
        ("Q2", q2, g2, "q2_db", q1["center_hz"] if both else None),
    ]


def design(qshape, fs, q, extra_texts, other_hz, dbs, where):
    """The run's Q, redesigned by `qshape qfilter` with the case study's bound order and options."""
    cmd = [qshape, "qfilter", "--fs", repr(fs), "--f0", repr(q["center_hz"]),
           "--bw", repr(q["bandwidth_hz"]), "--m", str(q["delay"]), "--nk", str(q["n_k"]),
           "--direction", "nt", "--json"]
    # dbs: (dc_db, nyquist_db, other_center_db) of the config
    bounds = [f"q:0:{dbs[0]!r}", f"q:{fs / 2!r}:{dbs[1]!r}"] + extra_texts
    if other_hz is not None:
        bounds.append(f"q:{other_hz!r}:{dbs[2]!r}")
    for b in bounds:
        cmd += ["--constraint", b]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        fail(f"cannot run {qshape!r} ({e}); set QSHAPE or --qshape to a qshape binary")
    if res.returncode != 0:
        fail(f"{where}: {' '.join(cmd)} exited with {res.returncode}: {res.stderr.strip()}")
    out = json.loads(res.stdout)
    if out["status"] != "optimal" or out["verification"]["overall"] != "passed":
        fail(f"{where}: {' '.join(cmd)}: status {out['status']}, verification "
             f"{out['verification']['overall']}: {out['message']}")
    return out, bounds


def q_db(num, den, fs, hz):
    zinv = np.exp(-2j * np.pi * np.asarray(hz, dtype=float) / fs)
    q = np.polyval(num[::-1], zinv) / np.polyval(den[::-1], zinv)
    return 20.0 * np.log10(np.abs(q))


def band_max(num, den, fs, lo, hi):
    """max |Q| in dB over [lo, hi]: the grid maximum, refined between its neighbours."""
    grid = np.linspace(lo, hi, GRID_POINTS)
    db = q_db(num, den, fs, grid)
    i = int(np.argmax(db))
    step = grid[1] - grid[0]
    a, b = max(lo, grid[i] - step), min(hi, grid[i] + step)
    r = minimize_scalar(lambda f: -q_db(num, den, fs, f), bounds=(a, b), method="bounded",
                        options={"xatol": 1e-6})
    if -r.fun > db[i]:
        return float(-r.fun), float(r.x)
    return float(db[i]), float(grid[i])


def csv_difference(path, column, num, den, fs):
    """Largest |difference| in dB between the run's Q-filter CSV and |Q| of the coefficients."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    hz = np.array([float(r["frequency_hz"]) for r in rows])
    run = np.array([float(r[column]) for r in rows])
    return float(np.max(np.abs(q_db(num, den, fs, hz) - run)))


def write_figure(designs, results, figures):
    """|Q| of both designs of each case from 8 kHz to fs/2, via gnuplot (PNG and SVG)."""
    out = results / "band-bounds"
    out.mkdir(parents=True, exist_ok=True)
    panels = []
    for case in ("paper", "ieej"):
        d = {(x["filter"], x["design"]): x for x in designs if x["case"] == case}
        fs = d[("Q1", "points")]["fs"]
        hz = np.linspace(8000.0, fs / 2, 3001)
        cols = [("Q1", "points"), ("Q1", "band"), ("Q2", "points"), ("Q2", "band")]
        data = out / f"{case}_q_response.csv"
        with open(data, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["frequency_hz"] + [f"{q.lower()}_{k}_db" for q, k in cols])
            curves = [q_db(d[c]["num"], d[c]["den"], fs, hz) for c in cols]
            for i, h in enumerate(hz):
                w.writerow([f"{h:.6g}"] + [f"{c[i]:.6f}" for c in curves])
        lo, hi, db = d[("Q1", "band")]["band"]
        points = [p for p, _ in d[("Q1", "points")]["points"]]
        panels.append((case, data, fs, lo, hi, db, points))
    titles = {"paper": "paper.toml (fs 26.4 kHz): points 11, 12, 12.7 kHz vs band 11-13.2 kHz",
              "ieej": "ieej-benchmark.toml (fs 50.4 kHz): points 19-23.5 kHz vs band 19-25.2 kHz"}
    gp = out / "band_bounds_q.gp"
    lines = ["set datafile separator ','", "set key bottom left box opaque font ',9'",
             "set grid", "set xlabel 'frequency [kHz]'", "set ylabel '|Q| [dB]'"]
    body = []
    for k, (case, data, fs, lo, hi, db, points) in enumerate(panels):
        body += [f"set title \"{titles[case]}\" font ',10'",
                 f"set xrange [8:{fs / 2000:g}]", "set yrange [-90:0]",
                 "unset object", "unset arrow",
                 f"set object 1 rect from {lo / 1000:g},-90 to {hi / 1000:g},{db:g} "
                 "fc rgb '#e8f0ff' fs solid 1.0 noborder behind"]
        for j, p in enumerate(points):
            body.append(f"set arrow {j + 1} from {p / 1000:g},-90 to {p / 1000:g},{db:g} "
                        "nohead lc rgb 'gray40' dt 3")
        body.append(
            f"plot '{data}' skip 1 u ($1/1000):2 w l lw 1.5 lc rgb '#1f77b4' t 'Q1 points', "
            f"'' skip 1 u ($1/1000):3 w l lw 1.5 lc rgb '#1f77b4' dt 2 t 'Q1 band', "
            f"'' skip 1 u ($1/1000):4 w l lw 1.5 lc rgb '#d62728' t 'Q2 points', "
            f"'' skip 1 u ($1/1000):5 w l lw 1.5 lc rgb '#d62728' dt 2 t 'Q2 band', "
            f"{db:g} w l lw 1 lc rgb 'black' t 'bound {db:g} dB', "
            f"'+' u ({points[0] / 1000:g}):(1/0) w l lc rgb 'gray40' dt 3 t 'point bounds'")
    figures.mkdir(parents=True, exist_ok=True)
    for term, ext in (("pngcairo size 900,900", "png"), ("svg size 900,900", "svg")):
        target = figures / f"band_bounds_q.{ext}"
        script = ["set terminal " + term, f"set output '{target}'"] + lines + [
            "set multiplot layout 2,1"] + body + ["unset multiplot", "set output"]
        text = "\n".join(script) + "\n"
        with open(gp, "w") as f:
            f.write(text)
        res = subprocess.run(["gnuplot", str(gp)], capture_output=True, text=True)
        if res.returncode != 0:
            fail(f"gnuplot {gp}: {res.stderr.strip()}")
    return [figures / "band_bounds_q.png", figures / "band_bounds_q.svg"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--qshape", default=os.environ.get("QSHAPE", "qshape"))
    ap.add_argument("--results", type=Path, default=HERE / "results")
    ap.add_argument("--csv", type=Path, default=HERE / "band_bounds.csv")
    ap.add_argument("--figures", type=Path, default=HERE / "figures")
    args = ap.parse_args()

    cfgs = {name: load_config(name) for _, _, name, _, _ in RUNS}
    band_cfg = {case: name for case, kind, name, _, _ in RUNS if kind == "band"}
    designs = []
    for case, kind, name, sub, qcsv in RUNS:
        where = f"{name or 'paper.toml (built-in)'} ({args.results / sub})"
        cfg = cfgs[name]
        texts = [bound_text(e, where) for e in cfg["constraints"].get("extra", [])]
        band = band_of([bound_text(e, band_cfg[case]) for e in
                        cfgs[band_cfg[case]]["constraints"]["extra"]], band_cfg[case])
        try:
            with open(args.results / sub / "summary.json") as f:
                summary = json.load(f)
        except OSError as e:
            fail(f"{where}: {e}; run `qshape run` first (regenerate.sh)")
        fs = float(summary["sample_rate_hz"])
        c = cfg["constraints"]
        dbs = (c["dc_db"], c["nyquist_db"], c["other_center_db"])
        for qname, q, gamma_run, column, other_hz in q_specs(summary, cfg):
            out, bounds = design(args.qshape, fs, q, texts, other_hz, dbs, f"{where} {qname}")
            num, den = np.array(out["q_num"]), np.array(out["q_den"])
            if abs(out["gamma"] - gamma_run) > 1e-9 * abs(gamma_run):
                fail(f"{where} {qname}: redesigned gamma {out['gamma']!r} is not the run's "
                     f"{gamma_run!r}")
            diff = csv_difference(args.results / sub / qcsv, column, num, den, fs)
            if diff > 1e-6:
                fail(f"{where} {qname}: |Q| of the redesign differs from {qcsv} by {diff:g} dB")
            peak_db, peak_hz = band_max(num, den, fs, band[0], band[1])
            pts = [(h, d) for h, d in point_bounds(texts) if band[0] <= h <= band[1]]
            worst_pt = max((float(q_db(num, den, fs, h)) - d for h, d in pts), default=math.nan)
            designs.append(dict(case=case, design=kind, filter=qname, fs=fs, num=num, den=den,
                                band=band, points=pts, config=name or "paper.toml",
                                bounds=bounds, gamma_run=gamma_run, gamma=out["gamma"],
                                csv_diff=diff, peak_db=peak_db, peak_hz=peak_hz,
                                worst_point=worst_pt, solve_time=out["solve_time_s"],
                                backend=out["solver_backend"], iterations=out["iterations"]))

    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "filter", "design", "config", "bounds", "band_lo_hz", "band_hi_hz",
                    "bound_db", "grid_points", "max_q_db", "above_bound_db", "at_hz",
                    "worst_point_above_bound_db", "gamma", "gamma_run", "csv_max_diff_db",
                    "qfilter_solve_time_s", "qfilter_iterations", "solver_backend"])
        for d in designs:
            lo, hi, db = d["band"]
            w.writerow([d["case"], d["filter"], d["design"], d["config"], " ".join(d["bounds"]),
                        f"{lo:g}", f"{hi:g}", f"{db:g}", GRID_POINTS, f"{d['peak_db']:.6f}",
                        f"{d['peak_db'] - db:.6f}", f"{d['peak_hz']:.2f}",
                        "" if math.isnan(d["worst_point"]) else f"{d['worst_point']:.6f}",
                        f"{d['gamma']:.10f}", f"{d['gamma_run']:.10f}", f"{d['csv_diff']:.2e}",
                        f"{d['solve_time']:.3f}", d["iterations"], d["backend"]])
            print(f"{d['case']:5} {d['filter']} {d['design']:6}: max |Q| over {lo:g}-{hi:g} Hz "
                  f"{d['peak_db']:9.4f} dB ({d['peak_db'] - db:+.4f} dB vs bound) at "
                  f"{d['peak_hz']:8.1f} Hz, gamma {d['gamma']:.6f}", file=sys.stderr)
    figs = write_figure(designs, args.results, args.figures)
    print(f"wrote {args.csv}, {', '.join(str(p) for p in figs)}", file=sys.stderr)


if __name__ == "__main__":
    main()
