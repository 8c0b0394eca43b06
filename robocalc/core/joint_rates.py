"""Velocities and joint rates (§3.10): [v; ω] = J·q̇ (3.27) and q̇ = J⁻¹·[v; ω] (3.119).

J is a geometric Jacobian of :mod:`robocalc.core.jacobian` (rows [dx dy dz δx δy δz]; in the base
frame the velocity of the hand origin and ω in base axes, in the tool frame Paul's ᵀⁿJ, and
q̇ = ᵀⁿJ⁻¹·ᵀⁿD is (3.120)); rates are per second, radians for revolute joints. For fewer than 6 joints the rows the arm cannot control are
deleted (3.134); a J that is still not square is inverted by the pseudo-inverse of the right side:
Jᵀ(JJᵀ)⁻¹ for a redundant arm (more joints than rows kept, the minimum-norm q̇) and (JᵀJ)⁻¹Jᵀ for
fewer joints (least squares). The book's (3.135) gives (JᵀJ)⁻¹Jᵀ for a 6×100 J, where JᵀJ has rank
6 and no inverse (docs/errata.md). Near a singularity damped least squares
Jᵀ(JJᵀ + λ²I)⁻¹ is offered with its λ reported; a singular J is never silently zeroed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robocalc.core.jacobian import NEAR_SINGULAR_COND, ROW_NAMES   # the one table of rows, one limit
from robocalc.core.notes import Note, note
from robocalc.errors import InputError, SingularError

#: a requested rate the answer misses by more than this (relative to the twist) is reported
MISS_TOL = 1e-9


def velocity(J, qdot) -> np.ndarray:
    """[v; ω] = J·q̇ (3.27)–(3.31): the hand's twist from the joint rates (rad/s, length/s)."""
    return np.asarray(J, float) @ np.asarray(qdot, float)


def conditioning(J) -> tuple[np.ndarray, int, float]:
    """(σ, rank, κ) of J from the shared conditioning measures (:func:`core.jacobian.jacobian_measures`);
    κ = ∞ when the rank drops."""
    from robocalc.core.jacobian import jacobian_measures

    m = jacobian_measures(np.asarray(J, float))
    return m.singular_values, m.rank, m.condition


def default_rows(robot, samples: int = 6, frame: str = "base") -> list[int]:
    """The rows (3.134) keeps for an arm of n < 6 joints: those it controls, translations first.

    A row is kept when it raises the rank of the kept rows at seeded generic configurations (the
    structure of the arm, not the given q, so that a singular q does not change the task): the
    planar 2R keeps dx, dy, a SCARA dx, dy, dz, δz. ``frame`` as :func:`core.jacobian.jacobian_in`."""
    from robocalc.core.jacobian import jacobian_in

    rng = np.random.default_rng(0)
    Q = np.empty((samples, robot.n))
    for i, j in enumerate(robot.joints):
        lo, hi = j.limits if j.limits is not None else ((-np.pi, np.pi) if j.revolute else (0.2, 1.0))
        if not j.revolute:                   # a slide of length ~0.2–1 (a zero length is special)
            lo = max(lo, min(0.2, hi))
            hi = min(hi, lo + 1.0)
        Q[:, i] = rng.uniform(lo, hi, samples)
    Js = jacobian_in(robot, Q, frame)[1]
    kept: list[int] = []
    rank = 0
    for i in range(6):
        r = max(conditioning(Jk[kept + [i]])[1] for Jk in Js)
        if r > rank:
            kept.append(i)
            rank = r
        if len(kept) == min(robot.n, 6):
            break
    return kept


@dataclass
class JointRates:
    """q̇ and how it was found: the rows kept, the inverse used, its conditioning, what it achieves."""
    qdot: np.ndarray            # (n,) rad/s for R joints, length/s for P
    rows: list[int]             # rows of J kept (3.134)
    method: str                 # inverse (3.119) | right_pseudo Jᵀ(JJᵀ)⁻¹ | left_pseudo (JᵀJ)⁻¹Jᵀ | damped
    J: np.ndarray               # the rows of J used (m, n)
    inverse: np.ndarray         # the (n, m) matrix that gives q̇ from the kept twist
    damping: float              # λ of damped least squares (0: none)
    singular_values: np.ndarray
    rank: int
    cond: float
    achieved: np.ndarray        # J·q̇ (6,): the twist the rates really give
    residual: float             # ‖J_kept·q̇ − twist_kept‖
    notes: list[Note] = field(default_factory=list)


