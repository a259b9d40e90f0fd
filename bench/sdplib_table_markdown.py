#!/usr/bin/env python3
"""Prints the Markdown table of bench/README.md from a table that sdplib_bench wrote.

Usage: bench/sdplib_table_markdown.py PREFIX.csv

One row per problem (qshape status, CPU seconds of qshape in-process, CSDP and SDPA, the ratios,
the whole qshape process and its ratio, the peak RSS of the three processes), then the geometric
means over the problems that have both times.
"""
import csv
import math
import sys


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def seconds(value):
    return "" if value is None else f"{value:.4g}"


def ratio(value):
    return "" if value is None else f"{value:.2f}"


def rss(value):
    return "-" if value is None else f"{value:.0f}"


def geometric_mean(values):
    values = [v for v in values if v is not None and v > 0.0]
    if not values:
        return None, 0
    return math.exp(sum(math.log(v) for v in values) / len(values)), len(values)


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    print("| problem | qshape status | qshape (s) | CSDP (s) | SDPA (s) | qshape/CSDP | qshape/SDPA "
          "| qshape process (s) | process/CSDP | RSS qshape / CSDP / SDPA (MiB) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['problem']} | {r['qshape_status']} | {seconds(number(r['qshape_s']))} "
              f"| {seconds(number(r['csdp_s']))} | {seconds(number(r['sdpa_s']))} "
              f"| {ratio(number(r['ratio_vs_csdp']))} | {ratio(number(r['ratio_vs_sdpa']))} "
              f"| {seconds(number(r.get('qshape_process_s')))} "
              f"| {ratio(number(r.get('process_ratio_vs_csdp')))} "
              f"| {rss(number(r.get('qshape_rss_mb')))} / {rss(number(r['csdp_rss_mb']))} / "
              f"{rss(number(r['sdpa_rss_mb']))} |")
    print()
    for column, label in (("ratio_vs_csdp", "qshape/CSDP"), ("ratio_vs_sdpa", "qshape/SDPA"),
                          ("process_ratio_vs_csdp", "qshape process/CSDP")):
        mean, count = geometric_mean([number(r.get(column)) for r in rows])
        if mean is not None:
            print(f"Geometric mean {label} = {mean:.2f} over {count} problems.")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
