"""qshape.solve against independent references: scipy.optimize.linprog for LPs, closed forms
for a second-order cone and a PSD cone (the latter checks the documented svec order)."""
import math

import numpy as np
import pytest
import scipy.optimize
import scipy.sparse as sp

import qshape


def lp_data():
    # min c'x  s.t.  A x = b,  G x <= h (as h - G x >= 0),  x >= 0 included in G.
    c = np.array([-2.0, -1.0, -3.0, 0.5])  # a unique, non-degenerate optimal vertex
    A = np.array([[1.0, 1.0, 1.0, 1.0]])
    b = np.array([4.0])
    G_ub = np.array([[1.0, 2.0, 0.0, 1.0], [2.0, 0.0, 1.0, 0.0], [0.0, 1.0, 3.0, 0.0]])
    h_ub = np.array([5.0, 6.0, 7.0])
    G = np.vstack([G_ub, -np.eye(4)])
    h = np.concatenate([h_ub, np.zeros(4)])
    return c, A, b, G, h, G_ub, h_ub


def test_lp_matches_linprog():
    c, A, b, G, h, G_ub, h_ub = lp_data()
    reference = scipy.optimize.linprog(c, A_ub=G_ub, b_ub=h_ub, A_eq=A, b_eq=b,
                                       bounds=[(0, None)] * 4, method="highs")
    assert reference.status == 0
    result = qshape.solve(c, A, b, G, h, {"l": 7})
    assert result.status == "optimal"
    assert result.objective_primal == pytest.approx(reference.fun, rel=1e-7, abs=1e-7)
    assert np.allclose(result.x, reference.x, atol=1e-6)
    # KKT: c + A'y + G'z = 0 with z >= 0, s = h - G x.
    assert np.allclose(c + A.T @ result.y + G.T @ result.z, 0.0, atol=1e-7)
    assert np.allclose(result.s, h - G @ result.x, atol=1e-9)
    assert result.dimacs_errors.shape == (6,)


def test_second_order_cone_closed_form():
    # min c'x s.t. ||x|| <= 1: x = -c/||c||, optimum -||c||.  s = (1, x) = h - G x.
    c = np.array([1.0, -2.0, 2.0])
    G = np.vstack([np.zeros(3), -np.eye(3)])
    h = np.array([1.0, 0.0, 0.0, 0.0])
    result = qshape.solve(c, None, None, G, h, {"q": [4]})
    assert result.status == "optimal"
    assert result.objective_primal == pytest.approx(-3.0, abs=1e-7)
    assert np.allclose(result.x, -c / 3.0, atol=1e-6)


def svec(S):
    """Lower triangle column by column, off-diagonal entries times sqrt(2) (solve's docstring)."""
    n = S.shape[0]
    return np.array([S[i, j] * (1.0 if i == j else math.sqrt(2.0))
                     for j in range(n) for i in range(j, n)])


def test_psd_cone_smallest_eigenvalue():
    # max t s.t. M - t I >= 0 has the optimum t = lambda_min(M); as min -t, h = svec(M),
    # G = svec(I) (one column), so h - G t = svec(M - t I).  A non-symmetric-looking M
    # (distinct off-diagonal entries) makes a wrong triangle or column order show.
    M = np.array([[4.0, 1.0, -2.0], [1.0, 3.0, 0.5], [-2.0, 0.5, 5.0]])
    h = svec(M)
    G = svec(np.eye(3)).reshape(-1, 1)
    result = qshape.solve(np.array([-1.0]), None, None, G, h, {"s": [3]})
    assert result.status == "optimal"
    assert result.x[0] == pytest.approx(np.linalg.eigvalsh(M)[0], abs=1e-7)


def test_mixed_cones_dense_and_every_sparse_format_agree():
    c, A, b, G, h, _, _ = lp_data()
    # Add a second-order cone ||x[:2]|| <= 3 below the LP rows.
    G_soc = np.vstack([np.zeros(4), -np.eye(4)[:2]])
    G = np.vstack([G, G_soc])
    h = np.concatenate([h, [3.0, 0.0, 0.0]])
    cones = {"l": 7, "q": [3]}
    dense = qshape.solve(c, A, b, G, h, cones)
    assert dense.status == "optimal"
    for convert in (sp.csr_matrix, sp.csc_matrix, sp.coo_matrix, sp.lil_matrix, sp.csr_array):
        sparse = qshape.solve(c, convert(A), b, convert(G), h, cones)
        assert sparse.status == "optimal"
        assert np.array_equal(sparse.x, dense.x)
        assert sparse.objective_primal == dense.objective_primal
    # Explicit zeros and duplicates (summed, as scipy does) give the same matrix.
    coo = sp.coo_matrix(G)
    rows = np.concatenate([coo.row, [0, 0]])
    cols = np.concatenate([coo.col, [3, 3]])
    vals = np.concatenate([coo.data - np.where((coo.row == 0) & (coo.col == 3), 0.25, 0.0),
                           [0.25, 0.0]])
    dup = sp.coo_matrix((vals, (rows, cols)), shape=G.shape)
    assert np.array_equal(qshape.solve(c, A, b, dup, h, cones).x, dense.x)


