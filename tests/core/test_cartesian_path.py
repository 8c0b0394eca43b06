"""core.cartesian_path (§5.6): the straight line between poses (5.125), IK at every point with the
branch kept, the differential method (5.126) and its drift, example 5.7 (table 5.2, corrected)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from robocalc.core import cartesian_path as CP
from robocalc.errors import InputError, NoSolutionError
from robocalc.robots import load_robot

Y = (1 + math.sqrt(3)) / 2          # the book's 1.366
P0, PF = [Y, Y], [-Y, Y]

# table 5.2 recomputed (the research digest ch5.md §3.7, analytic IK to 0.01°), both elbow branches
CORRECT_POS = [(30.00, 30.00), (22.35, 57.99), (21.84, 74.40), (25.56, 85.28), (32.84, 91.70), (43.08, 93.84),
               (55.46, 91.70), (69.16, 85.28), (83.76, 74.40), (99.67, 57.99), (120.00, 30.00)]
CORRECT_NEG = [(60.00, -30.00), (80.33, -57.99), (96.24, -74.40), (110.84, -85.28), (124.54, -91.70),
               (136.92, -93.84), (147.16, -91.70), (154.44, -85.28), (158.16, -74.40), (157.65, -57.99),
               (150.00, -30.00)]
# the book's printed angle columns (table 5.2, lines 5282–5312)
BOOK_T1 = [30, 33.36, 42.48, 55.92, 72.24, 90, 107.76, 124.08, 137.52, 146.64, 150]
BOOK_T2 = [30, 28.32, 23.76, 17.04, 8.88, 0, -8.88, -17.04, -23.76, -28.32, -30]
# FK(printed angles) to the listed point (ch5.json) and |Δy| from the line (ch5-review item 2)
BOOK_TO_POINT = [0, 0.2261, 0.3916, 0.5189, 0.6038, 0.634, 0.6038, 0.5189, 0.3916, 0.2261, 0]
BOOK_TO_LINE = [0, 0.064, 0.225, 0.418, 0.574, 0.634, 0.574, 0.418, 0.225, 0.064, 0]


@pytest.fixture(scope="module")
def r2():
    return load_robot("planar-2r")


def _fk2(q):
    """2R FK written out (l1 = l2 = 1), independent of robocalc."""
    q = np.atleast_2d(q)
    return np.c_[np.cos(q[:, 0]) + np.cos(q[:, 0] + q[:, 1]), np.sin(q[:, 0]) + np.sin(q[:, 0] + q[:, 1])]


@pytest.mark.parametrize("branch,table", [(0, CORRECT_POS), (1, CORRECT_NEG)])
def test_example_5_7_correct_table_both_branches(r2, branch, table):
    p = CP.straight_line(r2, P0, PF, segments=10, branch=branch)
    assert np.allclose(np.degrees(p.q), table, atol=0.006)
    assert np.allclose(p.planned[:, 0], Y - 0.2 * Y * np.arange(11)) and np.allclose(p.planned[:, 1], Y)
    assert p.max_deviation < 1e-12 and not p.unreachable and not p.jumps


def test_the_printed_inputs_agree_to_a_hundredth_of_a_degree(r2):
    # ch5-review item 6: with y = 1.366 as printed, row 1 gives θ2 = 30.01, row 3 θ1 = 21.83
    p = CP.straight_line(r2, [1.366, 1.366], [-1.366, 1.366], segments=10, branch=0)
    assert np.allclose(np.degrees(p.q), CORRECT_POS, atol=0.011)
    assert abs(math.degrees(p.q[0, 1]) - 30.01) < 0.005


def test_fk_of_every_planned_point_is_on_the_line(r2):
    p = CP.straight_line(r2, P0, PF, segments=37, branch=1)
    xy = _fk2(p.q)
    assert np.allclose(xy[:, 1], Y, atol=1e-12)
    assert np.allclose(xy, p.planned, atol=1e-12)


def test_the_book_columns_are_a_joint_space_cubic_off_the_line(r2):
    s = np.linspace(0, 1, 11)
    q = CP.joint_cubic(np.radians([30, 30]), np.radians([150, -30]), s)
    assert np.allclose(np.degrees(q[:, 0]), BOOK_T1, atol=0.006)
    assert np.allclose(np.degrees(q[:, 1]), BOOK_T2, atol=0.006)
    pts = np.c_[Y - 2 * Y * s, np.full(11, Y)]
    c = CP.compare_joint_space(r2, q, pts)
    assert np.allclose(c.to_point, BOOK_TO_POINT, atol=6e-4)
    assert np.allclose(c.to_line, BOOK_TO_LINE, atol=6e-4)
    assert np.allclose(c.to_line, np.abs(_fk2(q)[:, 1] - Y))          # the line is horizontal: |Δy|
    assert abs(c.max_to_point - c.max_to_line) < 1e-12 and abs(c.max_to_line - (2 - Y)) < 1e-12
    # the ends are on different branches: θ2 > 0 at the start, θ2 < 0 at the end
    assert q[0, 1] > 0 > q[-1, 1]


def _quat(R):
    """Rotation -> unit quaternion (w, x, y, z), Shepperd's method (independent of robocalc)."""
    t = np.trace(R)
    if t > 0:
        w = math.sqrt(1 + t) / 2
        return np.array([w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)])
    i = int(np.argmax(np.diag(R)))
    j, k = (i + 1) % 3, (i + 2) % 3
    v = math.sqrt(1 + R[i, i] - R[j, j] - R[k, k]) / 2
    q = np.zeros(4)
    q[i + 1] = v
    q[0] = (R[k, j] - R[j, k]) / (4 * v)
    q[j + 1] = (R[j, i] + R[i, j]) / (4 * v)
    q[k + 1] = (R[k, i] + R[i, k]) / (4 * v)
    return q


