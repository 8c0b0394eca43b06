"""Cartesian-space paths (§5.6): the tip on a straight line (or a circular arc), IK at every point.

The book's loop (lines 5249–5262): set the conditions; t += Δt; the pose T(t) on the line; IK → q(t);
send q(t); repeat. The pose between T_i and T_f is H = T_i⁻¹·T_f (5.125) split, option 3, into one
translation and one rotation about the axis k of H: T(s) = T_i·[R(k, s·θ), s·p_H] for s ∈ [0, 1]
(equal to roboticstoolbox's ``ctraj`` with a linear s). Option 1, the differential method (5.126):
D = J·D_q, D_q = J⁻¹·D, T_new = T_old + dT, accumulates its drift from the line, reported here.

IK at every point is ``robocalc.core.ik`` (closed form where the robot has one, numeric otherwise;
the vectorised closed form for N poses where it exists), the branch kept continuous: the solution
nearest to the previous point's. A point out of reach is listed (not fatal); a joint step above a
threshold, and the Jacobian's condition and manipulability at every point, show the jumps near
singularities (fig. 5.5). Radians and lengths inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.errors import InputError, NoSolutionError

#: default threshold on one step of one joint (rad): larger is reported as a jump (fig. 5.5)
JUMP_STEP = math.radians(30.0)
#: most points of one path (a table or --json; the bench uses 1,000)
MAX_POINTS = 100_000
#: the time scalings s(t) on [0, 1]
SCALINGS = ("linear", "cubic", "quintic")
METHODS = ("ik", "differential")
#: rows of D (3.25) a target mode constrains: [dx dy dz δx δy δz]
MODE_ROWS = {"xy": [0, 1], "xyz": [0, 1, 2], "pose": [0, 1, 2, 3, 4, 5]}


# ---------------------------------------------------------------- the path in Cartesian space

def scaling(kind: str, tau) -> np.ndarray:
    """s(τ) for τ = t/t_f ∈ [0, 1]: linear s = τ; cubic rest to rest 3τ² − 2τ³ (5.16);
    quintic 10τ³ − 15τ⁴ + 6τ⁵ (5.26) with zero end accelerations."""
    tau = np.asarray(tau, float)
    if kind == "linear":
        return tau.copy()
    if kind == "cubic":
        return tau * tau * (3 - 2 * tau)
    if kind == "quintic":
        return tau ** 3 * (10 - 15 * tau + 6 * tau * tau)
    raise InputError(note("cart.unknown_scaling", got=kind, known=", ".join(SCALINGS)))


def path_parameters(segments: int | None = None, *, dt: float | None = None, tf: float | None = None,
                    kind: str = "linear", profile: Callable | Any = None) -> tuple[np.ndarray, np.ndarray | None]:
    """(s, t): N equal segments (s = k/N, t None), or a time step Δt over t_f with s = s(t/t_f)
    (``kind``, or ``profile``: a callable of t or a core.trajectory Trajectory from 0 to 1)."""
    if dt is None:
        if segments is None or int(segments) < 1:
            raise InputError(note("cart.bad_segments", n=segments, max=MAX_POINTS - 1))
        n = int(segments)
        if n + 1 > MAX_POINTS:
            raise InputError(note("cart.bad_segments", n=n, max=MAX_POINTS - 1))
        return np.linspace(0.0, 1.0, n + 1), None
    if tf is None or not tf > 0 or not dt > 0:
        raise InputError(note("cart.bad_time", dt=float(dt), tf=float(tf if tf is not None else math.nan)))
    n = int(math.ceil(tf / dt - 1e-9))
    if n + 1 > MAX_POINTS:
        raise InputError(note("cart.bad_segments", n=n, max=MAX_POINTS - 1))
    t = np.minimum(np.arange(n + 1) * dt, tf)
    t[-1] = tf
    if profile is not None:
        ev = profile.evaluate if hasattr(profile, "evaluate") else profile
        s = np.asarray(ev(t), float)
    else:
        s = scaling(kind, t / tf)
    return s, t


def _as_pose(p) -> tuple[np.ndarray, str]:
    """A target as a 4×4 pose and its mode: a point (x, y) or (x, y, z), or a pose."""
    a = np.asarray(p, float)
    if a.shape == (4, 4):
        return a.copy(), "pose"
    if a.ndim == 1 and a.size in (2, 3):
        T = np.eye(4)
        T[:a.size, 3] = a
        return T, ("xy" if a.size == 2 else "xyz")
    raise InputError(note("cart.target_shape", shape=str(a.shape)))


def interpolate_poses(Ti, Tf, s) -> np.ndarray:
    """T(s) = T_i·[R(k, s·θ), s·p_H] with H = T_i⁻¹·T_f (5.125), option 3 (one translation and
    one rotation about k): the origin moves on the straight line, the hand turns about one axis.
    ``s`` (N,) -> (N, 4, 4)."""
    from robocalc.core.axis_angle import rotation_vector
    from robocalc.core.transforms import homogeneous_inverse, matrix_from_axis_angle

    Ti, Tf = np.asarray(Ti, float), np.asarray(Tf, float)
    s = np.atleast_1d(np.asarray(s, float))
    H = homogeneous_inverse(Ti) @ Tf
    kth = rotation_vector(H[:3, :3])
    theta = float(np.linalg.norm(kth))
    out = np.broadcast_to(np.eye(4), (s.size, 4, 4)).copy()
    if theta > 0:
        out[:, :3, :3] = matrix_from_axis_angle(kth / theta, s * theta)
    out[:, :3, 3] = s[:, None] * H[:3, 3]
    return Ti @ out


def arc_poses(Ti, P_mid, P_end, s) -> np.ndarray:
    """A circular arc (beyond the book) from T_i's origin through P_mid to P_end, the orientation
    of T_i kept; ``s`` ∈ [0, 1] the fraction of the arc's angle. Three points on one line raise."""
    Ti = np.asarray(Ti, float)
    a, b, c = Ti[:3, 3], np.pad(np.asarray(P_mid, float), (0, 3))[:3], np.pad(np.asarray(P_end, float), (0, 3))[:3]
    u, v = b - a, c - a
    w = np.cross(u, v)
    ww = float(w @ w)
    if ww < 1e-24 * max(1.0, float(u @ u) * float(v @ v)):
        raise InputError(note("cart.arc_collinear"))
    centre = a + (np.cross(w, u) * float(v @ v) + np.cross(v, w) * float(u @ u)) / (2 * ww)
    axis = w / math.sqrt(ww)
    ra, rc = a - centre, c - centre
    total = math.atan2(float(np.cross(ra, rc) @ axis), float(ra @ rc))
    if total <= 0:
        total += 2 * math.pi
    return arc_about_axis(Ti, centre, axis, total, s)


