"""FK of the shipped D-H tables checked against an independent library (modern_robotics).

modern_robotics (Lynch & Park) has no D-H: it composes rigid motions as matrix exponentials
and does forward kinematics as a product of exponentials of screw axes. Two checks:

1. each A_i rebuilt from four exponentials exp([ẑ]θ)·exp([v_z]d)·exp([v_x]a)·exp([x̂]α) (2.189);
2. product-of-exponentials FK, FKinSpace(M, S, q), with screw axes S read from the zero
   configuration: a different algorithm from the D-H chain, so it tests how q enters.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

mr = pytest.importorskip("modern_robotics", reason="peer check needs the test extra: pip install modern_robotics")

from robocalc.robots import DATA_DIR, list_robots, load_robot  # noqa: E402
from reference import random_q as _random_q, robot_rows  # noqa: E402


def _exp(w, v, t):
    return mr.MatrixExp6(mr.VecTose3(np.r_[w, v] * t))


def rz(t):
    return _exp([0, 0, 1], [0, 0, 0], t)


def rx(t):
    return _exp([1, 0, 0], [0, 0, 0], t)


def tz(d):
    return _exp([0, 0, 0], [0, 0, 1], d)


def tx(a):
    return _exp([0, 0, 0], [1, 0, 0], a)


def _rows(name):
    return robot_rows(DATA_DIR / f"{name}.toml")


def peer_dh_fk(name, q):
    T = np.eye(4)
    for (kind, th, d, a, al), qi in zip(_rows(name), q):
        th, d = (th + qi, d) if kind == "R" else (th, d + qi)
        T = T @ rz(th) @ tz(d) @ tx(a) @ rx(al)
    return T


def peer_poe_fk(name, q):
    """Screw axes from the zero configuration: joint i moves about/along z_{i-1} through O_{i-1}."""
    T = np.eye(4)
    screws = []
    for kind, th, d, a, al in _rows(name):
        w, p = T[:3, 2], T[:3, 3]
        screws.append(np.r_[w, -np.cross(w, p)] if kind == "R" else np.r_[0, 0, 0, w])
        T = T @ rz(th) @ tz(d) @ tx(a) @ rx(al)
    return mr.FKinSpace(T, np.array(screws).T, np.asarray(q, dtype=float))


@pytest.mark.parametrize("name", list_robots())
def test_fk_matches_peer(name):
    r = load_robot(name)
    assert r.base is None and r.tool is None  # the shipped arms; the peer chain has neither
    rng = np.random.default_rng(2024)
    Q = np.array([_random_q(r, rng) for _ in range(25)])
    batch = r.fk(Q)
    for k, q in enumerate(Q):
        np.testing.assert_allclose(batch[k], peer_dh_fk(name, q), atol=1e-10)
        np.testing.assert_allclose(batch[k], peer_poe_fk(name, q), atol=1e-10)


def test_stanford_example_2_25_with_peer():
    q = [math.radians(30), math.radians(60), 0.8, math.radians(40), math.radians(50), math.radians(20)]
    T = peer_poe_fk("stanford", q)
    assert T[1, 1] == pytest.approx(0.4214, abs=1e-4)  # o_y, printed wrongly in (2.204)
    np.testing.assert_allclose(load_robot("stanford").fk(q), T, atol=1e-12)
