"""core.taylor: Taylor's bounded-deviation algorithm (§5.6, lines 5314–5322) on the example 5.7 line."""

import math

import numpy as np
import pytest

from robocalc.core import taylor as TY
from robocalc.errors import InputError
from robocalc.robots import load_robot

Y = (1 + math.sqrt(3)) / 2
P0, PF = [Y, Y], [-Y, Y]


@pytest.fixture(scope="module")
def r2():
    return load_robot("planar-2r")


def _fk2(q):
    q = np.atleast_2d(q)
    return np.c_[np.cos(q[:, 0]) + np.cos(q[:, 0] + q[:, 1]), np.sin(q[:, 0]) + np.sin(q[:, 0] + q[:, 1])]


# the research digest ch5.md §3.8 (θ2 > 0 branch; the θ2 < 0 branch gives the same counts)
@pytest.mark.parametrize("eps,count", [(0.1, 4), (0.05, 6), (0.01, 16), (0.001, 40)])
@pytest.mark.parametrize("branch", [0, 1])
def test_segment_counts_on_the_example_5_7_line(r2, eps, count, branch):
    res = TY.taylor(r2, P0, PF, eps, branch=branch)
    assert res.count == count and not res.depth_reached and not res.notes
    assert all(sg.deviation <= eps for sg in res.segments)


def test_first_and_second_level_deviations(r2):
    res = TY.taylor(r2, P0, PF, 0.1)
    assert abs(res.levels[0] - 0.5658) < 5e-4 and abs(res.levels[1] - 0.2201) < 5e-4
    # the first joint midpoint (75°, 30°) maps to (0, 1.932)
    d, s_a, s_b, dev, split = res.tests[0]
    assert (d, s_a, s_b, split) == (0, 0.0, 1.0, True)
    assert np.allclose(_fk2(np.radians([75, 30]))[0], [0, 2 * math.cos(math.radians(15))])


def test_knots_are_on_the_line_and_their_joints_on_one_branch(r2):
    res = TY.taylor(r2, P0, PF, 0.01)
    assert np.allclose(_fk2(res.q), res.poses[:, :2, 3], atol=1e-12)
    assert np.allclose(res.poses[:, 1, 3], Y)
    assert np.all(res.q[:, 1] > 0)                       # θ2 > 0 throughout
    assert np.all(np.diff(res.s) > 0) and res.s[0] == 0 and res.s[-1] == 1
    # each accepted segment: FK of the joint midpoint within ε of the Cartesian midpoint
    for sg in res.segments:
        qm = (res.q[sg.a] + res.q[sg.b]) / 2
        pm = (res.poses[sg.a, :2, 3] + res.poses[sg.b, :2, 3]) / 2
        assert abs(np.linalg.norm(_fk2(qm)[0] - pm) - sg.deviation) < 1e-12


def test_the_depth_limit_is_reported_never_silent(r2):
    res = TY.taylor(r2, P0, PF, 0.001, max_depth=3)
    assert res.count == 8 and res.depth_reached
    assert [n.code for n in res.notes] == ["taylor.depth_limit"]
    assert res.notes[0].fields["n"] == sum(sg.over for sg in res.segments) > 0


def test_the_books_mixed_branch_ends_do_not_converge(r2):
    # (30°, 30°) → (150°, −30°): the joint midpoint leaves the line by 0.634 m, and near the
    # branch switch the halves never get within ε
    res = TY.taylor(r2, P0, PF, 0.01, q_end=np.radians([150, -30]), max_depth=8)
    assert abs(res.levels[0] - (2 - Y)) < 1e-9
    assert res.depth_reached


def test_puma_poses(r2):
    rb = load_robot("puma560")
    T0 = rb.fk(np.radians([10, 20, 30, 40, 50, 60]))
    T1 = rb.fk(np.radians([-30, 10, 40, 20, 60, -20]))
    res = TY.taylor(rb, T0, T1, 0.001)
    assert not res.depth_reached and res.count >= 2
    assert np.allclose(rb.fk(res.q), res.poses, atol=1e-9)


@pytest.mark.parametrize("kw", [dict(eps=0), dict(eps=-1), dict(eps=float("nan")), dict(eps=0.1, max_depth=99)])
def test_bad_input(r2, kw):
    with pytest.raises(InputError):
        TY.taylor(r2, P0, PF, **kw)
