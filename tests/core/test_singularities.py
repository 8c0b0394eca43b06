"""The singular families of §3.11 found by robocalc.core.singularities make J rank-deficient, and
random configurations off them are of full rank (planar 2R, 3R, SCARA, Stanford, Puma, simple-6r)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy

from robocalc.core.jacobian import jacobian, jacobian_measures
from robocalc.core.singularities import singularity_at, symbolic_singularities, task_rows
from robocalc.robots import load_robot

CASES = [("planar-2r", ["dx", "dy"]), ("planar-3r", None), ("scara", None), ("stanford", None),
         ("puma560", None)]


def _num(robot, v):
    return float(v.xreplace({sympy.Symbol(k, real=True): x for k, x in robot.params.items()}))


def _check(name, rows, rng):
    robot = load_robot(name)
    s = symbolic_singularities(robot, rows=rows, params={})
    full = s.full_rank
    fams = [f for f in s.families if f.kind in ("joint", "surface")]
    assert fams, name
    for f in fams:
        assert f.rank is not None and f.rank < full, (name, f.factor)
        if f.kind != "joint":
            continue
        for v in f.values:
            for _ in range(3):
                q = rng.uniform(-np.pi, np.pi, robot.n)
                q[[i for i, j in enumerate(robot.joints) if not j.revolute]] = rng.uniform(0.3, 1.0)
                q[f.joint] = _num(robot, v)
                assert jacobian_measures(jacobian(robot, q)[s.rows]).rank < full, (name, f.factor, v)
    # off the families: full rank (random configurations almost surely miss them)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, robot.n)
        q[[i for i, j in enumerate(robot.joints) if not j.revolute]] = rng.uniform(0.3, 1.0)
        assert jacobian_measures(jacobian(robot, q)[s.rows]).rank == full, (name, q)
    return s


@pytest.mark.parametrize("name,rows", CASES)
def test_families_are_singular_and_the_rest_full_rank(name, rows):
    _check(name, rows, np.random.default_rng(7))


def test_known_determinants():
    s = symbolic_singularities(load_robot("planar-2r"), rows=["dx", "dy"], params={})
    l1, l2, t2 = sympy.symbols("l1 l2 θ2", real=True)
    assert sympy.simplify(s.det - l1 * l2 * sympy.sin(t2)) == 0          # Example 3.17
    (fam,) = [f for f in s.families if f.kind == "joint"]
    assert fam.joint == 1 and fam.values == [0, sympy.pi] and fam.rank == 1
    st = symbolic_singularities(load_robot("stanford"), params={})
    assert st.block and {str(f.factor) for f in st.families} == {"sin(θ2)", "sin(θ5)", "d3"}
    assert [f.power for f in st.families if str(f.factor) == "d3"] == [2]
    puma = symbolic_singularities(load_robot("puma560"), params={})
    kinds = sorted(f.kind for f in puma.families)
    assert kinds == ["joint", "joint", "parameter", "surface"]        # wrist S5, elbow, shoulder surface


def test_simple_6r_det_by_laplace():
    s = _check("simple-6r", None, np.random.default_rng(3))
    a2, a3, a4 = sympy.symbols("a2 a3 a4", real=True)
    t = sympy.symbols("θ1:7", real=True)
    expect = a2 * a3 * sympy.sin(t[2]) * sympy.sin(t[4]) * (a2 * sympy.cos(t[1]) + a3 * sympy.cos(t[1] + t[2])
                                                              + a4 * sympy.cos(t[1] + t[2] + t[3]))
    assert sympy.simplify(sympy.expand_trig(s.det - expect)) == 0


def test_non_square_rows_use_the_minors():
    # all three non-zero rows of the 2R (dx dy δz): the minors l1l2S2, −l1S1, l1C1 never vanish together
    s = symbolic_singularities(load_robot("planar-2r"), params={})
    assert s.rows == [0, 1, 5] and s.form == "det(JᵀJ)"
    assert not [f for f in s.families if f.kind in ("joint", "surface")]
    assert [n.code for n in s.notes] == ["singular.never"]


def test_numeric_null_direction():
    robot = load_robot("planar-2r")
    a = singularity_at(robot, np.radians([30, 0]), rows=["dx", "dy"])
    assert a.measures.rank == 1 and a.null.shape == (1, 2)
    J = jacobian(robot, np.radians([30, 0]))[:2]
    np.testing.assert_allclose(J @ a.null[0], 0, atol=1e-12)
    assert np.linalg.norm(a.null[0]) == pytest.approx(1)
    near = singularity_at(robot, np.radians([30, 0.05]), rows=["dx", "dy"])
    assert near.measures.rank == 2 and near.weakest is not None and near.null.shape == (0, 2)
    assert [n.code for n in near.notes] == ["jacobian.near_singular"]
    far = singularity_at(robot, np.radians([30, 90]), rows=["dx", "dy"])
    assert far.weakest is None and not far.notes


def test_task_rows_drop_the_zero_rows():
    assert task_rows(load_robot("planar-2r")) == [0, 1, 5]
    assert task_rows(load_robot("scara")) == [0, 1, 2, 5]
    assert task_rows(load_robot("puma560")) == list(range(6))


def test_numeric_path_does_not_import_sympy():
    import subprocess
    import sys

    code = ("import sys\nfrom robocalc.cli import main\n"
            "rc = main(['singularities', 'puma560', '--at', '10,20,30,40,0,60'])\n"
            "print(rc, 'sympy' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "0 False"



@pytest.mark.parametrize("name", ["simple-6r", "puma560", "stanford"])
def test_frame_jacobian_has_the_det_of_J0_in_every_frame(name):
    # det(blockdiag(R, R)·[[I, [r]×], [0, I]]) = 1: the frame-{k} Jacobian keeps det J0 (§3.11)
    from robocalc.core.singularities import frame_jacobian
    from robocalc.core.symbolic import joint_symbols

    robot = load_robot(name)
    rng = np.random.default_rng(11)
    qs = joint_symbols(robot)
    for k in (0, 3, 6):
        f = sympy.lambdify(qs, frame_jacobian(robot, k, params=robot.params), "numpy")
        for _ in range(3):
            q = rng.uniform(-np.pi, np.pi, 6)
            q[[i for i, j in enumerate(robot.joints) if not j.revolute]] = rng.uniform(0.3, 1.0)
            d = np.linalg.det(np.array(f(*q), dtype=float))
            assert d == pytest.approx(np.linalg.det(jacobian(robot, q)), abs=1e-9)
            assert abs(d) > 1e-6                      # not trivially 0 = 0
