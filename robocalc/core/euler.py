"""Euler / Tait-Bryan angles: all 12 sequences about moving or fixed axes, every branch (§2.7.2).

Conventions (spelled out, because every library picks differently):

* ``seq`` is three axis letters, e.g. ``"zyz"``; the i-th angle turns about the i-th letter.
* ``axes="moving"`` (intrinsic, the book's default): each rotation is about the *current* axis, so the
  matrices post-multiply, R = R1(a)·R2(b)·R3(c). Euler ZYZ (2.110) = Rz(φ)·Ry(θ)·Rz(ψ),
  RPY (2.123) = Rz(φ)·Ry(ϑ)·Rx(η), Tait-Bryan ZXY (2.135) = Rz(θ1)·Rx(θ2)·Ry(θ3).
* ``axes="fixed"`` (extrinsic): each rotation is about an axis of the reference frame, applied in the
  order written, so they pre-multiply, R = R3(c)·R2(b)·R1(a) — the same as moving axes in reverse order
  (§2.7.2.1), e.g. the book's fixed "R_XYZ(φ,θ,ψ)" of (2.175) = Rz(ψ)·Ry(θ)·Rx(φ).

Inverse (matrix → angles) returns *both* branches: proper Euler angles (first = last axis) have the
middle angle θ in (0, π) or its mirror in (−π, 0) (the book's range (−π/2, π/2) on line 1462 is an
erratum); Tait-Bryan angles have it in (−π/2, π/2) or π − θ. At gimbal lock (proper θ = 0 or π,
Tait-Bryan θ = ±π/2) one :class:`~robocalc.core.solutions.Solution` is returned whose ``family``
says which sum or difference is determined; the first angle (in the order the user wrote it) is
set to 0 and listed in ``free``. All angles are wrapped to (−π, π].

Near gimbal lock (measure below :data:`REFINE_BELOW`) the atan2 branches are refined by Newton steps
so that each rebuilds R to ~1e-15; the family is reported only where the measure is below
:data:`GIMBAL_TOL` = 1e-13, where the family's representative rebuilds R as well as branches could.
Branches below :data:`NEAR_GIMBAL_TOL` carry ``meta["near_gimbal"]``, the family they approach (issue 8).

The inverse is one closed form for all 12 sequences (a table of index triples and a parity sign, as in
Shuster & Markley's general Euler formula); tests check it against explicit products for all 24
sequence/axes combinations.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from robocalc.core.axis_angle import skew_vector
from robocalc.core.notes import note
from robocalc.core.solutions import Solution, wrap_angle
from robocalc.core.transforms import rot3

PROPER = ("zxz", "xyx", "yzy", "zyz", "xzx", "yxy")
TAIT_BRYAN = ("xyz", "yzx", "zxy", "xzy", "zyx", "yxz")
SEQUENCES = PROPER + TAIT_BRYAN
AXES = ("moving", "fixed")

#: |sin θ| (proper) or |cos θ| (Tait-Bryan) below this is treated as gimbal lock: the family's
#: representative then rebuilds R to about this much, as well as branches could (issue 8). Above it
#: the two branches are returned, refined so that each rebuilds R to ~1e-15.
GIMBAL_TOL = 1e-13
#: below this measure the atan2 branches lose digits (their error is ~ε/measure): refine them
REFINE_BELOW = 1e-3
#: branches with a measure below this (the old gimbal tolerance) also carry the family they approach
NEAR_GIMBAL_TOL = 1e-6

_IDX = {"x": 0, "y": 1, "z": 2}
_LETTER = "xyz"


def check_sequence(seq: str, axes: str = "moving") -> str:
    """``seq`` (any of the 12, case and spaces ignored) in lower case, with ``axes`` checked to be
    "moving" or "fixed"; an unknown one is an InputError naming the choices."""
    s = str(seq).strip().lower()
    if s not in SEQUENCES:
        from robocalc.errors import InputError

        raise InputError(note("euler.unknown_sequence", seq=seq, choices=", ".join(SEQUENCES)))
    if axes not in AXES:
        from robocalc.errors import InputError

        raise InputError(note("euler.unknown_axes", axes=axes))
    return s


def is_proper(seq: str) -> bool:
    """True for proper (classic) Euler sequences, whose first and last axes coincide."""
    return seq[0] == seq[2]


def _parity(i: int, j: int) -> int:
    """+1 if (i, j, third) is a cyclic permutation of (x, y, z), else −1."""
    return 1 if (j - i) % 3 == 1 else -1


# ---------------------------------------------------------------- forward

def matrix_from_angles(angles, seq: str = "zyz", axes: str = "moving") -> np.ndarray:
    """Rotation matrix of three angles (radians) about ``seq`` (2.110, 2.115, 2.123, 2.135).

    ``angles`` is (3,) or (..., 3); moving axes post-multiply, fixed axes pre-multiply.
    """
    seq = check_sequence(seq, axes)
    a = np.asarray(angles, dtype=float)
    if a.shape[-1:] != (3,):
        from robocalc.errors import InputError

        raise InputError(note("euler.three_angles", shape=a.shape))
    R1, R2, R3 = (rot3(seq[n], a[..., n]) for n in range(3))
    if axes == "moving":
        return R1 @ R2 @ R3
    return R3 @ R2 @ R1


# ---------------------------------------------------------------- inverse (one matrix)

def _neg(text: str) -> str:
    return text[1:] if text.startswith("−") else "−" + text


def _moving_formula(R: np.ndarray, seq: str):
    """Branch-1 angles and the atan2 arguments for moving axes (the general closed form).

    Returns (values, args, middle) where args[n] = (y, x, y_text, x_text) with values[n] = atan2(y, x),
    and ``middle`` is |sin θ| (proper) or |cos θ| (Tait-Bryan), the gimbal-lock measure.
    """
    i, j = _IDX[seq[0]], _IDX[seq[1]]
    e = _parity(i, j)
    r = lambda p, q: float(R[p, q])  # noqa: E731
    nm = lambda p, q, sign=1: f"{'−' if sign < 0 else ''}r{p + 1}{q + 1}"  # noqa: E731
    if is_proper(seq):
        k = 3 - i - j
        # R[i,i] = Cθ; column i and row i carry Sθ times (C, S) of the first and last angle
        sb = math.hypot(r(i, j), r(i, k))
        args = [
            (r(j, i), -e * r(k, i), nm(j, i), nm(k, i, -e)),
            (sb, r(i, i), f"√({nm(i, j)}² + {nm(i, k)}²)", nm(i, i)),
            (r(i, j), e * r(i, k), nm(i, j), nm(i, k, e)),
        ]
        middle = sb
    else:
        k = _IDX[seq[2]]
        cb = math.hypot(r(i, i), r(i, j))
        args = [
            (-e * r(j, k), r(k, k), nm(j, k, -e), nm(k, k)),
            (e * r(i, k), cb, nm(i, k, e), f"√({nm(i, i)}² + {nm(i, j)}²)"),
            (-e * r(i, j), r(i, i), nm(i, j, -e), nm(i, i)),
        ]
        middle = cb
    values = np.array([math.atan2(a[0], a[1]) for a in args])
    return values, args, middle


def _second_branch_args(args, proper: bool):
    """atan2 arguments of the mirrored branch: divided by a negative Sθ (proper) or Cθ (Tait-Bryan)."""
    (y0, x0, yt0, xt0), (y1, x1, yt1, xt1), (y2, x2, yt2, xt2) = args
    mid = (-y1, x1, _neg(yt1), xt1) if proper else (y1, -x1, yt1, _neg(xt1))
    return [(-y0, -x0, _neg(yt0), _neg(xt0)), mid, (-y2, -x2, _neg(yt2), _neg(xt2))]


def _refine(R: np.ndarray, v: np.ndarray, mseq: str, steps: int = 6) -> np.ndarray:
    """Newton steps on moving-axes angles ``v`` (N, 3) so that R1(a)·R2(b)·R3(c) rebuilds ``R`` (N, 3, 3).

    Near gimbal lock the atan2 formulas give a and c each with an error ~ε/|sin θ| (or /|cos θ|), so
    the determined combination a ± c, and with it the rebuilt matrix, is off by that much. The residual
    rotation Rc(v)ᵀ·R is computed to ε; its rotation vector ω = J·δ with J's columns (R2R3)ᵀe1, R3ᵀe2,
    e3 (body rates), and δ = J⁻¹ω moves v onto R. J is near-singular only along the undetermined
    combination, whose error does not show in the rebuilt matrix.
    """
    v = np.array(v, dtype=float)
    e = np.eye(3)
    ax = [_IDX[ch] for ch in mseq]
    for _ in range(steps):
        R1, R2, R3 = (rot3(mseq[n], v[:, n]) for n in range(3))
        Rc = R1 @ R2 @ R3
        w = 0.5 * skew_vector(np.swapaxes(Rc, -1, -2) @ R)
        if not np.any(np.abs(w) > 1e-17):
            break
        R23t = np.swapaxes(R2 @ R3, -1, -2)
        J = np.stack((R23t @ e[ax[0]], np.swapaxes(R3, -1, -2) @ e[ax[1]],
                      np.broadcast_to(e[ax[2]], w.shape)), axis=-1)
        with np.errstate(all="ignore"):
            d = np.linalg.solve(J, w[..., None])[..., 0]
        ok = np.all(np.isfinite(d), axis=-1) & np.all(np.abs(d) < 1.0, axis=-1)
        v[ok] += d[ok]
    return v


def _rotation_angle_about(M: np.ndarray, axis: int) -> float:
    """t such that M = Rot(axis, t) (M must be such a rotation)."""
    j, k = (axis + 1) % 3, (axis + 2) % 3
    return math.atan2(float(M[k, j]), float(M[j, j]))


def angles_from_matrix(R, seq: str = "zyz", axes: str = "moving", *, names=None,
                     gimbal_tol: float = GIMBAL_TOL) -> list[Solution]:
    """All angle triples (radians) of rotation ``R`` for ``seq``/``axes`` (2.112, 2.120–2.122, 2.128, 2.138).

    Two branches in general; one :class:`Solution` with ``family``/``free`` at gimbal lock.
    ``names`` (three strings) name the angles in the labels and family notes. ``meta`` of each solution has
    ``atan2``: per angle ``(y, x, formula)`` as evaluated (moving-axes formula, indices 1-based), and
    at gimbal lock ``combination`` = {"coefficients", "value", "kind", "middle"}.
    """
    seq = check_sequence(seq, axes)
    R = np.asarray(R, dtype=float)
    if R.shape == (4, 4):
        R = R[:3, :3]
    if R.shape != (3, 3):
        from robocalc.errors import InputError

        raise InputError(note("euler.rotation_shape", shape=R.shape))
    proper = is_proper(seq)
    user_names = list(names) if names else (["φ", "θ", "ψ"] if proper else ["θ1", "θ2", "θ3"])
    # fixed axes = moving axes in reverse order with the angles reversed (§2.7.2.1)
    mseq = seq if axes == "moving" else seq[::-1]
    order = [0, 1, 2] if axes == "moving" else [2, 1, 0]   # user index n <- moving index order[n]
    mnames = [user_names[order.index(m)] for m in range(3)]

    v1, args, middle = _moving_formula(R, mseq)
    mid_name = mnames[1]
    sols: list[Solution] = []
    if middle < gimbal_tol:
        locked, s, t = _locked_combination(R, mseq, proper)
        # the free angle is the user's first one: moving index 0 (moving) or 2 (fixed)
        free_m = order[0]
        vals_m = np.array([0.0, locked, s * t]) if free_m == 0 else np.array([t, locked, 0.0])
        vals = wrap_angle(vals_m[order])
        kind = "sum" if s > 0 else "difference"
        a_name, c_name = mnames[0], mnames[2]
        combo = f"{a_name} {'+' if s > 0 else '−'} {c_name}"
        free_name = user_names[0]
        family = note("euler.gimbal_family", combo=combo, value=t, kind=kind, mid=mid_name,
                      locked=locked, free=free_name)
        coeffs = [0.0, 0.0, 0.0]
        coeffs[order.index(0)] = 1.0
        coeffs[order.index(2)] = float(s)
        meta = {"combination": {"coefficients": coeffs, "value": t, "kind": kind,
                                "middle": locked, "text": combo},
                "atan2": None, "middle_measure": middle, "sequence": seq, "axes": axes}
        sols.append(Solution(vals, label=note("euler.gimbal_lock", mid=mid_name, locked=locked),
                             family=family, free=(0,), meta=meta))
        return sols

    near = None
    if middle < REFINE_BELOW:
        v1 = wrap_angle(_refine(R[None], v1[None], mseq)[0])
        if middle < NEAR_GIMBAL_TOL:
            near = _near_family(R, mseq, mnames, proper)
    v2 = wrap_angle(np.array([v1[0] + math.pi, -v1[1] if proper else math.pi - v1[1], v1[2] + math.pi]))
    args2 = _second_branch_args(args, proper)
    if proper:
        labels = (note("euler.branch_proper_positive", mid=mid_name),
                  note("euler.branch_proper_negative", mid=mid_name))
    else:
        labels = (note("euler.branch_tait_bryan_inner", mid=mid_name),
                  note("euler.branch_tait_bryan_outer", mid=mid_name))
    for vals_m, a, lab, b in ((v1, args, labels[0], 1), (v2, args2, labels[1], 2)):
        user_args = [a[m] for m in order]
        meta = {"atan2": user_args, "branch": b, "middle_measure": middle, "sequence": seq, "axes": axes}
        if near is not None:
            meta["near_gimbal"] = near
        sols.append(Solution(wrap_angle(np.asarray(vals_m)[order]), label=lab, meta=meta))
    return sols


def _lock(R: np.ndarray, mseq: str, proper: bool) -> tuple[float, int]:
    """The locked middle angle nearest R's and the sign s of the determined combination a + s·c."""
    i, j = _IDX[mseq[0]], _IDX[mseq[1]]
    if proper:
        locked = 0.0 if R[i, i] > 0 else math.pi
        return locked, (1 if locked == 0.0 else -1)    # θ = 0: R = Ri(a + c); θ = π: R = Ri(a − c)·Rj(π)
    k = _IDX[mseq[2]]
    sb = 1 if _parity(i, j) * R[i, k] > 0 else -1
    return sb * math.pi / 2, _parity(i, j) * sb       # R = Ri(a + s·c)·Rj(±π/2)


