"""Homogeneous transforms of §2.3–2.6: Trans, Rot, rotation about any axis, composition, inverse.

Angles are radians. Every 4x4 is ``[R p; 0 0 0 1]`` with columns n, o, a, p (2.17).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.errors import InputError, InvalidValueError, NotARotationError

#: axis name -> index; n, o, a are the moving frame's x, y, z (same matrices, other frame)
AXES = {"x": 0, "y": 1, "z": 2, "n": 0, "o": 1, "a": 2}
MOVING_AXES = frozenset("noa")
FIXED_AXES = frozenset("xyz")

#: ‖RᵀR − I‖_F up to which a matrix counts as a rotation written with rounded entries.
#: The book prints 3-decimal matrices, whose rounding stays below 2.5e-3 (Ex. 2.20: 1.8e-3);
#: 2-decimal ones (0.71) are off by more and need an explicit --force.
ROUNDED_ROTATION_TOL = 5e-3
#: ‖RᵀR − I‖_F below which a matrix is a rotation to working precision (no "rounded" note)
EXACT_ROTATION_TOL = 1e-9


def _axis_index(axis: str) -> int:
    try:
        return AXES[axis.strip().lower()]
    except (KeyError, AttributeError):
        raise InputError(note("transform.unknown_axis", axis=axis)) from None


def homogeneous(R=None, p=None) -> np.ndarray:
    """``[R p; 0 1]`` (2.17)/(2.28); R defaults to I, p to 0."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = np.asarray(R, dtype=float)
    if p is not None:
        T[:3, 3] = np.asarray(p, dtype=float).ravel()[:3]
    return T


def trans(dx: float, dy: float, dz: float) -> np.ndarray:
    """Trans(dx, dy, dz), pure translation (2.29)."""
    return homogeneous(p=(dx, dy, dz))


def rot3(axis: str, theta) -> np.ndarray:
    """R(x|y|z|n|o|a, θ), elementary rotation 3x3 (2.44)–(2.46); θ an array gives (..., 3, 3)."""
    i = _axis_index(axis)
    t = np.asarray(theta, dtype=float)
    c, s = np.cos(t), np.sin(t)
    j, k = (i + 1) % 3, (i + 2) % 3
    R = np.zeros(t.shape + (3, 3))
    R[..., i, i] = 1.0
    R[..., j, j] = c
    R[..., k, k] = c
    R[..., k, j] = s
    R[..., j, k] = -s
    return R


def rot(axis: str, theta: float) -> np.ndarray:
    """Rot(x|y|z|n|o|a, θ) as a 4x4 homogeneous matrix (2.44)–(2.46)."""
    return homogeneous(rot3(axis, theta))


def unit_axis(k) -> tuple[np.ndarray, float]:
    """The unit vector of ``k`` and its original length (the book normalises l first)."""
    k = np.asarray(k, dtype=float).ravel()
    if k.shape != (3,):
        raise InputError(note("transform.axis_components", n=k.size))
    n = float(np.linalg.norm(k))
    if not np.isfinite(n) or n < 1e-12:
        raise InvalidValueError(note("transform.zero_axis"))
    return k / n, n


def matrix_from_axis_angle(k, theta) -> np.ndarray:
    """R(k, θ) about the axis k, closed form (2.59) (Rodrigues); k need not be unit. Vectorised over θ."""
    l, _ = unit_axis(k)
    th = np.asarray(theta, dtype=float)
    c, s = np.cos(th)[..., None, None], np.sin(th)[..., None, None]
    K = np.array([[0.0, -l[2], l[1]], [l[2], 0.0, -l[0]], [-l[1], l[0], 0.0]])
    return c * np.eye(3) + s * K + (1 - c) * np.outer(l, l)


def axis_decomposition(k) -> tuple[float, float]:
    """α, β of (2.50)–(2.57): R(k,θ) = R(z,α)R(y,β)R(z,θ)R(y,−β)R(z,−α); α = 0 when d = 0."""
    l, _ = unit_axis(k)
    d = float(np.hypot(l[0], l[1]))
    alpha = float(np.arctan2(l[1], l[0])) if d > 1e-12 else 0.0
    beta = float(np.arctan2(d, l[2]))
    return alpha, beta


def rot_about_axis(k, theta: float, point=None) -> np.ndarray:
    """4x4 rotation about axis k; through P0: Trans(P0)·R(k,θ)·Trans(−P0) (2.49)."""
    T = homogeneous(matrix_from_axis_angle(k, theta))
    if point is None:
        return T
    p0 = np.asarray(point, dtype=float).ravel()
    if p0.shape != (3,):
        raise InputError(note("transform.point_coordinates", n=p0.size))
    return trans(*p0) @ T @ trans(*(-p0))


@dataclass(frozen=True)
class Step:
    """One motion of a sequence: its 4x4 and whether it is about the fixed or moving frame."""

    relative_to: str            # "fixed" | "moving"
    matrix: np.ndarray
    label: str = ""             # book notation, e.g. "R(y,180°)" (a formula, not a sentence)