def describe_singularity(J, names, row_names=ROW_NAMES) -> Note:
    """Why J (its rows named ``row_names``) is singular: the joints whose common motion moves the
    hand nowhere (two collinear axes named as such), and the directions the hand cannot move in."""
    J = np.asarray(J, float)
    m, n = J.shape
    U, sv, Vt = np.linalg.svd(J)
    _, rank, _ = conditioning(J)
    parts: list[Note] = []
    if rank < n:
        v = Vt[-1]
        support = [i for i in range(n) if abs(v[i]) > 0.1 * np.max(np.abs(v))]
        if len(support) == 2:
            a, b = support
            scale = np.max(np.abs(J[:, [a, b]])) or 1.0
            if min(np.max(np.abs(J[:, a] - J[:, b])), np.max(np.abs(J[:, a] + J[:, b]))) < 1e-9 * scale:
                parts.append(note("rates.cause_collinear", a=names[a], b=names[b]))
        if not parts:
            parts.append(note("rates.cause_joints", joints=", ".join(names[i] for i in support)))
    if rank < m:
        u = U[:, -1]
        lost = [i for i in range(m) if abs(u[i]) > 0.1 * np.max(np.abs(u))]
        parts.append(note("rates.cause_lost", rows=", ".join(row_names[i] for i in lost)))
    cause = parts[0]
    for p in parts[1:]:
        cause = cause + p
    return cause


def _auto_damping(sv) -> float:
    """λ of damped least squares (Nakamura; Maciejewski–Klein): 0 while σ_min ≥ ε = σ_max/κ_near,
    then λ² = ε² − σ_min², so λ = ε at the singularity itself."""
    if not sv.size or sv[0] == 0:
        return 1.0
    eps = sv[0] / NEAR_SINGULAR_COND
    smin = sv[-1]
    return float(np.sqrt(eps ** 2 - smin ** 2)) if smin < eps else 0.0


def joint_rates(J, twist, rows=None, *, damped: bool = False, damping: float | None = None,
                joint_names=None, asked_all: bool = True) -> JointRates:
    """q̇ = J⁻¹·[v; ω] (3.119) with the rows ``rows`` of J and of the twist kept (3.134).

    Square: the inverse (a singular one raises SingularError naming the cause). More joints than
    rows: q̇ = Jᵀ(JJᵀ)⁻¹·x (the minimum-norm rates; not (3.135)). Fewer joints than rows:
    q̇ = (JᵀJ)⁻¹Jᵀ·x (least squares; the residual is reported). ``damped`` (λ chosen from σ_min)
    or ``damping`` = λ: q̇ = Jᵀ(JJᵀ + λ²I)⁻¹·x, which exists at a singularity too.
    ``asked_all``: the twist's deleted rows were asked too (a miss there is reported).
    """
    J = np.asarray(J, float)
    x = np.asarray(twist, float)
    if J.ndim != 2 or J.shape[0] != 6 or x.shape != (6,):
        raise ValueError("J must be 6×n and the twist 6 values")
    m_all, n = J.shape
    rows = list(range(6)) if rows is None else list(rows)
    names = list(joint_names) if joint_names is not None else [f"q{i + 1}" for i in range(n)]
    Jr, xr = J[rows], x[rows]
    m = len(rows)
    sv, rank, cond = conditioning(Jr)
    full = min(m, n)
    notes: list[Note] = []
    if damping is not None and damping < 0:
        raise InputError(note("rates.negative_damping", damping=damping))
    lam = float(damping) if damping is not None else (_auto_damping(sv) if damped else 0.0)
    if lam > 0:
        inv = Jr.T @ np.linalg.inv(Jr @ Jr.T + lam ** 2 * np.eye(m)) if m <= n \
            else np.linalg.inv(Jr.T @ Jr + lam ** 2 * np.eye(n)) @ Jr.T
        method = "damped"
        notes.append(note("rates.damped", damping=lam, sigma=float(sv[-1]) if sv.size else 0.0))
    else:
        if damped:
            notes.append(note("rates.not_damped", cond=cond, limit=NEAR_SINGULAR_COND))
        if rank < full:
            cause = describe_singularity(Jr, names, [ROW_NAMES[i] for i in rows])
            raise SingularError(note("rates.singular", rank=rank, full=full, cause=cause))
        if m == n:
            inv, method = np.linalg.inv(Jr), "inverse"
        elif m < n:
            inv, method = Jr.T @ np.linalg.inv(Jr @ Jr.T), "right_pseudo"
            notes.append(note("rates.redundant", n=n, m=m))
        else:
            inv, method = np.linalg.inv(Jr.T @ Jr) @ Jr.T, "left_pseudo"
        if cond > NEAR_SINGULAR_COND:
            notes.append(note("rates.near_singular", cond=cond, limit=NEAR_SINGULAR_COND))
    if m == n and method == "inverse":
        qdot = np.linalg.solve(Jr, xr)      # solve, not inv·x: the better-conditioned route
    else:
        qdot = inv @ xr
    achieved = J @ qdot
    residual = float(np.linalg.norm(Jr @ qdot - xr))
    scale = max(float(np.max(np.abs(x))), 1.0)
    if method in ("left_pseudo", "damped") and residual > MISS_TOL * scale:
        notes.append(note("rates.residual", residual=residual))
    dropped = [i for i in range(6) if asked_all and i not in rows and abs(achieved[i] - x[i]) > MISS_TOL * scale]
    if dropped:
        notes.append(note("rates.dropped_rows", rows=", ".join(ROW_NAMES[i] for i in dropped)))
    return JointRates(qdot, rows, method, Jr, inv, lam, sv, rank, cond, achieved, residual, notes)


