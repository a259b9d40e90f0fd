#!/usr/bin/python3
"""Reference data for the qshape::filters systems tests (tests/filters/).

Run with Debian's python3 (numpy, scipy):  /usr/bin/python3 generate.py
Writes reference.json next to this script. Every number here comes from numpy/scipy routines or
from closed forms, never from qshape:
  - frequency responses: scipy.signal.freqz (transfer functions) and per-frequency LU solves of
    (zI - A) x = B with numpy (state space);
  - poles/zeros/roots: numpy.roots, numpy.linalg.eigvals, and polynomials built from known roots;
  - ZOH with input delay: closed-form 2x2 block exponentials for the modal models, and
    scipy.signal.cont2discrete applied to the two sub-intervals for a dense model;
  - Tustin: scipy.signal.cont2discrete(method="bilinear");
  - lsim: scipy.signal.dlsim / scipy.signal.lfilter on 10^5 samples of a 32-bit LCG signal;
  - H-infinity: a dense grid of 2*10^5 + 1 frequencies plus every pole angle, then bounded scalar
    optimisation (scipy.optimize.minimize_scalar) around each local maximum near the top;
  - H2: scipy.linalg.solve_discrete_lyapunov.
"""
import json
import math
import os

import numpy as np
import scipy.linalg as sla
import scipy.optimize as sopt
import scipy.signal as sig

HERE = os.path.dirname(os.path.abspath(__file__))
LCG_A, LCG_C, LCG_SEED = 1664525, 1013904223, 20121017
LSIM_SAMPLES = 100000
FS = 50400.0
TS = 1.0 / FS


def lcg_signal(samples, channels):
    """u[k, i] = state / 2^32 - 0.5, state_{j+1} = (a state_j + c) mod 2^32, row-major order."""
    out = np.empty(samples * channels)
    state = LCG_SEED
    for j in range(samples * channels):
        state = (LCG_A * state + LCG_C) % (1 << 32)
        out[j] = state / 4294967296.0 - 0.5
    return out.reshape(samples, channels)


def complex_list(values):
    return [[float(v.real), float(v.imag)] for v in np.asarray(values, dtype=complex).ravel()]


def matrix(m):
    m = np.atleast_2d(np.asarray(m, dtype=float))
    return [[float(x) for x in row] for row in m]


def ss_response(a, b, c, d, w):
    """G(e^{jw}) for every w by LU solves (independent of qshape's Schur route)."""
    n = a.shape[0]
    out = np.empty((len(w), c.shape[0], b.shape[1]), dtype=complex)
    for k, wk in enumerate(w):
        z = np.exp(1j * wk)
        out[k] = c @ np.linalg.solve(z * np.eye(n) - a, b) + d if n else d
    return out


def sigma_max_factory(a, b, c, d):
    n = a.shape[0]

    def sigma(w):
        z = np.exp(1j * w)
        g = c @ np.linalg.solve(z * np.eye(n) - a, b) + d
        return np.linalg.svd(g, compute_uv=False)[0]
    return sigma


def hinf_reference(a, b, c, d):
    sigma = sigma_max_factory(a, b, c, d)
    grid = np.linspace(0.0, np.pi, 200001)
    poles = np.linalg.eigvals(a)
    grid = np.unique(np.concatenate([grid, np.abs(np.angle(poles))]))
    n = a.shape[0]
    values = np.empty(len(grid))
    chunk = 20000
    eye = np.eye(n)
    for start in range(0, len(grid), chunk):
        ws = grid[start:start + chunk]
        zs = np.exp(1j * ws)[:, None, None]
        g = c[None] @ np.linalg.solve(zs * eye[None] - a[None], np.broadcast_to(b, (len(ws),) + b.shape)) + d[None]
        values[start:start + chunk] = np.linalg.svd(g, compute_uv=False)[:, 0]
    best_value, best_w = -1.0, 0.0
    top = values.max()
    for k in range(len(grid)):
        left = values[k - 1] if k > 0 else -np.inf
        right = values[k + 1] if k + 1 < len(grid) else -np.inf
        if values[k] >= left and values[k] >= right and values[k] > 0.9 * top:
            lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
            if hi > lo:
                res = sopt.minimize_scalar(lambda x: -sigma(x), bounds=(lo, hi), method="bounded",
                                           options={"xatol": 1e-15, "maxiter": 500})
                cand = [(-res.fun, res.x), (values[k], grid[k])]
            else:
                cand = [(values[k], grid[k])]
            for v, x in cand:
                if v > best_value:
                    best_value, best_w = float(v), float(x)
    return best_value, best_w


