"""Operations of §5.6 (Cartesian paths): the points of a straight line in N equal segments, the
joint values along it (IK at every point, one branch kept, example 5.7 / table 5.2), the deviation
of a joint-space cubic from the line, and the line's midpoint (exercise 5.7 (c))."""

from __future__ import annotations

import numpy as np

from robocalc.checker.ops.base import table

OPERATIONS, op = table()


@op("cartesian.line_points", start="vector", end="vector", segments="int")
def _line_points(start, end, segments):
    """The N + 1 points of the straight line start–end in N equal segments (§5.6): (N + 1, k)."""
    from robocalc.core.cartesian_path import interpolate_poses, _as_pose

    Ti, mode = _as_pose(start)
    Tf, _ = _as_pose(end)
    k = len(start)
    return interpolate_poses(Ti, Tf, np.linspace(0, 1, segments + 1))[:, :k, 3]


@op("cartesian.line_joints", robot="robot", start="vector", end="vector", segments="int", branch="int?")
def _line_joints(robot, start, end, segments, branch=1):
    """Joint values at the N + 1 points of the line, IK at every point with the start's branch
    ``branch`` (1, 2, … as ``robocalc ik`` numbers them) kept: (N + 1, n), revolute entries in
    **degrees** (a table as table 5.2 prints it; the matrix kind compares plain numbers)."""
    from robocalc.core.cartesian_path import straight_line

    p = straight_line(robot, start, end, segments=segments, branch=int(branch) - 1)
    rev = np.array([j.revolute for j in robot.joints])
    return np.where(rev, np.degrees(p.q), p.q)


@op("cartesian.joint_cubic_deviation", robot="robot", q0="angles", qf="angles", start="vector", end="vector",
    segments="int")
def _joint_cubic_deviation(robot, q0, qf, start, end, segments):
    """The largest distance from the line of FK(the rest-to-rest joint-space cubic from q0 to qf)
    at the N + 1 points (what table 5.2's printed angles do: 0.634 m)."""
    from robocalc.core.cartesian_path import compare_joint_space, joint_cubic

    s = np.linspace(0, 1, segments + 1)
    pts = np.asarray(start, float) + np.outer(s, np.asarray(end, float) - np.asarray(start, float))
    return compare_joint_space(robot, joint_cubic(q0, qf, s), pts).max_to_line


@op("cartesian.midpoint", start="vector", end="vector")
def _midpoint(start, end):
    """The Cartesian midpoint (P_0 + P_f)/2 of the line (exercise 5.7 (c))."""
    return (np.asarray(start, float) + np.asarray(end, float)) / 2