# ---------------------------------------------------------------- example 3.16

def differential_ik_6r(q, a2: float, a3: float, a4: float, T, dT) -> np.ndarray:
    """dθ1 … dθ6 of the 6R arm of example 2.24 (a5 = 0, d = 0) by differentiating its IK
    equations (example 3.16): (3.122) dθ1, (3.124) dθ234, (3.126) dθ3, (3.128) dθ2 (the book says
    dθ4; docs/errata.md), dθ4 = dθ234 − dθ2 − dθ3, (3.130) dθ5, (3.132) dθ6.

    ``T`` and ``dT`` (4×4) give n, a, p and dn, da, dp; ``q`` (radians) the S_i, C_i. A vanishing
    denominator (reach, S5, S3, C2, C6) raises SingularError.
    """
    q = np.asarray(q, float)
    T, dT = np.asarray(T, float), np.asarray(dT, float)
    t1, t2, t3, t4, t5, t6 = q
    t234 = t2 + t3 + t4
    S1, C1, S2, C2, S3, C3 = np.sin(t1), np.cos(t1), np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    S5, C6 = np.sin(t5), np.cos(t6)
    S234, C234 = np.sin(t234), np.cos(t234)
    nx, ny, nz = T[:3, 0]
    ax, ay, az = T[:3, 2]
    px, py, pz = T[:3, 3]
    dnx, dny, dnz = dT[:3, 0]
    dax, day, daz = dT[:3, 2]
    dpx, dpy, dpz = dT[:3, 3]

    def den(value, which: str) -> float:
        if abs(value) < 1e-12:
            raise SingularError(note("rates.equation_singular", which=which))
        return value

    d1 = (-S1 * dpx + C1 * dpy) / den(px * C1 + py * S1, "px·C1 + py·S1")                       # (3.122)
    d234 = (S234 * (S1 * ax * d1 - C1 * dax - C1 * ay * d1 - S1 * day) + C234 * daz) \
        / den(C234 * (C1 * ax + S1 * ay) + S234 * az, "C234·(C1·ax + S1·ay) + S234·az")            # (3.124)
    reach = px * C1 + py * S1 - C234 * a4
    dreach = C1 * dpx - px * S1 * d1 + S1 * dpy + py * C1 * d1 + a4 * S234 * d234
    height = pz - S234 * a4
    dheight = dpz - a4 * C234 * d234
    d3 = (2 * reach * dreach + 2 * height * dheight) / den(-2 * a2 * a3 * S3, "−2·a2·a3·S3")   # (3.126)
    K = (a3 * C3 + a2) ** 2 + S3 ** 2 * a3 ** 2
    dK = 2 * (a3 * C3 + a2) * (-a3 * S3 * d3) + 2 * S3 * C3 * a3 ** 2 * d3
    rhs = -a3 * S3 * d3 * height + (C3 * a3 + a2) * dheight - a3 * C3 * d3 * reach - S3 * a3 * dreach
    d2 = (rhs - S2 * dK) / den(C2 * K, "C2·[(a3·C3 + a2)² + S3²·a3²]")                              # (3.128)
    d4 = d234 - d2 - d3
    d5 = -(S1 * ay * d1 - C1 * day + C1 * ax * d1 + S1 * dax) / den(S5, "S5")                       # (3.130)
    d6 = (-C234 * (C1 * nx + S1 * ny) * d234 - S234 * (-S1 * nx * d1 + C1 * dnx + C1 * ny * d1 + S1 * dny)
          - S234 * nz * d234 + C234 * dnz) / den(C6, "C6")                                          # (3.132)
    return np.array([d1, d2, d3, d4, d5, d6])


def frame_rate(T, twist) -> np.ndarray:
    """Ṫ of the hand for a base-frame twist [v; ω] of its origin: ṅ = ω×n, ȯ = ω×o, ȧ = ω×a,
    ṗ = v (the point-velocity form; ch3.md §2.8), the dT per second that example 3.16 takes."""
    T = np.asarray(T, float)
    v, w = np.asarray(twist[:3], float), np.asarray(twist[3:], float)
    W = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    dT = np.zeros((4, 4))
    dT[:3, :3] = W @ T[:3, :3]
    dT[:3, 3] = v
    return dT


__all__ = ["velocity", "joint_rates", "JointRates", "default_rows", "conditioning",
           "describe_singularity", "differential_ik_6r", "frame_rate", "ROW_NAMES", "NEAR_SINGULAR_COND"]
