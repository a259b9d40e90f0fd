"""TransferFunction, fit and ddob_analysis against independent computations (scipy.signal and
the paper's closed forms evaluated with numpy)."""
import numpy as np
import pytest
import scipy.signal

import qshape

TS = 1.0 / 1000.0


def test_freqresp_matches_freqz():
    num, den = [0.2, -0.1, 0.05], [1.0, -1.2, 0.5]
    tf = qshape.TransferFunction(num, den, TS)
    w = np.linspace(0.0, np.pi, 37)
    _, reference = scipy.signal.freqz(num, den, worN=w)
    assert np.allclose(tf.freqresp(w), reference, rtol=1e-13, atol=1e-15)
    assert np.allclose(tf.freqresp(hz=w / (2 * np.pi * TS)), reference, rtol=1e-12, atol=1e-15)
    assert np.allclose(np.sort_complex(tf.poles()), np.sort_complex(np.roots(den)), atol=1e-12)
    assert tf.is_stable()
    both = tf * qshape.TransferFunction([1.0], [1.0, -0.5], TS)
    _, second = scipy.signal.freqz([1.0], [1.0, -0.5], worN=w)
    assert np.allclose(both.freqresp(w), reference * second, rtol=1e-12)


@pytest.mark.parametrize("args, name", [
    (([1.0], [0.0, 1.0], TS), "den"),
    (([1.0], [1.0], -1.0), "dt"),
    (([np.nan], [1.0], TS), "num"),
    (([[1.0]], [1.0], TS), "num"),
])
def test_transfer_function_bad_input(args, name):
    with pytest.raises(ValueError, match=rf"^{name}"):
        qshape.TransferFunction(*args)
    with pytest.raises(ValueError, match="exactly one"):
        qshape.TransferFunction([1.0], [1.0], TS).freqresp()


def test_fit_recovers_an_exact_model():
    # z^-1 (0.1 + 0.05 z^-1) / (1 - 1.5 z^-1 + 0.7 z^-2), sampled exactly.
    num, den, fs = np.array([0.1, 0.05]), np.array([1.0, -1.5, 0.7]), 1000.0
    hz = np.linspace(1.0, 490.0, 200)
    _, h = scipy.signal.freqz(np.concatenate([[0.0], num]), den, worN=hz, fs=fs)
    result = qshape.fit(hz, h, fs, 1, 2, delay=1)
    assert result["status"] == "converged"
    assert result["delay"] == 1
    assert np.allclose(result["numerator"], num, atol=1e-9)
    assert np.allclose(result["denominator"], den, atol=1e-9)
    assert result["max_relative_error"] < 1e-9
    with pytest.raises(ValueError, match="^response"):
        qshape.fit(hz, h[:-1], fs, 1, 2)
    with pytest.raises(ValueError, match="freq_hz"):
        qshape.fit(hz[::-1], h, fs, 1, 2)


def test_ddob_matches_the_closed_forms():
    tf = lambda n, d: qshape.TransferFunction(n, d, TS)  # noqa: E731
    p1, p2 = tf([0.0, 0.1], [1.0, -0.9]), tf([0.0, 0.2], [1.0, -0.5])
    c1, c2 = tf([0.5], [1.0]), tf([0.3], [1.0])
    q2, m2 = tf([0.2, 0.1], [1.0, -0.3]), 1
    w1, w2 = tf([0.1], [1.0]), tf([0.2, 0.1], [1.0])
    hz = np.linspace(1.0, 499.0, 50)
    out = qshape.ddob_analysis((p1, p2), (c1, c2), q2, m2, hz, channel=2, weights=(w1, w2))
    P1, P2, C1, C2, Q2, W1, W2 = (g.freqresp(hz=hz) for g in (p1, p2, c1, c2, q2, w1, w2))
    z = np.exp(1j * 2 * np.pi * hz * TS)
    q = z ** -m2 * Q2
    base = 1 + P1 * C1 + P2 * C2
    # Paper (10) with P = P^: S = (1 - z^-m Q) / (1 + P1 C1 + P2 C2).
    assert np.allclose(out["sensitivity"], (1 - q) / base, rtol=1e-10)
    assert np.allclose(out["complementary"], 1 - (1 - q) / base, rtol=1e-10)
    # Paper (12): mu = (|(1 - q) P1 C1| |W1| + |P2 C2 + q (1 + P1 C1)| |W2|) / |1 + P1C1 + P2C2|.
    mu = (np.abs((1 - q) * P1 * C1) * np.abs(W1)
          + np.abs(P2 * C2 + q * (1 + P1 * C1)) * np.abs(W2)) / np.abs(base)
    assert np.allclose(out["mu"], mu, rtol=1e-10)
    assert out["mu_peak"] == pytest.approx(mu.max(), rel=1e-12)
    assert out["stability"]["verdict"] == "stable"
    with pytest.raises(ValueError, match="^plant"):
        qshape.ddob_analysis((p1,), (c1, c2), q2, m2, hz)
    with pytest.raises(ValueError, match="^channel"):
        qshape.ddob_analysis((p1, p2), (c1, c2), q2, m2, hz, channel=3)
