"""Numeric inverse kinematics for any D-H robot: damped least squares (Levenberg–Marquardt).

Used where no closed form exists (the book, §2.9: "numerical methods are used"). All seeded
starts of a pose — and in :func:`solve_many` those of many poses — iterate together, batch axis
last, so that numpy works on a few long arrays instead of many tiny ones. The pose and the
geometric Jacobian (rows dx dy dz δx δy δz) come from one pass over the chain
(:func:`robocalc.core.jacobian.fk_jacobian_batch`). A start leaves the batch when it converges,
stalls or sits in a local minimum, and when it has come within :data:`NEAR` of a solution
another start already reached. Every converged start is wrapped, fitted into the joint limits
and kept when distinct, in the order of the starts.

Every step is elementwise over the rows, so a pose's solutions do not depend on which other
poses share the batch nor on the chunk size.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core import solutions
from robocalc.core.axis_angle import rotation_vector
from robocalc.core.ik._common import scale as _scale
from robocalc.core.jacobian import fk_jacobian, fk_jacobian_batch
from robocalc.core.notes import note
from robocalc.errors import NoSolutionError

RES_TOL = 1e-10      # position and orientation residual a start must reach
CONVERGED = (RES_TOL * 1e-2) ** 2     # squared error at which a start stops
# a start this close (every joint, mod 360°) to a solution found already, and nearly converged,
# ends there: it is the solution distinct() would merge it into
NEAR = 1e-6
_NEAR_COST = 1e-16
CHUNK_ROWS = 4096    # starts (poses × seeds) iterated together by solve_many; no effect on results

_ROWS = {"pose": [0, 1, 2, 3, 4, 5], "xyz": [0, 1, 2], "xy": [0, 1], "xyphi": [0, 1, 5]}
_I1, _I2 = [1, 2, 0], [2, 0, 1]


def _error(R: np.ndarray, p: np.ndarray, Rt: np.ndarray, pt: np.ndarray, mode: str) -> np.ndarray:
    """Error rows (m, S) of hand (R (3, 3, S) by columns, p (3, S)) against the target.

    Position: p_t − p. Orientation: the rotation vector of Rt·Rᵀ (2.60)–(2.63), from its skew
    part ½·Σ r_c × t_c over the columns and its trace.
    """
    ep = pt - p
    if mode == "xyz":
        return ep
    if mode == "xy":
        return ep[:2]
    v = R[:, _I1] * Rt[:, _I2] - R[:, _I2] * Rt[:, _I1]
    w = 0.5 * v.sum(axis=0)
    # trace(Rt·Rᵀ) by two sums of 3: numpy sums 8 or more contiguous numbers pairwise, which
    # would make a row alone (S = 1) round differently from the same row in a batch
    c = 0.5 * ((R * Rt).sum(axis=0).sum(axis=0) - 1.0)
    s = np.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    th = np.arctan2(s, c)
    tiny = s < 1e-300
    eo = w * np.where(tiny, 1.0, th / np.where(tiny, 1.0, s))
    hard = (c < 0) & (s < 1e-3)
    if np.any(hard):
        # near 180° the skew part vanishes: the axis comes from the symmetric part
        k = np.nonzero(hard)[0]
        Rtk = np.broadcast_to(Rt, R.shape)[..., k]
        Re = np.einsum("cis,cjs->sij", Rtk, R[..., k])
        eo[:, k] = rotation_vector(Re).T
    if mode == "xyphi":
        return np.concatenate([ep[:2], eo[2:3]])
    return np.concatenate([ep, eo])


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


def _solve_spd(A: np.ndarray, g: np.ndarray) -> np.ndarray:
    """x with A·x = g for a batch of symmetric positive definite systems, A (n, n, S), g (n, S).

    Gaussian elimination without pivoting (A is damped, so its pivots are positive), written
    over the batch: np.linalg.solve costs ~2 µs a 6×6 system, this a few numpy calls in all.
    """
    n = A.shape[0]
    M = np.concatenate([A, g[:, None]], axis=1)
    for k in range(n - 1):
        f = M[k + 1:, k] / M[k, k]
        M[k + 1:, k + 1:] -= f[:, None] * M[k, None, k + 1:]
    x = np.empty_like(g)
    for k in range(n - 1, -1, -1):
        r = M[k, n]
        if k < n - 1:
            r = r - (M[k, k + 1:n] * x[k + 1:]).sum(axis=0)
        x[k] = r / M[k, k]
    return x


def _normal(J: np.ndarray) -> np.ndarray:
    """JᵀJ (n, n, S) of J (m, n, S), each entry summed over the m rows in order.

    On a long batch only the upper triangle is computed and mirrored (the (m, n, n, S) product
    of the short form is ~7 MB at 4096 rows); both forms give the same numbers, so a row's
    result does not depend on the batch it is in.
    """
    m, n, S = J.shape
    if S < 1024:
        return (J[:, :, None] * J[:, None]).sum(axis=0)
    A = np.empty((n, n, S))
    for i in range(n):
        r = (J[:, i, None] * J[:, i:]).sum(axis=0)
        A[i, i:] = r
        A[i + 1:, i] = r[1:]
    return A


class _Run:
    """The rows (starts) of one Levenberg–Marquardt run, batch axis last.

    ``Rt`` (3, 3, 1 or S) and ``pt`` (3, 1 or S): each row's target; ``pose`` (S,): the pose a
    row belongs to (rows are pose-major) and ``starts`` (S,) its start's number, used to end a
    start at a solution of its own pose; ``tol``: the (position, orientation) residuals a
    solution must reach. Without ``pose`` every row iterates to its own end (:func:`lm`).
    """

    def __init__(self, robot, Rt, pt, mode, max_iter, pose=None, starts=None, tol=None):
        self.robot, self.mode, self.max_iter = robot, mode, max_iter
        lo, hi = _limits(robot)
        rev = np.array([j.revolute for j in robot.joints])
        # only prismatic limits are enforced while iterating: clamping angles stalls the
        # descent, and a revolute result is fitted into its limits (mod 360°) afterwards
        self.clip = [(i, lo[i], hi[i]) for i in range(robot.n)
                     if not rev[i] and (np.isfinite(lo[i]) or np.isfinite(hi[i]))]
        self.rev = rev
        self.rows = _ROWS[mode]
        self.Rt, self.pt = Rt, pt
        self.pose, self.starts, self.tol = pose, starts, tol

    def _eval(self, q, Rt, pt):
        R, p, J = fk_jacobian_batch(self.robot, q)
        e = _error(R, p, Rt, pt, self.mode)
        if self.mode != "pose":
            J = J[self.rows]
        return e, J

    def run(self, q):
        """Iterate every row of q (S, n) to its end; returns q (n, S), e (m, S) and, per row,
        the index of the row whose solution it ended at (−1: none)."""
        q = np.array(q, dtype=float).T.copy()
        for i, a, b in self.clip:
            q[i] = np.clip(q[i], a, b)
        n, S = q.shape
        ended_at = np.full(S, -1)
        ids = np.arange(S)
        per_row = self.Rt.shape[-1] > 1
        Rt, pt = self.Rt, self.pt
        e, J = self._eval(q, Rt, pt)
        m = e.shape[0]
        # a row's whole state (q, e, J, cost) in one array: a step's accept/reject and the
        # retiring of rows are then one numpy call each, not one per piece
        Z = np.concatenate([q, e, J.reshape(m * n, S), (e * e).sum(axis=0)[None]])
        jz = n + m + m * n
        Q, E = q.copy(), e.copy()
        lam = np.full(S, 1e-3)
        stall = np.zeros(S, dtype=int)
        # for NEAR: the solutions found so far, by pose (NaN: none yet); rows are pose-major
        track = self.pose is not None
        if track:
            n_pose = int(self.pose[-1]) + 1 if S else 0
            k_start = S // max(n_pose, 1)
            found = np.full((n_pose, k_start, n), np.nan)
            pose = self.pose
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for it in range(1, self.max_iter + 1):
                s_ = Z.shape[1]
                q, e, J, cost = Z[:n], Z[n:n + m], Z[n + m:jz].reshape(m, n, s_), Z[jz]
                A = _normal(J)
                g = (J * e[:, None]).sum(axis=0)
                diag = A.reshape(n * n, -1)[:: n + 1]
                diag += lam * (diag + 1e-9)
                qn = q + _solve_spd(A, g)
                for i, a, b in self.clip:
                    qn[i] = np.clip(qn[i], a, b)
                en, Jn = self._eval(qn, Rt, pt)
                cn = (en * en).sum(axis=0)
                better = cn < cost
                Z = np.where(better, np.concatenate([qn, en, Jn.reshape(m * n, s_), cn[None]]), Z)
                cost = Z[jz]
                lam = np.where(better, np.maximum(lam / 3, 1e-12), lam * 4)
                stall = np.where(better, 0, stall + 1)
                done = (cost < CONVERGED) | (stall > 8) | (lam > 1e8)
                if it == 40:
                    # a start still far off after 40 steps sits in a local minimum: stop it
                    done |= cost >= 1e-6
                if it == self.max_iter:
                    done[:] = True
                if track:
                    near = ~done & (cost < _NEAR_COST)
                    if np.any(near):
                        k = np.nonzero(near)[0]
                        d = Z[:n, k].T[:, None] - found[pose[k]]
                        d = np.where(self.rev, solutions.wrap_angle(d), d)
                        hit = np.all(np.abs(d) <= NEAR, axis=-1)
                        first = np.argmax(hit, axis=-1)
                        ok = hit[np.arange(len(k)), first]
                        if np.any(ok):
                            done[k[ok]] = True
                            ended_at[ids[k[ok]]] = pose[k[ok]] * k_start + first[ok]
                if not np.any(done):
                    continue
                gi = ids[done]
                Zd = Z[:, done]
                Q[:, gi], E[:, gi] = Zd[:n], Zd[n:n + m]
                if track:
                    good = self._accepted(Zd[n:n + m]) & (ended_at[gi] < 0)
                    gk = gi[good]
                    found[pose[done][good], self.starts[gk]] = Zd[:n, good].T
                keep = ~done
                if not np.any(keep):
                    break
                Z, lam, stall, ids = Z[:, keep], lam[keep], stall[keep], ids[keep]
                if track:
                    pose = pose[keep]
                if per_row:
                    Rt, pt = Rt[..., keep], pt[:, keep]
        return Q, E, ended_at

    def _accepted(self, e):
        res = _residuals(e, self.mode)
        tol, otol = self.tol
        return (res[0] <= tol) & (res[1] <= otol)


def _target(T: np.ndarray):
    """Target rotation by columns (3, 3, N) and origin (3, N) of poses T (N, 4, 4)."""
    return np.ascontiguousarray(T[:, :3, :3].transpose(2, 1, 0)), np.ascontiguousarray(T[:, :3, 3].T)


def lm(robot, Tt: np.ndarray, q: np.ndarray, mode: str = "pose", max_iter: int = 100):
    """Levenberg–Marquardt from every row of q (S, n); returns q (S, n) and residuals (S, 2).

    Only prismatic limits are enforced while iterating: clamping angles stalls the descent, and
    a revolute result is fitted into its limits (mod 360°) afterwards, or dropped.
    """
    Rt, pt = _target(np.asarray(Tt, dtype=float)[None])
    Q, E, _ = _Run(robot, Rt, pt, mode, max_iter).run(q)
    return Q.T, _residuals(E, mode).T


def _residuals(e: np.ndarray, mode: str) -> np.ndarray:
    """(2, S): position and orientation residual norms of error rows e (m, S)."""
    if mode == "pose":
        return np.stack([np.sqrt((e[:3] * e[:3]).sum(axis=0)), np.sqrt((e[3:] * e[3:]).sum(axis=0))])
    if mode == "xyphi":
        return np.stack([np.sqrt((e[:2] * e[:2]).sum(axis=0)), np.abs(e[2])])
    return np.stack([np.sqrt((e * e).sum(axis=0)), np.zeros(e.shape[1])])


def fit_limits(robot, q: np.ndarray) -> np.ndarray | None:
    """Wrap R joints to (−180°, 180°] and shift by ±360° into their limits; None if impossible."""
    Q, ok = fit_limits_many(robot, np.asarray(q, dtype=float)[None])
    return Q[0] if ok[0] else None


def fit_limits_many(robot, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`fit_limits` for rows Q (K, n): the fitted rows and which of them fit."""
    Q = np.array(Q, dtype=float)
    ok = np.ones(len(Q), dtype=bool)
    for i, j in enumerate(robot.joints):
        if j.revolute:
            Q[:, i] = solutions.wrap_angle(Q[:, i])
        if j.limits is None:
            continue
        lo, hi = j.limits
        if j.revolute:
            v, fits = Q[:, i].copy(), np.zeros(len(Q), dtype=bool)
            for k in (-2, 2, -1, 1, 0):        # the first of 0, 1, −1, 2, −2 that fits wins
                w = Q[:, i] + 2 * math.pi * k
                f = (lo - 1e-12 <= w) & (w <= hi + 1e-12)
                v, fits = np.where(f, w, v), fits | f
            Q[:, i] = v
            ok &= fits
        else:
            ok &= (lo - 1e-12 <= Q[:, i]) & (Q[:, i] <= hi + 1e-12)
    return Q, ok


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
    Rt, pt = _target(np.asarray(T, dtype=float)[None])
    R, p, _ = fk_jacobian_batch(robot, q2[:, None])
    if np.linalg.norm(_error(R, p, Rt, pt, mode)[:, 0]) <= tol:
        return q2
    return q