def arc_about_axis(Ti, centre, axis, angle: float, s) -> np.ndarray:
    """The tip turned about the axis through ``centre`` by s·angle (orientation kept): Rot(k, θ)
    through a point (2.49) applied to T_i's origin."""
    from robocalc.core.transforms import rot_about_axis

    Ti = np.asarray(Ti, float)
    s = np.atleast_1d(np.asarray(s, float))
    out = np.broadcast_to(Ti, (s.size, 4, 4)).copy()
    p = np.append(Ti[:3, 3], 1.0)
    for i, si in enumerate(s):
        out[i, :3, 3] = (rot_about_axis(axis, si * angle, centre) @ p)[:3]
    return out


def distance_from_line(p, a, b) -> np.ndarray:
    """Distance of the points p (N, k) from the segment a–b (the line's end points clamp)."""
    p, a, b = np.atleast_2d(np.asarray(p, float)), np.asarray(a, float), np.asarray(b, float)
    d = b - a
    dd = float(d @ d)
    if dd == 0:
        return np.linalg.norm(p - a, axis=-1)
    s = np.clip((p - a) @ d / dd, 0.0, 1.0)
    return np.linalg.norm(p - (a + s[:, None] * d), axis=-1)


# ---------------------------------------------------------------- IK along the path

@dataclass
class CartesianPath:
    """A planned path and the joint values that follow it.

    ``poses`` (N, 4, 4) planned, ``q`` (N, n) (NaN rows where out of reach), ``reached`` (N, k) the
    tip by FK of q, ``deviation`` (N,) its distance from the line (or the arc's planned point),
    ``error`` (N,) its distance from the planned point; ``unreachable`` the indices out of reach
    (with their reasons in ``reasons``), ``jumps`` (i, joint, step) where a joint steps more than
    ``threshold`` from point i−1 to i; ``condition``/``manipulability`` of J (the mode's rows)."""

    s: np.ndarray
    t: np.ndarray | None
    poses: np.ndarray
    mode: str
    q: np.ndarray
    reached: np.ndarray
    deviation: np.ndarray
    error: np.ndarray
    method: str
    branch: Note | None
    unreachable: list[int] = field(default_factory=list)
    reasons: dict = field(default_factory=dict)
    jumps: list[tuple[int, int, float]] = field(default_factory=list)
    threshold: float = JUMP_STEP
    condition: np.ndarray | None = None
    manipulability: np.ndarray | None = None
    notes: list[Note] = field(default_factory=list)
    solver: str = ""
    # the planned tip positions (N, k) and the line's ends (k,), for the table and a plot
    planned: np.ndarray | None = None
    line: tuple | None = None
    # every IK branch at the first reachable point (``branch`` indexes these), and that point
    start_branches: list = field(default_factory=list)
    start_index: int = 0

    @property
    def max_deviation(self) -> float:
        d = self.deviation[np.isfinite(self.deviation)]
        return float(d.max()) if d.size else math.nan