def _mat(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _ctraj_linear(T0, T1, s):
    """roboticstoolbox's ctraj(T0, T1, s) with a linear s, reimplemented: p lerp, R slerp."""
    a, b = _quat(T0[:3, :3]), _quat(T1[:3, :3])
    if a @ b < 0:
        b = -b
    om = math.acos(min(1.0, float(a @ b)))
    out = []
    for si in s:
        q = a if om < 1e-12 else (math.sin((1 - si) * om) * a + math.sin(si * om) * b) / math.sin(om)
        T = np.eye(4)
        T[:3, :3] = _mat(q)
        T[:3, 3] = (1 - si) * T0[:3, 3] + si * T1[:3, 3]
        out.append(T)
    return np.array(out)


def _pose(rng):
    from robocalc.core.transforms import matrix_from_axis_angle

    T = np.eye(4)
    T[:3, :3] = matrix_from_axis_angle(rng.normal(size=3), rng.uniform(-3, 3))
    T[:3, 3] = rng.normal(size=3)
    return T


@pytest.mark.parametrize("seed", range(6))
def test_pose_interpolation_is_ctraj_with_linear_s(seed):
    rng = np.random.default_rng(seed)
    T0, T1 = _pose(rng), _pose(rng)
    s = np.linspace(0, 1, 9)
    assert np.allclose(CP.interpolate_poses(T0, T1, s), _ctraj_linear(T0, T1, s), atol=1e-12)


@settings(max_examples=30)
@given(st.floats(0, 1))
def test_the_origin_is_on_the_line_and_the_rotation_about_one_axis(s):
    rng = np.random.default_rng(3)
    T0, T1 = _pose(rng), _pose(rng)
    T = CP.interpolate_poses(T0, T1, [s])[0]
    assert np.allclose(T[:3, 3], T0[:3, 3] + s * (T1[:3, 3] - T0[:3, 3]), atol=1e-12)
    assert np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)


def test_puma_line_between_poses_ik_and_fk_back_on_the_line():
    rb = load_robot("puma560")
    T0 = rb.fk(np.radians([10, 20, 30, 40, 50, 60]))
    T1 = rb.fk(np.radians([-30, 10, 40, 20, 60, -20]))
    p = CP.straight_line(rb, T0, T1, segments=20)
    assert p.solver == "analytic" and not p.unreachable
    assert np.allclose(np.degrees(p.q[0]), [10, 20, 30, 40, 50, 60], atol=1e-7)
    assert np.allclose(np.degrees(p.q[-1]), [-30, 10, 40, 20, 60, -20], atol=1e-7)
    Tq = rb.fk(p.q)
    assert np.allclose(Tq, p.poses, atol=1e-9)        # position and orientation, every point
    steps = np.abs(np.diff(p.q, axis=0))
    assert steps.max() < math.radians(10)             # the branch is continuous


def test_numeric_ik_follows_too():
    rb = load_robot("planar-2r")
    a = CP.straight_line(rb, P0, PF, segments=6, branch=0, ik_method="numeric", seeds=16)
    b = CP.straight_line(rb, P0, PF, segments=6, branch=0)
    assert a.solver == "numeric"
    assert np.allclose(a.q, b.q, atol=1e-7)


