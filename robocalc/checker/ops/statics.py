"""Operations of §4.5–4.6: joint torques τ = JᵀF (4.171) for a given J or a robot at q (J0 or
Paul's ᵀJ), the wrench a set of torques holds, the named mistake J·F, and a wrench re-expressed in
a frame B by (4.180) or by F = (ᴮJ)ᵀ·ᴮF (4.179)."""

from __future__ import annotations

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.checker.ops.robots import joint_values
from robocalc.errors import InputError

OPERATIONS, op = table()


def _rows(rows):
    from robocalc.core.jacobian import row_indices

    return None if rows is None else row_indices(rows)


@op("statics.torques", J="matrix", F="vector")
def _torques(J, F):
    """τ = JᵀF (4.171) for a given J (6×n, or planar 2×n / 3×n) and F in its frame."""
    from robocalc.core.statics import joint_torques

    return joint_torques(J, F)


@op("statics.J_times_F", J="matrix", F="vector")
def _j_times_f(J, F):
    """J·F, the untransposed product (the mistake of example 4.11); J must be square."""
    J, F = np.asarray(J, float), np.asarray(F, float).ravel()
    if J.shape[1] != F.size:
        raise InputError(f"J·F needs {J.shape[1]} wrench entries, got {F.size}")
    return J @ F


@op("statics.robot_jacobian", robot="robot", q="raw", frame="str?", rows="strings?")
def _robot_jacobian(robot, q, frame="base", rows=None):
    """J0 (``frame = "base"``) or Paul's ᵀJ (``"tool"``) of a robot at q, the rows ``rows`` kept
    (dx … δz; e.g. the 2×n J of a planar arm's position)."""
    from robocalc.core.statics import robot_jacobian

    return robot_jacobian(robot, joint_values(robot, q), frame, _rows(rows))


@op("statics.robot_torques", robot="robot", q="raw", F="vector", frame="str?", rows="strings?")
def _robot_torques(robot, q, F, frame="base", rows=None):
    """τ = JᵀF (4.171) of a robot at q, F in the base frame (J0) or the hand frame (ᵀJ), one entry
    per row kept."""
    from robocalc.core.statics import joint_torques, robot_jacobian

    return joint_torques(robot_jacobian(robot, joint_values(robot, q), frame, _rows(rows)), F)


@op("statics.held_wrench", J="matrix", tau="vector")
def _held_wrench(J, tau):
    """The wrench F with JᵀF = τ: J⁻ᵀτ, or the minimum-norm / least-squares one (core.statics)."""
    from robocalc.core.statics import wrench_from_torques

    return wrench_from_torques(J, tau).F


@op("wrench.in_frame", T="matrix", F="vector", method="str?")
def _in_frame(T, F, method="projection"):
    """ᴮF of the wrench F (reference frame) in the frame B = T: (4.180) (``method = "projection"``)
    or F = (ᴮJ)ᵀ·ᴮF (4.179) solved (``"jacobian"``)."""
    from robocalc.core import wrench

    if method == "projection":
        return wrench.wrench_in_frame(T, F)
    if method == "jacobian":
        return wrench.wrench_in_frame_jacobian(T, F)
    raise InputError(f"method is projection or jacobian, not {method!r}")


@op("wrench.to_reference", T="matrix", F="vector")
def _to_reference(T, F):
    """F = (ᴮJ)ᵀ·ᴮF (4.179): a wrench given in B back in the reference frame."""
    from robocalc.core import wrench

    return wrench.wrench_to_reference(T, F)


@op("statics.planar_jacobian", lengths="vector", angles="angles", absolute="bool?")
def _planar_jacobian(lengths, angles, absolute=False):
    """The 2×n position Jacobian ∂(x, y)/∂θ of a planar nR arm with links l_i: angles relative
    to the previous link (the D-H reading) or, with ``absolute``, each from x0 (column i is then
    l_i·(−sin θ_i, cos θ_i)); a reading of a missing figure (exercise 4.8)."""
    l, th = np.asarray(lengths, float), np.asarray(angles, float)
    if l.size != th.size:
        raise InputError(f"{l.size} lengths and {th.size} angles")
    phi = th if absolute else np.cumsum(th)          # each link's direction from x0
    cols = np.stack([-l * np.sin(phi), l * np.cos(phi)])
    # relative angles: joint i moves links i … n
    return cols if absolute else np.cumsum(cols[:, ::-1], axis=1)[:, ::-1]


@op("wrench.mistake", T="matrix", F="vector", which="str")
def _mistake(T, F, which):
    """A typical wrong ᴮF: ``moment_not_carried`` (ᴮm = Rᵀm, the moment left at the reference
    origin) or ``p_cross_f`` ((p × f) + m projected: the cross product reversed)."""
    T, F = np.asarray(T, float), np.asarray(F, float).ravel()
    R, p, f, m = T[:3, :3], T[:3, 3], F[:3], F[3:]
    if which == "moment_not_carried":
        mm = m
    elif which == "p_cross_f":
        mm = np.cross(p, f) + m
    else:
        raise InputError(f"unknown mistake {which!r}")
    return np.concatenate([R.T @ f, R.T @ mm])


@op("wrench.moment_term", T="matrix", F="vector", what="str?")
def _moment_term(T, F, what="moment"):
    """The intermediate vectors of (4.180): ``fxp`` = f × p or ``moment`` = (f × p) + m."""
    from robocalc.core import wrench

    fxp, mm = wrench.projection_terms(T, F)
    if what not in ("fxp", "moment"):
        raise InputError(f"what is fxp or moment, not {what!r}")
    return fxp if what == "fxp" else mm