def _tolerances(robot, accept):
    tol = RES_TOL * max(1.0, _scale(robot) / 10)
    otol = RES_TOL
    if accept:
        tol, otol = max(tol, accept), max(otol, accept)
    return tol, otol


def solve_many(robot, targets, *, mode: str = "pose", n_seeds: int = 64, rng_seed: int = 0,
               q0=None, max_iter: int = 100, accept: float | None = None,
               chunk_rows: int = CHUNK_ROWS) -> list:
    """:func:`solve_numeric` for N targets (N, 4, 4), their starts iterated together.

    Returns one entry a target: its list of (q, residual pair), or the NoSolutionError it
    raises alone. The same as N calls of :func:`solve_numeric`, whatever ``chunk_rows``.
    """
    T = np.asarray(targets, dtype=float).reshape(-1, 4, 4)
    starts = seeds(robot, n_seeds, rng_seed, q0)
    K = len(starts)
    tols = _tolerances(robot, accept)
    per_chunk = max(1, chunk_rows // K)
    out: list = []
    for c0 in range(0, len(T), per_chunk):
        Tc = T[c0:c0 + per_chunk]
        P = len(Tc)
        Rt, pt = _target(Tc)
        idx = np.repeat(np.arange(P), K)               # pose-major rows
        track = mode in ("pose", "xyphi")
        run = _Run(robot, Rt[..., idx], pt[:, idx], mode, max_iter,
                   pose=idx if track else None, starts=np.tile(np.arange(K), P), tol=tols)
        Q, E, ended_at = run.run(np.tile(starts, (P, 1)))
        res = _residuals(E, mode).T
        Qt = Q.T
        for k in range(P):
            rows = slice(k * K, (k + 1) * K)
            out.append(_collect(robot, Tc[k], mode, Qt[rows], res[rows], ended_at[rows] - k * K, tols))
    return out


def _collect(robot, T, mode, q, res, ended_at, tols):
    """One target's solutions from its starts' end points, in the order of the starts."""
    tol, otol = tols
    # a start that ended at another's solution stands for it, at its own place in the order;
    # of the starts standing for one solution only the first is needed (distinct() would keep
    # that one and drop the others)
    key = np.where(ended_at >= 0, ended_at, np.arange(len(q)))
    first = np.zeros(len(q), dtype=bool)
    first[np.unique(key, return_index=True)[1]] = True
    q, res = q[key], res[key]
    good = np.nonzero(first & (res[:, 0] <= tol) & (res[:, 1] <= otol))[0]
    if good.size == 0:
        best = res[np.argmin(res.sum(axis=1))]
        return NoSolutionError(note("ik.numeric_failed", starts=len(q), p=float(best[0]), o=float(best[1])))
    qg = q[good]
    if mode in ("xy", "xyz"):
        qg = np.array([_rest_free(robot, T, qi, mode, tol) for qi in qg])
    fitted, ok = fit_limits_many(robot, qg)
    fitted, r = fitted[ok], res[good][ok]
    if not len(fitted):
        best = res[np.argmin(res.sum(axis=1))]
        return NoSolutionError(note("ik.numeric_failed", starts=len(q), p=float(best[0]), o=float(best[1])))
    keep = distinct(robot, list(fitted))
    return [(fitted[i], r[i]) for i in keep]


def solve_numeric(robot, T: np.ndarray, *, mode: str = "pose", n_seeds: int = 64, rng_seed: int = 0,
                  q0=None, max_iter: int = 100, accept: float | None = None):
    """Distinct joint vectors reaching T (residual ≤ 1e-10 in position and orientation).

    ``accept``: a looser residual for a target with rounded entries that the arm cannot match
    exactly (the least-squares fit is kept). Returns a list of (q, residual pair); raises
    NoSolutionError when no start converges.
    """
    found = solve_many(robot, np.asarray(T, dtype=float)[None], mode=mode, n_seeds=n_seeds,
                       rng_seed=rng_seed, q0=q0, max_iter=max_iter, accept=accept)[0]
    if isinstance(found, NoSolutionError):
        raise found
    return found