def _locked_combination(R: np.ndarray, mseq: str, proper: bool) -> tuple[float, int, float]:
    """At (or near) gimbal lock: the locked middle angle, the sign s, and the value t of the
    determined combination a + s·c (R·Rj(locked)ᵀ is a rotation by t about the first axis)."""
    locked, s = _lock(R, mseq, proper)
    M = R @ rot3(mseq[1], locked).T
    return locked, s, wrap_angle(_rotation_angle_about(M, _IDX[mseq[0]]))


def _near_family(R, mseq, mnames, proper):
    """The note for branches near gimbal lock: the middle angle's distance from the lock and the
    combination a ± c (the family the branches approach), both as numbers."""
    locked, s, t = _locked_combination(R, mseq, proper)
    combo = f"{mnames[0]} {'+' if s > 0 else '−'} {mnames[2]}"
    return note("euler.near_gimbal", mid=mnames[1], locked=locked, combo=combo, value=t,
                kind="sum" if s > 0 else "difference")


# ---------------------------------------------------------------- the book's named sets

def euler_zyz(phi, theta, psi) -> np.ndarray:
    """The book's Euler angles (2.110): R = Rot(a,φ)·Rot(o,θ)·Rot(a,ψ) = Rz(φ)·Ry(θ)·Rz(ψ)."""
    return matrix_from_angles(np.stack(np.broadcast_arrays(phi, theta, psi), -1), "zyz", "moving")


