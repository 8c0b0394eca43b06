"""Joint motion → frame motion (§3.9, Example 3.15, exercise 3.5): D = J·D_q → Δ (3.56) → dT = Δ·T
(3.54) → T_new = T + dT (3.62).

Two recipes, by name:

- ``book``: D = J·D_q put straight into Δ, as §3.9 and Example 3.15 do. Δ·T moves the hand origin
  by d + δ × p, so this is exact (to first order) only if J is Paul's spatial base Jacobian, whose
  translation rows are d = v − ω × p. With the §3.7 Jacobian (J0: velocity of the hand origin) it
  counts δ × p twice.
- ``exact``: J read as the §3.7 point-velocity Jacobian and carried to the spatial form
  [[I, [p]×], [0, I]]·J (``jacobian.spatial_from_base``), so that Δ·T moves the origin by J_v·D_q:
  right to first order.

The two differ only in T_new's origin, by δ × p. Rows the book drops (Example 3.15 drops δz) are
named; a dropped row of D is 0. Δ, dT, T_new come from :mod:`robocalc.core.differential`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from robocalc.core import differential as df
from robocalc.core import jacobian as jac
from robocalc.core.notes import note

RECIPES = ("book", "exact")
#: more rows than D's 6 are read only by dropping zero rows (exercise 3.5 prints 7): at most this many
MAX_ROWS = 12


@dataclass(frozen=True)
class Motion:
    """One recipe's pipeline: D into Δ (3.56), dT = Δ·T (3.54), T_new = T + dT (3.62)."""

    recipe: str
    J: np.ndarray            # 6×n: the Jacobian whose D goes into Δ
    D: np.ndarray            # (6,) dx dy dz δx δy δz
    Delta: np.ndarray
    dT: np.ndarray
    T_new: np.ndarray
    T_Delta: np.ndarray      # ᵀΔ = T⁻¹·Δ·T relative to T, by (3.69) (dT = T·ᵀΔ, (3.63))
    column_norms: np.ndarray
    dots: np.ndarray


@dataclass(frozen=True)
class FrameMotion:
    """Both recipes of §3.9 on one J, D_q, T; ``recipe`` is the one chosen."""

    recipe: str
    rows: list               # indices of D's rows that J gives (the others are 0)
    J: np.ndarray            # the given J with its rows in place, 6×n (zeros in dropped rows)
    dq: np.ndarray
    T: np.ndarray
    v: np.ndarray            # J_v·D_q: the hand origin's motion if J is the §3.7 Jacobian
    motions: dict            # recipe -> Motion
    difference: float        # max |T_new(book) − T_new(exact)| = max |δ × p|
    cross: np.ndarray        # δ × p
    notes: list = field(default_factory=list)
    fk: np.ndarray | None = None          # FK(q + D_q) for a robot
    fk_error: dict | None = None          # recipe -> max |T_new − FK(q + D_q)|

    @property
    def chosen(self) -> Motion:
        return self.motions[self.recipe]

    @property
    def other(self) -> Motion:
        return self.motions["exact" if self.recipe == "book" else "book"]


def check_recipe(recipe: str) -> str:
    from robocalc.errors import InputError

    r = str(recipe).strip().lower()
    if r not in RECIPES:
        raise InputError(note("frame_motion.unknown_recipe", recipe=recipe, choices=", ".join(RECIPES)))
    return r


def drop_zero_rows(J) -> tuple[np.ndarray, object]:
    """A J of more than 6 rows read as 6×n by dropping zero rows, when every choice of the rows to
    drop gives the same matrix (exercise 3.5's 7×4: three zero rows in a row); else InputError."""
    from robocalc.errors import InputError

    J = np.asarray(J, float)
    m = J.shape[0]
    if m <= 6:
        return J, None
    extra = m - 6
    zero = [i for i in range(m) if not np.any(J[i])]
    if m > MAX_ROWS or len(zero) < extra:
        raise InputError(note("frame_motion.too_many_rows", m=m))
    results = {tuple(map(tuple, np.delete(J, list(c), axis=0))) for c in combinations(zero, extra)}
    if len(results) != 1:
        raise InputError(note("frame_motion.too_many_rows", m=m))
    return np.array(next(iter(results))), note("frame_motion.zero_rows_dropped", m=m, k=extra)


