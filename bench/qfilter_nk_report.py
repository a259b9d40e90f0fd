#!/usr/bin/python3
"""Turns the Google Benchmark JSON of qfilter_nk_bench into the n_k report.

Usage: qfilter_nk_report.py BENCHMARK.json PREFIX [--machine TEXT] [--load TEXT]

Writes
  PREFIX.csv        one row per benchmark (method, n_k, CPU seconds, counters, status)
  PREFIX_ratios.md  markdown: speed-up of the structured method over every other method per n_k,
                    gamma agreement, the closed forms, the exponent fit and the time targets
  PREFIX_time.dat   gnuplot data (one block per method) and PREFIX.gp, the script that draws
                    PREFIX.png and PREFIX.svg (log-log time to solution against n_k)
and prints the markdown. Standard library only.
"""
import argparse
import csv
import json
import math
import sys

SWEEP_METHODS = ["structured", "structured_hkm", "generic_p", "generic_reduced", "csdp_p",
                 "sdpa_p", "csdp_reduced", "sdpa_reduced"]
TITLES = {
    "structured": "structured (reduced form, diagonal-sum backend)",
    "structured_hkm": "structured, HKM direction",
    "generic_p": "qshape generic engine, P form",
    "generic_reduced": "qshape generic engine, reduced form (SDPA dual)",
    "csdp_p": "CSDP, P form",
    "sdpa_p": "SDPA, P form",
    "csdp_reduced": "CSDP, reduced form",
    "sdpa_reduced": "SDPA, reduced form",
    "closed_causal_unique": "closed form: causal unique K",
    "closed_chen_tomizuka": "closed form: Chen-Tomizuka band-pass",
    "closed_binomial": "closed form: binomial low-pass",
}
COUNTERS = ["gamma", "ipm_iterations", "time_per_iteration_s", "solved", "wall_s", "build_s",
            "solve_s", "verify_s", "lmi_rel", "hinf_sensitivity", "q_dc_db", "q_nyquist_db",
            "constraints_met", "exit_code", "write_s", "relative_gap"]
# The engine's phases of the last in-process solve (SolveResult::timings), in table order.
PHASES = [("setup", "phase_setup_s"), ("residuals", "phase_residuals_s"),
          ("factor", "phase_factor_s"), ("KKT solves", "phase_kkt_solve_s"),
          ("step lengths", "phase_step_length_s"), ("scaling", "phase_scaling_s"),
          ("finish", "phase_finish_s"), ("other", "phase_other_s")]
COUNTERS += [counter for _, counter in PHASES]
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def parse_rows(path):
    with open(path) as f:
        data = json.load(f)
    rows = []
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        parts = b["name"].split("/")
        method = parts[0]
        order = None
        bounds = None
        for p in parts[1:]:
            if p.startswith("nk:") or p.startswith("order:"):
                order = int(p.split(":")[1])
            if p.startswith("p:"):
                bounds = int(p.split(":")[1])
        row = {"method": method, "nk": order, "bounds": bounds, "status": b.get("label", ""),
               "error": b.get("error_message", "") if b.get("error_occurred") else ""}
        row["time_s"] = (None if row["error"] else
                         b["real_time"] * UNIT_SECONDS[b.get("time_unit", "ns")])
        for c in COUNTERS:
            v = b.get(c)
            row[c] = None if v is None or (isinstance(v, float) and math.isnan(v)) else v
        rows.append(row)
    return data.get("context", {}), rows


def write_csv(rows, path):
    fields = ["method", "nk", "bounds", "time_s", "status", "error"] + COUNTERS
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in fields})


def fmt_time(t):
    if t is None:
        return "-"
    return f"{t * 1e3:.3g} ms" if t < 1.0 else f"{t:.3g} s"