def euler_zyz_from_matrix(R, **kw) -> list[Solution]:
    """(φ, θ, ψ) of (2.112), both branches: θ ∈ (0, π) and (−π, 0)."""
    return angles_from_matrix(R, "zyz", "moving", names=("φ", "θ", "ψ"), **kw)


def euler_zxz(phi, theta, psi) -> np.ndarray:
    """ZXZ Euler angles (2.115, with the (2,1) element corrected): Rz(φ)·Rx(θ)·Rz(ψ)."""
    return matrix_from_angles(np.stack(np.broadcast_arrays(phi, theta, psi), -1), "zxz", "moving")


def euler_zxz_from_matrix(R, **kw) -> list[Solution]:
    """(φ, θ, ψ) of (2.120)–(2.122) and the mirrored branch; θ = 0 and θ = π are both singular."""
    return angles_from_matrix(R, "zxz", "moving", names=("φ", "θ", "ψ"), **kw)


RPY_NAMES = ("φ", "ϑ", "η")   # yaw about a, pitch about o, roll about n (the book's §2.7.2.2)


def rpy(phi_a, phi_o, phi_n) -> np.ndarray:
    """The book's RPY (2.123): R = Rot(a,φ)·Rot(o,ϑ)·Rot(n,η) = Rz(yaw)·Ry(pitch)·Rx(roll).

    Arguments in the book's order (yaw φ=φa, pitch ϑ=φo, roll η=φn), not roll first as in many libraries.
    """
    return matrix_from_angles(np.stack(np.broadcast_arrays(phi_a, phi_o, phi_n), -1), "zyx", "moving")


