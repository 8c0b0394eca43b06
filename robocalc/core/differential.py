"""Differential motion of §3.3–3.5: Trans(dx,dy,dz), linearised rotations, the operator Δ.

Conventions of the book: δ = (δx, δy, δz) are radians and small; the motion is about and along the
reference axes, T + dT = Trans(d)·R(k,dθ)·T (3.52), so dT = Δ·T (3.54) with
Δ = [[0,−δz,δy,dx],[δz,0,−δx,dy],[−δy,δx,0,dz],[0,0,0,0]] (3.56). Relative to the frame T itself
dT = T·ᵀΔ (3.63), ᵀΔ = T⁻¹ΔT (3.65), read off by the dot products (3.69). The inverse problems
(exercises 3.2 and 3.4) read Δ = dT·T⁻¹ and report how far it is from skew-symmetric; when one entry
of the data explains that residual, it is named (exercise 3.2's dn_z).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robocalc.core import transforms as tf
from robocalc.core.notes import Note, note

#: Δ's rotation block counts as skew-symmetric up to this fraction of its largest entry: the book's
#: data are rounded to 3–5 digits (exercise 3.2's dT to 1e-5, a residual ~1e-5 of entries ~0.05);
#: a misprint leaves far more (exercise 3.2: 0.0088)
SKEW_REL_TOL = 2e-3
#: and never below this absolute floor (a Δ of zeros)
SKEW_ABS_TOL = 1e-9
#: |δ| (rad) above which a rotation is not "differential": the first-order error exceeds ~2e-2
#: (exercise 3.3's δ = (0.2, 0.1, 0.3) is past it; Example 3.5's 0.108 is not)
SMALL_ROTATION = 0.2

#: the book's names of the entries of dT (3.61): column dn/do/da/dp, row x/y/z
DT_NAMES = [[f"d{c}_{r}" for c in "noap"] for r in "xyz"]
#: the entries of a frame: n_x ... p_z (2.17)
T_NAMES = [[f"{c}_{r}" for c in "noap"] for r in "xyz"]


def _vec3(v, what: str = "d") -> np.ndarray:
    from robocalc.errors import InputError

    a = np.asarray(v, dtype=float).ravel()
    if a.shape != (3,):
        raise InputError(note("differential.vector3", what=what, n=int(a.size)))
    return a


def skew(delta) -> np.ndarray:
    """[δ]×: the 3x3 block of Δ (3.56), so that [δ]×·p = δ × p."""
    x, y, z = _vec3(delta, "δ")
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def diff_trans(d) -> np.ndarray:
    """Trans(dx, dy, dz), the differential translation (3.41): Trans(d) of (2.29) with small d."""
    return tf.trans(*_vec3(d, "d"))


def diff_rot(axis: str, delta: float) -> np.ndarray:
    """Linearised Rot(x|y|z, δ) (3.42)–(3.44): sin δ ≈ δ, cos δ ≈ 1."""
    v = np.zeros(3)
    v[tf._axis_index(axis) % 3] = float(delta)
    return diff_rot_k(v)


def diff_rot_k(delta) -> np.ndarray:
    """R(k, dθ) = Rot(x,δx)·Rot(y,δy)·Rot(z,δz) to first order = I + [δ]× (3.49)–(3.50), 4x4."""
    return tf.homogeneous(np.eye(3) + skew(delta))


@dataclass(frozen=True)
class RotationComparison:
    """R(k, dθ) of (3.50) against the exact rotations it approximates (Example 3.5)."""

    linear: np.ndarray      # I + [δ]× (3.50), 3x3
    exact: np.ndarray       # R(k, dθ) exact: k = δ/|δ|, dθ = |δ| (2.59)
    product: np.ndarray     # Rot(x,δx)·Rot(y,δy)·Rot(z,δz) exact (3.49)
    error: float            # max |linear − exact|
    product_error: float    # max |linear − product|
    angle: float            # dθ = |δ| (rad)
    axis: np.ndarray | None  # k (None for δ = 0)


def compare_rotation(delta) -> RotationComparison:
    """(3.50) and the exact R(k, |δ|) (2.59) and Rx·Ry·Rz (3.49): the first-order error, O(|δ|²)."""
    dv = _vec3(delta, "δ")
    lin = np.eye(3) + skew(dv)
    ang = float(np.linalg.norm(dv))
    if ang > 0:
        k = dv / ang
        exact = tf.matrix_from_axis_angle(k, ang)
    else:
        k, exact = None, np.eye(3)
    prod = tf.rot3("x", dv[0]) @ tf.rot3("y", dv[1]) @ tf.rot3("z", dv[2])
    return RotationComparison(lin, exact, prod, float(np.max(np.abs(lin - exact))),
                              float(np.max(np.abs(lin - prod))), ang, k)


def small_rotation_note(delta) -> Note | None:
    """A note when |δ| is past SMALL_ROTATION: (3.50) is then a poor stand-in for the rotation."""
    c = compare_rotation(delta)
    return note("differential.not_small", angle=c.angle, error=c.error) if c.angle > SMALL_ROTATION else None


def delta_operator(d, delta) -> np.ndarray:
    """Δ = Trans(d)·R(k,dθ) − I (3.55), the matrix (3.56) of d and δ (rad)."""
    D = np.zeros((4, 4))
    D[:3, :3] = skew(delta)
    D[:3, 3] = _vec3(d, "d")
    return D


@dataclass(frozen=True)
class OperatorParts:
    """d and δ read from a 4x4 Δ (3.56), and how far Δ is from that form."""

    d: np.ndarray
    delta: np.ndarray            # from the skew part: δx = (Δ32 − Δ23)/2, ...
    skew_residual: float         # max |Δ_rot + Δ_rotᵀ|/2: 0 for a differential operator
    last_row_residual: float     # max |Δ[3]|: 0 for an operator
    tol: float                   # the residual accepted as rounding
    notes: list = field(default_factory=list)


def skew_tolerance(S) -> float:
    """The skew residual accepted as rounding for a rotation block S (SKEW_REL_TOL of its size)."""
    return max(SKEW_ABS_TOL, SKEW_REL_TOL * float(np.max(np.abs(np.asarray(S, float)))))


def delta_operator_inverse(Delta) -> OperatorParts:
    """d, δ from Δ (3.56): d = Δ[0:3, 3], δx = Δ32, δy = Δ13, δz = Δ21, via the skew part so that a
    non-skew Δ gives its nearest operator; the residual says how far Δ is from (3.56)."""
    from robocalc.errors import InputError

    D = np.asarray(Delta, dtype=float)
    if D.shape != (4, 4):
        raise InputError(note("transform.not_4x4", shape="x".join(map(str, D.shape))))
    S = D[:3, :3]
    A = (S - S.T) / 2
    res = float(np.max(np.abs(S + S.T))) / 2
    last = float(np.max(np.abs(D[3])))
    tol = skew_tolerance(S)
    notes = []
    if res > tol:
        notes.append(note("differential.not_skew", residual=res, tol=tol))
    if last > SKEW_ABS_TOL:
        notes.append(note("differential.last_row", residual=last))
    return OperatorParts(D[:3, 3].copy(), np.array([A[2, 1], A[0, 2], A[1, 0]]), res, last, tol, notes)


@dataclass(frozen=True)
class Applied:
    """dT = Δ·T (3.54) and T_new = T + dT (3.62), with how far T_new is from a frame."""

    dT: np.ndarray
    T_new: np.ndarray
    column_norms: np.ndarray     # |n|, |o|, |a| of T_new: 1 only to first order
    dots: np.ndarray             # n·o, n·a, o·a of T_new: 0 only to first order
    exact: np.ndarray            # Trans(d)·R(k,|δ|)·T, the motion (3.52) without linearising
    exact_error: float           # max |T_new − exact|
    notes: list = field(default_factory=list)


def apply_operator(Delta, T) -> Applied:
    """dT = Δ·T (3.54), T_new = T + dT (3.62), Example 3.7–3.8; T_new's column norms and dot
    products (the book's "sum of the column elements" is the sum of squares), and the exact motion."""
    D = np.asarray(Delta, dtype=float)
    T = np.asarray(T, dtype=float)
    dT = D @ T
    Tn = T + dT
    R = Tn[:3, :3]
    norms = np.linalg.norm(R, axis=0)
    dots = np.array([R[:, 0] @ R[:, 1], R[:, 0] @ R[:, 2], R[:, 1] @ R[:, 2]])
    parts = delta_operator_inverse(D)
    cmp_ = compare_rotation(parts.delta)
    exact = tf.trans(*parts.d) @ tf.homogeneous(cmp_.exact) @ T
    return Applied(dT, Tn, norms, dots, exact, float(np.max(np.abs(Tn - exact))), list(parts.notes))


@dataclass(frozen=True)
class Relative:
    """ᵀΔ, ᵀd, ᵀδ: the operator relative to the frame T (3.63)–(3.69), two ways."""

    T_Delta: np.ndarray          # by (3.69)
    T_d: np.ndarray              # [n·(δ×p + d), o·(δ×p + d), a·(δ×p + d)]
    T_delta: np.ndarray          # [δ·n, δ·o, δ·a]
    cross: np.ndarray            # δ × p
    dp: np.ndarray               # δ × p + d
    T_inv: np.ndarray            # T⁻¹ by (3.67)
    similarity: np.ndarray       # T⁻¹·Δ·T with the numerical inverse (3.65)
    difference: float            # max |(3.69) − T⁻¹ΔT|: 0 unless T is rounded
    notes: list = field(default_factory=list)


def relative_operator(T, d, delta) -> Relative:
    """ᵀΔ by the dot products (3.69) and by T⁻¹ΔT (3.65) (Examples 3.9, 3.10)."""
    T = np.asarray(T, dtype=float)
    dv, rv = _vec3(d, "d"), _vec3(delta, "δ")
    n, o, a, p = T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3]
    cross = np.cross(rv, p)
    dp = cross + dv
    T_delta = np.array([rv @ n, rv @ o, rv @ a])
    T_d = np.array([n @ dp, o @ dp, a @ dp])
    TD = delta_operator(T_d, T_delta)
    sim = np.linalg.inv(T) @ delta_operator(dv, rv) @ T
    diff = float(np.max(np.abs(TD - sim)))
    notes = []
    err, _ = tf.rotation_error(T[:3, :3])
    if diff > 1e-9:
        notes.append(note("differential.rounded_frame", err=err, difference=diff))
    return Relative(TD, T_d, T_delta, cross, dp, tf.homogeneous_inverse(T), sim, diff, notes)