def test_options_by_name():
    c, A, b, G, h, _, _ = lp_data()
    limited = qshape.solve(c, A, b, G, h, {"l": 7}, max_iterations=1)
    assert limited.status in ("max_iterations", "almost_optimal")
    assert limited.iterations <= 1
    tight = qshape.solve(c, A, b, G, h, {"l": 7}, backend="sparse_ldl", equilibrate=False,
                         tolerances={"gap_abs": 1e-10, "gap_rel": 1e-10}, time_limit_s=math.inf)
    assert tight.status == "optimal"
    assert tight.backend != ""
    assert set(tight.timings) >= {"setup_s", "factor_s", "kkt_solve_s"}


def test_memory_limit_refuses_before_building():
    # One PSD block of order 30: the sparse KKT matrix holds a dense 465 x 465 block (svec size
    # 465, about 8 MB in the estimate), the Schur route a 1 x 1 matrix.
    n = 30
    G = np.zeros((n * (n + 1) // 2, 1))
    k = 0
    for j in range(n):  # svec: lower triangle column by column, diagonal first in each column
        G[k, 0] = -1.0
        k += n - j
    h = np.zeros(n * (n + 1) // 2)
    c = np.array([1.0])
    with pytest.raises(ValueError, match="memory limit of 4 MiB"):
        qshape.solve(c, None, None, G, h, {"s": [n]}, backend="sparse_ldl", memory_limit_mib=4)
    # min t s.t. t I >= 0: the Schur backend fits the same limit (optimum t = 0).
    result = qshape.solve(c, None, None, G, h, {"s": [n]}, backend="schur", memory_limit_mib=4)
    assert result.status in ("optimal", "almost_optimal")
    assert abs(result.x[0]) < 1e-6
    with pytest.raises(ValueError, match="memory_limit_mib"):
        qshape.solve(c, None, None, G, h, {"s": [n]}, memory_limit_mib=-1)


def test_concurrent_solves_from_threads():
    # solve releases the GIL; the engine shares nothing between calls, so threads agree.
    from concurrent.futures import ThreadPoolExecutor
    c, A, b, G, h, _, _ = lp_data()
    serial = qshape.solve(c, A, b, G, h, {"l": 7})
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda _: qshape.solve(c, A, b, G, h, {"l": 7}), range(6)))
    assert all(np.array_equal(r.x, serial.x) for r in results)


def test_psd_direction_option_and_result():
    # min t s.t. t I - J >= 0 (J the all-ones matrix of order 4): the optimum is
    # lambda_max(J) = 4, computed here by numpy, under each direction the Schur backend takes.
    n = 4
    rows = n * (n + 1) // 2
    G = np.zeros((rows, 1))
    h = np.zeros(rows)
    k = 0
    for j in range(n):  # svec: lower triangle column by column, off-diagonal entries times sqrt2
        for i in range(j, n):
            if i == j:
                G[k, 0] = -1.0
                h[k] = -1.0
            else:
                h[k] = -np.sqrt(2.0)
            k += 1
    expected = np.linalg.eigvalsh(np.ones((n, n))).max()
    c = np.array([1.0])
    for direction in ("nt", "hkm-dual", "auto"):
        result = qshape.solve(c, None, None, G, h, {"s": [n]}, backend="schur",
                              psd_direction=direction)
        assert result.status == "optimal"
        assert abs(result.objective_primal - expected) < 1e-6
        assert result.psd_direction == ("hkm-dual" if direction == "hkm-dual" else "nt")
    with pytest.raises(ValueError, match="psd_direction"):
        qshape.solve(c, None, None, G, h, {"s": [n]}, psd_direction="sideways")
    with pytest.raises(ValueError, match="psd_direction"):
        qshape.solve(c, None, None, G, h, {"s": [n]}, backend="dense", psd_direction="hkm-dual")