def _scale(robot) -> float:
    from robocalc.core.ik._common import scale

    return float(scale(robot)) / 10


def _k(mode: str) -> int:
    return {"xy": 2, "xyz": 3, "pose": 3}[mode]


def joint_step(robot, q_from, q_to) -> np.ndarray:
    """q_to − q_from with revolute differences wrapped to (−π, π] (a 360° turn is no step)."""
    from robocalc.core.solutions import wrap_angle

    d = np.asarray(q_to, float) - np.asarray(q_from, float)
    rev = np.array([j.revolute for j in robot.joints])
    return np.where(rev, wrap_angle(d), d)


def nearest(robot, candidates: np.ndarray, q_prev) -> int:
    """Index of the candidate (B, n) nearest to q_prev (max |Δq|, revolute wrapped): the branch kept.
    Rows with NaN (no branch there) are never chosen."""
    candidates = np.asarray(candidates, float)
    ok = np.nonzero(np.all(np.isfinite(candidates), axis=-1))[0]
    d = np.abs(joint_step(robot, np.asarray(q_prev, float)[None, :], candidates[ok]))
    return int(ok[np.argmin(np.max(d, axis=-1))])


def _continuous(robot, q_prev, q) -> np.ndarray:
    """q written next to q_prev (θ1 = 190° rather than −170° on a path), where no limit forbids it."""
    out = np.asarray(q_prev, float) + joint_step(robot, q_prev, q)
    for i, j in enumerate(robot.joints):
        if not j.revolute or (j.limits is not None and not (j.limits[0] - 1e-12 <= out[i] <= j.limits[1] + 1e-12)):
            out[i] = q[i]
    return out


def start_solutions(robot, target, *, method: str = "auto", seeds: int = 64) -> list:
    """Every IK branch at the start (as ``robocalc ik`` lists them), the branches a path may take."""
    from robocalc.core.ik import solve_ik_report

    return solve_ik_report(robot, target, method=method, seeds=seeds).solutions


def _pick_start(robot, sols, branch) -> tuple[np.ndarray, Note | None]:
    if branch is None:
        branch = 0
    if isinstance(branch, (int, np.integer)):
        if not 0 <= int(branch) < len(sols):
            raise InputError(note("cart.bad_branch", k=int(branch) + 1, n=len(sols)))
        s = sols[int(branch)]
        return np.asarray(s.values, float), s.label
    q0 = np.asarray(branch, float)
    k = nearest(robot, np.array([s.values for s in sols]), q0)
    return np.asarray(sols[k].values, float), sols[k].label


def _targets(robot, poses: np.ndarray, mode: str) -> list:
    k = _k(mode)
    return [P[:k, 3].copy() if mode != "pose" else P for P in poses]