def test_points_out_of_reach_are_listed_not_fatal(r2):
    p = CP.straight_line(r2, [1.9, 0.9], [-1.9, 0.9], segments=6)
    assert p.unreachable == [0, 6]
    assert np.isnan(p.q[0]).all() and np.isfinite(p.q[1:6]).all()
    assert any(n.code == "cart.unreachable" for n in p.notes)
    assert np.allclose(_fk2(p.q[1:6]), p.planned[1:6], atol=1e-12)


def test_nothing_reachable_raises(r2):
    with pytest.raises(NoSolutionError):
        CP.straight_line(r2, [3, 0], [3, 1], segments=3)


def test_a_jump_near_the_singularity_is_reported(r2):
    # a line past the inner boundary (the base, reach 0): θ1 turns by ~180° in two steps of 0.1
    p = CP.straight_line(r2, [0.5, 0.001], [-0.5, 0.001], segments=10)
    big = [j for j in p.jumps if j[1] == 0]
    assert [i for i, _, _ in big] == [5, 6] and sum(st for _, _, st in big) > math.radians(175)
    assert any(n.code == "cart.jump" for n in p.notes)
    assert p.manipulability[5] < 0.01 < 0.1 < p.manipulability[2]    # w = |sin θ2|: folded at x = 0


def test_the_differential_method_drifts_and_converges_with_more_steps(r2):
    d10 = CP.straight_line(r2, P0, PF, segments=10, method="differential")
    d100 = CP.straight_line(r2, P0, PF, segments=100, method="differential")
    d1000 = CP.straight_line(r2, P0, PF, segments=1000, method="differential")
    assert abs(d10.max_deviation - 0.4419) < 5e-4          # open loop: the drift accumulates
    assert d1000.max_deviation < d100.max_deviation < d10.max_deviation
    assert d1000.max_deviation < 0.01
    # the first step is D_q = J⁻¹D at (30°, 30°): J of the 2R written out
    q = np.radians([30, 30])
    J = np.array([[-math.sin(q[0]) - math.sin(q.sum()), -math.sin(q.sum())],
                  [math.cos(q[0]) + math.cos(q.sum()), math.cos(q.sum())]])
    assert np.allclose(d10.q[1] - d10.q[0], np.linalg.solve(J, [-0.2 * Y, 0]), atol=1e-12)


def test_differential_on_poses_follows_the_puma_line_closely():
    rb = load_robot("puma560")
    T0 = rb.fk(np.radians([10, 20, 30, 40, 50, 60]))
    T1 = rb.fk(np.radians([-30, 10, 40, 20, 60, -20]))
    d = CP.straight_line(rb, T0, T1, segments=400, method="differential")
    assert d.max_deviation < 1e-3 and d.error.max() < 1e-3


def test_time_scaling_cubic(r2):
    p = CP.straight_line(r2, P0, PF, dt=0.5, tf=2, kind="cubic")
    assert np.allclose(p.t, [0, 0.5, 1, 1.5, 2])
    assert np.allclose(p.s, [0, 0.15625, 0.5, 0.84375, 1])
    assert np.allclose(p.planned[2], [0, Y])


def test_a_trajectory_object_as_the_profile(r2):
    from robocalc.core.joint_polynomials import linear

    prof = linear(0.0, 1.0, 4.0)
    s, t = CP.path_parameters(dt=1.0, tf=4.0, profile=prof)
    assert np.allclose(s, [0, 0.25, 0.5, 0.75, 1]) and np.allclose(t, [0, 1, 2, 3, 4])


def test_arc_through_three_points(r2):
    p = CP.arc(r2, P0, [0, 1.9], PF, segments=8)
    xy = _fk2(p.q)
    centre_y = (Y * Y + Y * Y - 1.9 * 1.9 + 0) / (2 * (Y - 1.9))     # x = 0 by symmetry
    rad = np.hypot(xy[:, 0], xy[:, 1] - centre_y)
    assert np.allclose(rad, rad[0], atol=1e-12) and abs(xy[4, 1] - 1.9) < 1e-12
    with pytest.raises(InputError):
        CP.arc(r2, P0, [0, Y], PF, segments=4)


@pytest.mark.parametrize("kw", [dict(segments=0), dict(segments=None, dt=-1, tf=1), dict(segments=10**6)])
def test_bad_parameters_raise(r2, kw):
    with pytest.raises(InputError):
        CP.straight_line(r2, P0, PF, **kw)


def test_mixed_targets_and_bad_branch(r2):
    with pytest.raises(InputError):
        CP.straight_line(r2, P0, [1, 1, 1], segments=2)
    with pytest.raises(InputError):
        CP.straight_line(r2, P0, PF, segments=2, branch=5)