def h2_reference(a, b, c, d):
    if a.shape[0] == 0:
        return float(np.linalg.norm(d))
    p = sla.solve_discrete_lyapunov(a, b @ b.T)
    return float(math.sqrt(np.trace(c @ p @ c.T) + np.sum(d * d)))


def lsim_indices(samples):
    return sorted(set(list(range(0, samples, 499)) + list(range(samples - 200, samples))))


def frequency_grid(extra_angles=()):
    w = np.concatenate([np.logspace(-4, math.log10(math.pi), 300), np.linspace(0.01, math.pi, 101)])
    extra = []
    for ang in extra_angles:
        if 0 < ang < math.pi:
            extra.extend(ang * (1 + np.linspace(-0.02, 0.02, 9)))
    w = np.concatenate([w, np.asarray(extra)])
    return np.unique(w[(w > 0) & (w <= math.pi)])


def tf_entry(name, num, den, x_note=""):
    num = np.asarray(num, float)
    den = np.asarray(den, float)
    k = max(len(num), len(den)) - 1
    num_pad = np.concatenate([num, np.zeros(k + 1 - len(num))])
    den_pad = np.concatenate([den, np.zeros(k + 1 - len(den))])
    poles = np.roots(den_pad)
    zeros = np.roots(num_pad)
    w = frequency_grid(np.abs(np.angle(poles)))
    _, h = sig.freqz(num, den, worN=w)
    a, b, c, d = sig.tf2ss(num_pad, den_pad)
    entry = {
        "name": name, "kind": "tf", "sample_time": TS, "num": num.tolist(), "den": den.tolist(),
        "freq": {"w": w.tolist(), "h": complex_list(h)},
        "poles": complex_list(poles), "zeros": complex_list(zeros),
        "stable": bool(np.all(np.abs(poles) < 1)),
        "minimum_phase": bool(np.all(np.abs(zeros) < 1)),
    }
    if entry["stable"]:
        value, wpk = hinf_reference(a, b, c, d)
        entry["hinf"] = {"value": value, "w": wpk}
        entry["h2"] = h2_reference(a, b, c, d)
        u = lcg_signal(LSIM_SAMPLES, 1)[:, 0]
        y = sig.lfilter(num, den, u)
        idx = lsim_indices(LSIM_SAMPLES)
        entry["lsim"] = {"samples": LSIM_SAMPLES, "indices": idx, "y": [float(y[i]) for i in idx],
                         "max_abs": float(np.max(np.abs(y)))}
    return entry


def ss_entry(name, a, b, c, d, x0=None):
    a, b, c, d = (np.atleast_2d(np.asarray(m, float)) for m in (a, b, c, d))
    poles = np.linalg.eigvals(a)
    w = frequency_grid(np.abs(np.angle(poles)))
    g = ss_response(a, b, c, d, w)
    entry = {
        "name": name, "kind": "ss", "sample_time": TS,
        "a": matrix(a), "b": matrix(b), "c": matrix(c), "d": matrix(d),
        "freq": {"w": w.tolist(),
                 "h": [[complex_list(g[:, i, j]) for j in range(b.shape[1])] for i in range(c.shape[0])]},
        "poles": complex_list(poles), "stable": bool(np.all(np.abs(poles) < 1)),
    }
    if entry["stable"]:
        value, wpk = hinf_reference(a, b, c, d)
        entry["hinf"] = {"value": value, "w": wpk}
        entry["h2"] = h2_reference(a, b, c, d)
        u = lcg_signal(LSIM_SAMPLES, b.shape[1])
        x0v = np.zeros(a.shape[0]) if x0 is None else np.asarray(x0, float)
        _, y, _ = sig.dlsim((a, b, c, d, TS), u, x0=x0v)
        y = np.atleast_2d(y.T).T
        idx = lsim_indices(LSIM_SAMPLES)
        entry["lsim"] = {"samples": LSIM_SAMPLES, "indices": idx, "x0": x0v.tolist(),
                         "y": [[float(v) for v in y[i]] for i in idx],
                         "max_abs": float(np.max(np.abs(y)))}
    return entry


# ---- modal (HDD-actuator-like) models and their exact discretisation ----------------------------