def fit_exponent(points):
    """Least-squares slope of log y against log x."""
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def markdown(rows, machine, load):
    by = {(r["method"], r["nk"]): r for r in rows}
    nks = sorted({r["nk"] for r in rows if r["method"] in SWEEP_METHODS})
    present = [m for m in SWEEP_METHODS if any(r["method"] == m for r in rows)]
    others = [m for m in present if m != "structured"]
    out = []
    if machine:
        out.append(f"Machine: {machine}.")
    if load:
        out.append(f"Load: {load}.")
    if out:
        out.append("")
    out.append("CPU time to solution; in brackets the speed-up of the structured method "
               "(other / structured); `-` not run (above the method's cap), `fail` no solution.")
    out.append("")
    out.append("| n_k | structured | iters | s/iter | "
               + " | ".join(others) + " | max rel. gamma diff |")
    out.append("|---:|---:|---:|---:|" + "---:|" * len(others) + "---:|")
    for nk in nks:
        s = by.get(("structured", nk))
        st = s["time_s"] if s and s["solved"] == 1 else None
        cells = [str(nk)]
        if s is None:
            cells += ["-", "-", "-"]
        elif s["error"] or s["solved"] != 1:
            cells += [f"fail ({s['status'] or s['error']})", "-", "-"]
        else:
            cells += [fmt_time(st), str(int(s["ipm_iterations"])), fmt_time(s["time_per_iteration_s"])]
        gdiff = []
        for m in others:
            o = by.get((m, nk))
            if o is None:
                cells.append("-")
                continue
            if o["error"]:
                cells.append(f"fail ({o['error']})")
                continue
            ok = o["solved"] == 1
            full = o["status"].split(" ")[0] in ("optimal", "success", "pdOPT")
            cell = fmt_time(o["time_s"]) + ("" if full else f" [{o['status'].split(' ')[0]}]")
            if ok and st:
                cell += f" ({o['time_s'] / st:.3g}x)"
            cells.append(cell)
            if ok and s and s.get("gamma") and o.get("gamma"):
                gdiff.append(abs(o["gamma"] - s["gamma"]) / abs(s["gamma"]))
        cells.append(f"{max(gdiff):.1e}" if gdiff else "-")
        out.append("| " + " | ".join(cells) + " |")
    out.append("")

    closed = [r for r in rows if r["method"].startswith("closed_")]
    if closed:
        out.append("Closed-form designs (fixed order; CPU time of the design call, verification "
                   "included):")
        out.append("")
        out.append("| design | order | time | gamma = \\|\\|K\\|\\|_inf | "
                   "\\|\\|1 - z^-m Q\\|\\|_inf | \\|Q\\| DC (dB) | \\|Q\\| Nyquist (dB) | "
                   "-50 dB bounds met |")
        out.append("|---|---:|---:|---:|---:|---:|---:|---|")
        for r in closed:
            def num(k, f="{:.4g}"):
                return "-" if r.get(k) is None else f.format(r[k])
            out.append(f"| {r['method'][len('closed_'):]} | {r['nk']} | {fmt_time(r['time_s'])} "
                       f"| {num('gamma')} | {num('hinf_sensitivity')} | {num('q_dc_db', '{:.1f}')} "
                       f"| {num('q_nyquist_db', '{:.1f}')} | "
                       f"{'yes' if r.get('constraints_met') == 1 else 'no'} |")
        out.append("")
        st = [by.get(("structured", nk)) for nk in nks]
        st = [r for r in st if r and r["solved"] == 1 and r.get("hinf_sensitivity") is not None]
        if st:
            out.append("Structured optimal designs for comparison: "
                       + "; ".join(f"n_k {r['nk']}: \\|\\|1 - z^-m Q\\|\\|_inf "
                                   f"{r['hinf_sensitivity']:.4g}, \\|Q\\| DC "
                                   f"{r['q_dc_db']:.1f} dB, Nyquist {r['q_nyquist_db']:.1f} dB"
                                   for r in st if r["nk"] in (4, 32, 128, max(x["nk"] for x in st))))
            out.append("")

    # Exponent of the structured time per iteration from n_k = 128 to the largest n_k run.
    pts = [(r["nk"], r["time_per_iteration_s"]) for r in rows
           if r["method"] == "structured" and r["nk"] is not None and r["nk"] >= 128
           and r["solved"] == 1 and r.get("time_per_iteration_s")]
    exponent = None
    if len(pts) >= 2:
        exponent = fit_exponent(pts)
        lo, hi = min(pts), max(pts)
        two_point = math.log(hi[1] / lo[1]) / math.log(hi[0] / lo[0])
        out.append(f"Structured time per iteration: least-squares exponent {exponent:.2f} over "
                   f"n_k = {', '.join(str(p[0]) for p in sorted(pts))}; two-point exponent "
                   f"{two_point:.2f} between n_k = {lo[0]} and {hi[0]}.")
        out.append("")

    # Where the structured solve's time goes (wall clock of its last solve).
    phased = sorted((r for r in rows if r["method"] == "structured" and r["nk"] is not None
                     and r["bounds"] is None and r["solved"] == 1
                     and r.get("phase_factor_s") is not None), key=lambda r: r["nk"])
    if phased:
        out.append("Structured solve by phase (wall clock of the last solve, "
                   "`SolveResult::timings`; share of their sum):")
        out.append("")
        out.append("| n_k | total | " + " | ".join(name for name, _ in PHASES) + " |")
        out.append("|---:|---:|" + "---:|" * len(PHASES))
        for r in phased:
            total = sum(r[c] or 0.0 for _, c in PHASES)
            cells = [f"{100.0 * (r[c] or 0.0) / total:.0f} %" if total > 0 else "-"
                     for _, c in PHASES]
            out.append(f"| {r['nk']} | {fmt_time(total)} | " + " | ".join(cells) + " |")
        out.append("")

    # The time and ratio targets.
    def solved_time(m, nk):
        r = by.get((m, nk))
        return r["time_s"] if r and not r["error"] and r["solved"] == 1 else None

    def verdict(ok):
        return "not measured" if ok is None else ("met" if ok else "NOT met")

    out.append("Targets:")
    out.append("")
    t128, t1024 = solved_time("structured", 128), solved_time("structured", 1024)
    out.append(f"- n_k = 128 <= 20 ms: {fmt_time(t128)}, "
               f"{verdict(None if t128 is None else t128 <= 0.020)}")
    out.append(f"- n_k = 1024 <= 5 s: {fmt_time(t1024)}, "
               f"{verdict(None if t1024 is None else t1024 <= 5.0)}")
    out.append(f"- exponent <= 3.2 (n_k 128 .. {max(pts)[0] if pts else '?'}): "
               + (f"{exponent:.2f}, {verdict(exponent <= 3.2)}" if exponent is not None
                  else "not measured")
               + ("" if not pts or max(pts)[0] >= 1024 else " (not up to 1024)"))
    for nk in (64, 128, 256):
        st = solved_time("structured", nk)
        ext = [t for t in (solved_time("csdp_reduced", nk), solved_time("sdpa_reduced", nk)) if t]
        ratio = min(ext) / st if st and ext else None
        out.append(f"- >= 20x vs the faster of CSDP/SDPA on the reduced form at n_k = {nk}: "
                   + (f"{ratio:.3g}x, {verdict(ratio >= 20)}" if ratio else "not measured"))
    st, sd = solved_time("structured", 96), solved_time("sdpa_p", 96)
    ratio = sd / st if st and sd else None
    out.append("- >= 1000x vs SDPA on the P form at n_k = 96: "
               + (f"{ratio:.3g}x, {verdict(ratio >= 1000)}" if ratio else "not measured"))
    out.extend(bounds_section(rows))
    out.extend(bounds_section(rows, "structured_hkm_bounds", "structured, HKM direction"))
    return "\n".join(out) + "\n"