def _solve_all(robot, poses: np.ndarray, mode: str, method: str, seeds: int):
    """Every branch at every point: ((N, B, n) NaN where none, reasons, solver). The
    vectorised closed form is used for N poses where the robot has one."""
    from robocalc.core import ik as IK
    from robocalc.errors import RobocalcError

    name = IK.solver_name(robot)
    if mode == "pose" and name in IK.BATCH and method in ("auto", "analytic"):
        # the FK check of the chosen branch (follow) replaces the batch's own check of all 8
        b = IK.solve_ik_batch(robot, poses, verify=False)
        C = np.where(b.valid[..., None], b.q, np.nan)
        reasons = {int(i): note("cart.out_of_reach") for i in np.nonzero(~b.valid.any(axis=1))[0]}
        return C, reasons, "analytic"
    reps = IK.solve_ik_reports(robot, _targets(robot, poses, mode), method=method, seeds=seeds, force=True)
    cands, reasons, how = [], {}, "analytic"
    for i, r in enumerate(reps):
        if isinstance(r, RobocalcError):
            cands.append(None)
            reasons[i] = r.note if getattr(r, "note", None) is not None else note("cart.out_of_reach")
        else:
            cands.append(np.array([s.values for s in r.solutions], float))
            how = r.method if r.method == "numeric" else how
    return _padded(cands, robot.n), reasons, how