def operator_from_relative(T, T_Delta) -> np.ndarray:
    """Δ = T·ᵀΔ·T⁻¹, the inverse of (3.65)."""
    T = np.asarray(T, dtype=float)
    return T @ np.asarray(T_Delta, dtype=float) @ np.linalg.inv(T)


@dataclass(frozen=True)
class Misprint:
    """The one entry of the data whose change makes Δ skew-symmetric."""

    entry: str                   # the book's name: dn_z of dT, or n_z of T2
    row: int
    col: int
    given: float
    value: float                 # what the rest of the data asks for
    d: np.ndarray                # d and δ with that entry corrected
    delta: np.ndarray


@dataclass(frozen=True)
class Recovered:
    """Δ, d, δ from a frame and its change (exercises 3.2, 3.4), with the skew-symmetry check."""

    Delta: np.ndarray            # dT·T⁻¹ as computed (not forced to the form (3.56))
    d: np.ndarray
    delta: np.ndarray
    dT: np.ndarray
    skew_residual: float
    tol: float
    misprint: Misprint | None
    relative: Relative           # ᵀΔ, ᵀd, ᵀδ of the recovered d, δ (corrected when a misprint is named)
    notes: list = field(default_factory=list)


def _find_misprint(T, dT) -> tuple[int, int, float] | None:
    """(row, col, value) of the one entry of dT's rotation columns whose change makes dT·T⁻¹
    skew-symmetric (within the rounding tolerance); None if no single entry, or several, do.

    Changing dT[i, j] by ε adds ε·(T⁻¹)[j] to row i of Δ only: the best ε is a least-squares fit
    of the symmetric part, found for each entry in closed form. The p column of dT does not touch
    Δ's rotation block, so only n, o, a entries can be named."""
    Ti = np.linalg.inv(T)
    S0 = (dT @ Ti)[:3, :3]
    sym0 = (S0 + S0.T) / 2
    found = []
    for i in range(3):
        for j in range(3):
            E = np.zeros((3, 3))
            E[i] = Ti[j, :3]
            symE = (E + E.T) / 2
            nn = float(np.sum(symE * symE))
            if nn < 1e-18:
                continue
            eps = -float(np.sum(sym0 * symE)) / nn
            S = S0 + eps * E
            if float(np.max(np.abs(S + S.T))) / 2 <= skew_tolerance(S):
                found.append((i, j, float(dT[i, j] + eps)))
    return found[0] if len(found) == 1 else None