def bounds_section(all_rows, method="structured_bounds", title="structured"):
    """One structured method against the number p of magnitude bounds (its `method` rows)."""
    rows = sorted((r for r in all_rows if r["method"] == method and r["bounds"]),
                  key=lambda r: r["bounds"])
    if not rows:
        return []
    out = ["", f"Magnitude bounds ({title}, n_k = {rows[0]['nk']}):", "",
           "| p | time | iters | s/iter | status |", "|---:|---:|---:|---:|---|"]
    for r in rows:
        per = r.get("time_per_iteration_s")
        out.append(f"| {r['bounds']} | {fmt_time(r['time_s'])} | {r.get('ipm_iterations') or '-'} "
                   f"| {fmt_time(per)} | {r['status']} |")
    # Per-iteration time = a + b p: linear growth shows as a straight line.
    pts = [(r["bounds"], r["time_per_iteration_s"]) for r in rows
           if r.get("time_per_iteration_s") and not r["error"]]
    if len(pts) >= 2:
        n = len(pts)
        mx = sum(p for p, _ in pts) / n
        my = sum(t for _, t in pts) / n
        sxx = sum((p - mx) ** 2 for p, _ in pts)
        slope = sum((p - mx) * (t - my) for p, t in pts) / sxx if sxx > 0 else 0.0
        out.append("")
        out.append(f"Least-squares fit of the time per iteration: {fmt_time(my - slope * mx)} "
                   f"+ {fmt_time(slope)} per bound.")
    t256 = next((r["time_s"] for r in rows
                 if r["bounds"] == 256 and r["nk"] == 128 and r.get("solved") == 1), None)
    out.append("")
    out.append("- p = 256 at n_k = 128 <= 100 ms: "
               + ("not measured" if t256 is None else
                  f"{fmt_time(t256)}, {'met' if t256 <= 0.100 else 'NOT met'}"))
    return out


