"""Static forces (§4.5, (4.164)–(4.171)): the joint torques τ = JᵀF that hold a wrench, and back.

By virtual work δW = FᵀD = τᵀD_q (4.168) with D = J·D_q, τ = JᵀF (4.171). F = [Fx Fy Fz Mx My Mz]
(4.164) pairs with D = [dx dy dz δx δy δz] (4.166): F must be in the frame of J, with the moment
about the point whose velocity J's first rows give (the hand origin for J0 and Paul's ᵀJ). Planar
Jacobians (2×n, 3×n) take a wrench of as many entries. τ_i is a torque for a revolute joint and a
force for a prismatic one (4.5)–(4.6).

The inverse (the wrench a set of joint torques holds) solves JᵀF = τ: exactly by J⁻ᵀ when J is
square and regular; for more wrench rows than joints (m > n) the minimum-norm wrench
F = J(JᵀJ)⁻¹τ (the others differ by wrenches the structure holds, Jᵀ·F₀ = 0); for fewer rows than
joints (m < n, a redundant arm) the least-squares wrench F = (JJᵀ)⁻¹Jτ with the residual ‖JᵀF − τ‖
(torques no end wrench balances move the arm in its null space). A rank-deficient J raises
SingularError; nothing is divided by zero.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robocalc.core.jacobian import NEAR_SINGULAR_COND, ROW_NAMES
from robocalc.core.notes import Note, note
from robocalc.errors import InputError, SingularError

#: frames a robot's J (and so the wrench) can be in: base (J0) or the hand (Paul's ᵀJ)
FRAMES = ("base", "tool")
#: a residual of the inverse larger than this (relative to τ) is reported
RESIDUAL_TOL = 1e-9


def _check(J, n_vec: int, which: str) -> np.ndarray:
    J = np.asarray(J, float)
    if J.ndim != 2 or J.shape[0] < 1 or J.shape[1] < 1:
        raise InputError(note("statics.j_shape", shape="×".join(map(str, J.shape))))
    want = J.shape[0] if which == "wrench" else J.shape[1]
    if n_vec != want:
        what = note("statics.what_wrench") if which == "wrench" else note("statics.what_torques")
        raise InputError(note("statics.n_values", what=what, n=want, got=n_vec,
                              shape=f"{J.shape[0]}×{J.shape[1]}"))
    return J


def joint_torques(J, F) -> np.ndarray:
    """τ = JᵀF (4.171) for J (m×n: 6×n, or a planar 2×n/3×n) and a wrench F of m entries."""
    F = np.asarray(F, float).ravel()
    J = _check(J, F.size, "wrench")
    return J.T @ F


def robot_jacobian(robot, q, frame: str = "base", rows=None) -> np.ndarray:
    """The J of (4.171) for a robot at q: J0 (base frame) or Paul's ᵀJ (hand frame), from
    :func:`robocalc.core.jacobian.jacobian_in`; ``rows`` (indices into dx … δz) keeps a planar part."""
    from robocalc.core.jacobian import jacobian_in

    if frame not in FRAMES:
        raise InputError(note("jacobian.unknown_frame", frame=frame, choices=", ".join(FRAMES)))
    J = jacobian_in(robot, q, frame)[1]
    return J if rows is None else J[list(rows)]


@dataclass
class HeldWrench:
    """The wrench F with JᵀF = τ, and how it was found."""
    F: np.ndarray               # (m,)
    method: str                 # inverse J⁻ᵀ | min_norm J(JᵀJ)⁻¹ | least_squares (JJᵀ)⁻¹J
    inverse: np.ndarray         # the (m, n) matrix that gives F from τ
    rank: int
    cond: float
    achieved: np.ndarray        # JᵀF: the torques this wrench needs
    residual: float             # ‖JᵀF − τ‖
    notes: list[Note] = field(default_factory=list)


def wrench_from_torques(J, tau, *, joint_names=None, row_names=None) -> HeldWrench:
    """The wrench F that the joint torques τ hold, JᵀF = τ (4.171) solved for F.

    Square J: F = J⁻ᵀτ (exact). m > n: F = J(JᵀJ)⁻¹τ, the minimum-norm solution (any wrench F₀ with
    JᵀF₀ = 0 may be added). m < n: F = (JJᵀ)⁻¹Jτ, least squares, with the residual. A rank drop
    raises SingularError naming the joints and rows involved.
    """
    from robocalc.core.joint_rates import conditioning, describe_singularity

    tau = np.asarray(tau, float).ravel()
    J = _check(J, tau.size, "torques")
    m, n = J.shape
    names = list(joint_names) if joint_names is not None else [f"q{i + 1}" for i in range(n)]
    rnames = list(row_names) if row_names is not None else (list(ROW_NAMES) if m == 6 else
                                                            [f"F{i + 1}" for i in range(m)])
    sv, rank, cond = conditioning(J)
    if rank < min(m, n):
        cause = describe_singularity(J, names, rnames)
        raise SingularError(note("statics.singular", rank=rank, full=min(m, n), cause=cause))
    notes: list[Note] = []
    if m == n:
        F = np.linalg.solve(J.T, tau)
        inv, method = np.linalg.inv(J.T), "inverse"
    elif m > n:
        inv, method = J @ np.linalg.inv(J.T @ J), "min_norm"
        F = inv @ tau
        notes.append(note("statics.min_norm", m=m, n=n))
    else:
        inv, method = np.linalg.inv(J @ J.T) @ J, "least_squares"
        F = inv @ tau
        notes.append(note("statics.least_squares", m=m, n=n))
    if cond > NEAR_SINGULAR_COND:
        notes.append(note("statics.near_singular", cond=cond, limit=NEAR_SINGULAR_COND))
    achieved = J.T @ F
    residual = float(np.linalg.norm(achieved - tau))
    if residual > RESIDUAL_TOL * max(float(np.max(np.abs(tau))), 1.0):
        notes.append(note("statics.residual", residual=residual))
    return HeldWrench(F, method, inv, rank, cond, achieved, residual, notes)


def singular_note(J) -> Note | None:
    """A note when J has lost rank: some wrenches then need no joint torque at all (the structure
    holds them), and some torques hold no wrench."""
    from robocalc.core.joint_rates import conditioning

    J = np.asarray(J, float)
    _, rank, _ = conditioning(J)
    return note("statics.singular_config", rank=rank, full=min(J.shape)) if rank < min(J.shape) else None


def joint_torques_exact(J, F):
    """τ = JᵀF (4.171) with sympy matrices (√2/2 stays √2/2)."""
    import sympy

    J, F = sympy.Matrix(J), sympy.Matrix(F)
    if F.shape[0] != J.shape[0]:
        F = F.T
    return (J.T * F).applyfunc(sympy.simplify)


__all__ = ["joint_torques", "robot_jacobian", "wrench_from_torques", "HeldWrench", "singular_note",
           "joint_torques_exact", "FRAMES"]