def delta_from_change(T, dT, *, names=None, start=None) -> Recovered:
    """Δ = dT·T⁻¹ (inverse of (3.54)), d and δ read off (3.56), ᵀΔ relative to T (3.69); the
    skew-symmetry residual, and the misprinted entry of dT when one explains it (exercise 3.2).

    ``names`` are the entry names used in the note (DT_NAMES, or T_NAMES for the second frame of
    delta_from_frames); ``start`` adds that frame back to the named value (T2 = T1 + dT)."""
    from robocalc.errors import InputError, SingularError

    T = np.asarray(T, dtype=float)
    dT = np.asarray(dT, dtype=float)
    for M in (T, dT):
        if M.shape != (4, 4):
            raise InputError(note("transform.not_4x4", shape="x".join(map(str, M.shape))))
    if abs(np.linalg.det(T)) < 1e-12:
        raise SingularError(note("differential.singular_frame"))
    names = names or DT_NAMES
    Delta = dT @ np.linalg.inv(T)
    parts = delta_operator_inverse(Delta)
    notes: list[Note] = list(parts.notes)
    last_dT = float(np.max(np.abs(dT[3])))
    if last_dT > SKEW_ABS_TOL and not any(n.code == "differential.last_row" for n in notes):
        notes.append(note("differential.last_row", residual=last_dT))
    mis = None
    d, delta = parts.d, parts.delta
    if parts.skew_residual > parts.tol:
        found = _find_misprint(T, dT)
        if found is not None:
            i, j, value = found
            fixed = dT.copy()
            fixed[i, j] = value
            fp = delta_operator_inverse(fixed @ np.linalg.inv(T))
            base = 0.0 if start is None else float(np.asarray(start, float)[i, j])
            mis = Misprint(names[i][j], i, j, float(dT[i, j]) + base, value + base + 0.0, fp.d, fp.delta)
            d, delta = fp.d, fp.delta
            notes.append(note("differential.misprint", entry=mis.entry, given=mis.given, value=mis.value))
    rel = relative_operator(T, d, delta)
    return Recovered(Delta, d, delta, dT, parts.skew_residual, parts.tol, mis, rel, notes)


def delta_from_frames(T1, T2) -> Recovered:
    """Δ from two frames: dT = T2 − T1, Δ = dT·T1⁻¹ = T2·T1⁻¹ − I (exercise 3.4: Q = T2·T1⁻¹ = I + Δ).
    A misprint is named as the entry of T2."""
    T1 = np.asarray(T1, dtype=float)
    T2 = np.asarray(T2, dtype=float)
    return delta_from_change(T1, T2 - T1, names=T_NAMES, start=T1)
