#!/usr/bin/env python3
"""Exact (rational) check that a point x is feasible for an SDPA sparse problem (.dat-s).

usage: exact_sdpa_feasibility.py PROBLEM.dat-s X.txt [T]

X.txt holds x_1 .. x_m, one per line (each decimal read exactly as its double). The script forms
F(x) = sum_i F_i x_i - F_0 in rational arithmetic and reports, per block, whether F(x) - T I is
positive definite (LDL' pivots, all exact), and c'x. Used for SDPLIB's hinf5/hinf6, whose
published optima carry too few digits: a strictly feasible x below the published window proves
the published value is not the minimum (tests/solver_io/sdplib_test.cpp checks the same in
floating point).
"""
import sys
from fractions import Fraction as Q

def read_sdpa(path):
    toks = []
    for line in open(path):
        line = line.split('"')[0].split('*')[0]
        for ch in ',(){}':
            line = line.replace(ch, ' ')
        toks += line.split()
    m = int(toks[0]); nb = int(toks[1]); sizes = [int(t) for t in toks[2:2 + nb]]
    k = 2 + nb
    c = [Q(t) for t in toks[k:k + m]]; k += m
    ents = []
    while k < len(toks):
        i, b, r, col = (int(t) for t in toks[k:k + 4]); v = Q(toks[k + 4]); k += 5
        ents.append((i, b, r, col, v))
    return m, sizes, c, ents

def is_psd_shifted(A, t):
    n = len(A)
    M = [[A[i][j] - (t if i == j else 0) for j in range(n)] for i in range(n)]
    for p in range(n):
        if M[p][p] <= 0:
            return False, p, M[p][p]
        for i in range(p + 1, n):
            f = M[i][p] / M[p][p]
            for j in range(p + 1, n):
                M[i][j] -= f * M[p][j]
    return True, None, None

m, sizes, c, ents = read_sdpa(sys.argv[1])
x = [Q(float(l)) for l in open(sys.argv[2]) if l.strip()]
t = Q(sys.argv[3]) if len(sys.argv) > 3 else Q(0)
F = [[[Q(0)] * abs(s) for _ in range(abs(s))] for s in sizes]
for i, b, r, col, v in ents:
    coef = -1 if i == 0 else x[i - 1]
    blk = F[b - 1]
    if sizes[b - 1] < 0:
        blk[r - 1][r - 1] += coef * v
    else:
        blk[r - 1][col - 1] += coef * v
        if r != col:
            blk[col - 1][r - 1] += coef * v
cx = sum(ci * xi for ci, xi in zip(c, x))
print("c'x =", float(cx))
for k, blk in enumerate(F):
    ok, p, piv = is_psd_shifted(blk, t)
    print(f"block {k + 1} (order {len(blk)}): F(x) - {float(t):.3g} I is", "PD" if ok else f"NOT PD (pivot {p} = {float(piv):.3e})")
