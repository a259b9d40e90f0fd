"""Shared fixtures of the qshape Python tests.

A check that lacks what it compares against (../shared data, the qshape command line) follows
tests/support/skip.hpp: with CI=true it fails, otherwise it is skipped and its reason appended
to the file named by QSHAPE_SKIP_LOG (scripts/run-tests.sh prints the summary).
"""
import os
import pathlib

import pytest

import qshape

REPO = pathlib.Path(__file__).resolve().parents[2]

# One BLAS thread per call, as the C++ tests' main and the command line set it: results that do
# not depend on the core count, and equal to the command line's to the last bit.
qshape.set_blas_threads(1)


def _skip_check(request, reason):
    if os.environ.get("CI") == "true":
        pytest.fail(f"missing reference: {reason} (CI=true: a check that cannot run fails the run)")
    log = os.environ.get("QSHAPE_SKIP_LOG")
    if log:
        with open(log, "a", encoding="utf-8") as out:
            out.write(f"python:{request.node.name}\t{reason}\n")
    pytest.skip(reason)


@pytest.fixture
def skip_check(request):
    """skip_check(reason): skip (or fail under CI=true) a check that cannot run."""
    return lambda reason: _skip_check(request, reason)


@pytest.fixture
def shared_dir(request):
    """../shared beside the checkout (or QSHAPE_SHARED_DIR)."""
    path = pathlib.Path(os.environ.get("QSHAPE_SHARED_DIR", REPO.parent / "shared"))
    if not path.is_dir():
        _skip_check(request, f"shared test data directory {path} is absent")
    return path


@pytest.fixture
def qshape_cli(request):
    """The built `qshape` command line, from QSHAPE_CLI (python/CMakeLists.txt sets it)."""
    cli = os.environ.get("QSHAPE_CLI")
    if not cli or not os.access(cli, os.X_OK):
        _skip_check(request, "the qshape command line is not built (QSHAPE_CLI unset)")
    return cli