def compose(steps: Iterable[Step | tuple], start=None) -> tuple[np.ndarray, list[np.ndarray]]:
    """Compose motions in time order (2.69), §2.5: fixed pre-multiplies, moving post-multiplies.

    Returns the product and the partial product after each step.
    """
    T = np.eye(4) if start is None else np.asarray(start, dtype=float).copy()
    partial: list[np.ndarray] = []
    for st in steps:
        rel, M = (st.relative_to, st.matrix) if isinstance(st, Step) else (st[0], st[1])
        M = np.asarray(M, dtype=float)
        if rel not in ("fixed", "moving"):
            raise InputError(note("transform.step_relative", rel=rel))
        with np.errstate(over="ignore", invalid="ignore"):   # a 1e308 overflow shows as ∞, for the caller
            T = M @ T if rel == "fixed" else T @ M
        partial.append(T.copy())
    return T, partial


def book_order(steps: Sequence[Step | tuple]) -> list[int]:
    """Indices of ``steps`` in the order their matrices stand in the product (Ex. 2.10)."""
    order: list[int] = []
    for i, st in enumerate(steps):
        rel = st.relative_to if isinstance(st, Step) else st[0]
        order = [i] + order if rel == "fixed" else order + [i]
    return order


def rotation_error(R) -> tuple[float, float]:
    """(‖RᵀR − I‖_F, det R): the orthonormality residual of (2.20)/(2.108) and the handedness."""
    R = np.asarray(R, dtype=float)
    return float(np.linalg.norm(R.T @ R - np.eye(3))), float(np.linalg.det(R))


def classify_rotation(R, exact_tol: float = EXACT_ROTATION_TOL) -> tuple[str, float, float]:
    """The one policy for rotations typed with rounded entries (the book's 0.866): returns
    (kind, ‖RᵀR − I‖_F, det R) with kind "exact" (err ≤ exact_tol, det > 0), "rounded"
    (err ≤ ROUNDED_ROTATION_TOL, det > 0: used as printed, with a note) or "invalid"."""
    err, det = rotation_error(R)
    if det > 0 and err <= exact_tol:
        return "exact", err, det
    if det > 0 and err <= ROUNDED_ROTATION_TOL:
        return "rounded", err, det
    return "invalid", err, det


#: the book's names of the entries of R = [n o a]: column n/o/a, row x/y/z (2.17)
ENTRY_NAMES = [[f"{c}_{r}" for c in "noa"] for r in "xyz"]


def misprinted_entry(R) -> tuple[int, int, float] | None:
    """(row, column, value) of the one entry whose replacement makes R a rotation (a misprint,
    Exercise 2.4's o_y = 0.189 for 0.819); None if no single entry, or more than one, does.

    A rotation equals its cofactor matrix (R = det R · R⁻ᵀ, det R = 1), and the cofactor of an
    entry is made of the other rows and columns only: it is the value the rest of R asks for
    (the cross product of the other two columns). Accepted within ROUNDED_ROTATION_TOL."""
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3) or not np.all(np.isfinite(R)) or classify_rotation(R)[0] != "invalid":
        return None
    found = []
    for i in range(3):
        for j in range(3):
            rows, cols = [r for r in range(3) if r != i], [c for c in range(3) if c != j]
            minor = R[np.ix_(rows, cols)]
            value = (-1) ** (i + j) * float(minor[0, 0] * minor[1, 1] - minor[0, 1] * minor[1, 0])
            fixed = R.copy()
            fixed[i, j] = value
            if classify_rotation(fixed)[0] != "invalid":
                found.append((i, j, value))
    return found[0] if len(found) == 1 else None


def misprint_note(R):
    """The note naming the misprinted entry of R (see misprinted_entry), or None."""
    found = misprinted_entry(R)
    if found is None:
        return None
    i, j, value = found
    return note("calc.misprint", entry=ENTRY_NAMES[i][j], given=float(np.asarray(R, float)[i, j]),
                value=value + 0.0)     # + 0.0: no "−0"


def forced_distance_note(given, used):
    """How far the rotation --force used is from the matrix given: the largest entry change."""
    given, used = np.asarray(given, float), np.asarray(used, float)
    i, j = np.unravel_index(int(np.argmax(np.abs(used - given))), given.shape)
    return note("calc.forced_distance", d=float(abs(used[i, j] - given[i, j])), entry=ENTRY_NAMES[i][j],
                given=float(given[i, j]), used=float(used[i, j]) + 0.0)


def nearest_rotation(R) -> np.ndarray:
    """The rotation closest to R in the Frobenius norm (polar factor via SVD, det +1)."""
    U, _, Vt = np.linalg.svd(np.asarray(R, dtype=float))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt)) or 1.0])
    return U @ D @ Vt


