"""Frames (§2.2.3–2.2.4) and transform chains (§2.6): validity, completion (Ex. 2.3), chains (Ex. 2.13)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.core.transforms import rotation_error
from robocalc.errors import InputError, InvalidValueError, NoSolutionError, SingularError


@dataclass(frozen=True)
class FrameReport:
    """Residuals of the frame conditions (2.20) plus handedness a = n × o and the last row."""

    norms: tuple[float, float, float]          # |n|, |o|, |a|
    dots: tuple[float, float, float]           # n·o, n·a, o·a
    cross_error: float                         # ‖n × o − a‖
    det: float
    last_row_ok: bool
    has_last_row: bool
    tol: float

    @property
    def unit(self) -> bool:
        return all(abs(x - 1.0) <= self.tol for x in self.norms)

    @property
    def orthogonal(self) -> bool:
        return all(abs(x) <= self.tol for x in self.dots)

    @property
    def right_handed(self) -> bool:
        return self.cross_error <= max(self.tol, 1e-12) * 4 and self.det > 0

    @property
    def valid(self) -> bool:
        return self.unit and self.orthogonal and self.right_handed and self.last_row_ok


def check_frame(T, tol: float = 1e-6) -> FrameReport:
    """Check F = [n o a p; 0 0 0 1]: (2.20) n·o = n·a = o·a = 0, |n| = |o| = |a| = 1, and a = n × o."""
    T = np.asarray(T, dtype=float)
    if T.shape not in ((4, 4), (3, 4), (3, 3)):
        raise InputError(note("frame.shape_check", shape="x".join(map(str, T.shape))))
    n, o, a = T[:3, 0], T[:3, 1], T[:3, 2]
    has_last = T.shape[0] == 4
    last_ok = (not has_last) or bool(np.max(np.abs(T[3] - [0, 0, 0, 1])) <= tol)
    return FrameReport(
        norms=tuple(float(np.linalg.norm(v)) for v in (n, o, a)),
        dots=(float(n @ o), float(n @ a), float(o @ a)),
        cross_error=float(np.linalg.norm(np.cross(n, o) - a)),
        det=float(np.linalg.det(T[:3, :3])),
        last_row_ok=last_ok,
        has_last_row=has_last,
        tol=tol,
    )


# ---------------------------------------------------------------- completion (Ex. 2.3)

@dataclass(frozen=True)
class Completion:
    matrix: np.ndarray
    det: float

    @property
    def right_handed(self) -> bool:
        return self.det > 0


def _lines(R):
    """The six lines of R (columns then rows) as index lists; both are orthonormal for a rotation."""
    cols = [[(i, j) for i in range(3)] for j in range(3)]
    rows = [[(i, j) for j in range(3)] for i in range(3)]
    return cols + rows


def _unknown(R, line):
    return [ij for ij in line if np.isnan(R[ij])]


def _vals(R, line):
    return np.array([R[ij] for ij in line])


def _fill(R, cells, values):
    R = R.copy()
    for ij, v in zip(cells, values):
        R[ij] = v
    return R


def _branches(R, tol, rtol):
    """One deduction step on R (NaN = unknown): a list of candidate matrices, or None if stuck.

    A radicand below ``-tol`` has no root; one up to ``rtol`` is a double root (0).
    """
    lines = _lines(R)
    cols, rows = lines[:3], lines[3:]
    # 1. two complete columns (rows) fix the third up to sign: ±(u × v) (right-/left-handed)
    for group in (cols, rows):
        done = [k for k in range(3) if not _unknown(R, group[k])]
        todo = [k for k in range(3) if _unknown(R, group[k])]
        if len(done) >= 2 and todo:
            k = todo[0]
            i, j = (k + 1) % 3, (k + 2) % 3
            w = np.cross(_vals(R, group[i]), _vals(R, group[j]))
            return [_fill(R, group[k], s * w) for s in (1.0, -1.0)]
    # 2. orthogonality to a complete parallel line is linear in a single unknown: unique value
    for group in (cols, rows):
        full = [ln for ln in group if not _unknown(R, ln)]
        for ln in group:
            u = _unknown(R, ln)
            if len(u) != 1:
                continue
            for f in full:
                pos = ln.index(u[0])
                coef = _vals(R, f)[pos]
                if abs(coef) > 1e-9:
                    known = sum(_vals(R, f)[q] * R[ln[q]] for q in range(3) if q != pos)
                    return [_fill(R, u, [-known / coef])]
    # 3. a unit line with one unknown: x = ±√(1 − Σ known²)
    for ln in lines:
        u = _unknown(R, ln)
        if len(u) == 1:
            rest = 1.0 - sum(R[ij] ** 2 for ij in ln if ij != u[0])
            if rest < -tol:
                return []
            if rest <= rtol:          # a double root: 0 (within the rounding of the entries)
                return [_fill(R, u, [0.0])]
            x = np.sqrt(rest)
            return [_fill(R, u, [x]), _fill(R, u, [-x])]
    # 4. two unknowns on a line orthogonal to a complete parallel line: line ∩ circle
    for group in (cols, rows):
        full = [ln for ln in group if not _unknown(R, ln)]
        for ln in group:
            u = _unknown(R, ln)
            if len(u) != 2 or not full:
                continue
            f = _vals(R, full[0])
            q = [ln.index(c) for c in u]
            kq = [p for p in range(3) if p not in q][0]
            known = R[ln[kq]]
            a1, a2, b = f[q[0]], f[q[1]], -f[kq] * known       # a1 x + a2 y = b
            rr = 1.0 - known ** 2                                # x² + y² = rr
            nn = a1 * a1 + a2 * a2
            if nn < 1e-18:
                continue
            x0, y0 = a1 * b / nn, a2 * b / nn
            h2 = rr - b * b / nn
            if h2 < -tol:
                return []
            if max(h2, 0.0) / nn <= rtol:   # the line touches the circle: one point
                return [_fill(R, u, (x0, y0))]
            h = np.sqrt(h2 / nn)
            pts = [(x0 - a2 * h, y0 + a1 * h), (x0 + a2 * h, y0 - a1 * h)]
            return [_fill(R, u, pt) for pt in pts]
    return None


def complete_frame(T, tol: float = 1e-6, include_left_handed: bool = False,
                   rounded: bool = False) -> list[Completion]:
    """All orthonormal completions of a frame whose unknown entries are NaN, Example 2.3.

    Solves (2.20) for the unknowns of the rotation part; right-handed (det +1) ones first,
    left-handed ones (det −1, not frames) only with ``include_left_handed``. ``rounded``: the
    known entries are rounded (0.866 for √3/2), so an unknown whose square is within ``tol`` of 0
    is 0, and the conditions hold to ``10·tol``.
    """
    T = np.asarray(T, dtype=float)
    if T.shape not in ((4, 4), (3, 3)):
        raise InputError(note("frame.shape", shape="x".join(map(str, T.shape))))
    full = np.eye(4)
    full[: T.shape[0], : T.shape[1]] = T
    if T.shape == (4, 4):
        if np.isnan(T[:3, 3]).any():
            raise InputError(note("frame.position_unknown"))
        last = T[3]
        if np.isnan(last).any():
            full[3] = [0, 0, 0, 1]
        elif np.max(np.abs(last - [0, 0, 0, 1])) > tol:
            raise InvalidValueError(note("frame.last_row", row=last.tolist()))
    R0 = full[:3, :3].copy()
    big = np.abs(np.nan_to_num(R0)) > 1 + tol
    if big.any():
        i, j = (int(x) for x in np.argwhere(big)[0])
        raise NoSolutionError(note("frame.entry_range", row=i + 1, col=j + 1, value=float(R0[i, j])))
    rtol = tol if rounded else tol * tol
    stack, done, guard = [R0], [], 0
    while stack:
        guard += 1
        if guard > 10000:
            raise SingularError(note("frame.no_termination"))
        R = stack.pop()
        if not np.isnan(R).any():
            done.append(R)
            continue
        nxt = _branches(R, tol, rtol)
        if nxt is None:
            n = int(np.isnan(R).sum())
            raise SingularError(note("frame.too_few", n=n))
        stack.extend(reversed(nxt))
    out: list[Completion] = []
    known = ~np.isnan(R0)
    for R in done:
        err, _ = rotation_error(R)
        if err > max(tol, 1e-9) * 10 or np.max(np.abs(R[known] - R0[known]), initial=0) > tol * 10:
            continue
        if any(np.allclose(R, c.matrix[:3, :3], atol=10 * tol if rounded else 1e-9) for c in out):
            continue
        M = full.copy()
        M[:3, :3] = R + 0.0   # no -0.0 in the output
        out.append(Completion(M if T.shape == (4, 4) else R.copy(), float(np.linalg.det(R))))
    # right-handed first, then the book's habit: positive leading entries first
    out.sort(key=lambda c: (c.det < 0, tuple(-np.round(c.matrix[:3, :3].T.ravel(), 9))))
    if not include_left_handed:
        out = [c for c in out if c.right_handed]
    if not out:
        raise NoSolutionError(note("frame.no_completion"))
    return out


# ---------------------------------------------------------------- chains (Ex. 2.13, (2.76)–(2.79), (2.94))

def _inv(M) -> np.ndarray:
    """A general matrix inverse, on purpose not transforms.homogeneous_inverse: a chain's matrices
    are typed with the book's rounded entries (0.866), and X must satisfy the equation as written
    (frame solve checks its residual), which the transpose of a rounded rotation does not."""
    try:
        return np.linalg.inv(np.asarray(M, dtype=float))
    except np.linalg.LinAlgError:
        raise SingularError(note("frame.singular_chain")) from None


def _prod(ms: Sequence[np.ndarray]) -> np.ndarray:
    out = np.eye(4)
    for m in ms:
        out = out @ np.asarray(m, dtype=float)
    return out


def solve_chain(lhs: Sequence[np.ndarray | None], rhs: Sequence[np.ndarray]) -> np.ndarray:
    """X from A₁⋯X⋯Aₙ = B₁⋯Bₘ (X is the single ``None`` in ``lhs``), (2.79)/(2.94):

    X = (A₁⋯A_{i−1})⁻¹ · B₁⋯Bₘ · (A_{i+1}⋯Aₙ)⁻¹.
    """
    idx = [i for i, m in enumerate(lhs) if m is None]
    if len(idx) != 1 or any(m is None for m in rhs):
        raise InputError(note("frame.chain_one_unknown"))
    i = idx[0]
    before, after = lhs[:i], lhs[i + 1:]
    return _inv(_prod(before)) @ _prod(rhs) @ _inv(_prod(after))

