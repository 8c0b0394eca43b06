"""Issue 8 item 1: next to gimbal lock every returned branch rebuilds R to 1e-12, for all 12 sequences,
moving and fixed axes; only an exactly singular matrix gives the family. Same for a tiny axis-angle."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import euler
from robocalc.core.axis_angle import axis_angle_from_matrix
from robocalc.core.euler import AXES, SEQUENCES, angles_from_matrices, angles_from_matrix, matrix_from_angles
from robocalc.core.transforms import matrix_from_axis_angle
from reference import Rx, Ry, Rz

COMBOS = [(s, a) for s in SEQUENCES for a in AXES]
ROT = {"x": Rx, "y": Ry, "z": Rz}
angle = st.floats(-math.pi, math.pi, allow_nan=False)
# the distance of the middle angle from its singular value, log-uniform in [1e-12, 1e-3]
distance = st.floats(-12, -3).map(lambda p: 10.0 ** p)


def explicit(angles, seq, axes):
    M = [ROT[seq[n]](angles[n]) for n in range(3)]
    return M[0] @ M[1] @ M[2] if axes == "moving" else M[2] @ M[1] @ M[0]


def near_lock(a, c, d, seq, sign, high):
    """Angles (a, middle, c) with the middle angle d from its lock (proper 0 or π, Tait-Bryan ±π/2)."""
    if seq[0] == seq[2]:
        mid = (math.pi - d) if high else d * sign
    else:
        mid = sign * (math.pi / 2 - d)
    return [a, mid, c]


def rebuild_error(vals, seq, axes, R):
    return float(np.max(np.abs(matrix_from_angles(vals, seq, axes) - R)))


@pytest.mark.parametrize("seq,axes", COMBOS)
@given(a=angle, c=angle, d=distance, sign=st.sampled_from([-1, 1]), high=st.booleans())
def test_every_branch_rebuilds_R_near_gimbal_lock(seq, axes, a, c, d, sign, high):
    R = explicit(near_lock(a, c, d, seq, sign, high), seq, axes)
    sols = angles_from_matrix(R, seq, axes)
    assert len(sols) == 2 and not any(s.family for s in sols)      # not called a family any more
    for s in sols:
        assert rebuild_error(s.values, seq, axes, R) <= 1e-12
    # the vectorised path agrees and rebuilds as well
    batch = angles_from_matrices(R[None], seq, axes)
    assert not batch.gimbal[0]
    for arr in (batch.first, batch.second):
        assert rebuild_error(arr[0], seq, axes, R) <= 1e-12
    # within the old tolerance the branches name the family they approach
    if sols[0].meta["middle_measure"] < euler.NEAR_GIMBAL_TOL:
        n = sols[0].meta["near_gimbal"]
        assert n.code == "euler.near_gimbal" and n.fields["kind"] in ("sum", "difference")


@pytest.mark.parametrize("seq,axes", COMBOS)
@given(a=angle, c=angle, sign=st.sampled_from([-1, 1]), high=st.booleans())
def test_exactly_singular_is_still_the_family(seq, axes, a, c, sign, high):
    R = explicit(near_lock(a, c, 0.0, seq, sign, high), seq, axes)
    (s,) = angles_from_matrix(R, seq, axes)
    assert s.family is not None and s.free == (0,)
    assert rebuild_error(s.values, seq, axes, R) <= 1e-12
    assert angles_from_matrices(R[None], seq, axes).gimbal[0]


def test_issue_example_theta_9e_7():
    R = matrix_from_angles([0.5, 9e-7, 0.3], "zyz")
    sols = euler.euler_zyz_from_matrix(R)
    assert len(sols) == 2
    np.testing.assert_allclose(sols[0].values, [0.5, 9e-7, 0.3], rtol=0, atol=1e-12)


@given(k=st.tuples(angle, angle, angle).filter(lambda v: np.linalg.norm(v) > 0.1),
       t=st.floats(-12, -2).map(lambda p: 10.0 ** p), flip=st.booleans())
def test_axis_angle_near_zero_and_half_turn_rebuilds_R(k, t, flip):
    k = np.asarray(k) / np.linalg.norm(k)
    theta = math.pi - t if flip else t
    R = matrix_from_axis_angle(k, theta)
    sols = axis_angle_from_matrix(R)
    assert len(sols) == 2 and not any(s.family for s in sols)
    for s in sols:
        assert float(np.max(np.abs(matrix_from_axis_angle(s.values[:3], s.values[3]) - R))) <= 1e-12
    np.testing.assert_allclose(abs(sols[0].values[3]), theta, rtol=1e-6)


def test_axis_angle_identity_and_half_turn_exact():
    (s,) = axis_angle_from_matrix(np.eye(3))
    assert s.family is not None
    sols = axis_angle_from_matrix(np.diag([-1.0, -1.0, 1.0]))
    assert [float(x.values[3]) for x in sols] == [math.pi, math.pi]