def modal_continuous(rigid_gain, modes):
    """Same block layout as qshape::filters::to_state_space(ModalModel) (documented there)."""
    blocks_a, b_rows, c_cols = [], [], []
    if rigid_gain != 0.0:
        blocks_a.append(np.array([[0.0, 1.0], [0.0, 0.0]]))
        b_rows += [0.0, 1.0]
        c_cols += [rigid_gain, 0.0]
    for k, f, zeta in modes:
        w = 2 * math.pi * f
        blocks_a.append(np.array([[0.0, w], [-w, -2 * zeta * w]]))
        b_rows += [0.0, 1.0]
        c_cols += [k * w, 0.0]
    a = sla.block_diag(*blocks_a)
    return a, np.array(b_rows).reshape(-1, 1), np.array(c_cols).reshape(1, -1), np.zeros((1, 1))


def block_hold(block, t):
    """(e^{Bt}, int_0^t e^{Bs} ds [0;1]) for one 2x2 block in closed form."""
    if block[1, 0] == 0.0 and block[0, 0] == 0.0 and block[1, 1] == 0.0:  # rigid body
        return np.array([[1.0, t], [0.0, 1.0]]), np.array([[t * t / 2], [t]])
    lam, v = np.linalg.eig(block)
    vinv = np.linalg.inv(v)
    phi = (v @ np.diag(np.exp(lam * t)) @ vinv).real
    integ = (v @ np.diag(np.expm1(lam * t) / lam) @ vinv).real
    return phi, integ @ np.array([[0.0], [1.0]])


def modal_hold(a, t):
    n = a.shape[0]
    phi = np.zeros((n, n))
    gam = np.zeros((n, 1))
    for i in range(0, n, 2):
        p, g = block_hold(a[i:i + 2, i:i + 2], t)
        phi[i:i + 2, i:i + 2] = p
        gam[i:i + 2] = g
    return phi, gam


def dense_hold(a, b, t):
    ad, bd, *_ = sig.cont2discrete((a, b, np.zeros((1, a.shape[0])), np.zeros((1, b.shape[1]))), t,
                                   method="zoh")
    return ad, bd


def augment_delay(phi, gamma0, gamma1, c, d, delay_whole, fractional):
    """The documented layout of qshape::filters::discretize_zoh (plant states, then u[k-1], ...)."""
    n, m = gamma0.shape
    p = c.shape[0]
    q = delay_whole + (1 if fractional else 0)
    total = n + q * m
    ad = np.zeros((total, total))
    bd = np.zeros((total, m))
    cd = np.zeros((p, total))
    dd = np.zeros((p, m))
    ad[:n, :n] = phi
    cd[:, :n] = c

    def place(j, sg, og):
        nonlocal dd
        if j == 0:
            bd[:n] += sg
            dd = dd + og
        else:
            ad[:n, n + (j - 1) * m:n + j * m] += sg
            cd[:, n + (j - 1) * m:n + j * m] += og
    place(delay_whole, gamma0, np.zeros((p, m)) if fractional else d)
    if fractional:
        place(delay_whole + 1, gamma1, d)
    if q > 0:
        bd[n:n + m] = np.eye(m)
    for j in range(2, q + 1):
        ad[n + (j - 1) * m:n + j * m, n + (j - 2) * m:n + (j - 1) * m] = np.eye(m)
    return ad, bd, cd, dd


def zoh_delay(a, b, c, d, ts, delay_whole, theta, hold):
    late_phi, gamma0 = hold(ts - theta)
    if theta > 0:
        early_phi, early_gam = hold(theta)
        phi = late_phi @ early_phi
        gamma1 = late_phi @ early_gam
    else:
        phi, gamma1 = late_phi, np.zeros_like(gamma0)
    return augment_delay(phi, gamma0, gamma1, c, d, delay_whole, theta > 0)


RESONANT_MODES = [  # (gain, frequency Hz, damping): ten lightly damped modes -> 20 states
    (1.0, 450.0, 0.020), (-0.35, 1230.0, 0.010), (0.25, 2310.0, 0.008), (0.12, 3050.0, 0.015),
    (-0.08, 4470.0, 0.006), (0.06, 5980.0, 0.010), (0.05, 7420.0, 0.005), (-0.03, 9650.0, 0.012),
    (0.02, 12800.0, 0.008), (0.015, 17300.0, 0.010)]