def rpy_from_matrix(R, **kw) -> list[Solution]:
    """(φ, ϑ, η) of (2.128), both branches: ϑ ∈ (−90°, 90°) and (φ+π, π−ϑ, η+π)."""
    return angles_from_matrix(R, "zyx", "moving", names=RPY_NAMES, **kw)


def tait_bryan(angles, seq: str = "zxy", axes: str = "moving") -> np.ndarray:
    """Tait-Bryan angles (three different axes), e.g. Example 2.20's ZXY (2.135) = Rz(θ1)·Rx(θ2)·Ry(θ3)."""
    if is_proper(check_sequence(seq, axes)):
        from robocalc.errors import InputError

        raise InputError(note("euler.proper_not_tait_bryan", seq=seq))
    return matrix_from_angles(angles, seq, axes)


def tait_bryan_from_matrix(R, seq: str = "zxy", axes: str = "moving", **kw) -> list[Solution]:
    """(θ1, θ2, θ3) of a Tait-Bryan sequence (2.138 for ZXY), both branches; θ2 = ±90° is singular (2.139)."""
    if is_proper(check_sequence(seq, axes)):
        from robocalc.errors import InputError

        raise InputError(note("euler.proper_not_tait_bryan", seq=seq))
    return angles_from_matrix(R, seq, axes, names=("θ1", "θ2", "θ3"), **kw)


