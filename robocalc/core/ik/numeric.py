"""Numeric inverse kinematics for any D-H robot: damped least squares (Levenberg–Marquardt).

Used where no closed form exists (the book, §2.9: "numerical methods are used"). All seeded
starts of a pose — and in :func:`solve_many` those of many poses — iterate together, batch axis
last, so that numpy works on a few long arrays instead of many tiny ones. The pose and the
geometric Jacobian (rows dx dy dz δx δy δz) come from one pass over the chain
(:class:`robocalc.core.jacobian.BatchChain`, two numpy calls a link). A start leaves the batch
when it converges, stalls or sits in a local minimum (:data:`LOCAL_MIN`), and when it has come
within :data:`NEAR` of a solution another start already reached. Every converged start is
wrapped, fitted into the joint limits and kept when distinct, in the order of the starts.

Every step is elementwise over the rows, so a pose's solutions do not depend on which other
poses share the batch nor on the chunk size.

Speed (issue 9 item 2, ``make bench``): a step costs ~100 numpy calls whatever the number of
rows, so a pose alone is bound by call overhead times its ~30 steps; in a batch the arithmetic
of ~1,300 start-steps a pose bounds it (cos/sin, JᵀJ and the 6×6 solve lead).
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core import solutions
from robocalc.core.axis_angle import rotation_vector
from robocalc.core.ik._common import scale as _scale
from robocalc.core.jacobian import BatchChain, fk_jacobian, fk_jacobian_batch
from robocalc.core.notes import note
from robocalc.errors import NoSolutionError

RES_TOL = 1e-10      # position and orientation residual a start must reach
CONVERGED = (RES_TOL * 1e-2) ** 2     # squared error at which a start stops
# a start this close (every joint, mod 360°) to a solution found already, and nearly converged,
# ends there: it is the solution distinct() would merge it into
NEAR = 1e-6
_NEAR_COST = 1e-16
# a start whose squared error is still at least this after so many steps sits in a local
# minimum: it stops. The step-20 rule only for a whole pose and as many joints as its 6 error
# rows: on 200 poses each of simple-6r and puma560, and on 200 and 300 more held out, no start
# it stops would have reached a solution that no other start reaches (a rule at steps 25 and 30
# too lost one on the held-out poses); where the solutions form a continuum (a point target,
# a redundant or planar arm) a start can crawl along it and arrive late, and is left to step 40
LOCAL_MIN = {20: 1e-1, 40: 1e-6}
LOCAL_MIN_CONTINUUM = {40: 1e-6}
CHUNK_ROWS = 4096    # starts (poses × seeds) iterated together by solve_many; no effect on results

_ROWS = {"pose": [0, 1, 2, 3, 4, 5], "xyz": [0, 1, 2], "xy": [0, 1], "xyphi": [0, 1, 5]}


def _error(R: np.ndarray, p: np.ndarray, Rt: np.ndarray, pt: np.ndarray, mode: str) -> np.ndarray:
    """Error rows (m, S) of hand (R (3, 3, S) by columns, p (3, S)) against the target.

    Position: p_t − p. Orientation: the rotation vector of Rt·Rᵀ (2.60)–(2.63), from its skew
    part ½·Σ r_c × t_c over the columns and its trace, both read off X = Σ_c r_c·t_cᵀ.
    """
    ep = pt - p
    if mode == "xyz":
        return ep
    if mode == "xy":
        return ep[:2]
    S = np.broadcast_shapes(R.shape, Rt.shape)[-1]
    # X[k, l] = Σ_c R[k, c]·Rt[l, c]; the sum over the outer axis adds the 3 columns in order,
    # whatever S: a row alone rounds as in a batch
    X = (R[:, :, None] * Rt[:, None]).sum(axis=0).reshape(9, S)
    w = X[[5, 6, 1]] - X[[7, 2, 3]]            # 2·Σ r_c × t_c: X[1,2] − X[2,1], …
    w *= 0.5
    c = X[0] + X[4] + X[8]
    c -= 1.0
    c *= 0.5
    s = np.sqrt(np.einsum("kr,kr->r", w, w))
    th = np.arctan2(s, c)
    e = np.empty((6, S))
    e[:3] = ep
    np.multiply(w, np.divide(th, s, out=np.ones(S), where=s >= 1e-300), out=e[3:])
    hard = (c < 0) & (s < 1e-3)
    if hard.any():
        # near 180° the skew part vanishes: the axis comes from the symmetric part
        k = np.nonzero(hard)[0]
        Rtk = np.broadcast_to(Rt, R.shape)[..., k]
        Re = np.einsum("cis,cjs->sij", Rtk, R[..., k])
        e[3:, k] = rotation_vector(Re).T
    if mode == "xyphi":
        return e[[0, 1, 5]]
    return e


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


def _solve_spd(M: np.ndarray) -> np.ndarray:
    """x with A·x = g for a batch of symmetric positive definite systems, M = [A g] (n, n+1, S).

    Gaussian elimination without pivoting (A is damped, so its pivots are positive), written
    over the batch and in place: np.linalg.solve costs ~0.5 µs a 6×6 system (LAPACK called per
    system), this ~30 numpy calls in all. The back substitution goes by columns (x_k, then its
    share taken from the rows above), so that it needs no sums over the rows.
    """
    n = M.shape[0]
    for k in range(n - 1):
        f = M[k + 1:, k] / M[k, k]
        M[k + 1:, k + 1:] -= f[:, None] * M[k, None, k + 1:]
    b = M[:, n]
    for k in range(n - 1, 0, -1):
        b[k] /= M[k, k]
        b[:k] -= M[:k, k] * b[k]
    b[0] /= M[0, 0]
    return b


def _normal(J: np.ndarray, out=None) -> np.ndarray:
    """JᵀJ (n, n, S) of J (m, n, S), each entry summed over the m rows in order.

    einsum sums over m in order for every S, so a row's result does not depend on the batch
    it is in (a test checks it).
    """
    return np.einsum("kir,kjr->ijr", J, J, out=out)


class _Found:
    """The solutions reached so far, by pose, for the NEAR rule: a table padded with NaN, each
    solution beside the number of the start that reached it."""

    def __init__(self, n_pose: int, rev: np.ndarray):
        self.q = np.full((n_pose, 4, len(rev)), np.nan)
        self.start = np.full((n_pose, 4), -1)
        self.count = np.zeros(n_pose, dtype=int)
        # d − P·rint(d/P) wraps an R joint's difference (P = 360°) and leaves a P joint's
        self.period = np.where(rev, 2 * math.pi, 0.0)
        self.inv_period = np.where(rev, 1 / (2 * math.pi), 0.0)

    def add(self, poses, starts, qs) -> None:
        for p, k, q in zip(poses.tolist(), starts.tolist(), qs):
            c = self.count[p]
            if c == self.q.shape[1]:
                self.q = np.concatenate([self.q, np.full_like(self.q, np.nan)], axis=1)
                self.start = np.concatenate([self.start, np.full_like(self.start, -1)], axis=1)
            self.q[p, c], self.start[p, c] = q, k
            self.count[p] = c + 1

    def first(self, poses: np.ndarray, qs: np.ndarray) -> np.ndarray:
        """Per row of qs (K, n): the lowest start number whose solution of the row's pose lies
        within NEAR of it in every joint (mod 360° for R), or −1."""
        w = int(self.count[poses].max())
        d = qs[:, None] - self.q[poses, :w]
        d -= self.period * np.rint(d * self.inv_period)
        hit = (np.abs(d) <= NEAR).all(axis=-1)
        big = np.iinfo(self.start.dtype).max
        k = np.where(hit, self.start[poses, :w], big).min(axis=-1, initial=big)
        return np.where(k == big, -1, k)


class _Run:
    """The rows (starts) of one Levenberg–Marquardt run, batch axis last.

    ``Rt`` (3, 3, 1 or S) and ``pt`` (3, 1 or S): each row's target; ``pose`` (S,): the pose a
    row belongs to (rows are pose-major) and ``starts`` (S,) its start's number, used to end a
    start at a solution of its own pose; ``tol``: the (position, orientation) residuals a
    solution must reach. Without ``pose`` every row iterates to its own end (:func:`lm`).
    """

    def __init__(self, robot, Rt, pt, mode, max_iter, pose=None, starts=None, tol=None):
        self.robot, self.mode, self.max_iter = robot, mode, max_iter
        self.chain = BatchChain(robot)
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

    def _eval(self, q, Rt, pt, out):
        """Write a candidate's state into ``out`` (rows of :meth:`run`'s Z) for rows q (n, S)."""
        n, m = q.shape[0], len(self.rows)
        R, p, J = self.chain(q)
        e = _error(R, p, Rt, pt, self.mode)
        if self.mode != "pose":
            J = J[self.rows]
        out[n:n + m] = e
        # the normal equations JᵀJ·δ = Jᵀe (augmented, row i = [(JᵀJ)_i, (Jᵀe)_i]) rather than J:
        # a rejected step retries with a larger λ from them, and einsum writes them in place
        # (``out`` is whole rows of a C-ordered array, so this reshape is a view, not a copy)
        M = out[n + m:-1].reshape(n, n + 1, -1)
        _normal(J, out=M[:, :n])
        np.einsum("kir,kr->ir", J, e, out=M[:, n])
        np.einsum("kr,kr->r", e, e, out=out[-1])

    def run(self, q):
        """Iterate every row of q (S, n) to its end; returns q (n, S), e (m, S) and, per row,
        the index of the row whose solution it ended at (−1: none)."""
        q = np.array(q, dtype=float).T.copy()
        for i, a, b in self.clip:
            q[i] = np.clip(q[i], a, b)
        n, S = q.shape
        m = len(self.rows)
        if S == 0:
            return q, np.zeros((m, 0)), np.full(0, -1)
        # a row's whole state in one array, so that a step's accept/reject and the retiring of
        # rows are one numpy call each: q | e | [JᵀJ Jᵀe] | cost, then λ and the rejected-step count
        jm, jc = n + m, n + m + n * (n + 1)
        jl, js = jc + 1, jc + 2
        Z = np.empty((jc + 3, S))
        Z[:n] = q
        Rt, pt = self.Rt, self.pt
        self._eval(q, Rt, pt, Z[:jl])
        Z[jl], Z[js] = 1e-3, 0.0
        out = np.empty_like(Z)                    # every row's final state
        ended_at = np.full(S, -1)
        ids = np.arange(S)
        per_row = self.Rt.shape[-1] > 1
        track = self.pose is not None
        if track:
            k_start = S // max(int(self.pose[-1]) + 1 if S else 0, 1)
            found = _Found(int(self.pose[-1]) + 1 if S else 0, self.rev)
            pose = self.pose
        Zn = np.empty((jl, S))
        # rows that ended stay in the arrays, frozen, until a quarter of them has: dropping
        # them copies the whole state, which would cost more than their share of the steps
        live = np.ones(S, dtype=bool)
        n_live = S
        local_min = LOCAL_MIN if self.mode == "pose" and m == n else LOCAL_MIN_CONTINUUM
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for it in range(1, self.max_iter + 1):
                s_ = Z.shape[1]
                lam, stall, cost = Z[jl], Z[js], Z[jc]
                M = Z[jm:jc].reshape(n, n + 1, s_).copy()
                diag = M.reshape(n * (n + 1), s_)[:: n + 2]
                diag += lam * (diag + 1e-9)
                np.add(Z[:n], _solve_spd(M), out=Zn[:n])
                for i, a, b in self.clip:
                    np.clip(Zn[i], a, b, out=Zn[i])
                self._eval(Zn[:n], Rt, pt, Zn)
                better = Zn[jc] < cost
                better &= live
                np.copyto(Z[:jl], Zn, where=better)
                np.maximum(np.where(better, lam / 3, lam * 4), 1e-12, out=lam)
                np.copyto(stall, np.where(better, 0.0, stall + 1.0))
                done = (cost < CONVERGED) | (stall > 8) | (lam > 1e8)
                if it in local_min:
                    done |= cost >= local_min[it]
                if it == self.max_iter:
                    done[:] = True
                done &= live
                if track:
                    near = cost < _NEAR_COST
                    near &= live
                    near &= ~done
                    if near.any():
                        k = np.nonzero(near)[0]
                        first = found.first(pose[k], Z[:n, k].T)
                        ok = first >= 0
                        if ok.any():
                            done[k[ok]] = True
                            ended_at[ids[k[ok]]] = pose[k[ok]] * k_start + first[ok]
                if not done.any():
                    continue
                gi = ids[done]
                Zd = Z[:, done]
                out[:, gi] = Zd
                if track:
                    good = self._accepted(Zd[n:jm]) & (ended_at[gi] < 0)
                    found.add(pose[done][good], self.starts[gi[good]], Zd[:n, good].T)
                live &= ~done
                n_live = np.count_nonzero(live)
                if n_live == 0:
                    break
                if 4 * n_live > 3 * s_:
                    continue
                keep = live
                Z, ids, live = Z[:, keep], ids[keep], live[keep]
                Zn = np.empty((jl, n_live))
                if track:
                    pose = pose[keep]
                if per_row:
                    Rt, pt = Rt[..., keep], pt[:, keep]
        return out[:n], out[n:jm], ended_at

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
    """:func:`fit_limits` for rows Q (K, n): the fitted rows and which of them fit.

    All R joints are wrapped, and all limited ones shifted, together (a report fits each of
    its solutions, so this runs often on a few rows).
    """
    Q = np.array(Q, dtype=float)
    ok = np.ones(len(Q), dtype=bool)
    joints = robot.joints
    rev = [i for i, j in enumerate(joints) if j.revolute]
    if rev:
        Q[:, rev] = solutions.wrap_angle(Q[:, rev])
    lim = [i for i in rev if joints[i].limits is not None]
    if lim:
        lo = np.array([joints[i].limits[0] for i in lim]) - 1e-12
        hi = np.array([joints[i].limits[1] for i in lim]) + 1e-12
        V = Q[:, lim]
        fits = np.zeros(V.shape, dtype=bool)
        for k in (-2, 2, -1, 1, 0):            # the first of 0, 1, −1, 2, −2 that fits wins
            W = Q[:, lim] + 2 * math.pi * k
            f = (lo <= W) & (W <= hi)
            V, fits = np.where(f, W, V), fits | f
        Q[:, lim] = V
        ok &= fits.all(axis=1)
    for i, j in enumerate(joints):
        if not j.revolute and j.limits is not None:
            lo_i, hi_i = j.limits
            ok &= (lo_i - 1e-12 <= Q[:, i]) & (Q[:, i] <= hi_i + 1e-12)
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
