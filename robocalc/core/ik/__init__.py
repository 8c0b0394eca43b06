"""Inverse kinematics (§2.9): every branch, each verified by forward kinematics.

``solve_ik(robot, target)`` picks the robot's closed-form solver (its TOML ``ik`` name, see
:data:`SOLVERS`) or the numeric one, converts D-H variables to joint values (offsets),
wraps angles to (−180°, 180°], honours declared joint limits, drops any branch whose FK misses
the target by more than 1e-9 and removes duplicates. Targets: a 4x4 pose, or a point
(x, y[, z]) for positional arms, optionally with a planar heading φ.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from robocalc.core.ik import numeric, paul6r, planar, puma, slide, spatial3r, stanford
from robocalc.core.ik._common import FK_TOL, Cand, scale as _scale
from robocalc.core.notes import Note, note
from robocalc.core.solutions import Solution, wrap_angle
from robocalc.core.transforms import rot3
from robocalc.errors import InputError, NoSolutionError

# robot TOML `ik` name -> closed-form solver (robot, T, mode, trace, phi) -> list[Cand]
SOLVERS: dict[str, Callable] = {
    "planar_2r": planar.solve_2r,
    "planar_3r": planar.solve_3r,
    "scara": planar.solve_scara,
    "planar_rp": slide.solve_rp,
    "cylindrical": slide.solve_cylindrical,
    "spatial_3r": spatial3r.solve,
    "spherical": stanford.solve,
    "stanford": stanford.solve,
    "paul_6r": paul6r.solve,
    "puma560": puma.solve,
}
ALIASES = {"puma": "puma560", "6r_paul": "paul_6r", "paul": "paul_6r", "rp": "planar_rp",
           "2r": "planar_2r", "3r": "planar_3r"}
# vectorised all-branch solvers (N poses -> (N, 8, 6) and a validity mask)
BATCH = {"puma560": puma.batch, "paul_6r": paul6r.batch, "stanford": stanford.batch}

METHODS = ("auto", "analytic", "numeric")
# 64 starts find every branch of the Puma 560, Stanford and 6R arms in tests where 16 missed one
# in eight (a few ms more: the starts run vectorised)
# a pose typed with rounded entries is reproduced this closely by an arm that cannot match it
# exactly (max |ΔT| entry; the same bound as the rounded rotations every command accepts)
ROUNDED_FK_TOL = 5e-3
# a redundant arm (more joints than the target has freedoms) shows this many points of its continuum
REDUNDANT_SHOWN = 8
# a target rotation closer than this to orthonormal is exact (check_transform's own tolerance);
# up to ROUNDED_ROTATION_TOL it was typed with rounded entries
_EXACT_TOL = 1e-6


@dataclass
class IKReport:
    """What ``solve_ik`` found, with notes (dropped branches, repaired target) and the method."""

    solutions: list[Solution]
    method: str
    solver: str | None = None
    notes: list[Note] = field(default_factory=list)
    # --steps: (title, kind, value[, labels]); a title or label is a Note, or a formula string
    # with an equation number (language neutral); the CLI renders both
    trace: list = field(default_factory=list)
    mode: str = "pose"


def solver_name(robot) -> str | None:
    name = (robot.ik_solver or "").strip().lower().replace("-", "_")
    name = ALIASES.get(name, name)
    return name if name in SOLVERS else None


def make_target(target, *, phi: float | None = None, force: bool = False):
    """(T 4x4, mode, notes) from a 4x4 pose or a point of 2 or 3 coordinates."""
    from robocalc.core.transforms import check_transform, classify_rotation

    arr = np.asarray(target, dtype=float)
    notes: list = []
    if not np.all(np.isfinite(arr)):
        raise InputError(note("ik.target_not_finite"))
    if arr.shape == (4, 4):
        if phi is not None:
            raise InputError(note("ik.phi_with_pose"))
        kind, err, _ = classify_rotation(arr[:3, :3], exact_tol=_EXACT_TOL)
        if kind == "rounded" and not force:
            # a pose typed with the book's rounded entries (0.866): solve for the nearest rigid
            # pose, say so; the branches then reproduce it, not the rounded numbers
            T, _ = check_transform(arr, force=True)
            notes.append(note("ik.note.rounded_rotation", err=float(err)))
            return T, "pose", notes
        T, warning = check_transform(arr, force=force)
        if warning:
            notes.append(warning)
        return T, "pose", notes
    if arr.shape == (3, 4):
        return make_target(np.vstack([arr, [0, 0, 0, 1]]), phi=phi, force=force)
    if arr.ndim == 1 and arr.size in (2, 3):
        T = np.eye(4)
        T[: arr.size, 3] = arr
        if phi is not None:
            if arr.size == 3:
                raise InputError(note("ik.phi_with_planar"))
            T[:3, :3] = rot3("z", phi)
            return T, "xyphi", notes
        return T, ("xy" if arr.size == 2 else "xyz"), notes
    raise InputError(note("ik.target_shape", shape=arr.shape))


def residual(Tq: np.ndarray, Tt: np.ndarray, mode: str) -> np.ndarray:
    """FK residual per mode: max |ΔT| entry (pose), max |Δp| (points), plus |Δφ| (xyphi)."""
    if mode == "pose":
        return np.max(np.abs(Tq[..., :3, :] - Tt[..., :3, :]), axis=(-2, -1))
    k = 2 if mode in ("xy", "xyphi") else 3
    r = np.max(np.abs(Tq[..., :k, 3] - Tt[..., :k, 3]), axis=-1)
    if mode == "xyphi":
        dphi = np.arctan2(Tq[..., 1, 0], Tq[..., 0, 0]) - np.arctan2(Tt[..., 1, 0], Tt[..., 0, 0])
        r = np.maximum(r, np.abs(wrap_angle(dphi)))
    return r


def _to_local(robot, T: np.ndarray, mode: str) -> np.ndarray:
    """Target in the frame of joint 1 without the tool: base⁻¹·T·tool⁻¹."""
    from robocalc.core.transforms import inverse_transform

    if robot.tool is not None and mode != "pose" and np.any(np.abs(robot.tool[:3, 3]) > 0):
        raise InputError(note("ik.point_with_tool"))
    out = T
    if robot.base is not None:
        out = inverse_transform(robot.base, force=True) @ out
    if robot.tool is not None and mode == "pose":
        out = out @ inverse_transform(robot.tool, force=True)
    return out


def _joint_values(robot, dh: np.ndarray) -> np.ndarray:
    """D-H variables -> joint values q (R: θ − offset, P: d − constant part)."""
    tab = robot.numeric_table()
    rev = np.array([j.revolute for j in robot.joints])
    return dh - np.where(rev, tab[:, 0], tab[:, 1])


def _rounded(target) -> bool:
    """Is the target a pose typed with rounded entries (the book's 0.866)? See make_target."""
    from robocalc.core.transforms import classify_rotation

    arr = np.asarray(target, dtype=float)
    if arr.shape not in ((4, 4), (3, 4)) or not np.all(np.isfinite(arr)):
        return False
    return classify_rotation(arr[:3, :3], exact_tol=_EXACT_TOL)[0] == "rounded"


# the note on closest fits: a rounded pose, or a point and a heading for an arm of fewer than 3 joints
_ROUNDED_NOTE = "ik.note.rounded_fit"
_HEADING_NOTE = "ik.note.heading_fit"


def _finish(robot, cands: list[Cand], T: np.ndarray, mode: str, method: str,
            loose: float | None = None, loose_note: str = _ROUNDED_NOTE) -> tuple[list[Solution], list[Note]]:
    """Verify, fit into limits and deduplicate the candidates.

    ``loose``: the target's entries are rounded, so an arm with fewer joints than the pose has
    freedoms (2R, RRR, spherical, ...) cannot reproduce it exactly; a branch is then kept when a
    least-squares polish brings its FK within ``loose`` of it (and said so).
    """
    notes: list[Note] = []
    if not cands:
        raise NoSolutionError(note("ik.no_candidates"))
    Q = np.array([_joint_values(robot, np.asarray(c.values, dtype=float)) for c in cands])
    res = residual(robot.fk(Q), T, mode)
    tol = FK_TOL * max(1.0, _scale(robot) / 10)
    # at a workspace boundary (arm stretched) acos loses half the digits; a few damped
    # Newton steps from the closed form restore them (the branch is unchanged)
    near = np.nonzero((res > tol) & (res < 1e-5))[0]
    if near.size:
        Qp, _ = numeric.lm(robot, T, Q[near], mode, max_iter=8)
        rp = residual(robot.fk(Qp), T, mode)
        better = rp < res[near]
        Q[near[better]], res[near[better]] = Qp[better], rp[better]
    # which branches reach the position (or point) at all: judged before any polish towards
    # the full target moves them off it
    pos_only = residual(robot.fk(Q), T, {"pose": "xyz", "xyphi": "xy"}[mode]) if mode in ("pose", "xyphi") else res
    acc = tol
    if loose:
        # near the edge of the workspace a rounded entry moves the closed form far (θ ∝ √ε):
        # polish every branch that misses, keep those that then fit within the rounding
        far = np.nonzero(~(res <= tol))[0]
        if far.size:
            Qp, _ = numeric.lm(robot, T, Q[far], mode, max_iter=60)
            rp = residual(robot.fk(Qp), T, mode)
            better = rp < res[far]
            Q[far[better]], res[far[better]] = Qp[better], rp[better]
        acc = loose
    kept: list[tuple[Cand, np.ndarray, float]] = []
    n_fk = n_lim = 0
    n_orient = 0
    orient_q: list[np.ndarray] = []
    for c, q, r, rp in zip(cands, Q, res, pos_only):
        if not np.isfinite(r) or r > acc:
            if mode in ("pose", "xyphi") and rp <= acc:
                if not any(np.allclose(q, o, atol=1e-9) for o in orient_q):
                    orient_q.append(q)
                    n_orient += 1
            else:
                n_fk += 1
            continue
        qf = numeric.fit_limits(robot, q)
        if qf is None:
            n_lim += 1
            continue
        kept.append((c, qf, float(r)))
    if not kept:
        if n_lim:
            raise NoSolutionError(note("ik.all_outside_limits", n=n_lim))
        if mode == "pose" and n_orient:
            raise NoSolutionError(note("ik.wrong_orientation"))
        if mode == "xyphi" and n_orient:
            raise NoSolutionError(note("ik.wrong_heading"))
        if mode == "pose":
            raise NoSolutionError(note("ik.wrong_orientation_best", r=float(np.min(res))))
        raise NoSolutionError(note("ik.no_branch_best", r=float(np.min(res))))
    n_round = sum(1 for _, _, r in kept if r > tol)
    # least-squares polishes of one branch agree to ~1e-8, not to the exact branches' 1e-9
    idx = numeric.distinct(robot, [q for _, q, _ in kept], tol=1e-6 if n_round else 1e-9)
    if n_round:
        worst = max(kept[i][2] for i in idx)
        notes.append(note("ik.note.heading_fit", r=worst, n=robot.n) if loose_note == _HEADING_NOTE
                     else note("ik.note.rounded_fit", r=worst))
    sols = []
    for i in idx:
        c, q, r = kept[i]
        meta = {"residual": r, "method": method, **c.meta}
        sols.append(Solution(q, c.label, c.family, tuple(c.free), meta))
    if n_lim:
        notes.append(note("ik.note.limits_left_out", n=n_lim))
    if n_orient and mode == "xyphi":
        notes.append(note("ik.note.more_heading", n=n_orient))
    elif n_orient:
        notes.append(note("ik.note.more_orientation", n=n_orient))
    if n_fk and method == "analytic":
        notes.append(note("ik.note.failed_fk", n=n_fk, tol=float(tol)))
    return sols, notes


def solve_ik_report(robot, target, *, method: str = "auto", phi: float | None = None,
                    seeds: int = 64, rng_seed: int = 0, force: bool = False,
                    steps: bool = False) -> IKReport:
    """Every IK branch of ``robot`` for ``target`` (see module doc), with notes and steps."""
    work = _report(robot, target, method=method, phi=phi, seeds=seeds, force=force, steps=steps)
    try:
        T, mode, loose = next(work)
    except StopIteration as done:
        return done.value
    try:
        found = numeric.solve_numeric(robot, T, mode=mode, n_seeds=seeds, rng_seed=rng_seed, accept=loose)
    except NoSolutionError as e:
        return _resume(work, e)
    return _resume(work, found)


def solve_ik_reports(robot, targets, *, method: str = "auto", phi: float | None = None,
                     seeds: int = 64, rng_seed: int = 0, force: bool = False) -> list:
    """:func:`solve_ik_report` for many targets (``ik --batch``): one entry a target, its
    IKReport or the RobocalcError it raises alone. Targets solved numerically have their starts
    iterated together (:func:`numeric.solve_many`); each report is the one it gets alone."""
    from robocalc.errors import RobocalcError

    out: list = [None] * len(targets)
    pending: dict = {}
    for k, target in enumerate(targets):
        work = _report(robot, target, method=method, phi=phi, seeds=seeds, force=force, steps=False)
        try:
            T, mode, loose = next(work)
        except StopIteration as done:
            out[k] = done.value
        except RobocalcError as e:
            out[k] = e
        else:
            pending.setdefault((mode, loose), []).append((k, T, work))
    for (mode, loose), group in pending.items():
        found = numeric.solve_many(robot, [T for _, T, _ in group], mode=mode, n_seeds=seeds,
                                   rng_seed=rng_seed, accept=loose)
        for (k, _, work), f in zip(group, found):
            try:
                out[k] = _resume(work, f)
            except RobocalcError as e:
                out[k] = e
    return out


def _resume(work, found):
    """Hand the numeric solutions (or the NoSolutionError) to a suspended :func:`_report`."""
    try:
        if isinstance(found, NoSolutionError):
            work.throw(found)
        else:
            work.send(found)
    except StopIteration as done:
        return done.value
    raise RuntimeError      # unreachable: _report asks once


def _report(robot, target, *, method, phi, seeds, force, steps):
    """solve_ik_report's work, a generator: it yields (T, mode, accept) when the numeric solver
    is needed and takes its solutions back (or has its NoSolutionError thrown in), so that
    solve_ik_reports can solve many targets' starts together; it returns the IKReport."""
    method = (method or "auto").lower()
    if method not in METHODS:
        raise InputError(note("ik.unknown_method", method=method, choices=", ".join(METHODS)))
    T, mode, notes = make_target(target, phi=phi, force=force)
    loose = ROUNDED_FK_TOL if _rounded(target) else None
    loose_note = _ROUNDED_NOTE
    if mode == "xyphi" and robot.n < 3:
        # x, y, φ typed to a few decimals (exercise 2.6: 0.6978, 0.8172, 107°) never agree exactly
        loose, loose_note = ROUNDED_FK_TOL, _HEADING_NOTE
    name = solver_name(robot)
    if robot.ik_solver and name is None and method != "numeric":
        # a misspelt `ik = "stanfrod"` in a robot file would otherwise go numeric silently
        notes.append(note("ik.note.unknown_solver", solver=robot.ik_solver, solvers=", ".join(sorted(SOLVERS))))
    if mode != "pose" and robot.n >= 6:
        raise InputError(note("ik.pose_needed", robot=robot.name, n=robot.n))
    trace: list = [] if steps else None
    closed_err: NoSolutionError | None = None
    if method in ("auto", "analytic") and name is not None:
        try:
            Tl = _to_local(robot, T, mode)
            cands = SOLVERS[name](robot, Tl, mode, trace, **({"phi": phi} if name in _PHI else {}))
        except InputError as e:
            if method == "analytic":
                raise
            notes.append(note("ik.note.closed_form_na", reason=_reason(e)))
        except NoSolutionError as e:
            # a rounded pose at the edge of the workspace (arm stretched) can fall just outside
            # it: the closest fit is then found numerically; a target really out of reach keeps
            # the closed form's reason
            if not loose or method == "analytic":
                raise
            closed_err = e
            notes.append(note("ik.note.closed_form_rounded", reason=_reason(e)))
        else:
            sols, more = _finish(robot, cands, T, mode, "analytic", loose, loose_note)
            return IKReport(sols, "analytic", name, notes + more, trace or [], mode)
    elif method == "analytic":
        raise InputError(note("ik.no_analytic", robot=robot.name, solvers=", ".join(sorted(SOLVERS))))
    try:
        found = yield T, mode, loose
    except NoSolutionError:
        if closed_err is not None:
            raise closed_err from None
        raise
    cands = []
    for i, (q, r) in enumerate(found):
        free = numeric.free_joints(robot, q, mode)
        fam = None
        if free:
            names = ", ".join(robot.joint_names[k] for k in free)
            if len(free) == 1:
                fam = note("ik.family.axis_through_point_1", joints=names)
            else:
                fam = note("ik.family.axis_through_point", joints=names)
        cands.append(Cand(_dh_of(robot, q), note("ik.label.numeric", i=i + 1), fam, tuple(free),
                          meta={"residual_position": float(r[0]), "residual_orientation": float(r[1])}))
    sols, more = _finish(robot, cands, T, mode, "numeric", loose, loose_note)
    if robot.n > {"pose": 6, "xyz": 3, "xy": 2, "xyphi": 3}[mode]:
        # every start lands somewhere else on the continuum: a few samples, not one per start
        shown = sols[:REDUNDANT_SHOWN]
        notes.append(note("ik.note.redundant", shown=len(shown), seeds=seeds))
        return IKReport(shown, "numeric", None, notes + more, trace or [], mode)
    if loose and len(sols) > REDUNDANT_SHOWN:
        # a rounded pose next to a singular one (θ5 ≈ 0): the closest fits spread along the
        # family the exact pose would have had
        notes.append(note("ik.note.singular_continuum", shown=REDUNDANT_SHOWN, total=len(sols)))
        return IKReport(sols[:REDUNDANT_SHOWN], "numeric", None, notes + more, trace or [], mode)
    notes.append(note("ik.note.numeric", n=len(sols), seeds=seeds))
    return IKReport(sols, "numeric", None, notes + more, trace or [], mode)


def _reason(e: Exception):
    """An error's note (rendered inside another note in the same language), or its text."""
    return getattr(e, "note", None) or str(e)


_PHI = {"planar_2r", "planar_3r", "scara", "planar_rp", "cylindrical", "spatial_3r"}


def _dh_of(robot, q: np.ndarray) -> np.ndarray:
    tab = robot.numeric_table()
    rev = np.array([j.revolute for j in robot.joints])
    return q + np.where(rev, tab[:, 0], tab[:, 1])


def solve_ik(robot, target, *, method: str = "auto", phi: float | None = None, seeds: int = 64,
             rng_seed: int = 0, force: bool = False) -> list[Solution]:
    """Every IK branch, each verified by FK (≤ 1e-9): list[Solution] (joint values, radians)."""
    return solve_ik_report(robot, target, method=method, phi=phi, seeds=seeds, rng_seed=rng_seed,
                           force=force).solutions


@dataclass
class IKBatch:
    q: np.ndarray          # (N, B, n) joint values (R wrapped to (−π, π])
    valid: np.ndarray      # (N, B) reachable, within limits and FK-verified
    labels: list[Note]     # branch labels ("elbow up/down": which one per pose is `elbow_up`)
    residual: np.ndarray   # (N, B) FK residual (max |ΔT|), inf where unreachable
    elbow_up: np.ndarray | None = None


def solve_ik_batch(robot, T: np.ndarray, *, verify: bool = True) -> IKBatch:
    """Vectorised all-branch IK for N poses (Puma 560, 6R of 2.29, Stanford): (N, 8, n) + mask."""
    name = solver_name(robot)
    if name not in BATCH:
        raise InputError(note("ik.no_batch", solvers=", ".join(sorted(BATCH)), robot=robot.name))
    T = np.asarray(T, dtype=float)
    if T.ndim == 2:
        T = T[None]
    Tl = T
    if robot.base is not None or robot.tool is not None:
        Tl = np.array([_to_local(robot, Ti, "pose") for Ti in T])
    out = BATCH[name](robot, Tl)
    Qdh, ok, labels = out[0], out[1], out[2]
    up = out[4] if name == "puma560" else (out[3] if name == "paul_6r" else None)
    N, B, n = Qdh.shape
    Q = _joint_values(robot, Qdh.reshape(-1, n)).reshape(N, B, n)
    rev = np.array([j.revolute for j in robot.joints])
    Q = np.where(rev, wrap_angle(Q), Q)
    valid = ok.copy()
    for i, j in enumerate(robot.joints):
        if j.limits is not None:
            lo, hi = j.limits
            v = Q[..., i]
            if j.revolute:
                v = np.where(v < lo - 1e-12, v + 2 * np.pi, np.where(v > hi + 1e-12, v - 2 * np.pi, v))
                Q[..., i] = v
            valid &= (v >= lo - 1e-12) & (v <= hi + 1e-12)
    res = np.full((N, B), np.inf)
    if verify:
        Tq = robot.fk(Q.reshape(-1, n)).reshape(N, B, 4, 4)
        r = residual(Tq, T[:, None], "pose")
        res = np.where(ok, r, np.inf)
        valid &= res <= FK_TOL * max(1.0, _scale(robot) / 10)
    return IKBatch(Q, valid, labels, res, up)


__all__ = ["solve_ik", "solve_ik_report", "solve_ik_reports", "solve_ik_batch", "SOLVERS", "IKReport", "IKBatch",
           "make_target", "residual"]
