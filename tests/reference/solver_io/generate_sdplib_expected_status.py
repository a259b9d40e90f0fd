#!/usr/bin/env python3
"""Fills the csdp_status column of sdplib_expected_status.csv by running CSDP on each problem.

Usage: generate_sdplib_expected_status.py [SDPLIB_DIR]   (default ../shared/sdplib of the checkout)

For every row of SDPLIB_DIR/optimal.csv it runs `csdp PROBLEM.dat-s` (one thread) and records
CSDP's verdict from its final "Success: ..." / "Partial Success: ..." / "Failure: ..." line and
its return code (0 solved, 1 primal infeasible, 2 dual infeasible, 3 partial success, ...). The
expected_qshape_status column is kept as it is in the existing file: it is the status floor that
tests/solver_io/sdplib_test.cpp enforces, set by hand from `ctest -L sdplib` runs (a new problem
gets "optimal", or the infeasibility of optimal.csv, until a run shows otherwise).
"""
import csv
import os
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
OUT = HERE / "sdplib_expected_status.csv"
HEADER = [
    "# problem: the SDPLIB problem (a row of ../shared/sdplib/optimal.csv)",
    "# expected_qshape_status: the weakest qshape status tests/solver_io/sdplib_test.cpp accepts, a",
    "#   floor set from ctest -L sdplib runs: optimal accepts only optimal; almost_optimal accepts",
    "#   optimal too (the test says so); primal_infeasible / dual_infeasible accept only the",
    "#   certificate within the full tolerance, almost_primal_infeasible / almost_dual_infeasible",
    "#   the almost_ one too",
    "# csdp_status: CSDP 6.2.0's verdict on the same file, its final Success / Partial Success /",
    "#   Failure line verbatim, and its return code; written by generate_sdplib_expected_status.py.",
    "#   CSDP's primal is SDPA's dual: its \"primal infeasible\" is optimal.csv's \"dual infeasible\"",
]
def csdp_status(problem_file: pathlib.Path) -> str:
    env = dict(os.environ, OMP_NUM_THREADS="1")
    run = subprocess.run(["csdp", str(problem_file)], capture_output=True, text=True, env=env,
                         cwd="/tmp", check=False)
    words = [line for line in run.stdout.splitlines()
             if line.startswith(("Success", "Partial Success", "Failure"))]
    verdict = words[-1] if words else "no verdict"
    print(f"{problem_file.stem}: {verdict} (rc {run.returncode})", file=sys.stderr)
    return f"{verdict} (rc {run.returncode})"


def main() -> None:
    default = HERE.parents[2].parent / "shared" / "sdplib"
    sdplib = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else default
    expected = {}
    if OUT.exists():
        with OUT.open() as f:
            for row in csv.reader(line for line in f if not line.startswith("#")):
                if row and row[0] != "problem":
                    expected[row[0]] = row[1]
    with (sdplib / "optimal.csv").open() as f:
        problems = {row["problem"]: row["optimal_sdpa_convention"] for row in csv.DictReader(f)}
    lines = HEADER + ["problem,expected_qshape_status,csdp_status"]
    for name, optimum in problems.items():
        status = csdp_status(sdplib / f"{name}.dat-s")
        default = optimum.replace(" ", "_") if "infeasible" in optimum else "optimal"
        lines.append(f"{name},{expected.get(name, default)},{status}")
    OUT.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
