"""Bad input to qshape.solve raises ValueError naming the argument, never crashes."""
import math

import numpy as np
import pytest
import scipy.sparse as sp

import qshape

C = np.array([-1.0, -1.0])
G = np.array([[1.0, 2.0], [3.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
H = np.array([4.0, 6.0, 0.0, 0.0])
A = np.array([[1.0, -1.0]])
B = np.array([0.0])


def call(**changes):
    args = dict(c=C, A=A, b=B, G=G, h=H, cones={"l": 4})
    args.update(changes)
    return qshape.solve(args["c"], args["A"], args["b"], args["G"], args["h"], args["cones"],
                        **args.get("options", {}))


def test_valid_problem_solves():
    assert call().status == "optimal"
    assert call(A=None, b=None).status == "optimal"


@pytest.mark.parametrize("changes, name", [
    (dict(G=G[:, :1]), "G"),
    (dict(G=sp.csr_matrix(G[:3])), "G"),
    (dict(h=H[:3]), "cones"),
    (dict(A=np.ones((2, 2))), "A"),
    (dict(A=np.ones((1, 3))), "A"),
    (dict(b=np.ones(2)), "A"),
    (dict(c=C.reshape(2, 1)), "c"),
    (dict(G=G[0]), "G"),
    (dict(A=None), "A"),
    (dict(b=None), "b"),
])
def test_wrong_shapes_name_the_argument(changes, name):
    with pytest.raises(ValueError, match=rf"^{name}\b"):
        call(**changes)


@pytest.mark.parametrize("changes, name", [
    (dict(c=np.array([math.nan, 1.0])), "c"),
    (dict(h=np.array([4.0, math.inf, 0.0, 0.0])), "h"),
    (dict(b=np.array([math.nan])), "b"),
    (dict(A=np.array([[math.nan, 1.0]])), "A"),
    (dict(G=sp.csr_matrix(np.where(G == 3.0, math.nan, G))), "G"),
    (dict(c=np.array([1j, 1.0])), "c"),
    (dict(c=["a", "b"]), "c"),
    (dict(G=None), "G"),
])
def test_non_finite_and_non_numeric_entries_name_the_argument(changes, name):
    with pytest.raises(ValueError, match=rf"^{name}\b"):
        call(**changes)


@pytest.mark.parametrize("cones, text", [
    ({"l": 2, "e": [2]}, "unknown cone kind 'e'"),
    ({"l": 3}, "cones: the cones take 3 rows"),
    ({"l": 2, "q": [3]}, "cones: the cones take more than 4 rows"),
    ({"l": 1, "q": [1]}, "cones: the cones take 2 rows"),
    ({"s": [2**31 - 1] * 8}, "cones: the cones take more than 4 rows"),
    ({"s": [2**40]}, r"cones\['s'\]\[0\]: out of the range"),
    ({"q": [0, 4]}, r"cones\['q'\]\[0\]"),
    ({"l": -1}, r"cones\['l'\]"),
    ({"l": 4.0}, r"cones\['l'\]"),
    ({"s": 2}, r"cones\['s'\]"),
    ([4], "cones"),
])
def test_bad_cones(cones, text):
    with pytest.raises(ValueError, match=text):
        call(cones=cones)


@pytest.mark.parametrize("options, text", [
    ({"max_iteration": 5}, "unknown option 'max_iteration'"),
    ({"max_iterations": 2.5}, "max_iterations"),
    ({"max_iterations": -1}, "options.max_iterations"),
    ({"equilibrate": 1}, "equilibrate"),
    ({"backend": "magic"}, "backend"),
    ({"tolerances": {"gap": 1e-9}}, "tolerances"),
    ({"tolerances": {"gap_abs": -1.0}}, "gap_abs"),
    ({"max_step_fraction": math.nan}, "max_step_fraction"),
    ({"step_fraction_rule": "largest"}, "step_fraction_rule"),
])
def test_bad_options(options, text):
    with pytest.raises(ValueError, match=text):
        call(options=options)
