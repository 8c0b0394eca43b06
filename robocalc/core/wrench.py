"""A wrench re-expressed in another frame (§4.6, (4.174)–(4.181)).

F = [f; m] = [Fx Fy Fz Mx My Mz] acts in the reference frame (m about its origin); B = [n o a p]
is a frame given in the reference frame. By (4.180) the same wrench in B is
ᴮf = (n·f, o·f, a·f) and ᴮm = (n·((f×p) + m), o·((f×p) + m), a·((f×p) + m)), the moment carried to
B's origin. Equivalently, by the power a wrench does on a differential motion (FᵀD = ᴮFᵀ·ᴮD) and
ᴮD = ᴮJ·D (4.176), F = (ᴮJ)ᵀ·ᴮF (4.179) with ᴮJ = [[Rᵀ, −RᵀS(p)], [0, Rᵀ]] (the differential motion
transform of (3.69); S(p)x = p × x). The two routes agree for an orthonormal B; for a B with rounded
entries (the book's 0.707) (4.180) uses the columns as printed and (ᴮJ)ᵀ is inverted, so they
differ by the rounding. A left-handed B (det R = −1, the book's second example 4.9) is reported;
the projection still runs.
"""

from __future__ import annotations

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.errors import InputError, SingularError


def skew(p) -> np.ndarray:
    """S(p): S(p)·x = p × x."""
    x, y, z = np.asarray(p, float)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _parts(T, F) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    T = np.asarray(T, float)
    F = np.asarray(F, float).ravel()
    if T.shape not in ((4, 4), (3, 4)):
        raise InputError(note("wrench.frame_shape", shape="×".join(map(str, T.shape))))
    if F.size != 6:
        raise InputError(note("wrench.n_values", got=F.size))
    return T[:3, :3], T[:3, 3], F[:3], F[3:]


def frame_notes(T) -> list[Note]:
    """What is unusual about B = [n o a p]: rounded entries (used as given, the rounded-rotation
    limit of :mod:`robocalc.core.transforms`), not orthonormal at all, or left-handed (det R < 0)."""
    from robocalc.core.transforms import EXACT_ROTATION_TOL, ROUNDED_ROTATION_TOL, rotation_error

    R = np.asarray(T, float)[:3, :3]
    err, det = rotation_error(R)
    out: list[Note] = []
    if err > ROUNDED_ROTATION_TOL:
        out.append(note("wrench.not_orthonormal", err=err, det=det, tol=ROUNDED_ROTATION_TOL))
    elif err > EXACT_ROTATION_TOL:
        out.append(note("wrench.rounded", err=err, det=det))
    if det < 0:
        out.append(note("wrench.left_handed", det=det))
    return out


def projection_terms(T, F) -> tuple[np.ndarray, np.ndarray]:
    """The intermediate vectors of (4.180): f × p and (f × p) + m (the moment about B's origin)."""
    _, p, f, m = _parts(T, F)
    fxp = np.cross(f, p)
    return fxp, fxp + m


def wrench_in_frame(T, F) -> np.ndarray:
    """ᴮF by (4.180): the projections of f and of (f × p) + m on B's columns n, o, a."""
    R, p, f, m = _parts(T, F)
    _, mm = projection_terms(T, F)
    return np.concatenate([R.T @ f, R.T @ mm])


def wrench_jacobian(T) -> np.ndarray:
    """ᴮJ = [[Rᵀ, −RᵀS(p)], [0, Rᵀ]] (4.176): ᴮD = ᴮJ·D, the differential motion in B ((3.69))."""
    R, p, _, _ = _parts(T, np.zeros(6))
    out = np.zeros((6, 6))
    out[:3, :3] = R.T
    out[:3, 3:] = -R.T @ skew(p)
    out[3:, 3:] = R.T
    return out


def wrench_in_frame_jacobian(T, F) -> np.ndarray:
    """ᴮF from F = (ᴮJ)ᵀ·ᴮF (4.179), solved for ᴮF; a singular B (no ᴮJ⁻ᵀ) raises SingularError."""
    _parts(T, F)
    BJ = wrench_jacobian(T)
    if np.linalg.matrix_rank(BJ) < 6:
        raise SingularError(note("wrench.singular_frame"))
    return np.linalg.solve(BJ.T, np.asarray(F, float).ravel())


def wrench_to_reference(T, FB) -> np.ndarray:
    """F = (ᴮJ)ᵀ·ᴮF (4.179): a wrench given in B back in the reference frame."""
    return wrench_jacobian(T).T @ np.asarray(FB, float).ravel()


def wrench_in_frame_exact(T, F):
    """(4.180) with sympy matrices: (ᴮf, ᴮm, f × p, (f × p) + m), exact where T and F are."""
    import sympy

    T, F = sympy.Matrix(T), sympy.Matrix(list(F))
    R, p = T[:3, :3], T[:3, 3]
    f, m = F[:3, 0], F[3:, 0]
    fxp = f.cross(p)
    mm = fxp + m
    simp = sympy.simplify
    return ((R.T * f).applyfunc(simp), (R.T * mm).applyfunc(simp), fxp.applyfunc(simp), mm.applyfunc(simp))


__all__ = ["skew", "frame_notes", "projection_terms", "wrench_in_frame", "wrench_jacobian",
           "wrench_in_frame_jacobian", "wrench_to_reference", "wrench_in_frame_exact"]
