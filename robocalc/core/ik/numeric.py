"""Numeric inverse kinematics for any D-H robot: damped least squares (Levenberg–Marquardt).

Used where no closed form exists (the book, §2.9: "numerical methods are used"). Several
seeded starts run together (vectorised); every converged start is wrapped, fitted into the
joint limits and kept when distinct. The geometric Jacobian (rows dx dy dz δx δy δz,
:mod:`robocalc.core.jacobian`) comes from the same pass over the link matrices A_i as the pose.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core import solutions
from robocalc.core.axis_angle import rotation_vector
from robocalc.core.ik._common import scale as _scale
from robocalc.core.jacobian import fk_jacobian
from robocalc.core.notes import note
from robocalc.errors import NoSolutionError

RES_TOL = 1e-10      # position and orientation residual a start must reach


def _error(Tq: np.ndarray, Tt: np.ndarray, mode: str) -> np.ndarray:
    ep = Tt[..., :3, 3] - Tq[..., :3, 3]
    if mode == "xyz":
        return ep
    if mode == "xy":
        return ep[..., :2]
    eo = rotation_vector(Tt[..., :3, :3] @ np.swapaxes(Tq[..., :3, :3], -1, -2))
    if mode == "xyphi":
        return np.concatenate([ep[..., :2], eo[..., 2:3]], axis=-1)
    return np.concatenate([ep, eo], axis=-1)


def _limits(robot):
    lo = np.full(robot.n, -np.inf)
    hi = np.full(robot.n, np.inf)
    for i, j in enumerate(robot.joints):
        if j.limits is not None:
            lo[i], hi[i] = j.limits
    return lo, hi


def seeds(robot, count: int, rng_seed: int = 0, q0=None) -> np.ndarray:
    """Start configurations: q0 (or the limits' middle / zero) and ``count − 1`` uniform draws."""
    rng = np.random.default_rng(rng_seed)
    lo, hi = _limits(robot)
    L = _scale(robot)
    rev = np.array([j.revolute for j in robot.joints])
    a = np.where(np.isfinite(lo), lo, np.where(rev, -np.pi, -L))
    b = np.where(np.isfinite(hi), hi, np.where(rev, np.pi, L))
    first = np.asarray(q0, dtype=float) if q0 is not None else np.clip(np.zeros(robot.n), a, b)
    rest = a + (b - a) * rng.random((max(count - 1, 0), robot.n))
    return np.vstack([first[None], rest])


_ROWS = {"pose": [0, 1, 2, 3, 4, 5], "xyz": [0, 1, 2], "xy": [0, 1], "xyphi": [0, 1, 5]}


def lm(robot, Tt: np.ndarray, q: np.ndarray, mode: str = "pose", max_iter: int = 100):
    """Levenberg–Marquardt from every row of q (S, n); returns q (S, n) and residuals (S, 2).

    Only prismatic limits are enforced while iterating: clamping angles stalls the descent, and
    a revolute result is fitted into its limits (mod 360°) afterwards, or dropped.
    """
    lo, hi = _limits(robot)
    rev = np.array([j.revolute for j in robot.joints])
    lo, hi = np.where(rev, -np.inf, lo), np.where(rev, np.inf, hi)
    rows = _ROWS[mode]
    q = np.clip(np.array(q, dtype=float), lo, hi)
    S, n = q.shape
    lam = np.full(S, 1e-3)
    Tq, J = fk_jacobian(robot, q)
    J = J[:, rows]
    e = _error(Tq, Tt, mode)
    cost = np.sum(e * e, axis=-1)
    active = np.ones(S, dtype=bool)
    stall = np.zeros(S, dtype=int)
    eye = np.eye(n)
    for it in range(max_iter):
        if it == 40:
            # a start still far off after 40 steps sits in a local minimum: stop it
            active &= np.sqrt(cost) < 1e-3
        idx = np.nonzero(active)[0]
        if idx.size == 0:
            break
        Ji = J[idx]
        JT = np.swapaxes(Ji, 1, 2)
        A = JT @ Ji
        g = (JT @ e[idx][..., None])[..., 0]
        diag = np.einsum("sii->si", A)
        A2 = A + (lam[idx][:, None] * (diag + 1e-9))[..., None] * eye
        try:
            dq = np.linalg.solve(A2, g[..., None])[..., 0]
        except np.linalg.LinAlgError:
            dq = (np.linalg.pinv(A2) @ g[..., None])[..., 0]
        qn = np.clip(q[idx] + dq, lo, hi)
        Tn, Jn = fk_jacobian(robot, qn)
        en = _error(Tn, Tt, mode)
        cn = np.sum(en * en, axis=-1)
        better = cn < cost[idx]
        bi = idx[better]
        q[bi], e[bi], cost[bi], J[bi] = qn[better], en[better], cn[better], Jn[better][:, rows]
        lam[bi] = np.maximum(lam[bi] / 3, 1e-12)
        wi = idx[~better]
        lam[wi] = lam[wi] * 4
        stall[wi] += 1
        stall[bi] = 0
        done = np.sqrt(cost[idx]) < RES_TOL * 1e-2
        active[idx[done]] = False
        active[idx[(stall[idx] > 8) | (lam[idx] > 1e8)]] = False
    return q, _residuals(e, mode)


def _residuals(e: np.ndarray, mode: str) -> np.ndarray:
    if mode == "pose":
        return np.stack([np.linalg.norm(e[:, :3], axis=-1), np.linalg.norm(e[:, 3:], axis=-1)], axis=-1)
    if mode == "xyphi":
        return np.stack([np.linalg.norm(e[:, :2], axis=-1), np.abs(e[:, 2])], axis=-1)
    return np.stack([np.linalg.norm(e, axis=-1), np.zeros(len(e))], axis=-1)


def fit_limits(robot, q: np.ndarray) -> np.ndarray | None:
    """Wrap R joints to (−180°, 180°] and shift by ±360° into their limits; None if impossible."""
    q = np.array(q, dtype=float)
    for i, j in enumerate(robot.joints):
        if j.revolute:
            q[i] = solutions.wrap_angle(q[i])
        if j.limits is not None:
            lo, hi = j.limits
            if j.revolute:
                for k in (0, 1, -1, 2, -2):
                    v = q[i] + 2 * math.pi * k
                    if lo - 1e-12 <= v <= hi + 1e-12:
                        q[i] = v
                        break
                else:
                    return None
            elif not (lo - 1e-12 <= q[i] <= hi + 1e-12):
                return None
    return q


def distinct(robot, qs: list[np.ndarray], tol: float = 1e-6) -> list[int]:
    """Indices of the first of each group of equal configurations (R joints mod 360°)."""
    return solutions.distinct(qs, [j.revolute for j in robot.joints], tol)


def free_joints(robot, q: np.ndarray, mode: str) -> list[int]:
    """Revolute joints whose axis passes through the tip, for a point target (xy, xyz).

    Turning such a joint leaves the point where it is, so its value is arbitrary: the starts
    would otherwise return one "distinct" solution per value they happened to end at.
    """
    if mode not in ("xy", "xyz"):
        return []
    _, J = fk_jacobian(robot, np.asarray(q, dtype=float)[None])
    tol = 1e-9 * _scale(robot)
    return [i for i, j in enumerate(robot.joints)
            if j.revolute and float(np.linalg.norm(J[0, :3, i])) < tol]


def _rest_free(robot, T: np.ndarray, q: np.ndarray, mode: str, tol: float) -> np.ndarray:
    """q with its free joints (see :func:`free_joints`) set to 0 (or into their limits), if the
    point is still reached."""
    free = free_joints(robot, q, mode)
    if not free:
        return q
    lo, hi = _limits(robot)
    q2 = np.array(q, dtype=float)
    for i in free:
        q2[i] = min(max(0.0, lo[i]), hi[i])
    Tq, _ = fk_jacobian(robot, q2[None])
    if np.linalg.norm(_error(Tq, T, mode)[0]) <= tol:
        return q2
    return q


def solve_numeric(robot, T: np.ndarray, *, mode: str = "pose", n_seeds: int = 64, rng_seed: int = 0,
                  q0=None, max_iter: int = 100, accept: float | None = None):
    """Distinct joint vectors reaching T (residual ≤ 1e-10 in position and orientation).

    ``accept``: a looser residual for a target with rounded entries that the arm cannot match
    exactly (the least-squares fit is kept). Returns a list of (q, residual pair); raises
    NoSolutionError when no start converges.
    """
    T = np.asarray(T, dtype=float)
    starts = seeds(robot, n_seeds, rng_seed, q0)
    q, res = lm(robot, T, starts, mode, max_iter)
    tol = RES_TOL * max(1.0, _scale(robot) / 10)
    otol = RES_TOL
    if accept:
        tol, otol = max(tol, accept), max(otol, accept)
    good = [(_rest_free(robot, T, q[i], mode, tol), res[i]) for i in range(len(q))
            if res[i, 0] <= tol and res[i, 1] <= otol]
    fitted = [(fit_limits(robot, qi), r) for qi, r in good]
    fitted = [(qi, r) for qi, r in fitted if qi is not None]
    if not fitted:
        best = res[np.argmin(res.sum(axis=1))]
        raise NoSolutionError(note("ik.numeric_failed", starts=len(starts), p=float(best[0]), o=float(best[1])))
    keep = distinct(robot, [qi for qi, _ in fitted])
    return [fitted[i] for i in keep]
