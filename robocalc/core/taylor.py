"""Taylor's bounded-deviation algorithm (§5.6, lines 5314–5322).

IK at both ends of the Cartesian line (one branch); the joint midpoint q_m = (q_a + q_b)/2; FK of
it; if its distance from the Cartesian midpoint exceeds ε, the Cartesian midpoint (its IK on the
same branch: the solution nearest to q_m) becomes a knot and both halves are treated the same way.
The result is the knots (the points the controller gets, joint-interpolated between them) and the
deviation of each accepted segment. A segment still above ε at the depth limit is reported, never
accepted silently. Radians and lengths inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocalc.core import cartesian_path as CP
from robocalc.core.notes import Note, note
from robocalc.errors import InputError, NoSolutionError

#: default recursion-depth limit (2^12 = 4096 segments at most)
MAX_DEPTH = 12
#: the hard bound on the depth a caller may ask for
DEPTH_BOUND = 20


@dataclass
class TaylorSegment:
    """One accepted segment between knots a and b (indices into the knots): the deviation of
    FK(joint midpoint) from the Cartesian midpoint, its depth, and whether the limit stopped it."""

    a: int
    b: int
    deviation: float
    depth: int
    over: bool = False              # still above ε: the depth limit (or an unreachable midpoint) stopped it


@dataclass
class TaylorResult:
    s: np.ndarray                   # knot parameters on the line, ascending (0 … 1)
    poses: np.ndarray               # (K, 4, 4) knot poses
    q: np.ndarray                   # (K, n) joint values at the knots
    segments: list[TaylorSegment]
    eps: float
    max_depth: int
    mode: str
    branch: Note | None
    levels: list[float] = field(default_factory=list)   # largest deviation tested at each depth
    notes: list[Note] = field(default_factory=list)
    tests: list = field(default_factory=list)           # every midpoint test: (depth, s_a, s_b, deviation, split)

    @property
    def count(self) -> int:
        return len(self.segments)

    @property
    def depth_reached(self) -> bool:
        return any(sg.over for sg in self.segments)


def _ik_near(robot, T, mode, q_hint, method, seeds):
    from robocalc.core.ik import solve_ik_report

    tgt = T[:CP._k(mode), 3].copy() if mode != "pose" else T
    sols = solve_ik_report(robot, tgt, method=method, seeds=seeds).solutions
    c = np.array([s.values for s in sols], float)
    return c[CP.nearest(robot, c, q_hint)], sols


#: points of the line followed to find the end's solution on the start's branch
FOLLOW_SEGMENTS = 32


def _same_branch(robot, Ti, Tf, mode, qa, method, seeds) -> np.ndarray:
    """The end's solution on the start's branch: the one reached by following the line with the
    branch kept continuous (a label such as "elbow up" can change along a line; the branch cannot)."""
    poses = CP.interpolate_poses(Ti, Tf, np.linspace(0, 1, FOLLOW_SEGMENTS + 1))
    path = CP.follow(robot, poses, mode, branch=qa, method=method, seeds=seeds)
    if not np.all(np.isfinite(path.q[-1])):
        raise NoSolutionError(note("taylor.end_unreachable"))
    return path.q[-1]


def taylor(robot, start, end, eps: float, *, max_depth: int = MAX_DEPTH, branch: Any = None,
           q_end: Any = None, method: str = "auto", seeds: int = 64) -> TaylorResult:
    """Knots on the line start–end (points or 4×4 poses) such that joint interpolation between
    them stays within ``eps`` of the Cartesian midpoint of every segment (the book's test)."""
    if not (eps > 0 and math.isfinite(eps)):
        raise InputError(note("taylor.bad_eps", eps=float(eps)))
    if not 0 <= int(max_depth) <= DEPTH_BOUND:
        raise InputError(note("taylor.bad_depth", depth=int(max_depth), max=DEPTH_BOUND))
    from robocalc.core.jacobian import fk_jacobian

    Ti, mode = CP._as_pose(start)
    Tf, mf = CP._as_pose(end)
    if mode != mf:
        raise InputError(note("cart.mixed_targets"))
    k = CP._k(mode)
    sols = CP.start_solutions(robot, CP._targets(robot, Ti[None], mode)[0], method=method, seeds=seeds)
    qa, label = CP._pick_start(robot, sols, branch)
    if q_end is not None:
        qb = np.asarray(q_end, float)
    else:
        qb = _same_branch(robot, Ti, Tf, mode, qa, method, seeds)
    qb = CP._continuous(robot, qa, qb)

    knots: dict[float, tuple[np.ndarray, np.ndarray]] = {0.0: (Ti, qa), 1.0: (Tf, qb)}
    segs: list[tuple[float, float, float, int, bool]] = []
    levels: dict[int, float] = {}
    tests: list = []
    notes: list[Note] = []

    def pose_at(s: float) -> np.ndarray:
        return CP.interpolate_poses(Ti, Tf, [s])[0]

    # an explicit stack (not Python recursion): depth-first, left half first
    stack = [(0.0, 1.0, 0)]
    while stack:
        sa, sb, depth = stack.pop()
        (_, qa_), (_, qb_) = knots[sa], knots[sb]
        qm = (qa_ + qb_) / 2
        sm = (sa + sb) / 2
        Tm = pose_at(sm)
        Tq, _ = fk_jacobian(robot, qm)
        dev = float(np.linalg.norm(Tq[:k, 3] - Tm[:k, 3]))
        levels[depth] = max(levels.get(depth, 0.0), dev)
        if dev <= eps:
            tests.append((depth, sa, sb, dev, False))
            segs.append((sa, sb, dev, depth, False))
            continue
        if depth >= max_depth:
            tests.append((depth, sa, sb, dev, False))
            segs.append((sa, sb, dev, depth, True))
            continue
        try:
            qmid, _ = _ik_near(robot, Tm, mode, qm, method, seeds)
        except NoSolutionError:
            notes.append(note("taylor.midpoint_unreachable", s=sm))
            tests.append((depth, sa, sb, dev, False))
            segs.append((sa, sb, dev, depth, True))
            continue
        knots[sm] = (Tm, CP._continuous(robot, qm, qmid))
        tests.append((depth, sa, sb, dev, True))
        stack.append((sm, sb, depth + 1))
        stack.append((sa, sm, depth + 1))

    order = sorted(knots)
    index = {s: i for i, s in enumerate(order)}
    segments = [TaylorSegment(index[a], index[b], d, dep, over) for a, b, d, dep, over in sorted(segs)]
    over = [sg for sg in segments if sg.over]
    if over:
        notes.append(note("taylor.depth_limit", n=len(over), depth=int(max_depth), eps=float(eps),
                          worst=max(sg.deviation for sg in over)))
    return TaylorResult(s=np.array(order), poses=np.array([knots[s][0] for s in order]),
                        q=np.array([knots[s][1] for s in order]), segments=segments, eps=float(eps),
                        max_depth=int(max_depth), mode=mode, branch=label,
                        levels=[levels[d] for d in sorted(levels)], notes=notes, tests=tests)