def write_plot(rows, prefix, title):
    nks = [r["nk"] for r in rows if r["method"] in SWEEP_METHODS and r["nk"]]
    if not nks:
        return
    lo, hi = min(nks), max(nks)
    blocks, names = [], []
    for m in SWEEP_METHODS:
        pts = sorted((r["nk"], r["time_s"]) for r in rows
                     if r["method"] == m and r["time_s"] and r["solved"] == 1)
        if pts:
            blocks.append("\n".join(f"{nk} {t:.9g}" for nk, t in pts))
            names.append(TITLES[m])
    for r in rows:  # closed forms: one cost for every n_k (their order is fixed)
        if r["method"].startswith("closed_") and r["time_s"]:
            blocks.append(f"{lo} {r['time_s']:.9g}\n{hi} {r['time_s']:.9g}")
            names.append(TITLES.get(r["method"], r["method"]) + " (fixed order)")
    with open(prefix + "_time.dat", "w") as f:
        f.write("\n\n\n".join(blocks) + "\n")
    plots = []
    for i, name in enumerate(names):
        style = ("with lines dashtype 2 lw 1.5" if "fixed order" in name
                 else "with linespoints lw 2 pt 7 ps 0.8")
        plots.append(f"data index {i} using 1:2 {style} title '{name}'")
    # A slope-3 guide through the structured point nearest n_k = 128 (the target is <= 3.2).
    ref = sorted(((abs(math.log(r["nk"] / 128)), r["nk"], r["time_s"]) for r in rows
                  if r["method"] == "structured" and r["time_s"] and r["solved"] == 1))
    if ref:
        _, nk0, t0 = ref[0]
        plots.append(f"{t0:.9g} * (x / {nk0}.0)**3 with lines dashtype 3 lc rgb 'gray40' "
                     f"title 'slope 3 (n_k^3) through structured at n_k = {nk0}'")
    base = prefix.split("/")[-1]
    # Labelled ticks at the powers of two; other n_k (96) get an unlabelled tick.
    ticks = sorted(set(nks))
    labels = [f"'{n}' {n}" if n & (n - 1) == 0 else f"'' {n}" for n in ticks]
    script = f"""# Generated by qfilter_nk_report.py: gnuplot {base}.gp (in its directory)
data = '{base}_time.dat'
set logscale xy
set xrange [{lo / 1.25}:{hi * 1.25}]
set xlabel 'FIR order n_k'
set ylabel 'CPU time to solution (s)'
set title '{title}' noenhanced
set key below maxrows 5 noenhanced box
set grid xtics ytics mytics
set xtics ({', '.join(labels)})
set format y '10^{{%L}}'
set terminal pngcairo size 1200,900 font ',11'
set output '{base}.png'
plot {', '.join(plots)}
set terminal svg size 1200,900 dynamic font ',11'
set output '{base}.svg'
replot
"""
    with open(prefix + ".gp", "w") as f:
        f.write(script)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("benchmark_json")
    ap.add_argument("prefix")
    ap.add_argument("--machine", default="")
    ap.add_argument("--load", default="")
    ap.add_argument("--title", default="Optimal Q filter, paper configuration: time to solution")
    args = ap.parse_args()
    _, rows = parse_rows(args.benchmark_json)
    if not rows:
        sys.exit(f"{args.benchmark_json}: no benchmark rows")
    write_csv(rows, args.prefix + ".csv")
    md = markdown(rows, args.machine, args.load)
    with open(args.prefix + "_ratios.md", "w") as f:
        f.write(md)
    write_plot(rows, args.prefix, args.title)
    print(md)


if __name__ == "__main__":
    main()