VCM_RIGID_GAIN = 2.0e7
VCM_MODES = [(0.02, 3000.0, 0.03), (-0.01, 6500.0, 0.02), (0.005, 9600.0, 0.01)]


def zoh_cases():
    cases = []
    modal_sets = [("resonant20", 0.0, RESONANT_MODES), ("vcm_rigid", VCM_RIGID_GAIN, VCM_MODES)]
    for name, rigid, modes in modal_sets:
        a, b, c, d = modal_continuous(rigid, modes)
        # Sanity: the closed form agrees with scipy's Pade route on the undelayed case.
        ad_s, bd_s = dense_hold(a, b, TS)
        ad_c, bd_c = modal_hold(a, TS)
        assert np.max(np.abs(ad_s - ad_c)) < 1e-11 * np.max(np.abs(ad_c)), name
        assert np.max(np.abs(bd_s - bd_c)) < 1e-11 * np.max(np.abs(bd_c)), name
        for delay_samples in (0.0, 0.37, 1.0, 1.6, 2.25):
            whole = int(math.floor(delay_samples))
            theta = (delay_samples - whole) * TS
            ad, bd, cd, dd = zoh_delay(a, b, c, d, TS, whole, theta, lambda t: modal_hold(a, t))
            cases.append({"name": f"{name}_delay{delay_samples}", "rigid_body_gain": rigid,
                          "modes": [list(m) for m in modes], "sample_time": TS,
                          "input_delay": whole * TS + theta,
                          "ad": matrix(ad), "bd": matrix(bd), "cd": matrix(cd), "dd": matrix(dd)})
    rng = np.random.default_rng(7)
    a = rng.standard_normal((4, 4)) * 3000.0 - 2000.0 * np.eye(4)
    b = rng.standard_normal((4, 2))
    c = rng.standard_normal((1, 4))
    d = np.array([[0.5, -0.25]])
    for delay_samples in (0.0, 0.5, 1.3):
        whole = int(math.floor(delay_samples))
        theta = (delay_samples - whole) * TS
        ad, bd, cd, dd = zoh_delay(a, b, c, d, TS, whole, theta, lambda t: dense_hold(a, b, t))
        cases.append({"name": f"dense4x2_delay{delay_samples}", "a": matrix(a), "b": matrix(b),
                      "c": matrix(c), "d": matrix(d), "sample_time": TS,
                      "input_delay": whole * TS + theta,
                      "ad": matrix(ad), "bd": matrix(bd), "cd": matrix(cd), "dd": matrix(dd)})
    return cases


def tustin_cases():
    cases = []
    a, b, c, d = modal_continuous(0.0, RESONANT_MODES[:4])
    for prewarp in (None, 3050.0):
        h = TS if prewarp is None else 2 * math.tan(2 * math.pi * prewarp * TS / 2) / (2 * math.pi * prewarp)
        ad, bd, cd, dd, _ = sig.cont2discrete((a, b, c, d), h, method="bilinear")
        cases.append({"name": f"resonant8_tustin_{prewarp}", "modes": [list(m) for m in RESONANT_MODES[:4]],
                      "rigid_body_gain": 0.0, "sample_time": TS, "prewarp_hz": prewarp,
                      "ad": matrix(ad), "bd": matrix(bd), "cd": matrix(cd), "dd": matrix(dd)})
    return cases


def roots_cases():
    known = [0.9 * np.exp(0.3j), 0.9 * np.exp(-0.3j), -0.5, 2.0, 0.99 * np.exp(2.5j), 0.99 * np.exp(-2.5j),
             1.5 * np.exp(1j), 1.5 * np.exp(-1j), 0.05, -1.2]
    coeffs = np.real(np.poly(known)) * 3.0
    cases = [{"name": "known10", "coefficients": coeffs.tolist(), "roots": complex_list(known),
              "exact": True}]
    b, a = sig.ellip(8, 0.5, 60, 0.4)
    cases.append({"name": "ellip8_den", "coefficients": a.tolist(), "roots": complex_list(np.roots(a)),
                  "exact": False})
    cases.append({"name": "ellip8_num", "coefficients": b.tolist(), "roots": complex_list(np.roots(b)),
                  "exact": False})
    trailing = [0.0, 0.0, 1.0, -0.4, 0.1, 0.0]  # leading zeros (roots at infinity) and a root at 0
    cases.append({"name": "padded", "coefficients": trailing, "roots": complex_list(np.roots(trailing)),
                  "exact": False})
    return cases