# ---------------------------------------------------------------- vectorised

class AnglesBatch(NamedTuple):
    first: np.ndarray    # (N, 3) branch 1 (proper: θ ∈ [0, π]; Tait-Bryan: θ ∈ [−π/2, π/2])
    second: np.ndarray   # (N, 3) the mirrored branch (equal to ``first`` where gimbal)
    gimbal: np.ndarray   # (N,) bool: gimbal lock; there the user's first angle is 0


def _plus_pi(a: np.ndarray) -> np.ndarray:
    return np.where(a > 0, a - np.pi, a + np.pi)


def angles_from_matrices(R, seq: str = "zyz", axes: str = "moving",
                       gimbal_tol: float = GIMBAL_TOL) -> AnglesBatch:
    """Vectorised :func:`angles_from_matrix` for (N, 3, 3) matrices: both branches and a gimbal mask.

    Pure numpy (arctan2 on slices); same values as the scalar path, gimbal rows included.
    """
    seq = check_sequence(seq, axes)
    R = np.asarray(R, dtype=float)
    if R.shape[-2:] == (4, 4):
        R = R[..., :3, :3]
    mseq = seq if axes == "moving" else seq[::-1]
    i, j = _IDX[mseq[0]], _IDX[mseq[1]]
    e = _parity(i, j)
    proper = is_proper(seq)
    if proper:
        k = 3 - i - j
        rii, rij, rik = R[..., i, i], R[..., i, j], R[..., i, k]
        sb = np.sqrt(rij * rij + rik * rik)
        a = np.arctan2(R[..., j, i], (-e) * R[..., k, i])
        b = np.arctan2(sb, rii)
        c = np.arctan2(rij, e * rik)
        middle = sb
    else:
        k = _IDX[mseq[2]]
        rii, rij = R[..., i, i], R[..., i, j]
        cb = np.sqrt(rii * rii + rij * rij)
        a = np.arctan2((-e) * R[..., j, k], R[..., k, k])
        b = np.arctan2(e * R[..., i, k], cb)
        c = np.arctan2((-e) * rij, rii)
        middle = cb
    gimbal = middle < gimbal_tol
    first = np.stack((a, b, c), axis=-1)
    near = (middle < REFINE_BELOW) & ~gimbal
    if np.any(near):     # as the scalar path: Newton steps so that the branch rebuilds R
        first[near] = wrap_angle(_refine(R[near], first[near], mseq))
        a, b, c = first[..., 0], first[..., 1], first[..., 2]
    second = np.stack((_plus_pi(a), -b if proper else np.where(b > 0, np.pi - b, -np.pi - b),
                       _plus_pi(c)), axis=-1)
    if axes == "fixed":
        first, second = first[..., ::-1].copy(), second[..., ::-1].copy()
    if np.any(gimbal):
        v = _gimbal_rows(R[gimbal], mseq, proper, axes)
        first[gimbal] = v
        second[gimbal] = v
    return AnglesBatch(first, second, gimbal)


