"""Joint-space trajectories of chapter 5 as piecewise polynomials (§5.5).

A :class:`Segment` is one polynomial q(τ) = a0 + a1·τ + … + an·τⁿ in its **local time**
τ = t − t0 on [t0, t1] (the book's τ_j, examples 5.3 and 5.5); a :class:`Trajectory` is a chain of
segments in global time t. Every family of §5.5 (linear, cubic, quintic, piecewise 3-2-3 / 4-2,
LSPB) returns a Trajectory, so that sampling, extremes, the jumps at the joins and plotting are
written once.

Values are **linear in the data**: a segment does not know units. The CLI passes joint values as
typed (degrees by default, as the book plans them), so exact data stay exact — ``exact`` holds the
coefficients as :class:`fractions.Fraction` (or sympy numbers) when they were computed exactly.

The one primitive of every boundary-condition system is :func:`derivative_row` (5.30): the row of
the Vandermonde-derivative matrix that imposes q⁽ᵏ⁾(τ) = value on a polynomial of a given degree.
"""

from __future__ import annotations

from math import comb, factorial
from typing import Any, Sequence

import numpy as np

#: names of the derivative orders: position, velocity, acceleration, jerk
ORDERS = ("q", "dq", "ddq", "dddq")


def falling(n: int, k: int) -> int:
    """n·(n−1)·…·(n−k+1): the factor of τ^(n−k) in dᵏ/dτᵏ τⁿ (0 when k > n)."""
    return factorial(n) // factorial(n - k) if k <= n else 0


def derivative_row(degree: int, order: int, tau: Any) -> list[Any]:
    """Row r with r·[a0 … a_degree] = q⁽ᵒʳᵈᵉʳ⁾(τ) (5.30); entries are of τ's type (float,
    Fraction or sympy), so one routine builds the float, the exact and the symbolic systems."""
    row: list[Any] = []
    for i in range(degree + 1):
        if i < order:
            row.append(0 * tau)
        else:
            row.append(falling(i, order) * tau ** (i - order))
    return row


def derivative_coeffs(coeffs: Sequence[Any], order: int = 1) -> list[Any]:
    """Ascending coefficients of the ``order``-th derivative (an empty derivative is [0])."""
    out = [falling(i, order) * c for i, c in enumerate(coeffs) if i >= order]
    return out or [0 * coeffs[0]] if len(coeffs) else [0]


def shift_coeffs(coeffs: Sequence[Any], t0: Any) -> list[Any]:
    """Ascending coefficients in global t of q(τ) with τ = t − t0 (binomial expansion): the form
    "in global time" of exercise 5.8 and example 5.3."""
    n = len(coeffs)
    out: list[Any] = [0 * coeffs[0] if n else 0] * n
    for i, a in enumerate(coeffs):
        for j in range(i + 1):
            out[j] = out[j] + a * comb(i, j) * (-t0) ** (i - j)
    return out


def polyval_ascending(coeffs: Sequence[float], x: Any) -> np.ndarray:
    """Horner's rule on ascending coefficients, vectorised over x."""
    x = np.asarray(x, dtype=float)
    cs = [float(c) for c in coeffs] or [0.0]
    y = np.full(x.shape, cs[-1])
    for c in reversed(cs[:-1]):
        # in place: no temporary per coefficient (10⁶ samples at numpy.polyval's speed, bench/trajectory.py)
        y *= x
        y += c
    return y


class Segment:
    """q(τ) = Σ a_i τ^i on [t0, t1], τ = t − t0 (local time).

    A plain class, not a dataclass: making one costs ~1 ms of every traj command's start-up."""

    __slots__ = ("t0", "t1", "coeffs", "exact", "meta")

    def __init__(self, t0: float, t1: float, coeffs: np.ndarray, exact: tuple | None = None,
                 meta: dict | None = None):
        self.t0 = t0
        self.t1 = t1
        self.coeffs = coeffs              # ascending, floats
        self.exact = exact                # the same coefficients exactly (Fraction / sympy), if known
        self.meta = {} if meta is None else meta

    def __repr__(self) -> str:
        return f"Segment({self.t0!r}, {self.t1!r}, {self.coeffs!r})"

    def __eq__(self, other) -> bool:
        return type(other) is Segment and (self.t0, self.t1, self.exact, self.meta) == \
            (other.t0, other.t1, other.exact, other.meta) and np.array_equal(self.coeffs, other.coeffs)

    @property
    def degree(self) -> int:
        """The degree of the polynomial (trailing zero coefficients dropped)."""
        nz = np.flatnonzero(np.abs(self.coeffs) > 0)
        return int(nz[-1]) if nz.size else 0

    @property
    def duration(self) -> float:
        return self.t1 - self.t0

    def coefficients(self, order: int = 0) -> np.ndarray:
        """Ascending local-time coefficients of q⁽ᵒʳᵈᵉʳ⁾."""
        return np.asarray(derivative_coeffs(list(self.coeffs), order), dtype=float)

    def value(self, t: Any, order: int = 0) -> np.ndarray:
        """q⁽ᵒʳᵈᵉʳ⁾ at global times t (no range check: a segment extends as a polynomial)."""
        t = np.asarray(t, dtype=float)
        return polyval_ascending(self.coefficients(order), t - self.t0 if self.t0 else t)

    def global_coeffs(self) -> np.ndarray:
        """Ascending coefficients in global time t."""
        return np.asarray(shift_coeffs([float(c) for c in self.coeffs], float(self.t0)), dtype=float)


