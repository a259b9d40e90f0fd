#!/usr/bin/python3
"""Reference for qshape::filters::simulate_multirate_diso on the IEEJ benchmark (case RT).

An independent implementation of the benchmark's multirate loop, written from the description in
filters/data/ieej_hdd_benchmark.json ("timing") and the published simulation order: every Ts the
position is sampled and e = d_RRO - y, ud = Cd e (state space with feedthrough); every Ts/2 the
multirate filters run on the held ud, uc = Fm ud; every fine step Ts/20 the continuous plants,
discretised by scipy's zero-order hold, advance with uc + d_f (VCM) and uc (PZT), and the position
is y = y_vcm + y_pzt + d_p. The disturbances are deterministic sinusoids (formulas below, repeated
in tests/experiments/ieej_multirate_simulation_test.cpp) so that no random generator has to agree.

Run: /usr/bin/python3 tests/reference/experiments/generate_ieej_multirate_reference.py
Writes ieej_multirate_reference.json next to this script.
"""
import json
import os

import numpy as np
from scipy.signal import cont2discrete, tf2ss

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "..", "filters", "data", "ieej_hdd_benchmark.json")

SAMPLES = 300          # servo samples simulated
FINE = 20              # fine steps per Ts (2 filter samples x 10 plant steps)
MULTIRATE = 2
# Disturbances (SI units): d_f = A_F sin(2 pi F_F t), d_p = A_P1 sin(2 pi F_P1 t) + A_P2 cos(2 pi F_P2 t)
# at t = n h, h = Ts / FINE; d_RRO[k] = rro_data[k mod 420] * rro_scale.
A_F, F_F = 2e-10, 250.0
A_P1, F_P1 = 2e-9, 3300.0
A_P2, F_P2 = 1e-9, 6660.0


def modal(freq, zeta, kappa, gain, ff, zf):
    blocks_a, blocks_b, blocks_c = [], [], []
    for f, z, k in zip(freq, zeta, kappa):
        w = 2 * np.pi * f * ff
        blocks_a.append(np.array([[0.0, 1.0], [-w * w, -2.0 * z * zf * w]]))
        blocks_b.append(np.array([[0.0], [1.0]]))
        blocks_c.append(np.array([[k * gain, 0.0]]))
    n = 2 * len(freq)
    a = np.zeros((n, n))
    for i, blk in enumerate(blocks_a):
        a[2 * i:2 * i + 2, 2 * i:2 * i + 2] = blk
    return a, np.vstack(blocks_b), np.hstack(blocks_c)


def discrete(d, key):
    a = np.array(d[key]["A"], dtype=float)
    b = np.array(d[key]["B"], dtype=float).reshape(-1, 1)
    c = np.array(d[key]["C"], dtype=float).reshape(1, -1)
    return a, b, c, float(d[key]["D"])


