"""Jacobians in other frames (§3.8–3.9), their measures (§3.11), E_R (3.35)–(3.39), the symbolic J0
and the Jacobian of a mapping (§3.2): each against an independent method (finite differences of FK,
of the angle maps, the digest's recomputed numbers)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robocalc.core import analytic_jacobian as aj
from robocalc.core.euler import SEQUENCES, angles_from_matrix, matrix_from_angles
from robocalc.core.jacobian import (change_frame, fk_jacobian, jacobian, jacobian_in, jacobian_measures,
                                    jacobian_tool, row_indices, spatial_from_base)
from robocalc.errors import InputError, SingularError
from robocalc.robots import list_robots, load_robot, robot_from_table
from reference import random_q

D = np.radians
Q6 = D([20, 35, -50, 25, 40, 60])      # the digest's 6R test configuration (ch3.md §7)


def _vee(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def _fd(robot, q, h=1e-6):
    """Per joint: (dT/dq_i) by central differences of FK."""
    out = []
    for i in range(robot.n):
        e = np.zeros(robot.n)
        e[i] = h
        out.append((robot.fk(q + e) - robot.fk(q - e)) / (2 * h))
    return out


def _fd_hand(robot, q):
    """ᵀJ from FK alone: v and ω of the hand, both in hand axes (Rᵀ dp, vee(Rᵀ dR))."""
    T = robot.fk(q)
    R = T[:3, :3]
    cols = [np.concatenate([R.T @ dT[:3, 3], _vee(R.T @ dT[:3, :3])]) for dT in _fd(robot, q)]
    return np.column_stack(cols)


def _fd_spatial(robot, q):
    """The J whose D gives Δ = dT·T⁻¹ (3.54): d = Δ[:3, 3], δ = vee(Δ[:3, :3])."""
    Ti = np.linalg.inv(robot.fk(q))
    cols = []
    for dT in _fd(robot, q):
        Delta = dT @ Ti
        cols.append(np.concatenate([Delta[:3, 3], _vee(Delta[:3, :3])]))
    return np.column_stack(cols)


def _robots():
    rs = [load_robot(n) for n in list_robots()]
    r = robot_from_table("q 0 0 0; q 0.1 0.4 -90; 0 q 0.2 90; q 0.3 0.1 -90", convention="modified")
    rs.append(r)
    s = load_robot("stanford")
    s.base = np.array([[0, -1, 0, 0.5], [1, 0, 0, -0.2], [0, 0, 1, 0.3], [0, 0, 0, 1.0]])
    s.tool = np.array([[1, 0, 0, 0.05], [0, 0, -1, 0.0], [0, 1, 0, 0.12], [0, 0, 0, 1.0]])
    rs.append(s)
    return rs


ROBOTS = _robots()


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda r: f"{r.name}-{r.convention}")
def test_paul_tool_jacobian_is_the_hand_frame_derivative_of_fk(robot):
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = random_q(robot, rng)
        Je = jacobian_tool(robot, q)
        np.testing.assert_allclose(Je, _fd_hand(robot, q), atol=2e-8)
        # (3.111): ⁰J = blockdiag(⁰R_n, ⁰R_n)·ᵀJ, i.e. ᵀJ = blockdiag(Rᵀ, Rᵀ)·J0
        R = robot.fk(q)[:3, :3]
        np.testing.assert_allclose(change_frame(jacobian(robot, q), R.T), Je, atol=1e-12)


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda r: f"{r.name}-{r.convention}")
def test_spatial_jacobian_gives_delta_of_dT(robot):
    rng = np.random.default_rng(12)
    for _ in range(10):
        q = random_q(robot, rng)
        T, Js = jacobian_in(robot, q, "spatial")
        np.testing.assert_allclose(Js, _fd_spatial(robot, q), atol=2e-8)
        np.testing.assert_allclose(Js, spatial_from_base(jacobian(robot, q), T[:3, 3]), atol=1e-14)


def test_batched_frames_match_single():
    r = load_robot("puma560")
    rng = np.random.default_rng(5)
    Q = np.array([random_q(r, rng) for _ in range(4)])
    Je = jacobian_tool(r, Q)
    T, Js = jacobian_in(r, Q, "spatial")
    for k in range(4):
        np.testing.assert_allclose(Je[k], jacobian_tool(r, Q[k]), atol=1e-14)
        np.testing.assert_allclose(Js[k], jacobian_in(r, Q[k], "spatial")[1], atol=1e-14)


def test_6r_numbers_of_the_digest_and_the_misprinted_3_108():
    r = load_robot("simple-6r")
    J0 = jacobian(r, Q6)
    Je = jacobian_tool(r, Q6)
    np.testing.assert_allclose(J0[:, 0], [-0.645507, 1.773515, 0, 0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(Je[:, 0], [0.606578, -1.050624, -1.445783, 0.91938, 0.377203, 0.111619], atol=1e-6)
    assert jacobian_measures(J0).det == pytest.approx(-0.743465, abs=1e-6)
    assert jacobian_measures(Je).det == pytest.approx(-0.743465, abs=1e-6)
    # (3.108) as printed (−n_x p_y − n_y p_x): wrong by up to 3.47 on this arm (ch3.md §7)
    mats = r.link_transforms(Q6)
    printed = Je.copy()
    F = np.eye(4)
    for i in range(5, -1, -1):
        F = mats[i] @ F
        n, p = F[:3, 0], F[:3, 3]
        printed[0, i] = -n[0] * p[1] - n[1] * p[0]
    assert np.abs(printed - Je).max() == pytest.approx(3.470355, abs=1e-5)


def test_unknown_frame_is_an_input_error():
    with pytest.raises(InputError, match="unknown frame 'hand'"):
        jacobian_in(load_robot("rrr"), [0, 0, 0], "hand")


# ---------------------------------------------------------------- measures (§3.11)

def test_measures_planar_2r_det_is_l1_l2_sin_theta2():
    r = load_robot("planar-2r").with_params(l1=0.5, l2=0.3)
    for th2 in (30.0, 100.0, -70.0):
        J = jacobian(r, D([25.0, th2]))[:2]
        m = jacobian_measures(J)
        assert m.det == pytest.approx(0.5 * 0.3 * math.sin(D(th2)), abs=1e-14)
        assert m.manipulability == pytest.approx(abs(m.det), abs=1e-14)
        sv = np.linalg.svd(J, compute_uv=False)
        assert m.condition == pytest.approx(sv[0] / sv[1])
        assert m.rank == 2 and not m.notes


def test_measures_singular_and_near_singular():
    r = load_robot("planar-2r")
    m = jacobian_measures(jacobian(r, D([40.0, 0.0]))[:2])
    assert m.rank == 1 and m.det == 0.0 and m.manipulability == 0.0 and math.isinf(m.condition)
    assert [n.code for n in m.notes] == ["jacobian.singular"]
    m = jacobian_measures(jacobian(r, D([40.0, 0.01]))[:2])
    assert m.rank == 2 and [n.code for n in m.notes] == ["jacobian.near_singular"]
    # a tall J (6×2): w = √det(JᵀJ), the product of its singular values
    J = jacobian(r, D([40.0, 60.0]))
    m = jacobian_measures(J)
    assert m.det is None and m.manipulability_form == "JᵀJ"
    assert m.manipulability == pytest.approx(math.sqrt(np.linalg.det(J.T @ J)))


def test_measures_of_a_jacobian_of_rounding_noise():
    # regression: J = [cos 90°] = [6e-17] had rank 1 and condition 1
    m = jacobian_measures([[math.cos(math.pi / 2)]])
    assert m.rank == 0 and m.singular and m.det == 0.0 and math.isinf(m.condition)


def test_row_names_and_aliases():
    assert row_indices(["dx", "dy", "δz"]) == [0, 1, 5]
    assert row_indices(["rx", "deltay", "wz", "vz"]) == [3, 4, 5, 2]
    with pytest.raises(InputError, match="unknown row 'dq'"):
        row_indices(["dq"])
    with pytest.raises(InputError, match="twice"):
        row_indices(["dx", "vx"])


# ---------------------------------------------------------------- analytic Jacobian (3.35)–(3.39)

@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("axes", ["moving", "fixed"])
def test_rate_matrix_against_finite_differences(seq, axes):
    rng = np.random.default_rng(hash((seq, axes)) % 2**32)
    for _ in range(5):
        a, rates, h = rng.uniform(-1.2, 1.2, 3), rng.uniform(-1, 1, 3), 1e-6
        R = matrix_from_angles(a, seq, axes)
        dR = (matrix_from_angles(a + h * rates, seq, axes) - matrix_from_angles(a - h * rates, seq, axes)) / (2 * h)
        w = _vee(dR @ R.T)
        np.testing.assert_allclose(aj.rate_matrix(a, seq, axes) @ rates, w, atol=1e-8)
        np.testing.assert_allclose(aj.rate_inverse(a, seq, axes) @ w, rates, atol=1e-7)


def test_E_R_of_example_3_4_zxz():
    rng = np.random.default_rng(3)
    for _ in range(5):
        phi, th, psi = rng.uniform(0.2, 2.8, 3)
        S, C = math.sin, math.cos
        book = [[-S(phi) * C(th) / S(th), C(phi) * C(th) / S(th), 1], [C(phi), S(phi), 0],
                [S(phi) / S(th), -C(phi) / S(th), 0]]
        np.testing.assert_allclose(aj.rate_inverse([phi, th, psi], "zxz"), book, atol=1e-12)


@pytest.mark.parametrize("seq,angles", [("zxz", [0.3, 0.0, 0.2]), ("zyz", [0.1, math.pi, 0.4]),
                                        ("rpy", [0.2, math.pi / 2, 0.1]), ("xyz", [0.3, -math.pi / 2, 0.0])])
def test_E_R_singular_case_is_reported_not_divided(seq, angles):
    with pytest.raises(SingularError) as e:
        aj.rate_inverse(angles, seq)
    assert e.value.note.code == "jacobian.rates_singular"


def test_analytic_jacobian_is_the_derivative_of_position_and_angles():
    # J_A = ∂[p; angles(R(q))]/∂q, the angles read back from FK (an independent route)
    r = load_robot("simple-6r")
    for seq in ("zxz", "zyz", "rpy", "xzy"):
        s = aj.sequence(seq)
        T, J = fk_jacobian(r, Q6)
        a = np.asarray(angles_from_matrix(T[:3, :3], s)[0].values)
        JA = aj.analytic_jacobian(J, a, s)
        h = 1e-6
        for i in range(6):
            e = np.zeros(6)
            e[i] = h

            def x(qq):
                Tq = r.fk(qq)
                sols = angles_from_matrix(Tq[:3, :3], s)
                b = min((np.asarray(sl.values) for sl in sols), key=lambda v: np.abs(np.angle(np.exp(1j * (v - a)))).sum())
                return np.concatenate([Tq[:3, 3], a + np.angle(np.exp(1j * (b - a)))])

            np.testing.assert_allclose(JA[:, i], (x(Q6 + e) - x(Q6 - e)) / (2 * h), atol=1e-7)


# ---------------------------------------------------------------- symbolic J0 and mappings

@pytest.mark.parametrize("name", list_robots())
def test_symbolic_jacobian_equals_numeric(name):
    import sympy

    from robocalc.core.symbolic import joint_symbols
    from robocalc.core.symbolic_jacobian import symbolic_jacobian

    r = load_robot(name)
    J = symbolic_jacobian(r, params=r.params)
    rng = np.random.default_rng(4)
    q = random_q(r, rng)
    N = np.array(J.xreplace(dict(zip(joint_symbols(r), map(sympy.Float, q)))).evalf(), dtype=float)
    np.testing.assert_allclose(N, jacobian(r, q), atol=1e-12)


@pytest.mark.parametrize("name", list_robots())
def test_symbolic_paul_tool_jacobian_equals_numeric(name):
    import sympy

    from robocalc.core.symbolic import joint_symbols
    from robocalc.core.symbolic_jacobian import symbolic_jacobian_tool

    r = load_robot(name)
    J = symbolic_jacobian_tool(r, params=r.params)
    q = random_q(r, np.random.default_rng(6))
    N = np.array(J.xreplace(dict(zip(joint_symbols(r), map(sympy.Float, q)))).evalf(), dtype=float)
    np.testing.assert_allclose(N, jacobian_tool(r, q), atol=1e-12)


def test_symbolic_det_of_the_planar_2r_and_block_triangular_6x6():
    import sympy

    from robocalc.core.symbolic_jacobian import symbolic_det, symbolic_jacobian

    J = symbolic_jacobian(load_robot("planar-2r"))
    l1, l2, t2 = sympy.symbols("l1 l2 θ2", real=True)
    assert sympy.simplify(symbolic_det(J[:2, :]) - l1 * l2 * sympy.sin(t2)) == 0
    # the Puma's hand origin is its wrist centre: J is block triangular, det = det J11·det J22
    from robocalc.core.symbolic import joint_symbols

    r = load_robot("puma560")
    d = symbolic_det(symbolic_jacobian(r, params=r.params))
    q = random_q(r, np.random.default_rng(9))
    value = float(d.xreplace(dict(zip(joint_symbols(r), map(sympy.Float, q)))))
    assert value == pytest.approx(np.linalg.det(jacobian(r, q)), abs=1e-12)
    # too large and not block triangular (a4 ≠ 0): None, no minutes-long expansion
    assert symbolic_det(symbolic_jacobian(load_robot("simple-6r"))) is None


def test_mapping_example_3_2_position_jacobian():
    import sympy

    from robocalc.core.mapping import jacobian_of_mapping

    t1, t2, d2, d3 = sympy.symbols("θ1 θ2 d2 d3", real=True)
    qs = [t1, t2, d3] + list(sympy.symbols("θ4 θ5 θ6", real=True))
    S, C = sympy.sin, sympy.cos
    P = [C(t1) * S(t2) * d3 - S(t1) * d2, S(t1) * S(t2) * d3 + C(t1) * d2, C(t2) * d3]
    J = jacobian_of_mapping(P, qs)
    book = sympy.Matrix([[-P[1], C(t1) * C(t2) * d3, C(t1) * S(t2), 0, 0, 0],
                         [P[0], S(t1) * C(t2) * d3, S(t1) * S(t2), 0, 0, 0],
                         [0, -S(t2) * d3, C(t2), 0, 0, 0]])
    assert (J - book).applyfunc(sympy.simplify).is_zero_matrix


@pytest.mark.parametrize("name", list_robots())
def test_tool_and_spatial_frames_match_modern_robotics(name):
    # ᵀJ = JacobianBody and the spatial J = JacobianSpace, each with its (ω, v) blocks swapped
    from test_jacobian import _screws

    mr, S, M = _screws(name)
    B = mr.Adjoint(mr.TransInv(M)) @ S
    r = load_robot(name)
    rng = np.random.default_rng(13)
    for _ in range(5):
        q = random_q(r, rng)
        Jb, Js = mr.JacobianBody(B, q), mr.JacobianSpace(S, q)
        np.testing.assert_allclose(jacobian_tool(r, q), np.r_[Jb[3:], Jb[:3]], atol=1e-10)
        np.testing.assert_allclose(jacobian_in(r, q, "spatial")[1], np.r_[Js[3:], Js[:3]], atol=1e-10)
