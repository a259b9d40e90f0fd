"""qshape.design_qfilter gives what `qshape qfilter ... --json` gives, and its Q meets the bounds
when evaluated independently (scipy.signal.freqz)."""
import json
import subprocess

import numpy as np
import pytest
import scipy.signal

import qshape

# The paper's configuration (DSCC 2012, Sec. 4): fs 26.4 kHz, notch at 1 kHz with 400 Hz
# bandwidth, delay m = 2, and the command line's default bounds, -50 dB at DC and at fs/2.
PAPER = dict(fs=26400.0, f0=1000.0, bw=400.0, m=2)


def test_paper_configuration_matches_command_line(qshape_cli):
    nk = 32
    cli = json.loads(subprocess.run(
        [qshape_cli, "qfilter", "--fs", "26400", "--f0", "1000", "--bw", "400", "--m", "2",
         "--nk", str(nk), "--json"], check=True, capture_output=True, text=True).stdout)
    design = qshape.design_qfilter(**PAPER, nk=nk)
    assert design["status"] == cli["status"] == "optimal"
    assert abs(design["gamma"] - cli["gamma"]) <= 1e-12 * cli["gamma"]
    assert np.allclose(design["taps"], cli["taps"], rtol=0, atol=1e-9)
    assert np.allclose(design["q_num"], cli["q_num"], rtol=0, atol=1e-9)
    assert np.allclose(design["q_den"], cli["q_den"], rtol=0, atol=1e-12)
    assert design["verification"]["overall"] == "passed"
    assert [c["limit_db"] for c in design["constraints"]] == [-50.0, -50.0]


def test_directions_agree_and_the_default_is_hkm(qshape_cli):
    hkm = qshape.design_qfilter(**PAPER, nk=32)
    nt = qshape.design_qfilter(**PAPER, nk=32, direction="nt")
    assert hkm["psd_direction"] == "hkm" and nt["psd_direction"] == "nt"
    assert abs(hkm["gamma"] - nt["gamma"]) <= 1e-7 * nt["gamma"]
    cli = json.loads(subprocess.run(
        [qshape_cli, "qfilter", "--fs", "26400", "--f0", "1000", "--bw", "400", "--m", "2",
         "--nk", "32", "--direction", "nt", "--json"], check=True, capture_output=True,
        text=True).stdout)
    assert cli["psd_direction"] == "nt"
    assert abs(cli["gamma"] - nt["gamma"]) <= 1e-12 * nt["gamma"]
    with pytest.raises(ValueError, match="direction"):
        qshape.design_qfilter(**PAPER, nk=32, direction="xz")


def test_bounds_hold_by_an_independent_frequency_response():
    bounds = [(0.0, -50.0), (13200.0, -50.0), (5000.0, -20.0)]
    design = qshape.design_qfilter(**PAPER, nk=32, bounds=bounds)
    assert design["status"] == "optimal"
    hz = np.array([b[0] for b in bounds])
    _, response = scipy.signal.freqz(design["q_num"], design["q_den"], worN=hz, fs=26400.0)
    limits = 10.0 ** (np.array([b[1] for b in bounds]) / 20.0)
    assert np.all(np.abs(response) <= limits * (1 + 1e-6))
    # The returned TransferFunction is the same Q.
    assert np.allclose(design["q"].freqresp(hz=hz), response, rtol=1e-12, atol=1e-15)
    # ||K||_inf recomputed by the library's verification equals the optimum.
    assert design["hinf_k"] == pytest.approx(design["gamma"], rel=1e-6)


def test_sensitivity_bound_as_text():
    bounds = [(0.0, -50.0), "q:13200:-50", "sensitivity:3000:6"]
    design = qshape.design_qfilter(**PAPER, nk=16, bounds=bounds)
    assert design["status"] == "optimal"
    assert [c["kind"] for c in design["constraints"]] == ["q", "q", "sensitivity"]
    # |1 - z^-m Q| at 3000 Hz by scipy from the returned Q.
    w = 2 * np.pi * 3000.0 / 26400.0
    _, q = scipy.signal.freqz(design["q_num"], design["q_den"], worN=[w])
    s = abs(1 - np.exp(-1j * w * design["m"]) * q[0])
    assert s <= 10 ** (6.0 / 20) * (1 + 1e-6)
    assert design["constraints"][2]["achieved_db"] == pytest.approx(20 * np.log10(s), abs=1e-9)


def test_closed_form_method():
    design = qshape.design_qfilter(**PAPER, method="closed-form")
    assert design["status"] == "closed_form"
    assert design["nk"] == 1 and design["iterations"] == 0


@pytest.mark.parametrize("changes, name", [
    (dict(fs=-1.0), "fs"),
    (dict(f0=20000.0), "f0"),
    (dict(alpha=0.9), "bw/alpha"),
    (dict(bw=float("nan")), "bw"),
    (dict(m=-1), "m"),
    (dict(m=1.5), "m"),
    (dict(nk=None), "nk"),
    (dict(m=40), "m"),
    (dict(bounds=[(0.0,)]), r"bounds\[0\]"),
    (dict(bounds=[(0.0, -50.0), (20000.0, -50.0)]), r"bounds\[1\]"),
    (dict(bounds=[(0.0, -50.0), "band:1:2"]), r"bounds\[1\]"),
    (dict(bounds=[(0.0, -50.0), "sensitivity:20000:0"]), r"bounds\[1\]"),
    (dict(objective="h2"), "objective"),
])
def test_bad_input_names_the_argument(changes, name):
    args = dict(PAPER, nk=8)
    args.update(changes)
    with pytest.raises(ValueError, match=rf"^{name}"):
        qshape.design_qfilter(**args)