def check_rotation(R, tol: float = 1e-6, force: bool = False) -> tuple[np.ndarray, str | None]:
    """Validate a rotation matrix (RᵀR = I, det = +1) (2.80), (2.108)–(2.109).

    Returns (R, None) when valid; with ``force`` returns (nearest rotation, warning: a Note);
    otherwise raises :class:`NotARotationError` naming the error and det.
    """
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise InputError(note("rotation.not_3x3", shape=f"{R.shape[0]}x{R.shape[1] if R.ndim > 1 else 1}"))
    if not np.all(np.isfinite(R)):
        raise InvalidValueError(note("rotation.non_finite"))
    err, det = rotation_error(R)
    if err <= tol and det > 0:
        return R, None
    if det < 0 and err <= max(tol, ROUNDED_ROTATION_TOL):
        # orthonormal but left-handed: no rotation is near it, so --force does not repair it
        raise NotARotationError(note("calc.reflection", err=err, det=det), err, det)
    if not force:
        why, hint = note("rotation.not_rotation_at", err=err, det=det, tol=tol), misprint_note(R)
        raise NotARotationError(why + hint if hint else why, err, det)
    if abs(det) < 1e-9:
        raise NotARotationError(note("rotation.not_rotation_singular_at", err=err, det=det, tol=tol), err, det)
    Rn = nearest_rotation(R)
    warning = (note("rotation.nearest_reflection", err=err, det=det, tol=tol) if det < 0
               else note("rotation.nearest", err=err, det=det, tol=tol))
    # one line for every command: what was wrong, the entry that explains it, how far the repair went
    hint = misprint_note(R)
    return Rn, (warning + hint if hint else warning) + forced_distance_note(R, Rn)


def check_transform(T, tol: float = 1e-6, force: bool = False) -> tuple[np.ndarray, str | None]:
    """Validate a rigid homogeneous transform (2.17): rotation part and last row [0 0 0 1]."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        raise InputError(note("transform.not_4x4", shape="x".join(map(str, T.shape))))
    bottom = float(np.max(np.abs(T[3] - [0, 0, 0, 1])))
    if bottom > tol and not force:
        raise InvalidValueError(note("transform.last_row_is", row=T[3].tolist()))
    R, warning = check_rotation(T[:3, :3], tol, force)
    out = homogeneous(R, T[:3, 3])
    if bottom > tol:
        replaced = note("transform.last_row_replaced")
        warning = warning + replaced if warning else replaced
    return out, warning


def homogeneous_inverse(T) -> np.ndarray:
    """T⁻¹ = [Rᵀ  −Rᵀp; 0 1], rows n, o, a and −p·n, −p·o, −p·a (2.83)–(2.84), (3.67); no check.

    Batched over leading axes (..., 4, 4); a (..., 3, 3) rotation gives its transpose.
    """
    T = np.asarray(T, dtype=float)
    if T.shape[-2:] == (3, 3):
        return np.swapaxes(T, -1, -2).copy()
    if T.shape[-2:] != (4, 4):
        raise InputError(note("transform.not_4x4", shape="x".join(map(str, T.shape))))
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out = np.zeros(T.shape)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -(Rt @ T[..., :3, 3:4])[..., 0]
    out[..., 3, 3] = 1.0
    return out


def inverse_transform(T, tol: float = 1e-6, force: bool = False) -> np.ndarray:
    """T⁻¹ (2.83)–(2.84) of a validated rotation or rigid transform (see homogeneous_inverse)."""
    T = np.asarray(T, dtype=float)
    if T.shape == (3, 3):
        check_rotation(T, tol, force)
        return homogeneous_inverse(T)
    check_transform(T, tol, force)
    return homogeneous_inverse(T)


def apply(T, p, w: float = 1.0) -> np.ndarray:
    """T·[w·p; w] for a point (w ≠ 0, stored components w·p (2.6)); T·[p; 0] for a direction (2.5)."""
    T = np.asarray(T, dtype=float)
    p = np.asarray(p, dtype=float)
    if T.shape == (3, 3):
        T = homogeneous(T)
    if T.shape != (4, 4):
        raise InputError(note("transform.apply_shape", shape="x".join(map(str, T.shape))))
    if p.shape[-1] == 4:
        h = p
    elif p.shape[-1] == 3:
        # a direction (w = 0) keeps its components, (2.5); a point stores w·p, (2.6)
        h = np.concatenate([(w if w != 0 else 1.0) * p, np.full(p.shape[:-1] + (1,), float(w))], axis=-1)
    else:
        raise InputError(note("transform.point_shape", n=p.shape[-1]))
    return h @ T.T


def dehomogenise(h) -> np.ndarray:
    """(x/w, y/w, z/w) of a homogeneous vector (2.6); w = 0 is a direction, returned as is."""
    h = np.asarray(h, dtype=float)
    w = h[..., 3:4]
    return np.where(np.abs(w) > 1e-15, h[..., :3] / np.where(w == 0, 1, w), h[..., :3])
