"""Solution branches returned by every inverse (Euler angles, axis-angle, IK, coordinates).

An inverse never returns a single silently chosen answer: it returns a list of
:class:`Solution`, one per branch, and marks a degenerate case (gimbal lock, θ = 0 or 180°,
a wrist singularity) with ``family`` — a note saying which combination of values is
determined — and ``free``, the indices of the values that may be chosen freely. The values
of such a solution are one representative member of the family (the free ones set to 0).
Labels and families are :class:`~robocalc.core.notes.Note` (a code and fields, rendered by
:mod:`robocalc.messages`); ``str(label)`` is the English text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robocalc.core.notes import Note


@dataclass(frozen=True)
class Solution:
    values: np.ndarray                 # angles in radians, lengths in the input's unit
    label: Note | str = ""             # e.g. note("euler.branch_proper_positive", mid="θ"): "θ ∈ (0°, 180°)"
    family: Note | str | None = None   # set when only a combination is determined
    free: tuple[int, ...] = ()         # indices that are arbitrary within the family
    meta: dict = field(default_factory=dict, compare=False)

    @property
    def degenerate(self) -> bool:
        return self.family is not None


def distinct(values, periodic=True, tol: float = 1e-9) -> list[int]:
    """Indices of the first of each group of equal value vectors.

    ``periodic``: True, False, or one flag per entry — the entries that are angles, compared
    mod 2π (a revolute joint at θ and θ + 360° is one configuration).
    """
    V = np.asarray([np.asarray(v, dtype=float) for v in values], dtype=float)
    if len(V) == 0:
        return []
    # every pair at once (numeric IK hands in one vector a start, 64 by default)
    wrap = np.broadcast_to(np.asarray(periodic, dtype=bool), V.shape[1:])
    d = V[:, None] - V[None]
    d = np.where(wrap, wrap_angle(d), d)
    same = np.all(np.abs(d) <= tol, axis=tuple(range(2, d.ndim))).tolist()
    kept: list[int] = []
    for i, row in enumerate(same):
        if not any(row[k] for k in kept):
            kept.append(i)
    return kept


_TWO_PI = 2 * np.pi


def wrap_angle(x, *, positive: bool = False):
    """Wrap to (−π, π] (scalar or array); ``positive``: to [0, 2π) (the book's 243.4°, not −116.6°).

    An angle already in range comes back unchanged: fmod is exact, and so is the one ±2π
    that follows (Sterbenz).
    """
    a = np.asarray(x, dtype=float)
    if positive:
        y = np.mod(a, _TWO_PI)
        y = np.where(np.abs(y - _TWO_PI) < 1e-12, 0.0, y)
    else:
        y = np.fmod(a, _TWO_PI)
        y = np.where(y > np.pi, y - _TWO_PI, np.where(y < -np.pi, y + _TWO_PI, y))
        y = np.where(y <= -np.pi + 1e-15, np.pi, y)
    return float(y) if np.ndim(y) == 0 else y
