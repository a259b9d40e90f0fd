"""A small reader of SDPA sparse files (.dat-s) for the tests, independent of qshape's own.

SDPA's primal is  minimise c'x  s.t.  sum_i F_i x_i - F_0 >= 0.  In qshape.solve's form
s = h - G x in K this is  G[:, i] = -svec(F_i),  h = -svec(F_0),  one cone per block in block
order (a diagonal block, given with a negative size, is a nonnegative cone).  svec takes the
lower triangle column by column with off-diagonal entries times sqrt(2); like qshape's reader it
scales the file's decimal value in extended precision (numpy.longdouble), so both readers build
the same doubles.
"""
import re

import numpy as np
import scipy.sparse as sp

_SQRT2 = np.longdouble("1.41421356237309504880168872420969808")


def _numbers(line):
    return re.sub(r"[{}(),]", " ", line).split()


def read_sdpa_sparse(path):
    """(c, G, h, cones), cones as CVXOPT dims; refuses block orders that dims cannot state."""
    lines = [ln for ln in open(path, encoding="ascii").read().splitlines()]
    body = [ln for ln in lines if ln.strip() and not ln.lstrip().startswith(('"', "*"))]
    tokens = iter(body)
    m = int(_numbers(next(tokens))[0])
    nblocks = int(_numbers(next(tokens))[0])
    sizes = [int(float(t)) for t in _numbers(next(tokens))[:nblocks]]
    c = np.array([float(t) for t in _numbers(next(tokens))[:m]])
    blocks = []  # (offset, order, diagonal)
    offset = 0
    for size in sizes:
        order, diagonal = abs(size), size < 0
        blocks.append((offset, order, diagonal))
        offset += order if diagonal else order * (order + 1) // 2
    h = np.zeros(offset)
    rows, cols, vals = [], [], []
    for line in tokens:
        matno, block, i, j, text = line.split()
        start, order, diagonal = blocks[int(block) - 1]
        i, j = int(i) - 1, int(j) - 1
        if i < j:
            i, j = j, i  # lower triangle
        row = start + (i if diagonal else j * order - j * (j - 1) // 2 + (i - j))
        value = np.longdouble(text)
        entry = -float(value if i == j else value * _SQRT2)
        if entry == 0.0:
            continue
        if int(matno) == 0:
            h[row] = entry
        else:
            rows.append(row)
            cols.append(int(matno) - 1)
            vals.append(entry)
    G = sp.csc_matrix((vals, (rows, cols)), shape=(offset, m))
    kinds = ["l" if d else "s" for (_, _, d) in blocks]
    if kinds != sorted(kinds):  # CVXOPT dims list the nonnegative cone first
        raise ValueError(f"{path}: a diagonal block after a PSD block")
    cones = {"l": sum(o for (_, o, d) in blocks if d), "s": [o for (_, o, d) in blocks if not d]}
    if sum(1 for k in kinds if k == "l") > 1:
        raise ValueError(f"{path}: several diagonal blocks (qshape's reader keeps them apart)")
    return c, G, h, cones