def place_rows(J, rows=None) -> tuple[np.ndarray, list, list]:
    """J (m×n) with its rows named (jacobian.row_indices; all 6 in order by default) -> 6×n with
    zeros in the rows not given (the book's dropped rows, (3.134), Example 3.15), the row indices,
    and notes."""
    from robocalc.errors import InputError

    J = np.asarray(J, float)
    if J.ndim != 2:
        raise InputError(note("frame_motion.not_matrix"))
    notes = []
    if rows is None:
        J, n = drop_zero_rows(J)
        if n is not None:
            notes.append(n)
        if J.shape[0] != 6:
            raise InputError(note("frame_motion.name_rows", m=J.shape[0]))
        idx = list(range(6))
    else:
        idx = jac.row_indices(rows)
        if len(idx) != J.shape[0]:
            raise InputError(note("frame_motion.rows_count", m=J.shape[0], k=len(idx)))
    full = np.zeros((6, J.shape[1]))
    full[idx] = J
    return full, idx, notes


def _motion(recipe: str, J6, dq, T) -> Motion:
    D = J6 @ dq
    Delta = df.delta_operator(D[:3], D[3:])
    a = df.apply_operator(Delta, T)
    rel = df.relative_operator(T, D[:3], D[3:])
    return Motion(recipe, J6, D, Delta, a.dT, a.T_new, rel.T_Delta, a.column_norms, a.dots)


def frame_motion(J, dq, T, *, recipe: str = "book", rows=None, tol: float = 5e-5,
                 given: bool = True) -> FrameMotion:
    """D = J·D_q → Δ → dT = Δ·T → T_new by both recipes (§3.9); ``recipe`` picks the result.

    ``J`` is m×n, its rows those named in ``rows`` (default dx … δz); ``dq`` (n,) radians for R
    joints, lengths for P; ``T`` the current frame. A note when the recipes' T_new differ by more
    than ``tol`` (the data's precision). ``given`` says J is data (Example 3.15) rather than a
    robot's J0 (only the note's wording)."""
    from robocalc.errors import InputError

    recipe = check_recipe(recipe)
    J6, idx, notes = place_rows(J, rows)
    dq = np.asarray(dq, float).ravel()
    if dq.shape[0] != J6.shape[1]:
        raise InputError(note("frame_motion.dq_count", got=int(dq.shape[0]), n=int(J6.shape[1])))
    T = np.asarray(T, float)
    p = T[:3, 3]
    motions = {"book": _motion("book", J6, dq, T),
               "exact": _motion("exact", jac.spatial_from_base(J6, p), dq, T)}
    delta = motions["book"].D[3:]
    cross = np.cross(delta, p)
    diff = float(np.max(np.abs(motions["book"].T_new - motions["exact"].T_new)))
    small = df.small_rotation_note(delta)
    if small is not None:
        notes.append(small)
    if diff > tol:
        pe = motions["exact"].T_new[:3, 3]
        pb = motions["book"].T_new[:3, 3]
        if recipe == "book":
            f = dict(diff=diff, tol=tol, x=pe[0], y=pe[1], z=pe[2])
            notes.append(note("frame_motion.book_given", **f) if given else note("frame_motion.book_robot", **f))
        else:
            f = dict(diff=diff, tol=tol, x=pb[0], y=pb[1], z=pb[2])
            notes.append(note("frame_motion.exact_given", **f) if given else note("frame_motion.exact_robot", **f))
    v = J6[:3] @ dq
    return FrameMotion(recipe, idx, J6, dq, T, v, motions, diff, cross, notes)


def robot_frame_motion(robot, q, dq, *, recipe: str = "book", rows=None, tol: float = 5e-5) -> FrameMotion:
    """§3.9 for a robot: J0 at q (§3.7, base frame), D_q, both recipes, and FK(q + D_q) with each
    recipe's distance from it (the exact one is off by O(D_q²) only). Dropped rows of D are 0; a
    note when J0·D_q is not 0 there."""
    q = np.asarray(robot._q(q), float)
    dq = np.asarray(dq, float).ravel()
    T, J0 = jac.fk_jacobian(robot, q)
    notes = []
    Jg = J0
    if rows is not None:
        idx = jac.row_indices(rows)
        Jg = J0[idx]
        full = J0 @ dq if dq.shape[0] == J0.shape[1] else None
        if full is not None:
            for i in range(6):
                if i not in idx and abs(full[i]) > tol:
                    notes.append(note("frame_motion.row_dropped", row=jac.ROW_NAMES[i], value=float(full[i])))
    fm = frame_motion(Jg, dq, T, recipe=recipe, rows=rows, tol=tol, given=False)
    Tq = robot.fk(q + dq)
    err = {k: float(np.max(np.abs(m.T_new - Tq))) for k, m in fm.motions.items()}
    return FrameMotion(fm.recipe, fm.rows, fm.J, fm.dq, fm.T, fm.v, fm.motions, fm.difference, fm.cross,
                       notes + fm.notes, Tq, err)


__all__ = ["RECIPES", "Motion", "FrameMotion", "frame_motion", "robot_frame_motion", "place_rows",
           "drop_zero_rows", "check_recipe"]
