"""Numeric IK (damped least squares): converged, distinct, limits honoured, clear failure."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robocalc.core.ik import solve_ik, solve_ik_report
from robocalc.core.axis_angle import rotation_vector
from robocalc.core.ik.numeric import solve_numeric
from robocalc.robots import load_robot
from robocalc.errors import NoSolutionError

D = np.radians


def _rand_q(robot, rng):
    out = []
    for j in robot.joints:
        if j.limits is not None:
            lo, hi = j.limits
            out.append(rng.uniform(lo, hi) if j.revolute else rng.uniform(max(lo, 0.05), min(hi, 1.0)))
        else:
            out.append(rng.uniform(-math.pi, math.pi) if j.revolute else rng.uniform(0.1, 1.0))
    return np.array(out)


@pytest.mark.parametrize("name", ["puma560", "simple-6r", "rrr", "stanford"])
@settings(max_examples=8)
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_numeric_reaches_random_poses(name, seed):
    r = load_robot(name)
    T = r.fk(_rand_q(r, np.random.default_rng(seed)))
    sols = solve_ik(r, T, method="numeric", seeds=12)
    assert sols
    for s in sols:
        assert np.max(np.abs(r.fk(s.values) - T)) < 1e-9
        assert r.out_of_limits(s.values) == []
        assert s.meta["method"] == "numeric"


def test_numeric_finds_the_paul_branches():
    r = load_robot("simple-6r")
    T = r.fk(D([30, 40, -50, 20, 60, 10]))
    analytic = solve_ik(r, T)
    numeric = solve_ik(r, T, method="numeric", seeds=32)
    assert len(numeric) == len(analytic) == 4
    for s in numeric:
        assert any(np.allclose((s.values - a.values + np.pi) % (2 * np.pi) - np.pi, 0, atol=1e-7)
                   for a in analytic)


def test_numeric_is_deterministic():
    r = load_robot("puma560")
    T = r.fk(D([10, 20, 30, 40, 50, 60]))
    a = solve_ik(r, T, method="numeric", seeds=8)
    b = solve_ik(r, T, method="numeric", seeds=8)
    assert len(a) == len(b) and all(np.array_equal(x.values, y.values) for x, y in zip(a, b))


def test_numeric_distinct_mod_2pi():
    r = load_robot("rrr")
    T = r.fk(D([30, 45, 60]))
    found = solve_numeric(r, T, n_seeds=24)
    qs = [q for q, _ in found]
    for i in range(len(qs)):
        for k in range(i):
            d = (qs[i] - qs[k] + np.pi) % (2 * np.pi) - np.pi
            assert np.max(np.abs(d)) > 1e-6
    assert all(-math.pi < v <= math.pi for q in qs for v in q)


def test_numeric_unreachable_raises():
    r = load_robot("puma560")
    T = np.eye(4)
    T[:3, 3] = [3.0, 0, 0.5]
    with pytest.raises(NoSolutionError, match="no inverse-kinematics solution found"):
        solve_ik(r, T, method="numeric", seeds=4)


def test_numeric_position_only_point():
    r = load_robot("spatial-3r")
    p = r.fk(D([30, 20, 50]))[:3, 3]
    rep = solve_ik_report(r, p, method="numeric", seeds=24)
    assert 1 <= len(rep.solutions) <= 4
    for s in rep.solutions:
        assert np.max(np.abs(r.fk(s.values)[:3, 3] - p)) < 1e-9


def test_auto_falls_back_to_numeric_for_rrr():
    r = load_robot("rrr")
    rep = solve_ik_report(r, r.fk(D([30, 45, 60])))
    assert rep.method == "numeric"


def test_log_rot_near_pi():
    from robocalc.core.transforms import rot3

    w = rotation_vector(rot3("z", np.array([math.pi - 1e-9, 0.3, 1e-9])))
    assert w[0, 2] == pytest.approx(math.pi - 1e-9, abs=1e-6) or w[0, 2] == pytest.approx(-(math.pi - 1e-9), abs=1e-6)
    assert w[1, 2] == pytest.approx(0.3) and w[2, 2] == pytest.approx(1e-9)


# ---- issue 9 item 2: the starts of one pose (and of many poses) iterate together

def _poses(robot, count, seed):
    rng = np.random.default_rng(seed)
    return np.array([robot.fk(_rand_q(robot, rng)) for _ in range(count)])


def _same_branch(a, b, revolute):
    d = np.where(revolute, (a - b + np.pi) % (2 * np.pi) - np.pi, a - b)
    return np.max(np.abs(d)) < 1e-6


@pytest.mark.parametrize("name, seed", [("simple-6r", 11), ("puma560", 12)])
def test_numeric_finds_every_analytic_branch(name, seed):
    # the solver before the batched rewrite found all of these branches (72 and 32): keep it so
    r = load_robot(name)
    rev = np.array([j.revolute for j in r.joints])
    for T in _poses(r, 10, seed):
        analytic = solve_ik(r, T, method="analytic")
        numeric = solve_ik(r, T, method="numeric")
        for a in analytic:
            assert any(_same_branch(s.values, a.values, rev) for s in numeric), a.values
        for s in numeric:
            assert np.max(np.abs(r.fk(s.values) - T)) < 1e-9
            assert r.out_of_limits(s.values) == []


def _as_values(found):
    if isinstance(found, NoSolutionError):
        return str(found)
    return [(q.tolist(), r.tolist()) for q, r in found]


@pytest.mark.parametrize("name, mode", [("puma560", "pose"), ("stanford", "pose"), ("spatial-3r", "xyz"),
                                        ("planar-3r", "xyphi"), ("planar-2r", "xy")])
def test_solve_many_is_solve_numeric_per_pose_whatever_the_chunk(name, mode):
    from robocalc.core.ik import make_target
    from robocalc.core.ik.numeric import solve_many

    r = load_robot(name)
    rng = np.random.default_rng(3)
    T = []
    for _ in range(5):
        F = r.fk(_rand_q(r, rng))
        target = {"pose": F, "xyz": F[:3, 3], "xy": F[:2, 3]}.get(mode, F[:2, 3])
        phi = math.atan2(F[1, 0], F[0, 0]) if mode == "xyphi" else None
        T.append(make_target(target, phi=phi)[0])
    far = np.eye(4)
    far[:3, 3] = [30.0, 0, 0.5]
    T = np.array(T[:2] + [far] + T[2:])
    alone = []
    for Ti in T:
        try:
            alone.append(_as_values(solve_numeric(r, Ti, mode=mode, n_seeds=16)))
        except NoSolutionError as e:
            alone.append(str(e))
    if "P" not in r.types:                 # a slide without limits reaches 30 m
        assert isinstance(alone[2], str) and "no inverse-kinematics solution" in alone[2]
    assert all(isinstance(a, list) and a for k, a in enumerate(alone) if k != 2)
    for chunk in (16, 40, 4096):
        together = [_as_values(f) for f in solve_many(r, T, mode=mode, n_seeds=16, chunk_rows=chunk)]
        assert together == alone          # bit for bit: rows do not see each other


def test_starts_ending_at_a_found_solution_change_nothing(monkeypatch):
    # a start that comes within NEAR of a solution already found ends there; without that rule
    # every start iterates to its own end: the same solutions, in the same order
    from robocalc.core.ik import numeric

    r = load_robot("simple-6r")
    rev = np.array([j.revolute for j in r.joints])
    for T in _poses(r, 4, 5):
        quick = numeric.solve_numeric(r, T)
        monkeypatch.setattr(numeric, "NEAR", -1.0)
        slow = numeric.solve_numeric(r, T)
        monkeypatch.undo()
        assert len(quick) == len(slow)
        for (a, _), (b, _) in zip(quick, slow):
            assert _same_branch(a, b, rev)


def test_solve_ik_reports_are_the_reports_alone():
    from robocalc.core.ik import solve_ik_reports
    from robocalc.errors import RobocalcError

    r = load_robot("rrr")
    T = list(_poses(r, 3, 8))
    bad = np.eye(4)
    bad[:3, 3] = [9.0, 0, 0]
    targets = T[:1] + [bad] + T[1:]
    reps = solve_ik_reports(r, targets)
    assert isinstance(reps[1], RobocalcError) and reps[1].exit_code == 4
    for target, rep in zip(targets, reps):
        if target is bad:
            continue
        alone = solve_ik_report(r, target)
        assert rep.method == alone.method == "numeric"
        assert [str(n) for n in rep.notes] == [str(n) for n in alone.notes]
        # the same solutions; to rounding, since another CPU's BLAS may round a batch's
        # rows differently in the last bits (identical bits on this machine's)
        assert len(rep.solutions) == len(alone.solutions)
        for a, b in zip(rep.solutions, alone.solutions):
            np.testing.assert_allclose(a.values, b.values, rtol=0, atol=1e-12)


def test_fit_limits_many_is_fit_limits_row_by_row():
    from robocalc.core.ik.numeric import fit_limits, fit_limits_many

    r = load_robot("puma560")
    rng = np.random.default_rng(4)
    Q = rng.uniform(-9, 9, (200, r.n))
    F, ok = fit_limits_many(r, Q)
    for q, f, k in zip(Q, F, ok):
        one = fit_limits(r, q)
        assert (one is not None) == k
        if k:
            assert np.array_equal(one, f)
            assert r.out_of_limits(f) == []
    assert 0 < ok.sum() < len(Q)


def test_normal_equations_are_the_same_numbers_in_a_long_batch():
    # a long batch takes JᵀJ by its upper triangle; a row must get the same bits as alone
    from robocalc.core.ik.numeric import _normal

    J = np.random.default_rng(6).standard_normal((6, 6, 1500))
    long = _normal(J)
    alone = np.concatenate([_normal(J[..., s:s + 1]) for s in range(0, 1500, 7)], axis=-1)
    assert np.array_equal(long[..., ::7], alone)
    np.testing.assert_allclose(long.transpose(2, 0, 1), J.transpose(2, 1, 0) @ J.transpose(2, 0, 1), atol=1e-12)


# ---- issue 9 item 2 (speed): a faster solver finds what the 64 starts found before

def _solution_set_differences(found, before, revolute):
    """(solutions of ``before`` missing in ``found``, solutions of ``found`` not in ``before``),
    equal within 1e-6 with R joints mod 360°."""
    def has(qs, q):
        return any(_same_branch(np.asarray(x), np.asarray(q), revolute) for x in qs)
    return [q for q in before if not has(found, q)], [q for q in found if not has(before, q)]


def test_the_solution_sets_of_200_poses_are_those_of_the_solver_before_the_speed_work():
    # tests/data/numeric_ik_simple6r.json: what solve_numeric returned for these 200 poses
    # before issue 9 item 2 (commit 1dd4501); every branch still found, and nothing else
    import json
    from pathlib import Path

    from robocalc.core.ik.numeric import solve_many

    data = json.loads((Path(__file__).parent.parent / "data" / "numeric_ik_simple6r.json").read_text())
    r = load_robot("simple-6r")
    rev = np.array([j.revolute for j in r.joints])
    T = r.fk(np.array(data["q"]))
    missing, extra = [], []
    for k, (now, before) in enumerate(zip(solve_many(r, T), data["solutions"])):
        assert not isinstance(now, NoSolutionError), k
        m, e = _solution_set_differences([q for q, _ in now], before, rev)
        missing += [(k, q) for q in m]
        extra += [(k, q) for q in e]
    assert sum(len(b) for b in data["solutions"]) == 1379
    assert not missing and not extra


def test_the_solution_set_comparison_can_fail():
    rev = np.array([True, False])
    assert _solution_set_differences([np.array([0.1, 1.0])], [[0.1 + 2 * np.pi, 1.0 + 1e-9]], rev) == ([], [])
    m, e = _solution_set_differences([np.array([0.1, 1.0])], [[0.1, 1.0 + 1e-5]], rev)
    assert len(m) == len(e) == 1


def test_lm_from_no_start_returns_nothing():
    from robocalc.core.ik.numeric import lm

    r = load_robot("simple-6r")
    for mode in ("pose", "xyz"):
        q, res = lm(r, r.fk(np.zeros(6)), np.zeros((0, 6)), mode)
        assert q.shape == (0, 6) and res.shape == (0, 2)


def test_fit_limits_many_is_the_joint_by_joint_rule():
    # all joints fitted together (issue 9 item 2) must give what the rule says joint by joint:
    # an R joint wrapped to (−180°, 180°], then the first of 0, +360°, −360°, +720°, −720° that
    # lands in its limits; a P joint must lie in its limits as it is
    from robocalc.core.ik.numeric import fit_limits_many
    from robocalc.core.solutions import wrap_angle

    for name in ("puma560", "stanford", "scara", "simple-6r"):
        r = load_robot(name)
        Q = np.random.default_rng(5).uniform(-9, 9, (300, r.n))
        F, ok = fit_limits_many(r, Q)
        for q, f, k in zip(Q, F, ok):
            fits = True
            for i, j in enumerate(r.joints):
                v = wrap_angle(q[i]) if j.revolute else q[i]
                if j.limits is not None:
                    lo, hi = j.limits
                    shifts = [v + 2 * math.pi * s for s in ((0, 1, -1, 2, -2) if j.revolute else (0,))]
                    inside = [w for w in shifts if lo - 1e-12 <= w <= hi + 1e-12]
                    fits &= bool(inside)
                    v = inside[0] if inside else v
                if fits:
                    assert f[i] == v
            assert k == fits
        assert 0 < ok.sum() < len(Q) or name == "simple-6r"
