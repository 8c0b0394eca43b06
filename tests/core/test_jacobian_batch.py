"""The batched pose and Jacobian of numeric IK (dh.chain_frames, jacobian.fk_jacobian_batch),
batch axis last: the same as dh_matrix / fk_jacobian, configuration by configuration."""

from __future__ import annotations

import numpy as np
import pytest

from robocalc.core.dh import chain_frames, dh_matrix, partial_products
from robocalc.core.jacobian import fk_jacobian, fk_jacobian_batch
from robocalc.robots import list_robots, load_robot, robot_from_table
from reference import random_q


def _check(robot, rng, count=7):
    Q = np.array([random_q(robot, rng) for _ in range(count)])
    T, J = fk_jacobian(robot, Q)
    R, p, Jb = fk_jacobian_batch(robot, Q.T)
    np.testing.assert_allclose(R.transpose(2, 1, 0), T[:, :3, :3], atol=1e-13)
    np.testing.assert_allclose(p.T, T[:, :3, 3], atol=1e-13)
    np.testing.assert_allclose(Jb.transpose(2, 0, 1), J, atol=1e-13)


@pytest.mark.parametrize("name", list_robots())
def test_batch_is_fk_jacobian(name):
    _check(load_robot(name), np.random.default_rng(9))


def test_batch_modified_dh_base_and_tool():
    _check(robot_from_table("q 0 0 0; q 0.1 0.4 -90; 0 q 0.2 90; q 0.3 0.1 -90", convention="modified"),
           np.random.default_rng(1))
    r = load_robot("stanford")
    r.base = np.array([[0, -1, 0, 0.5], [1, 0, 0, -0.2], [0, 0, 1, 0.3], [0, 0, 0, 1.0]])
    r.tool = np.array([[1, 0, 0, 0.05], [0, 0, -1, 0.0], [0, 1, 0, 0.12], [0, 0, 0, 1.0]])
    _check(r, np.random.default_rng(2))


def _assert_frames_are_the_running_products(table, q, types, convention):
    """chain_frames' every frame, for each configuration column of ``q``, against the running
    products of dh_matrix (2.189)."""
    R, p = chain_frames(table, q, types, convention)
    for s in range(q.shape[1]):
        mats = []
        for i, (th, d, a, al) in enumerate(table):
            th, d = (th + q[i, s], d) if types[i] == "R" else (th, d + q[i, s])
            mats.append(dh_matrix(th, d, a, al, convention))
        for i, F in enumerate(partial_products(mats), 1):
            np.testing.assert_allclose(R[i, :, :, s].T, F[:3, :3], atol=1e-14)
            np.testing.assert_allclose(p[i, :, s], F[:3, 3], atol=1e-14)


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_chain_frames_are_the_running_products(convention):
    rng = np.random.default_rng(5)
    table = rng.uniform(-1, 1, (5, 4))
    table[2, 2] = 0.0                        # a = 0 and α = 0 take short cuts
    table[3, 3] = 0.0
    types = "RPRRP"
    q = rng.uniform(-2, 2, (5, 3))
    _assert_frames_are_the_running_products(table, q, types, convention)


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_chain_frames_right_angle_twists(convention):
    # α = ±90°, 0°, 180° write the frame's y and z columns as copies or negations: the same
    # frames as the running products of dh_matrix
    rng = np.random.default_rng(8)
    table = rng.uniform(-1, 1, (5, 4))
    table[:, 3] = np.radians([90, -90, 0, 180, -90])
    types = "RRPRR"
    q = rng.uniform(-2, 2, (5, 4))
    _assert_frames_are_the_running_products(table, q, types, convention)


@pytest.mark.parametrize("name", ["simple-6r", "stanford"])
def test_batch_chain_gives_a_configuration_the_same_numbers_alone_and_in_a_batch(name):
    # issue 9 item 2: numeric IK promises results independent of the batch; BatchChain's dgemm
    # and complex products must round a configuration alike whatever S
    from robocalc.core.jacobian import BatchChain

    robot = load_robot(name)
    Q = np.array([random_q(robot, np.random.default_rng(3)) for _ in range(37)]).T
    chain = BatchChain(robot)
    R, p, J = chain(Q)
    for s in (0, 1, 17, 36):
        Rs, ps, Js = chain(Q[:, s:s + 1])
        # bit-identical with this machine's BLAS; another CPU's dgemm may round the rows of
        # a long product differently in the last bit, so the test allows rounding only
        for a, b in ((Rs[..., 0], R[..., s]), (ps[:, 0], p[:, s]), (Js[..., 0], J[..., s])):
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-13)
    R0, p0, J0 = chain(Q[:, :0])
    assert R0.shape == (3, 3, 0) and p0.shape == (3, 0) and J0.shape == (6, robot.n, 0)