def main():
    with open(DATA) as f:
        d = json.load(f)
    ts = d["timing"]["Ts_s"]
    h = ts / FINE
    case = [c for c in d["plant"]["cases"] if c["name"] == "RT"][0]
    v = d["plant"]["vcm"]
    p = d["plant"]["pzt"]
    av, bv, cv = modal(v["freq_hz"], v["zeta"], v["kappa"], v["Kp"], case["vcm_freq_factor"],
                       case["vcm_zeta_factor"])
    ap, bp, cp = modal(p["freq_hz"], p["zeta"], p["kappa"], 1.0, case["pzt_freq_factor"],
                       case["pzt_zeta_factor"])
    dc = (cp @ np.linalg.solve(-ap, bp))[0, 0]
    cp = cp * case["pzt_gain"] / abs(dc)
    avd, bvd, cvd, _, _ = cont2discrete((av, bv, cv, np.zeros((1, 1))), h, method="zoh")
    apd, bpd, cpd, _, _ = cont2discrete((ap, bp, cp, np.zeros((1, 1))), h, method="zoh")
    controllers = [discrete(d, "Cd_vcm"), discrete(d, "Cd_pzt")]
    filters = [discrete(d, "Fm_vcm"), discrete(d, "Fm_pzt")]
    rro = np.array(d["disturbances"]["rro"]["data"]) * d["disturbances"]["rro"]["scale"]

    xv = np.zeros((avd.shape[0], 1))
    xp = np.zeros((apd.shape[0], 1))
    xc = [np.zeros((c[0].shape[0], 1)) for c in controllers]
    xf = [np.zeros((f[0].shape[0], 1)) for f in filters]
    ud = [0.0, 0.0]
    uc = [0.0, 0.0]
    errors, fine_position = [], []
    for n in range(SAMPLES * FINE):
        t = n * h
        dp = A_P1 * np.sin(2 * np.pi * F_P1 * t) + A_P2 * np.cos(2 * np.pi * F_P2 * t)
        df = A_F * np.sin(2 * np.pi * F_F * t)
        y = (cvd @ xv)[0, 0] + (cpd @ xp)[0, 0] + dp
        fine_position.append(y)
        if n % FINE == 0:
            k = n // FINE
            e = rro[k % len(rro)] - y
            errors.append(e)
            for i, (a, b, c, dd) in enumerate(controllers):
                ud[i] = (c @ xc[i])[0, 0] + dd * e
                xc[i] = a @ xc[i] + b * e
        if n % (FINE // MULTIRATE) == 0:
            for i, (a, b, c, dd) in enumerate(filters):
                uc[i] = (c @ xf[i])[0, 0] + dd * ud[i]
                xf[i] = a @ xf[i] + b * ud[i]
        xv = avd @ xv + bvd * (uc[0] + df)
        xp = apd @ xp + bpd * uc[1]

    # The disturbance generator's references: numpy's own draws, and the first fan mode (seed 2)
    # and the rotational vibration (seed 1) as the benchmark makes them: scipy zoh at h, uniform
    # noise in [-0.5, 0.5), output C x[n] (the state before the n-th draw, feedthrough dropped).
    np.random.seed(2)
    numpy_draws = np.random.rand(5).tolist()
    head = 400

    def filtered(num, den, seed):
        a, b, c, _ = tf2ss(num, den)
        a, b, c, _, _ = cont2discrete((a, b, c, np.zeros((1, 1))), h, method="zoh")
        np.random.seed(seed)
        w = np.random.rand(head) - 0.5
        x = np.zeros((a.shape[0], 1))
        out = []
        for n in range(head):
            out.append((c @ x)[0, 0])
            x = a @ x + b * w[n]
        return out

    m0 = d["disturbances"]["fan_induced_dp"]["modes"][0]
    w0 = 2 * np.pi * m0["freq_hz"]
    fan0 = filtered([m0["gain"]], [1.0, 2 * m0["zeta"] * w0, w0 * w0], m0["noise_seed"])
    rv = d["disturbances"]["rotational_vibration_df"]
    wz, wp = 2 * np.pi * rv["zero_hz"], 2 * np.pi * rv["pole_hz"]
    wn, zn = 2 * np.pi * rv["num_2nd"]["freq_hz"], rv["num_2nd"]["zeta"]
    wd, zd = 2 * np.pi * rv["den_2nd"]["freq_hz"], rv["den_2nd"]["zeta"]
    rv_num = rv["gain"] * np.polymul([1.0, wz], [1.0, 2 * zn * wn, wn * wn])
    rv_den = np.polymul([1.0, wp], [1.0, 2 * zd * wd, wd * wd])
    rotational = filtered(rv_num, rv_den, 1)

    out = {
        "description": "IEEJ benchmark RT, baseline Cd/Fm loop, deterministic disturbances; "
                       "made by generate_ieej_multirate_reference.py (scipy zoh, explicit loop)",
        "samples": SAMPLES,
        "fine_steps_per_sample": FINE,
        "multirate_factor": MULTIRATE,
        "disturbances": {"A_F": A_F, "F_F": F_F, "A_P1": A_P1, "F_P1": F_P1, "A_P2": A_P2,
                         "F_P2": F_P2},
        "error": errors,
        "fine_position_head": fine_position[:40 * FINE],
        "numpy_rand_seed2": numpy_draws,
        "fan_mode0_head": fan0,
        "rotational_head": rotational,
    }
    with open(os.path.join(HERE, "ieej_multirate_reference.json"), "w") as f:
        json.dump(out, f, indent=0)
        f.write("\n")


if __name__ == "__main__":
    main()
