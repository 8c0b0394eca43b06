"""Solution branches returned by every inverse (Euler angles, axis-angle, IK, coordinates).

An inverse never returns a single silently chosen answer: it returns a list of
:class:`Solution`, one per branch, and marks a degenerate case (gimbal lock, θ = 0 or 180°,
a wrist singularity) with ``family`` — a sentence saying which combination of values is
determined — and ``free``, the indices of the values that may be chosen freely. The values
of such a solution are one representative member of the family (the free ones set to 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Solution:
    values: np.ndarray                 # angles in radians, lengths in the input's unit
    label: str = ""                    # e.g. "θ ∈ (0°, 180°)", "elbow up", "k, θ"
    family: str | None = None          # set when only a combination is determined
    free: tuple[int, ...] = ()         # indices that are arbitrary within the family
    meta: dict = field(default_factory=dict, compare=False)

    @property
    def degenerate(self) -> bool:
        return self.family is not None


def unique(solutions: list[Solution], tol: float = 1e-9, period: float | None = 2 * np.pi) -> list[Solution]:
    """Drop branches that coincide (mod ``period`` where given), keeping the first."""
    kept: list[Solution] = []
    for s in solutions:
        v = np.asarray(s.values, dtype=float)
        dup = False
        for k in kept:
            d = v - np.asarray(k.values, dtype=float)
            if period is not None:
                d = (d + period / 2) % period - period / 2
            if np.all(np.abs(d) <= tol):
                dup = True
                break
        if not dup:
            kept.append(s)
    return kept


def wrap_angle(x):
    """Wrap to (-π, π] (scalar or array)."""
    y = np.mod(np.asarray(x, dtype=float) + np.pi, 2 * np.pi) - np.pi
    y = np.where(y <= -np.pi + 1e-15, np.pi, y)
    return float(y) if np.ndim(y) == 0 else y