class Trajectory:
    """A chain of segments in global time; segment k covers [t_k, t_{k+1})."""

    __slots__ = ("segments", "meta")

    def __init__(self, segments: list[Segment], meta: dict | None = None):
        self.segments = segments
        self.meta = {} if meta is None else meta

    def __repr__(self) -> str:
        return f"Trajectory({self.segments!r})"

    def __eq__(self, other) -> bool:
        return type(other) is Trajectory and self.segments == other.segments and self.meta == other.meta

    @property
    def t0(self) -> float:
        return self.segments[0].t0

    @property
    def t1(self) -> float:
        return self.segments[-1].t1

    @property
    def knots(self) -> list[float]:
        """The segment boundaries t0 < t1 < … (via points are the inner ones)."""
        return [self.segments[0].t0] + [s.t1 for s in self.segments]

    def index(self, t: Any) -> np.ndarray:
        """The segment of each time (times outside [t0, t1] take the first or last segment)."""
        inner = np.asarray([s.t1 for s in self.segments[:-1]], dtype=float)
        return np.searchsorted(inner, np.asarray(t, dtype=float), side="right")

    def evaluate(self, t: Any, order: int = 0) -> np.ndarray:
        """q⁽ᵒʳᵈᵉʳ⁾(t), vectorised; at a join the later segment's value (its right limit)."""
        t = np.asarray(t, dtype=float)
        if len(self.segments) == 1:
            return self.segments[0].value(t, order)
        idx = self.index(t)
        out = np.empty_like(t)
        for k, seg in enumerate(self.segments):
            mask = idx == k
            if np.any(mask):
                out[mask] = seg.value(t[mask], order)
        return out

    def sample(self, n: int, max_order: int = 2) -> tuple[np.ndarray, np.ndarray]:
        """n equally spaced times over [t0, t1] (both ends) and q, q̇, … up to ``max_order``
        (shape (max_order + 1, n))."""
        t = np.linspace(self.t0, self.t1, int(n))
        return t, np.vstack([self.evaluate(t, k) for k in range(max_order + 1)])

    def extremes(self, order: int) -> list[tuple[float, float]]:
        """(t, value) of the largest |q⁽ᵒʳᵈᵉʳ⁾| over the trajectory (every time it is reached,
        to 1e-9), from the roots of the next derivative in each segment and the segment ends."""
        cands: list[tuple[float, float]] = []
        for seg in self.segments:
            ts = [seg.t0, seg.t1]
            d = seg.coefficients(order + 1)
            if np.any(np.abs(d) > 0) and len(d) > 1:
                trimmed = np.trim_zeros(d, "b")
                if len(trimmed) > 1:
                    for r in np.roots(trimmed[::-1]):
                        if abs(r.imag) < 1e-9 and -1e-12 <= r.real <= seg.duration + 1e-12:
                            ts.append(seg.t0 + float(r.real))
            for t in ts:
                cands.append((t, float(seg.value(t, order))))
        if not cands:
            return []
        peak = max(abs(v) for _, v in cands)
        tol = 1e-9 * max(1.0, peak)
        out: list[tuple[float, float]] = []
        for t, v in sorted(cands):
            if abs(abs(v) - peak) <= tol and not any(abs(t - u) <= 1e-9 and abs(v - w) <= tol for u, w in out):
                out.append((t, v))
        return out

    def jumps(self, order: int, tol: float = 1e-9) -> list[tuple[float, float, float]]:
        """(t, left, right) at each inner join where q⁽ᵒʳᵈᵉʳ⁾ jumps (example 5.3's acceleration)."""
        out = []
        for a, b in zip(self.segments, self.segments[1:]):
            left, right = float(a.value(a.t1, order)), float(b.value(b.t0, order))
            if abs(left - right) > tol * max(1.0, abs(left), abs(right)):
                out.append((a.t1, left, right))
        return out
