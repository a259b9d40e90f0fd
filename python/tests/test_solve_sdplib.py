"""qshape.solve on SDPLIB problems read by an independent Python reader gives the objective of
`qshape solve FILE --json` (qshape's own reader, the same engine)."""
import json
import subprocess

import pytest

import qshape
from sdpa_reader import read_sdpa_sparse

# Small problems that solve to "optimal" in well under a second each.
PROBLEMS = ["control1", "truss1", "theta1", "mcp100", "qap5"]


@pytest.mark.parametrize("name", PROBLEMS)
def test_sdplib_objective_matches_command_line(name, shared_dir, qshape_cli, skip_check):
    path = shared_dir / "sdplib" / f"{name}.dat-s"
    if not path.is_file():
        skip_check(f"{path} is absent")
    cli = json.loads(
        subprocess.run([qshape_cli, "solve", str(path), "--json"], check=True,
                       capture_output=True, text=True).stdout)
    assert cli["status"] == "optimal"
    c, G, h, cones = read_sdpa_sparse(path)
    result = qshape.solve(c, None, None, G, h, cones)
    assert result.status == "optimal"
    reference = cli["objective_primal"]
    assert abs(result.objective_primal - reference) <= 1e-10 * max(1.0, abs(reference))
    assert abs(result.objective_dual - cli["objective_dual"]) <= 1e-10 * max(1.0, abs(reference))