def _measures(robot, q: np.ndarray, mode: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """FK positions (N, k), condition and manipulability of J's rows for the mode, NaN where q is."""
    from robocalc.core.jacobian import fk_jacobian

    N = q.shape[0]
    k = _k(mode)
    pos = np.full((N, k), np.nan)
    cond = np.full(N, np.nan)
    manip = np.full(N, np.nan)
    ok = np.all(np.isfinite(q), axis=1)
    if ok.any():
        T, J = fk_jacobian(robot, q[ok])
        pos[ok] = T[:, :k, 3]
        Jr = J[:, _rows(robot, mode), :]
        Jt = np.swapaxes(Jr, 1, 2)
        # σ² are the eigenvalues of JJᵀ (or JᵀJ, the smaller): much cheaper than an SVD of N matrices
        G = Jr @ Jt if Jr.shape[1] <= Jr.shape[2] else Jt @ Jr
        lam = np.maximum(np.linalg.eigvalsh(G), 0.0)        # ascending
        sv_min, sv_max = np.sqrt(lam[:, 0]), np.sqrt(lam[:, -1])
        cond[ok] = np.where(sv_min > 1e-12 * np.maximum(sv_max, 1.0), sv_max / np.maximum(sv_min, 1e-300), np.inf)
        manip[ok] = np.sqrt(np.prod(lam, axis=1))
    return pos, cond, manip


def _rows(robot, mode: str) -> list[int]:
    """The rows of J the target constrains; a planar arm's pose is x, y and δz."""
    if mode == "pose" and _planar(robot):
        return [0, 1, 5]
    return MODE_ROWS[mode]


def _planar(robot) -> bool:
    tab = robot.numeric_table()
    return robot.base is None and bool(np.all(np.abs(np.sin(tab[:, 3])) < 1e-12)) and all(j.revolute for j in robot.joints)


def _finish(robot, s, t, poses, mode, q, method, label, reasons, threshold, solver, line, notes):
    pos, cond, manip = _measures(robot, q, mode)
    k = _k(mode)
    planned = poses[:, :k, 3]
    err = np.linalg.norm(pos - planned, axis=1)
    a, b = line if line is not None else (planned[0], planned[-1])
    dev = distance_from_line(pos, a, b) if line is not None else err
    dev = np.where(np.isfinite(err), dev, np.nan)
    steps = np.abs(joint_step(robot, q[:-1], q[1:])) if len(q) > 1 else np.zeros((0, robot.n))
    with np.errstate(invalid="ignore"):
        ii, jj = np.nonzero(steps > threshold)             # NaN (a point out of reach) is no step
    jumps = [(int(i) + 1, int(j), float(steps[i, j])) for i, j in zip(ii, jj)]
    unreachable = sorted(reasons)
    notes = list(notes)
    if unreachable:
        notes.append(note("cart.unreachable", n=len(unreachable), total=len(q),
                          points=", ".join(str(i + 1) for i in unreachable)))
    for i, j, st in jumps:
        notes.append(note("cart.jump", i=i + 1, joint=robot.joint_names[j], step=st, limit=threshold,
                          cond=float(cond[i]), w=float(manip[i])))
    from robocalc.core.jacobian import NEAR_SINGULAR_COND

    near = [i for i in range(len(q)) if cond[i] > NEAR_SINGULAR_COND]     # NaN (out of reach) is not
    if near:
        notes.append(note("cart.near_singular", points=", ".join(str(i + 1) for i in near), limit=NEAR_SINGULAR_COND))
    return CartesianPath(s=s, t=t, poses=poses, mode=mode, q=q, reached=pos, deviation=dev, error=err,
                         method=method, branch=label, unreachable=unreachable, reasons=reasons, jumps=jumps,
                         threshold=threshold, condition=cond, manipulability=manip, notes=notes, solver=solver,
                         planned=planned, line=(np.asarray(a), np.asarray(b)) if line is not None else None)


def _padded(cands: list, n: int) -> np.ndarray:
    """The branches of every point as one array (N, B, n), NaN where a point has fewer (or none)."""
    B = max((len(c) for c in cands if c is not None), default=0)
    C = np.full((len(cands), max(B, 1), n), np.nan)
    for i, c in enumerate(cands):
        if c is not None and len(c):
            C[i, :len(c)] = c
    return C


#: points looked ahead at once along a run of one branch index (see _choose)
_WINDOW = 256


def _choose(robot, C: np.ndarray, first: int, j0: int) -> np.ndarray:
    """The branch index at every point: j0 at ``first``, then the one nearest (max |Δq|, revolute
    wrapped) to the previous reachable point's value. Vectorised along a run of one index: the
    distances from each point of the run to every branch of the next point at once; a new run
    starts only where another branch is nearer (a batch solver's index follows a branch)."""
    N, B, n = C.shape
    rev = np.array([j.revolute for j in robot.joints])
    ok = np.all(np.isfinite(C), axis=2)
    idx = np.nonzero(ok.any(axis=1))[0]
    idx = idx[idx >= first]
    Cr = np.where(ok[idx][..., None], C[idx], 0.0)      # the reachable points, no NaN
    bad = np.where(ok[idx], 0.0, np.inf)                 # a missing branch is never nearest
    two_pi = 2 * np.pi
    out = np.full(len(idx), -1)
    start, j = 0, j0
    while True:
        out[start] = j
        if start == len(idx) - 1:
            break
        stop = min(start + 1 + _WINDOW, len(idx))        # a window: the order of numeric branches is arbitrary
        run = Cr[start:stop - 1, j]                      # the run's values, each the "previous" one
        d = np.abs(Cr[start + 1:stop] - run[:, None, :])
        if rev.any():
            w = d % two_pi
            d = np.where(rev, np.minimum(w, two_pi - w), d)
        am = np.argmin(d.max(axis=2) + bad[start + 1:stop], axis=1)
        fail = np.nonzero(am != j)[0]
        if not fail.size:
            out[start + 1:stop] = j
            if stop == len(idx):
                break
            start = stop - 1
            continue
        k = int(fail[0])
        out[start + 1:start + 1 + k] = j
        start, j = start + 1 + k, int(am[k])
    choice = np.full(N, -1)
    choice[idx] = out
    return choice


def _unwrap(robot, Q: np.ndarray) -> np.ndarray:
    """Consecutive revolute values within π of each other (θ1 = 190° rather than −170° on a path),
    for joints without limits; rows of NaN (out of reach) are skipped."""
    from robocalc.core.solutions import wrap_angle

    Q = Q.copy()
    ok = np.nonzero(np.all(np.isfinite(Q), axis=1))[0]
    if ok.size < 2:
        return Q
    for j, jt in enumerate(robot.joints):
        if not jt.revolute or jt.limits is not None:
            continue
        v = Q[ok, j]
        Q[ok, j] = v[0] + np.concatenate([[0.0], np.cumsum(wrap_angle(np.diff(v)))])
    return Q


def follow(robot, poses: np.ndarray, mode: str, *, s=None, t=None, branch: Any = None, method: str = "auto",
           seeds: int = 64, threshold: float = JUMP_STEP, line: tuple | None = None) -> CartesianPath:
    """IK at every planned pose (N, 4, 4), the branch continuous: the start's branch ``branch``
    (an index into the start's solutions, or joint values to be nearest to), then at each point the
    solution nearest to the previous point's. Points out of reach are NaN rows, listed."""
    poses = np.asarray(poses, float)
    N = poses.shape[0]
    s = np.linspace(0, 1, N) if s is None else np.asarray(s, float)
    C, reasons, how = _solve_all(robot, poses, mode, method, seeds)
    reach = np.nonzero(np.all(np.isfinite(C), axis=2).any(axis=1))[0]
    if not reach.size:
        raise NoSolutionError(note("cart.nothing_reachable", n=N))
    first = int(reach[0])
    # the start's branch: as `ik` lists them at the first reachable point
    sols = start_solutions(robot, _targets(robot, poses[first:first + 1], mode)[0], method=method, seeds=seeds)
    q0, label = _pick_start(robot, sols, branch)
    j0 = nearest(robot, C[first], q0)
    choice = _choose(robot, C, first, j0)
    q = np.full((N, robot.n), np.nan)
    sel = choice >= 0
    q[sel] = C[np.nonzero(sel)[0], choice[sel]]
    q = _unwrap(robot, q)
    out = _finish(robot, s, t, poses, mode, q, "ik", label, reasons, threshold, how, line, [])
    if how == "analytic" and mode == "pose":
        from robocalc.core.ik import residual

        ok = np.all(np.isfinite(q), axis=1)
        bad = np.nonzero(ok)[0][residual(robot.fk(q[ok]), poses[ok], "pose") > 1e-9 * max(1.0, _scale(robot))]
        if bad.size:
            # a closed-form branch that FK does not confirm (the batch was not verified): not reached
            q[bad] = np.nan
            reasons.update({int(i): note("cart.out_of_reach") for i in bad})
            out = _finish(robot, s, t, poses, mode, q, "ik", label, reasons, threshold, how, line, [])
    out.start_branches, out.start_index = sols, first
    return out


def differential(robot, poses: np.ndarray, mode: str, *, s=None, t=None, branch: Any = None,
                 method: str = "auto", seeds: int = 64, threshold: float = JUMP_STEP,
                 line: tuple | None = None) -> CartesianPath:
    """The differential method (5.126): IK once at the start, then per step D = [d; δ] of the
    planned motion, D_q = J⁻¹·D (the pseudo-inverse for a non-square J of the mode's rows),
    q += D_q; T_new = T_old + dT = T_old + Δ·T_old (3.62) is the book's estimate of the pose, and
    FK(q) where the arm really is: its drift from the line is reported. A singular J stops it."""
    from robocalc.core.axis_angle import rotation_vector
    from robocalc.core.jacobian import fk_jacobian

    poses = np.asarray(poses, float)
    N = poses.shape[0]
    s = np.linspace(0, 1, N) if s is None else np.asarray(s, float)
    sols = start_solutions(robot, _targets(robot, poses[:1], mode)[0], method=method, seeds=seeds)
    q0, label = _pick_start(robot, sols, branch)
    rows = _rows(robot, mode)
    q = np.full((N, robot.n), np.nan)
    q[0] = q0
    reasons: dict = {}
    notes: list = []
    for i in range(1, N):
        D = np.zeros(6)
        D[:3] = poses[i, :3, 3] - poses[i - 1, :3, 3]
        # δ in base axes: R_i = R_{i-1}·R(k, dθ) is the base rotation R_{i-1}·R(k, dθ)·R_{i-1}ᵀ
        D[3:] = rotation_vector(poses[i, :3, :3] @ poses[i - 1, :3, :3].T)
        _, J = fk_jacobian(robot, q[i - 1])
        Jr = J[rows]
        sv = np.linalg.svd(Jr, compute_uv=False)
        m = min(Jr.shape)
        if sv[m - 1] <= 1e-12 * max(1.0, sv[0]):
            for r in range(i, N):
                reasons[r] = note("cart.differential_singular", i=i)
            notes.append(note("cart.differential_stopped", i=i))
            break
        Dq = np.linalg.solve(Jr, D[rows]) if Jr.shape[0] == Jr.shape[1] else np.linalg.pinv(Jr) @ D[rows]
        q[i] = q[i - 1] + Dq
    out = _finish(robot, s, t, poses, mode, q, "differential", label, reasons, threshold, "differential",
                  line, notes)
    out.start_branches = sols
    return out


def straight_line(robot, start, end, *, segments: int | None = 10, dt: float | None = None,
                  tf: float | None = None, kind: str = "linear", profile=None, branch: Any = None,
                  method: str = "ik", ik_method: str = "auto", seeds: int = 64,
                  threshold: float = JUMP_STEP) -> CartesianPath:
    """The straight line from ``start`` to ``end`` (points (x, y[, z]) or 4×4 poses), in N equal
    segments or at Δt with s(t), and the joints along it (example 5.7, table 5.2)."""
    if method not in METHODS:
        raise InputError(note("cart.unknown_method", got=method, known=", ".join(METHODS)))
    Ti, mi = _as_pose(start)
    Tf, mf = _as_pose(end)
    if mi != mf:
        raise InputError(note("cart.mixed_targets"))
    s, t = path_parameters(segments, dt=dt, tf=tf, kind=kind, profile=profile)
    poses = interpolate_poses(Ti, Tf, s)
    k = _k(mi)
    line = (Ti[:k, 3], Tf[:k, 3])
    run = follow if method == "ik" else differential
    return run(robot, poses, mi, s=s, t=t, branch=branch, method=ik_method, seeds=seeds,
               threshold=threshold, line=line)


def arc(robot, start, via, end, *, segments: int = 10, branch: Any = None, ik_method: str = "auto",
        seeds: int = 64, threshold: float = JUMP_STEP) -> CartesianPath:
    """A circular arc through three points (beyond the book), IK at every point; the deviation
    column is the distance from the planned point."""
    Ti, mode = _as_pose(start)
    s, _ = path_parameters(segments)
    poses = arc_poses(Ti, via, end, s)
    return follow(robot, poses, mode, s=s, branch=branch, method=ik_method, seeds=seeds, threshold=threshold)


# ---------------------------------------------------------------- joint-space interpolation, compared

def joint_cubic(q0, qf, s) -> np.ndarray:
    """Rest-to-rest cubic in joint space θ(s) = θ0 + (θf − θ0)(3s² − 2s³) (5.16), s = t/t_f:
    (N, n). The book's table 5.2 angle columns are this from (30°, 30°) to (150°, −30°)."""
    q0, qf = np.asarray(q0, float), np.asarray(qf, float)
    return q0 + np.outer(scaling("cubic", s), qf - q0)


@dataclass
class JointSpaceComparison:
    """FK of joint values (N, n) against the listed points (N, k) and the line a–b: the distance
    from the listed point ``to_point`` and the distance from the line ``to_line`` (for the
    horizontal line of example 5.7 that is |Δy|)."""

    q: np.ndarray
    reached: np.ndarray
    points: np.ndarray
    to_point: np.ndarray
    to_line: np.ndarray

    @property
    def max_to_point(self) -> float:
        return float(np.max(self.to_point))

    @property
    def max_to_line(self) -> float:
        return float(np.max(self.to_line))


def compare_joint_space(robot, q, points, a=None, b=None) -> JointSpaceComparison:
    """Where joint values put the tip (FK), how far from the listed points and from the line
    (ch5-review item 2: the two measures differ except at their common maximum, 0.634 m)."""
    from robocalc.core.jacobian import fk_jacobian

    q = np.atleast_2d(np.asarray(q, float))
    points = np.atleast_2d(np.asarray(points, float))
    k = points.shape[1]
    T, _ = fk_jacobian(robot, q)
    reached = T[:, :k, 3]
    a = points[0] if a is None else np.asarray(a, float)
    b = points[-1] if b is None else np.asarray(b, float)
    d = b - a
    dd = float(d @ d)
    # the infinite line: the listed points span it, and a deviation is measured across it
    rel = reached - a
    perp = rel - np.outer(rel @ d / dd, d) if dd > 0 else rel
    return JointSpaceComparison(q, reached, points, np.linalg.norm(reached - points, axis=1),
                                np.linalg.norm(perp, axis=1))
