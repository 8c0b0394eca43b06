"""The geometric Jacobian (core/jacobian.py, §3.7): against finite differences of FK, against
modern_robotics' JacobianSpace/JacobianBody, and against the book's 2R Jacobian (Example 3.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robocalc.core.jacobian import fk_jacobian, jacobian
from robocalc.robots import DATA_DIR, list_robots, load_robot, robot_from_table
from reference import random_q as _random_q, robot_rows


def _fd_jacobian(robot, q, h=1e-6):
    """Central differences of FK: dp/dq_i, and ω_i from dR/dq_i·Rᵀ = [ω_i]×."""
    R = robot.fk(q)[:3, :3]
    J = np.zeros((6, robot.n))
    for i in range(robot.n):
        e = np.zeros(robot.n)
        e[i] = h
        Tp, Tm = robot.fk(q + e), robot.fk(q - e)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T
        J[3:, i] = [W[2, 1], W[0, 2], W[1, 0]]
    return J


def _check_fd(robot, rng, count=20):
    for _ in range(count):
        q = _random_q(robot, rng)
        np.testing.assert_allclose(jacobian(robot, q), _fd_jacobian(robot, q), atol=2e-8)


@pytest.mark.parametrize("name", list_robots())
def test_jacobian_is_the_derivative_of_fk(name):
    _check_fd(load_robot(name), np.random.default_rng(7))


def test_modified_dh_base_and_tool():
    # Craig's convention turns joint i about z_i; base and tool move the hand origin
    r = robot_from_table("q 0 0 0; q 0.1 0.4 -90; 0 q 0.2 90; q 0.3 0.1 -90", convention="modified")
    _check_fd(r, np.random.default_rng(1))
    r = load_robot("stanford")
    r.base = np.array([[0, -1, 0, 0.5], [1, 0, 0, -0.2], [0, 0, 1, 0.3], [0, 0, 0, 1.0]])
    r.tool = np.array([[1, 0, 0, 0.05], [0, 0, -1, 0.0], [0, 1, 0, 0.12], [0, 0, 0, 1.0]])
    _check_fd(r, np.random.default_rng(2))


def test_batch_pose_and_columns():
    r = load_robot("stanford")
    rng = np.random.default_rng(3)
    Q = np.array([_random_q(r, rng) for _ in range(5)])
    T, J = fk_jacobian(r, Q)
    assert T.shape == (5, 4, 4) and J.shape == (5, 6, 6)
    np.testing.assert_allclose(T, r.fk(Q), atol=1e-12)
    for k in range(5):
        Tk, Jk = fk_jacobian(r, Q[k])
        assert Jk.shape == (6, 6)
        np.testing.assert_allclose(Jk, J[k], atol=1e-12)
        np.testing.assert_allclose(Tk, T[k], atol=1e-12)
        # joint 3 slides along z2 = 0R2·k: no rotation, a unit translation (3.97 with ρ = 0)
        assert np.all(J[k, 3:, 2] == 0) and math.isclose(np.linalg.norm(J[k, :3, 2]), 1.0)
        z2 = r.fk(Q[k]) @ np.linalg.inv(r.link_transforms(Q[k])[2] @ r.link_transforms(Q[k])[3]
                                        @ r.link_transforms(Q[k])[4] @ r.link_transforms(Q[k])[5])
        np.testing.assert_allclose(J[k, :3, 2], z2[:3, 2], atol=1e-12)


def test_example_3_1_planar_2r():
    # J = [[−l1S1 − l2S12, −l2S12], [l1C1 + l2C12, l2C12]] (Example 3.1), det = l1·l2·S2
    r = load_robot("planar-2r").with_params(l1=0.7, l2=0.4)
    t1, t2 = 0.3, 1.1
    J = jacobian(r, [t1, t2])
    want = [[-0.7 * math.sin(t1) - 0.4 * math.sin(t1 + t2), -0.4 * math.sin(t1 + t2)],
            [0.7 * math.cos(t1) + 0.4 * math.cos(t1 + t2), 0.4 * math.cos(t1 + t2)]]
    np.testing.assert_allclose(J[:2], want, atol=1e-15)
    np.testing.assert_allclose(J[2:5], 0, atol=1e-15)
    np.testing.assert_allclose(J[5], [1, 1])
    assert np.linalg.det(J[:2]) == pytest.approx(0.7 * 0.4 * math.sin(t2))


def test_wrong_number_of_joint_values():
    from robocalc.errors import InputError

    with pytest.raises(InputError, match="6 joints"):
        jacobian(load_robot("puma560"), [0.0, 0.0])


# ---------------------------------------------------------------- peer: modern_robotics


def _screws(name):
    """Space screw axes (ω, v) and the home pose M from the zero configuration (as test_fk_peer)."""
    mr = pytest.importorskip("modern_robotics")
    T = np.eye(4)
    screws = []
    for kind, th, d, a, al in robot_rows(DATA_DIR / f"{name}.toml"):
        w, p = T[:3, 2], T[:3, 3]
        screws.append(np.r_[w, -np.cross(w, p)] if kind == "R" else np.r_[0, 0, 0, w])
        c, s, ca, sa = math.cos(th), math.sin(th), math.cos(al), math.sin(al)
        T = T @ np.array([[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]])
    return mr, np.array(screws).T, T


@pytest.mark.parametrize("name", list_robots())
def test_jacobian_matches_modern_robotics(name):
    mr, S, M = _screws(name)
    B = mr.Adjoint(mr.TransInv(M)) @ S
    r = load_robot(name)
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = _random_q(r, rng)
        T, J = fk_jacobian(r, q)
        R, p = T[:3, :3], T[:3, 3]
        # space twist (ω_s, v_s): v_s is the velocity of the point at the base origin,
        # so the hand origin moves with v_s + ω_s × p
        Js = mr.JacobianSpace(S, q)
        np.testing.assert_allclose(J[3:], Js[:3], atol=1e-10)
        np.testing.assert_allclose(J[:3], Js[3:] + np.cross(Js[:3].T, p).T, atol=1e-10)
        # body twist (ω_b, v_b) in hand axes: rotate both halves into the base (3.111)
        Jb = mr.JacobianBody(B, q)
        np.testing.assert_allclose(J[3:], R @ Jb[:3], atol=1e-10)
        np.testing.assert_allclose(J[:3], R @ Jb[3:], atol=1e-10)
