"""Dynamics from D-H (§4.4, issue 11): route B (Uicker–Paul D-terms) against recursive Newton–Euler,
both against modern_robotics (an independent implementation: product of exponentials, spatial
inertias), the U_ijk zero rules against finite differences, the pseudo-inertia (4.87), and the
energy of the simulated free arm."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from robocalc.core import dynamics as dyn
from robocalc.core import newton_euler as ne
from robocalc.core.robot import Joint, LinkInertia, Robot
from robocalc.core.simulate import simulate
from robocalc.robots import load_robot


def _random_links(rng, n):
    links = []
    for _ in range(n):
        A = rng.normal(size=(3, 3))
        I = A @ A.T + 0.05 * np.eye(3)                 # a positive definite centroidal tensor
        links.append(LinkInertia(mass=float(rng.uniform(0.5, 3)), com=tuple(rng.normal(size=3) * 0.2),
                                 inertia=(I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[1, 2], I[0, 2])))
    return links


def _random_arm(rng, types: str, motors: bool = False) -> Robot:
    joints = []
    for t in types:
        a, d, al = float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-math.pi, math.pi))
        if t == "R":
            joints.append(Joint("R", 0.0, d, a, al, offset=float(rng.uniform(-1, 1))))
        else:
            joints.append(Joint("P", float(rng.uniform(-1, 1)), 0.0, a, al, offset=float(rng.uniform(0, 1))))
    links = _random_links(rng, len(types))
    if motors:
        links = [dataclasses.replace(k, motor_inertia=0.01 * (i + 1), gear_ratio=3.0) for i, k in enumerate(links)]
    return Robot(name="random", joints=joints, links=links, gravity=tuple(rng.normal(size=3) * 5))


# ---------------------------------------------------------------- modern_robotics

def _mr_model(robot: Robot):
    """Mlist, Glist, Slist of modern_robotics from the D-H table and the inertial data."""
    data = dyn.inertial(robot)
    mats = robot.link_transforms(np.zeros(robot.n))
    T = np.eye(4)
    frames, S = [], []
    for i, (A, j) in enumerate(zip(mats, robot.joints)):
        z, p = T[:3, 2], T[:3, 3]          # joint i turns about / slides along z_{i-1} through O_{i-1}
        S.append(np.r_[z, -np.cross(z, p)] if j.revolute else np.r_[np.zeros(3), z])
        T = T @ A
        C = T.copy()
        C[:3, 3] = T[:3, :3] @ data.com[i] + T[:3, 3]     # the CoM frame, axes of link frame i
        frames.append(C)
    Mlist, prev = [], np.eye(4)
    for C in frames:
        Mlist.append(np.linalg.inv(prev) @ C)
        prev = C
    Mlist.append(np.eye(4))
    Glist = [np.block([[data.Ic[i], np.zeros((3, 3))], [np.zeros((3, 3)), data.m[i] * np.eye(3)]])
             for i in range(robot.n)]
    return Mlist, Glist, np.array(S).T, data.g


@pytest.mark.parametrize("which", ["puma560", "random-3r", "random-rpr"])
def test_newton_euler_and_route_b_equal_modern_robotics(which):
    mr = pytest.importorskip("modern_robotics")
    rng = np.random.default_rng(11)
    robot = load_robot("puma560") if which == "puma560" else _random_arm(rng, "RRR" if which == "random-3r" else "RPR")
    Mlist, Glist, Slist, g = _mr_model(robot)
    Q = rng.uniform(-1.5, 1.5, (8, robot.n))
    DQ, DDQ = rng.normal(size=(2, 8, robot.n))
    tau = ne.rne(robot, Q, DQ, DDQ, motors=False)
    M = ne.mass_matrix(robot, Q, motors=False)
    for s in range(8):
        ref_tau = mr.InverseDynamics(Q[s], DQ[s], DDQ[s], g, np.zeros(6), Mlist, Glist, Slist)
        ref_M = mr.MassMatrix(Q[s], Mlist, Glist, Slist)
        scale = max(1.0, np.abs(ref_M).max())
        np.testing.assert_allclose(tau[s], ref_tau, atol=1e-9 * scale, rtol=0)
        np.testing.assert_allclose(M[s], ref_M, atol=1e-9 * scale, rtol=0)
        terms = dyn.numeric_d_terms(robot, Q[s])
        np.testing.assert_allclose(terms.torque(DQ[s], DDQ[s]) - terms.motor * DDQ[s], ref_tau, atol=1e-9 * scale, rtol=0)
        np.testing.assert_allclose(ne.gravity_torque(robot, Q[s]),
                                   mr.GravityForces(Q[s], g, Mlist, Glist, Slist), atol=1e-9 * scale, rtol=0)


def test_puma_gravity_and_actuators_are_the_toolbox_values():
    puma = load_robot("puma560")
    data = dyn.inertial(puma)
    assert list(data.m) == [0, 17.4, 4.8, 0.82, 0.34, 0.09]
    np.testing.assert_allclose(data.motor, [200e-6 * 62.6111**2, 200e-6 * 107.815**2, 200e-6 * 53.7063**2,
                                            33e-6 * 76.0364**2, 33e-6 * 71.923**2, 33e-6 * 76.686**2])
    np.testing.assert_allclose(data.g, [0, 0, -9.81])
    # the actuators add G²·J_m·q̈ on the diagonal only (4.115)
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(ne.mass_matrix(puma, q) - ne.mass_matrix(puma, q, motors=False), np.diag(data.motor),
                               atol=1e-14)


# ---------------------------------------------------------------- the two routes, batches

@pytest.mark.parametrize("types", ["RR", "RRR", "RPR", "PRP", "RRPR", "RRRRRR", "PPP"])
def test_route_b_equals_newton_euler_on_random_arms(types):
    rng = np.random.default_rng(len(types) * 7 + types.count("P"))
    robot = _random_arm(rng, types, motors=True)
    for _ in range(5):
        q, dq, ddq = rng.normal(size=(3, robot.n))
        terms = dyn.numeric_d_terms(robot, q)
        scale = max(1.0, np.abs(terms.M).max())
        np.testing.assert_allclose(terms.torque(dq, ddq), ne.rne(robot, q, dq, ddq), atol=1e-9 * scale, rtol=0)
        np.testing.assert_allclose(terms.M, ne.mass_matrix(robot, q), atol=1e-9 * scale, rtol=0)
        np.testing.assert_allclose(terms.Dg, ne.gravity_torque(robot, q), atol=1e-9 * scale, rtol=0)


def test_batch_rows_equal_single_states_and_forward_undoes_inverse():
    rng = np.random.default_rng(3)
    robot = load_robot("puma560")
    Q, DQ, DDQ = rng.normal(size=(3, 50, 6))
    tau = ne.rne(robot, Q, DQ, DDQ)
    for s in (0, 17, 49):
        np.testing.assert_allclose(tau[s], ne.rne(robot, Q[s], DQ[s], DDQ[s]), atol=1e-12, rtol=0)
    np.testing.assert_allclose(ne.forward_dynamics(robot, Q, DQ, tau), DDQ, atol=1e-8, rtol=0)
    M = ne.mass_matrix(robot, Q)
    assert np.all(np.linalg.eigvalsh(M)[:, 0] > 0)
    V = ne.velocity_torque(robot, Q, DQ)
    G = ne.gravity_torque(robot, Q)
    np.testing.assert_allclose(np.einsum("sij,sj->si", M, DDQ) + V + G, tau, atol=1e-9, rtol=0)


def test_velocity_terms_vanish_at_rest_and_are_quadratic():
    # C(q, 0) = 0 (4.150), and V(q, kq̇) = k²V(q, q̇)
    rng = np.random.default_rng(5)
    robot = _random_arm(rng, "RPRR")
    q, dq = rng.normal(size=(2, 4))
    np.testing.assert_allclose(ne.velocity_torque(robot, q, 0 * dq), 0, atol=1e-14)
    np.testing.assert_allclose(ne.velocity_torque(robot, q, 3 * dq), 9 * ne.velocity_torque(robot, q, dq), rtol=1e-10)


# ---------------------------------------------------------------- U_ij, U_ijk and the zero rules

@pytest.mark.parametrize("seed", range(4))
def test_u_matrices_are_the_derivatives_and_the_zero_rules_hold(seed):
    rng = np.random.default_rng(100 + seed)
    types = "".join(rng.choice(["R", "P"], size=4))
    robot = _random_arm(rng, types)
    q = rng.normal(size=4)
    U, U3 = dyn.numeric_u(robot, q)
    h = 1e-6

    def T(qq, i):
        mats = robot.link_transforms(qq)
        out = np.eye(4)
        for A in mats[:i]:
            out = out @ A
        return out

    for i in range(1, 5):
        for j in range(1, 5):
            e = np.eye(4)[j - 1] * h
            fd = (T(q + e, i) - T(q - e, i)) / (2 * h)
            if j > i:
                assert (i, j) not in U and dyn.u_zero(types, i, j) is not None
                np.testing.assert_allclose(fd, 0, atol=1e-9)
                continue
            np.testing.assert_allclose(U[(i, j)], fd, atol=1e-7)
            for k in range(1, 5):
                Up, Um = dyn.numeric_u(robot, q + np.eye(4)[k - 1] * h)[0], dyn.numeric_u(robot, q - np.eye(4)[k - 1] * h)[0]
                fd2 = (Up[(i, j)] - Um[(i, j)]) / (2 * h)
                X = dyn.u3(U3, i, j, k)
                if X is None:
                    assert dyn.u_zero(types, i, j, k) is not None
                    np.testing.assert_allclose(fd2, 0, atol=1e-7)
                else:
                    assert dyn.u_zero(types, i, j, k) is None
                    np.testing.assert_allclose(X, fd2, atol=1e-6)


def test_example_4_6_u434_of_a_scara_is_identically_zero():
    # RRPR: joint 3 prismatic, so U434 = A1A2·Qtrans·A3·Qrot·A4 = 0 for any D-H values
    z = dyn.u_zero("RRPR", 4, 3, 4)
    assert z is not None and z.code == "dynamics.u_zero_prismatic" and z.fields["p"] == 3
    assert dyn.u_zero("RRPR", 4, 3, 1) is None            # U431 = U413 is not zero
    np.testing.assert_array_equal(dyn.Q_TRANS @ dyn.Q_ROT, 0)


# ---------------------------------------------------------------- pseudo-inertia

def test_pseudo_inertia_of_a_rod_is_the_books_4_124():
    m, l = 2.0, 0.7
    J = np.array(dyn.pseudo_inertia(m, [-l / 2, 0, 0], [0, m * l**2 / 12, m * l**2 / 12, 0, 0, 0]))
    ref = np.zeros((4, 4))
    ref[0, 0], ref[0, 3], ref[3, 0], ref[3, 3] = m * l**2 / 3, -m * l / 2, -m * l / 2, m
    np.testing.assert_allclose(J, ref, atol=1e-15)
    # the book's (4.87) input: moments about the frame axes Jxx = ∫(y²+z²)dm = 0, Jyy = Jzz = ml²/3
    J2 = np.array(dyn.pseudo_inertia(m, [-l / 2, 0, 0], [0, m * l**2 / 3, m * l**2 / 3, 0, 0, 0], about="frame"))
    np.testing.assert_allclose(J2, ref, atol=1e-15)


def test_pseudo_inertia_is_the_second_moment_of_point_masses():
    # J = Σ m r rᵀ (4.82): three point masses, their own centroidal tensor and CoM
    rng = np.random.default_rng(8)
    pts, ms = rng.normal(size=(3, 3)), rng.uniform(0.5, 2, 3)
    m = ms.sum()
    c = (ms[:, None] * pts).sum(0) / m
    d = pts - c
    Ic = sum(mi * (di @ di * np.eye(3) - np.outer(di, di)) for mi, di in zip(ms, d))
    J = np.array(dyn.pseudo_inertia(m, list(c), [Ic[0, 0], Ic[1, 1], Ic[2, 2], Ic[0, 1], Ic[1, 2], Ic[0, 2]]))
    r = np.c_[pts, np.ones(3)]
    np.testing.assert_allclose(J, (ms[:, None, None] * r[:, :, None] * r[:, None, :]).sum(0), atol=1e-12)
    # the same body described the book's way: moments about the frame axes, products ∫xy dm
    S = J[:3, :3]
    Jxx, Jyy, Jzz = S[1, 1] + S[2, 2], S[0, 0] + S[2, 2], S[0, 0] + S[1, 1]
    J2 = np.array(dyn.pseudo_inertia(m, list(c), [Jxx, Jyy, Jzz, S[0, 1], S[1, 2], S[0, 2]], about="frame"))
    np.testing.assert_allclose(J2, J, atol=1e-12)


# ---------------------------------------------------------------- symbols

def test_symbolic_route_b_equals_numeric_newton_euler():
    import sympy

    rng = np.random.default_rng(21)
    robot = _random_arm(rng, "RRP", motors=True)
    s = dyn.symbolic_dynamics(robot)
    f = sympy.lambdify([*s.q, *s.dq, *s.ddq], s.tau, "numpy")
    for _ in range(4):
        q, dq, ddq = rng.normal(size=(3, 3))
        np.testing.assert_allclose(f(*q, *dq, *ddq), ne.rne(robot, q, dq, ddq), atol=1e-8)


def test_example_4_7_d_terms_of_the_shipped_2r_at_equal_lengths():
    import sympy

    robot = load_robot("planar-2r")
    s = dyn.symbolic_dynamics(robot)
    l, m1, m2 = sympy.symbols("l m1 m2", real=True)
    q1, q2 = s.q
    sub = {sympy.Symbol("l1", real=True): l, sympy.Symbol("l2", real=True): l}
    C2, S2 = sympy.cos(q2), sympy.sin(q2)
    expected = {  # ch4.md example 4.7, (4.126)
        (0, 0): m1 * l**2 / 3 + 4 * m2 * l**2 / 3 + m2 * l**2 * C2, (0, 1): m2 * l**2 / 3 + m2 * l**2 * C2 / 2,
        (1, 1): m2 * l**2 / 3}
    for (i, j), e in expected.items():
        assert sympy.simplify(s.D[i, j].xreplace(sub) - e) == 0
    D3 = {(0, 0, 0): 0, (0, 0, 1): -m2 * l**2 * S2 / 2, (0, 1, 0): -m2 * l**2 * S2 / 2, (0, 1, 1): -m2 * l**2 * S2 / 2,
          (1, 0, 0): m2 * l**2 * S2 / 2, (1, 0, 1): 0, (1, 1, 0): 0, (1, 1, 1): 0}
    for (i, j, k), e in D3.items():
        assert sympy.simplify(s.D3[i][j][k].xreplace(sub) - e) == 0
    g = sympy.Symbol("g", real=True)
    assert sympy.simplify(s.Dg[0].xreplace(sub) - (m1 * g * l * sympy.cos(q1) / 2 + m2 * g * l * sympy.cos(q1 + q2) / 2
                                                   + m2 * g * l * sympy.cos(q1))) == 0
    assert sympy.simplify(s.Dg[1].xreplace(sub) - m2 * g * l * sympy.cos(q1 + q2) / 2) == 0


def test_symbolic_params_substitute_and_the_prismatic_note_is_given():
    rng = np.random.default_rng(2)
    robot = _random_arm(rng, "RPR")
    s = dyn.symbolic_dynamics(robot)
    assert [n.code for n in s.notes] == ["dynamics.u_zero_prismatic"]       # U323 only (j = 2 < k = 3)
    assert (3, 2, 3) not in s.U3 and (3, 1, 2) in s.U3


# ---------------------------------------------------------------- simulation

def test_free_2r_arm_keeps_its_energy_and_falls():
    robot = load_robot("planar-2r")
    sim = simulate(robot, [0.0, 0.0], [0.0, 0.0], dt=0.005, steps=200)
    assert sim.relative_drift < 1e-6
    assert sim.q[-1, 0] < -0.5                     # it falls under g along −y0
    coarse = simulate(robot, [0.0, 0.0], [0.0, 0.0], dt=0.04, steps=25)
    assert coarse.relative_drift > sim.relative_drift   # RK4's error grows with the step


def test_torque_driven_arm_balances_work_and_energy():
    robot = load_robot("planar-2r")
    G0 = ne.gravity_torque(robot, np.array([0.3, 0.2]))
    sim = simulate(robot, [0.3, 0.2], [0.0, 0.0], G0, dt=0.01, steps=50)
    np.testing.assert_allclose(sim.q[-1], [0.3, 0.2], atol=1e-9)     # held by its gravity torque
    sim2 = simulate(robot, [0.0, 0.0], [0.0, 0.0], [30.0, 5.0], dt=0.005, steps=100)
    assert sim2.relative_drift < 1e-6


def test_missing_inertial_values_and_kinematic_robots_are_errors():
    from robocalc.errors import InputError

    with pytest.raises(InputError) as e:
        dyn.inertial(load_robot("stanford"))
    assert e.value.note.code == "dynamics.no_links"
    bare = dataclasses.replace(load_robot("planar-2r"), params={"l1": 1.0, "l2": 1.0})
    with pytest.raises(InputError) as e:
        dyn.inertial(bare)
    assert e.value.note.code == "dynamics.no_value" and e.value.note.fields["names"] == "g, m1, m2"