def _gimbal_rows(Rg: np.ndarray, mseq: str, proper: bool, axes: str) -> np.ndarray:
    """Vectorised gimbal-lock representatives (same values as :func:`angles_from_matrix`), user order."""
    i, j = _IDX[mseq[0]], _IDX[mseq[1]]
    e = _parity(i, j)
    if proper:
        up = Rg[:, i, i] > 0
        locked = np.where(up, 0.0, np.pi)
        s = np.where(up, 1.0, -1.0)
    else:
        k = _IDX[mseq[2]]
        sb = np.where(e * Rg[:, i, k] > 0, 1.0, -1.0)
        locked = sb * (np.pi / 2)
        s = e * sb
    M = Rg @ np.swapaxes(rot3(mseq[1], locked), -1, -2)
    j1, k1 = (i + 1) % 3, (i + 2) % 3
    t = wrap_angle(np.arctan2(M[:, k1, j1], M[:, j1, j1]))
    zero = np.zeros_like(t)
    if axes == "moving":      # the user's first angle is moving index 0
        vals = np.stack((zero, locked, s * t), axis=-1)
    else:                     # user order is reversed; the user's first angle is moving index 2
        vals = np.stack((zero, locked, t), axis=-1)
    return np.atleast_2d(wrap_angle(vals))


def rpy_from_matrices(R) -> AnglesBatch:
    """Vectorised (2.128) for (N, 3, 3) → (N, 3) [φ yaw, ϑ pitch, η roll]."""
    return angles_from_matrices(R, "zyx", "moving")


# ---------------------------------------------------------------- the book's own formulas (for --steps)

def book_atan2_arguments(R, seq: str, values) -> list[tuple[float, float, str, str]] | None:
    """The atan2 arguments of the book's sequential solutions, evaluated for one branch ``values``.

    ZYZ (2.112), ZXZ (2.120)–(2.122), RPY = zyx (2.128), ZXY (2.138, written with atan2); moving axes only.
    Each entry is (y, x, y_text, x_text); ``None`` for the other sequences (use the general formula).
    For the mirrored branch the first angle is atan2(−y, −x), as the book's "or" alternatives say.
    """
    R = np.asarray(R, dtype=float)[:3, :3]
    (nx, ox, ax), (ny, oy, ay), (nz, oz, az) = R.tolist()
    f = float(values[0])
    cf, sf = math.cos(f), math.sin(f)
    if seq == "zyz":
        g = 1.0 if values[1] >= 0 else -1.0
        return [(g * ay, g * ax, "a_y" if g > 0 else "−a_y", "a_x" if g > 0 else "−a_x"),
                (ax * cf + ay * sf, az, "a_x·Cφ + a_y·Sφ", "a_z"),
                (-nx * sf + ny * cf, -ox * sf + oy * cf, "−n_x·Sφ + n_y·Cφ", "−o_x·Sφ + o_y·Cφ")]
    if seq == "zxz":
        g = 1.0 if values[1] >= 0 else -1.0
        neg = "" if g > 0 else "−"
        return [(g * ax, -g * ay, f"{neg}r13", _neg(f"{neg}r23")),
                (ax * sf - ay * cf, az, "r13·Sφ − r23·Cφ", "r33"),
                (g * nz, g * oz, f"{neg}r31", f"{neg}r32")]
    if seq == "zyx":
        g = 1.0 if abs(wrap_angle(values[1])) <= math.pi / 2 else -1.0
        return [(g * ny, g * nx, "n_y" if g > 0 else "−n_y", "n_x" if g > 0 else "−n_x"),
                (-nz, nx * cf + ny * sf, "−n_z", "n_x·Cφ + n_y·Sφ"),
                (ax * sf - ay * cf, -ox * sf + oy * cf, "a_x·Sφ − a_y·Cφ", "−o_x·Sφ + o_y·Cφ")]
    if seq == "zxy":
        g = 1.0 if abs(wrap_angle(values[1])) <= math.pi / 2 else -1.0
        neg = "" if g > 0 else "−"
        return [(-g * ox, g * oy, _neg(f"{neg}r12"), f"{neg}r22"),
                (oz, g * math.hypot(ox, oy), "r32", f"{neg}√(r12² + r22²)"),
                (-g * nz, g * az, _neg(f"{neg}r31"), f"{neg}r33")]
    return None