# Band bounds: ("q" | "sensitivity", (f1, f2), db) tuples are the kinds "q-band" and
# "sensitivity-band" of the text form; the closed-form Q (no solve) carries their checks.
BAND_FORMS = [
    (("q", (11000.0, 13200.0), -50.0), "q-band:11000-13200:-50", "q-band"),
    (("sensitivity", [100.0, 2000.5], 6), "sensitivity-band:100-2000.5:6", "sensitivity-band"),
]


@pytest.mark.parametrize("band, text, kind", BAND_FORMS)
def test_band_tuple_is_the_band_text(band, text, kind):
    by_tuple = qshape.design_qfilter(**PAPER, method="closed-form", bounds=[(0.0, -50.0), band])
    by_text = qshape.design_qfilter(**PAPER, method="closed-form", bounds=[(0.0, -50.0), text])
    row = by_tuple["constraints"][1]
    assert row == by_text["constraints"][1]
    assert row["kind"] == kind
    assert row["band_hz"] == [float(band[1][0]), float(band[1][1])]
    assert row["limit_db"] == float(band[2])
    assert "band_hz" not in by_tuple["constraints"][0]
    # The reported peak, against scipy on a dense grid of the band: no lower than any grid
    # value, and attained in the band (its frequency inside, its value the response there).
    f1, f2 = band[1]
    hz = np.linspace(f1, f2, 20001)
    _, q = scipy.signal.freqz(by_tuple["q_num"], by_tuple["q_den"], worN=hz, fs=26400.0)
    if kind == "q-band":
        magnitude = np.abs(q)
    else:
        magnitude = np.abs(1 - np.exp(-2j * np.pi * hz / 26400.0 * by_tuple["m"]) * q)
    grid_peak_db = 20 * np.log10(magnitude.max())
    assert row["achieved_db"] >= grid_peak_db - 1e-9
    assert row["achieved_db"] <= grid_peak_db + 1e-3
    assert f1 * (1 - 1e-12) <= row["hz"] <= f2 * (1 + 1e-12)


def test_band_tuple_design_matches_command_line_band(qshape_cli):
    band = ("q", (11000.0, 13200.0), -50.0)
    design = qshape.design_qfilter(**PAPER, nk=8, bounds=[(0.0, -50.0), band])
    cli = json.loads(subprocess.run(
        [qshape_cli, "qfilter", "--fs", "26400", "--f0", "1000", "--bw", "400", "--m", "2",
         "--nk", "8", "--constraint", "0:-50", "--band", "q:11000-13200:-50", "--json"],
        check=True, capture_output=True, text=True).stdout)
    assert design["status"] == cli["status"] == "optimal"
    assert abs(design["gamma"] - cli["gamma"]) <= 1e-12 * cli["gamma"]
    assert design["constraints"][1]["band_hz"] == cli["constraints"][1]["band_hz"] == [
        11000.0, 13200.0]
    # The bound the solver's Gram matrices prove: no lower than |Q| on a dense grid (scipy), and
    # within the band's -50 dB (to the check's 1e-6 relative).
    row = design["constraints"][1]
    assert row["certificate"] == cli["constraints"][1]["certificate"] == "passed"
    hz = np.linspace(11000.0, 13200.0, 20001)
    _, q = scipy.signal.freqz(design["q_num"], design["q_den"], worN=hz, fs=26400.0)
    assert 20 * np.log10(np.abs(q).max()) <= row["certified_db"] + 1e-9
    assert row["certified_db"] <= -50.0 + 20 * np.log10(1 + 1e-6)
    assert "certificate" not in design["constraints"][0]


@pytest.mark.parametrize("bound, message", [
    (("x", (1.0, 2.0), -50.0), r"^bounds\[1\]\[0\]: expected \"q\""),
    ((3, (1.0, 2.0), -50.0), r"^bounds\[1\]\[0\]"),
    (("q", (1.0,), -50.0), r"^bounds\[1\]\[1\]: expected the band"),
    (("q", "1-2", -50.0), r"^bounds\[1\]\[1\]"),
    (("q", (1.0, float("nan")), -50.0), r"^bounds\[1\] f2"),
    (("q", (1.0, 2.0), "x"), r"^bounds\[1\] db"),
    (("q", (13000.0, 12000.0), -50.0), r"^bounds\[1\].*empty"),
    (("q", (500.0, 500.0), -50.0), r"^bounds\[1\].*empty"),
    (("sensitivity", (11000.0, 14000.0), -6.0), r"^bounds\[1\].*high_hz.*outside"),
    (("q", (1.0, 2.0), -50.0, 4), r"^bounds\[1\]: expected a pair"),
    ("q-band:1:2", r"^bounds\[1\]: band: '1' is not F1-F2"),
])
def test_bad_band_bounds_name_the_argument(bound, message):
    with pytest.raises(ValueError, match=message):
        qshape.design_qfilter(**PAPER, method="closed-form", bounds=[(0.0, -50.0), bound])
