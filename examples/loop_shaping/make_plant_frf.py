#!/usr/bin/env python3
"""Writes plant_frf.csv, the "measured" frequency response of the loop_shaping example.

The plant, sampled at fs = 10 kHz, is one sample of delay, an actuator resonance at 1.5 kHz
(damping 0.05) and a second, unmodelled resonance at 4.2 kHz (damping 0.03) with unit DC gain:
    P(z) = z^-1 b (1 + 0.5 z^-1) / D1(z^-1) * D2(1) / D2(z^-1),
    Dk = 1 - 2 r cos(theta) z^-1 + r^2 z^-2,  r = exp(-zeta w Ts), theta = w Ts sqrt(1 - zeta^2),
with b giving P(1) = 1. The response is multiplied by (1 + e), e complex Gaussian with 0.5 %
standard deviation per part (seeded), as a measurement would be. Python standard library only.
Usage: python3 make_plant_frf.py > plant_frf.csv
"""
import cmath
import math
import random

FS = 10000.0
TS = 1.0 / FS


def section(f_hz, zeta):
    w = 2.0 * math.pi * f_hz
    r = math.exp(-zeta * w * TS)
    theta = w * TS * math.sqrt(1.0 - zeta * zeta)
    return [1.0, -2.0 * r * math.cos(theta), r * r]


def poly(c, q):  # c in ascending powers of q = z^-1
    return sum(ck * q**k for k, ck in enumerate(c))


D1 = section(1500.0, 0.05)
D2 = section(4200.0, 0.03)
N = [1.0, 0.5]
B = poly(D1, 1.0) / poly(N, 1.0)  # unit DC gain of the modelled part


def plant(f_hz):
    q = cmath.exp(-2j * math.pi * f_hz * TS)
    return q * B * poly(N, q) / poly(D1, q) * poly(D2, 1.0) / poly(D2, q)


def main():
    rng = random.Random(20261220)
    print("# loop_shaping example plant, fs = 10000 Hz; written by make_plant_frf.py")
    print("hz,re,im")
    n = 200
    for k in range(n):
        f = 10.0 * (4900.0 / 10.0) ** (k / (n - 1))  # 10 Hz .. 4.9 kHz, log spaced
        h = plant(f) * (1.0 + complex(rng.gauss(0.0, 0.005), rng.gauss(0.0, 0.005)))
        print(f"{f:.10g},{h.real:.12g},{h.imag:.12g}")


if __name__ == "__main__":
    main()