# ---------------------------------------------------------------- exact (sympy, only on request)

def angles_from_matrix_exact(M, seq: str, axes: str = "moving"):
    """Exact angle triples (sympy) for an exactly orthonormal sympy matrix, in the order of
    :func:`angles_from_matrix`'s branches; ``None`` when M is not exactly a rotation. Imports sympy."""
    import sympy as sp

    seq = check_sequence(seq, axes)
    M = sp.Matrix(M)
    if M.shape == (4, 4):
        M = M[:3, :3]
    if M.shape != (3, 3):
        return None
    if any(sp.simplify(e) != 0 for e in (M.T * M - sp.eye(3))) or sp.simplify(M.det() - 1) != 0:
        return None
    mseq = seq if axes == "moving" else seq[::-1]
    order = [0, 1, 2] if axes == "moving" else [2, 1, 0]
    i, j = _IDX[mseq[0]], _IDX[mseq[1]]
    e = _parity(i, j)
    S = lambda x: sp.nsimplify(sp.simplify(x))  # noqa: E731
    at = lambda y, x: sp.simplify(sp.atan2(S(y), S(x)))  # noqa: E731
    if is_proper(seq):
        k = 3 - i - j
        sb = sp.sqrt(S(M[i, j] ** 2 + M[i, k] ** 2))
        gimbal = S(sb) == 0
        y0, x0, y2, x2 = M[j, i], -e * M[k, i], M[i, j], e * M[i, k]
        b1, b2 = at(sb, M[i, i]), at(-sb, M[i, i])
    else:
        k = _IDX[mseq[2]]
        cb = sp.sqrt(S(M[i, i] ** 2 + M[i, j] ** 2))
        gimbal = S(cb) == 0
        y0, x0, y2, x2 = -e * M[j, k], M[k, k], -e * M[i, j], M[i, i]
        b1, b2 = at(e * M[i, k], cb), at(e * M[i, k], -cb)
    if gimbal:
        if is_proper(seq):
            locked = sp.Integer(0) if S(M[i, i]) > 0 else sp.pi
            s = 1 if locked == 0 else -1
        else:
            sgn = 1 if S(e * M[i, k]) > 0 else -1
            locked = sgn * sp.pi / 2
            s = e * sgn
        c, sn = sp.cos(locked), sp.sin(locked)
        Rj = sp.eye(3)
        jj, kk = (j + 1) % 3, (j + 2) % 3
        Rj[jj, jj], Rj[kk, kk], Rj[kk, jj], Rj[jj, kk] = c, c, sn, -sn
        Mm = M * Rj.T
        t = at(Mm[(i + 2) % 3, (i + 1) % 3], Mm[(i + 1) % 3, (i + 1) % 3])
        vals_m = [0, locked, s * t] if order[0] == 0 else [t, locked, 0]
        return [[sp.simplify(vals_m[m]) for m in order]]
    v1 = [at(y0, x0), b1, at(y2, x2)]
    v2 = [at(-y0, -x0), b2, at(-y2, -x2)]
    return [[v[m] for m in order] for v in (v1, v2)]
