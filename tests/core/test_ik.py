"""Analytic inverse kinematics: every branch FK-verified, the book's examples 2.26–2.29."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robocalc.core.ik import SOLVERS, solve_ik, solve_ik_batch, solve_ik_report
from robocalc.core.ik.wrist import solve_spherical_wrist
from robocalc.robots import list_robots, load_robot
from robocalc.errors import InputError, NoSolutionError, NotARotationError

D = np.radians


def wrapped(a, b, robot):
    d = np.asarray(a, float) - np.asarray(b, float)
    rev = np.array([j.revolute for j in robot.joints])
    d = np.where(rev, (d + np.pi) % (2 * np.pi) - np.pi, d)
    return np.all(np.abs(d) < 1e-7)


def fk_err(robot, q, T):
    return float(np.max(np.abs(robot.fk(np.asarray(q)) - T)))


def as_deg(robot, q):
    return [round(math.degrees(v), 3) if j.revolute else round(float(v), 4)
            for v, j in zip(q, robot.joints)]


# ------------------------------------------------------------ the book's examples

def test_example_2_26_rp_atan2_quadrant():
    r = load_robot("planar-rp")
    sols = solve_ik(r, np.array([-3.0, 4.0]))
    assert len(sols) == 1                        # d ≥ 0 by the declared limits
    assert math.degrees(sols[0].values[0]) == pytest.approx(126.8699, abs=1e-4)
    assert sols[0].values[1] == pytest.approx(5.0)


def test_example_2_27_four_branches():
    r = load_robot("spatial-3r")
    p = r.fk(D([30, 20, 50]))[:3, 3]
    sols = solve_ik(r, p)
    got = sorted(tuple(np.round(as_deg(r, s.values), 2)) for s in sols)
    want = sorted([(30.0, 20.0, 50.0), (30.0, 62.38, -50.0), (-150.0, 117.62, 50.0), (-150.0, 160.0, -50.0)])
    assert got == want
    assert "book" in str(sols[0].label)


def test_example_2_28_stanford_all_branches():
    r = load_robot("stanford")
    q = np.array([D(30), D(60), 0.8, D(40), D(50), D(20)])
    T = r.fk(q)
    sols = solve_ik(r, T)
    for s in sols:
        assert fk_err(r, s.values, T) < 1e-9
    pos = sorted(tuple(np.round(as_deg(r, s.values), 1)) for s in sols if s.values[2] > 0)
    assert pos == sorted([(30.0, 60.0, 0.8, 40.0, 50.0, 20.0), (30.0, 60.0, 0.8, -140.0, -50.0, -160.0),
                          (-117.8, -60.0, 0.8, 176.8, 40.8, 57.3),
                          (-117.8, -60.0, 0.8, -3.2, -40.8, -122.7)])
    lim = r.joints[2].limits
    assert len(sols) == (8 if lim is None or lim[0] < 0 else 4)


def test_example_2_29_paul_branches():
    r = load_robot("simple-6r")
    T = r.fk(D([30, 40, -50, 20, 60, 10]))
    sols = solve_ik(r, T)
    got = sorted(tuple(np.round(as_deg(r, s.values), 2)) for s in sols)
    assert got == sorted([(30.0, -4.07, 50.0, -35.93, 60.0, 10.0), (30.0, 40.0, -50.0, 20.0, 60.0, 10.0),
                          (-150.0, 140.0, 50.0, -20.0, 120.0, -170.0),
                          (-150.0, -175.93, -50.0, 35.93, 120.0, -170.0)])


def test_paul_has_eight_branches_for_some_pose():
    r = load_robot("simple-6r")
    T = r.fk(D([20, 10, 100, -80, 50, 10]))
    sols = solve_ik(r, T)
    assert len(sols) == 8
    assert all(fk_err(r, s.values, T) < 1e-9 for s in sols)


def test_puma_eight_branches_without_limits():
    r = load_robot("puma560")
    for j in r.joints:
        j.limits = None
    T = r.fk(D([10, 20, 30, 40, 50, 60]))
    sols = solve_ik(r, T)
    assert len(sols) == 8
    labels = {str(s.label) for s in sols}
    assert any("left arm" in x for x in labels) and any("elbow up" in x for x in labels)
    assert any("wrist flipped" in x for x in labels)


def test_puma_joint_limits_honoured():
    r = load_robot("puma560")
    T = r.fk(D([10, 20, 30, 40, 50, 60]))
    rep = solve_ik_report(r, T)
    for s in rep.solutions:
        assert r.out_of_limits(s.values) == []
    assert any("joint limits" in str(n) for n in rep.notes)


# ------------------------------------------------------------ singular, unreachable, invalid

@pytest.mark.parametrize("name,q", [
    ("stanford", [D(30), D(60), 0.8, D(40), 0.0, D(20)]),
    ("puma560", D([10, 20, 30, 40, 0, 60])),
])
def test_wrist_singularity_reports_family(name, q):
    r = load_robot(name)
    T = r.fk(np.asarray(q))
    sols = solve_ik(r, T)
    fam = [s for s in sols if s.family]
    assert fam and all(s.free == (3,) for s in fam)
    assert "θ4 + θ6" in str(fam[0].family)
    assert all(fk_err(r, s.values, T) < 1e-9 for s in sols)


def test_spherical_wrist_180_difference_family():
    from robocalc.core.transforms import rot3

    def rz3(t):
        return rot3("z", t)

    R = rz3(0.3) @ np.diag([-1.0, 1.0, -1.0]) @ rz3(0.1)
    sols = solve_spherical_wrist(R)
    assert len(sols) == 1 and "θ4 − θ6" in str(sols[0].family)
    assert sols[0].meta["value"] == pytest.approx(0.2)
    two = solve_spherical_wrist(rz3(0.3) @ np.array([[math.cos(1), 0, math.sin(1)], [0, 1, 0],
                                                      [-math.sin(1), 0, math.cos(1)]]) @ rz3(0.1))
    assert len(two) == 2 and two[0].values == pytest.approx([0.3, 1.0, 0.1])


def test_unreachable_is_no_solution_with_reason():
    r = load_robot("planar-2r")
    with pytest.raises(NoSolutionError, match="beyond the reach 2"):
        solve_ik(r, np.array([3.0, 0.5]))
    with pytest.raises(NoSolutionError):
        solve_ik(load_robot("puma560"), np.array([[1, 0, 0, 3.0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]))


def test_not_rigid_target():
    T = np.eye(4)
    T[0, 1] = 0.3
    with pytest.raises(NotARotationError):
        solve_ik(load_robot("stanford"), T)


def test_planar_3r_point_without_heading_is_refused():
    with pytest.raises(InputError):
        solve_ik(load_robot("planar-3r"), np.array([1.0, 0.5]), method="analytic")


def test_planar_3r_with_heading():
    r = load_robot("planar-3r")
    q = D([30, 40, -20])
    sols = solve_ik(r, r.fk(q)[:2, 3], phi=float(np.sum(q)))
    assert len(sols) == 2 and any(wrapped(s.values, q, r) for s in sols)


def test_every_shipped_analytic_robot_is_registered():
    for name in list_robots():
        r = load_robot(name)
        if r.ik_solver:
            assert r.ik_solver in SOLVERS, name


# ------------------------------------------------------------ property: FK -> IK round trip

def _sample(robot, rng):
    q = []
    for j in robot.joints:
        lo, hi = j.limits if j.limits is not None else ((-math.pi, math.pi) if j.revolute else (0.1, 1.0))
        if not j.revolute:
            lo, hi = max(lo, 0.05), min(hi, 1.0)
        q.append(rng.uniform(lo * 0.95 if j.revolute else lo, hi * 0.95 if j.revolute else hi))
    return np.array(q)


ANALYTIC = [n for n in list_robots() if load_robot(n).ik_solver in SOLVERS]


@pytest.mark.parametrize("name", ANALYTIC)
@settings(max_examples=40)
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_roundtrip_every_branch(name, seed):
    r = load_robot(name)
    q = _sample(r, np.random.default_rng(seed))
    T = r.fk(q)
    target = T
    phi = None
    if name in ("planar-3r",):
        target, phi = T[:2, 3], float(np.sum(q))
    sols = solve_ik(r, target, phi=phi)
    assert any(wrapped(s.values, q, r) for s in sols)
    for s in sols:
        Tq = r.fk(s.values)
        if phi is None:
            assert np.max(np.abs(Tq - T)) < 1e-9
        else:
            assert np.max(np.abs(Tq[:2, 3] - T[:2, 3])) < 1e-9
        assert np.all(np.isfinite(s.values))


def test_batch_matches_scalar_and_recovers():
    for name in ("puma560", "simple-6r", "stanford"):
        r = load_robot(name)
        rng = np.random.default_rng(3)
        Q = np.array([_sample(r, rng) for _ in range(200)])
        T = r.fk(Q)
        b = solve_ik_batch(r, T)
        assert b.q.shape == (200, 8, r.n) and b.valid.shape == (200, 8)
        d = b.q - Q[:, None, :]
        rev = np.array([j.revolute for j in r.joints])
        d = np.where(rev, (d + np.pi) % (2 * np.pi) - np.pi, d)
        assert np.all(np.any(np.all(np.abs(d) < 1e-7, axis=2) & b.valid, axis=1))
        assert np.all(b.residual[b.valid] < 1e-9)
        for i in range(3):
            assert b.valid[i].sum() == len(solve_ik(r, T[i]))


# ------------------------------------------------------------ edge cases: near-singular, boundary, axis

@pytest.mark.parametrize("name,q", [
    ("puma560", D([10, 20, 30, 40, 1e-7, 60])),          # wrist nearly singular: θ4 + θ6 from the sum
    ("stanford", [D(30), D(60), 0.8, D(40), 1e-8, D(20)]),
    ("spatial-3r", D([30, 90, 0])),                       # stretched arm on the base axis
    ("spatial-3r", D([30, 20, 0])),                       # stretched arm (acos at 1)
    ("planar-2r", D([30, 180])),                          # folded onto the shoulder
    ("cylindrical", [0.3, 0.2, 0.0]),                     # on the axis: θ1 from the orientation
    ("simple-6r", D([30, 40, 0, 20, 60, 10])),            # elbow straight
])
def test_edge_poses_recover_the_joints(name, q):
    r = load_robot(name)
    q = np.asarray(q, dtype=float)
    T = r.fk(q)
    sols = solve_ik(r, T)
    assert any(wrapped(s.values, q, r) for s in sols)
    assert all(fk_err(r, s.values, T) < 1e-9 for s in sols)


def test_stanford_wrist_at_shoulder_is_a_theta2_family():
    r = load_robot("stanford")
    T = r.fk(np.array([D(30), D(60), 0.0, D(40), D(50), D(20)]))
    sols = solve_ik(r, T)
    assert sols and all(s.family and 1 in s.free for s in sols)
    assert all(fk_err(r, s.values, T) < 1e-9 for s in sols)


def test_point_on_axis_is_a_theta1_family():
    r = load_robot("spatial-3r")
    sols = solve_ik(r, np.array([0.0, 0.0, 2.0]))
    assert sols and all(s.free == (0,) for s in sols)