def notch_poly(f0, alpha):
    w0 = 2 * math.pi * f0 * TS
    return np.array([1.0, -2 * math.cos(w0), 1.0]), np.array([1.0, -2 * alpha * math.cos(w0), alpha * alpha])


def systems():
    out = []
    # 1. product of two of the paper's notches (bandwidths 400 Hz and 600 Hz).
    n1, d1 = notch_poly(3000.0, 1 - math.pi * 400.0 * TS)
    n2, d2 = notch_poly(6500.0, 1 - math.pi * 600.0 * TS)
    out.append(tf_entry("notch_product", np.convolve(n1, n2), np.convolve(d1, d2)))
    # 2. Butterworth low-pass, 6th order.
    b, a = sig.butter(6, 0.3)
    out.append(tf_entry("butter6", b, a))
    # 3. elliptic, 8th order (zeros on the unit circle: not minimum phase).
    b, a = sig.ellip(8, 0.5, 60, 0.4)
    out.append(tf_entry("ellip8", b, a))
    # 4. non-minimum-phase plant with a two-step delay (numerator starts with z^-2).
    num = np.concatenate([[0.0, 0.0], np.convolve([1.0, -1.6], [0.5, 0.2])])
    den = np.real(np.poly([0.95 * np.exp(0.2j), 0.95 * np.exp(-0.2j), 0.7, -0.3]))
    out.append(tf_entry("nonmin_phase_delay2", num, den))
    # 5. binomial FIR low-pass of order 4.
    out.append(tf_entry("binomial4", np.array([1, 4, 6, 4, 1]) / 16.0, [1.0]))
    # 6. 20th-order lightly damped resonant model: exact ZOH of ten modes (scipy's Pade route).
    a, b, c, d = modal_continuous(0.0, RESONANT_MODES)
    ad, bd, cd, dd, _ = sig.cont2discrete((a, b, c, d), TS, method="zoh")
    x0 = [0.01 * (i + 1) * (-1) ** i for i in range(ad.shape[0])]
    out.append(ss_entry("resonant20", ad, bd, cd, dd, x0=x0))
    # 7. random stable 2x2 MIMO model with 6 states and a feedthrough.
    rng = np.random.default_rng(11)
    am = rng.standard_normal((6, 6))
    am *= 0.9 / np.max(np.abs(np.linalg.eigvals(am)))
    out.append(ss_entry("mimo2x2", am, rng.standard_normal((6, 2)), rng.standard_normal((2, 6)),
                        rng.standard_normal((2, 2)) * 0.3))
    # 8. random stable 2x2 MIMO models of orders 8 and 12 with resonances, for the H-infinity
    # level-set route on MIMO models; the second has two lightly damped modes (0.999, 0.998).
    for name, seed, radii in (("mimo2x2_order8", 101, (0.995, 0.97, 0.9, 0.6)),
                              ("mimo2x2_order12", 202, (0.999, 0.998, 0.98, 0.9, 0.8, 0.5))):
        out.append(ss_entry(name, *random_modal_mimo(np.random.default_rng(seed), radii)))
    return out


def random_modal_mimo(rng, radii):
    """Pole pairs r e^{+-j theta} at the given radii and random angles, in a dense random basis."""
    n = 2 * len(radii)
    modal = np.zeros((n, n))
    for k, r in enumerate(radii):
        theta = rng.uniform(0.05, np.pi - 0.05)
        modal[2 * k:2 * k + 2, 2 * k:2 * k + 2] = r * np.array([[np.cos(theta), np.sin(theta)],
                                                                [-np.sin(theta), np.cos(theta)]])
    t = rng.standard_normal((n, n)) + 2.0 * np.eye(n)
    a = t @ modal @ np.linalg.inv(t)
    return a, rng.standard_normal((n, 2)), rng.standard_normal((2, n)), 0.3 * rng.standard_normal((2, 2))


def main():
    data = {
        "generator": "tests/reference/filters/generate.py",
        "lcg": {"a": LCG_A, "c": LCG_C, "seed": LCG_SEED},
        "systems": systems(),
        "zoh": zoh_cases(),
        "tustin": tustin_cases(),
        "roots": roots_cases(),
    }
    with open(os.path.join(HERE, "reference.json"), "w") as f:
        json.dump(data, f)
        f.write("\n")


if __name__ == "__main__":
    main()
