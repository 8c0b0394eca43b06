"""The workspace of an arm (§1.12, exercises 1.7, 1.8, 1.10): the tip positions its joints reach.

The joints are sampled over their ranges (the robot file's ``limits``; a revolute joint without
limits turns fully, a prismatic one gets :data:`PRISMATIC_DEFAULT`, and a note says so), seeded
random or on a grid, and the tip of every configuration comes from one vectorised FK
(:func:`robocalc.core.dh.chain_frames`). The reach figures are those of the samples (a sampled
minimum is an upper bound of the true one, a sampled maximum a lower bound), and for a planar arm
of revolute joints without limits the exact annulus [max(0, 2·max a_i − Σa_i), Σa_i] (for two links
[|l1 − l2|, l1 + l2], §1.12). Radians and the robot's lengths; no I/O.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robocalc.core.dh import chain_frames
from robocalc.core.notes import Note, note
from robocalc.errors import InputError, LimitError

#: the range of a prismatic joint without limits (the robot's length unit)
PRISMATIC_DEFAULT = (0.0, 1.0)
#: the most configurations one call samples
MAX_SAMPLES = 2_000_000
#: configurations per FK batch (memory stays flat in the samples)
CHUNK = 50_000
METHODS = ("random", "grid")


@dataclass(frozen=True)
class JointRange:
    """The range a joint is sampled over: ``source`` is limits, full_turn, default or given."""

    name: str
    revolute: bool
    lo: float
    hi: float
    source: str
    moves_tip: bool = True


@dataclass
class Workspace:
    """Sampled tip positions and the reach figures of a robot's workspace."""

    points: np.ndarray                  # (3, S) tip positions in base coordinates
    q: np.ndarray                       # (n, S) the configurations sampled
    ranges: list[JointRange]
    method: str
    origin: np.ndarray                  # the base frame's origin
    axis: np.ndarray                    # unit vector of the first joint's axis
    axis_point: np.ndarray              # a point of that axis
    planar: bool                        # every tip lies in one plane normal to the first axis
    annulus: tuple[float, float] | None  # the exact reach in the plane, where it applies
    notes: list[Note] = field(default_factory=list)

    @property
    def n(self) -> int:
        return self.points.shape[1]

    def from_origin(self) -> np.ndarray:
        """Distance of each tip from the base origin."""
        return np.linalg.norm(self.points - self.origin[:, None], axis=0)

    def along_axis(self) -> np.ndarray:
        """Height of each tip along the first joint's axis (from ``axis_point``)."""
        return self.axis @ (self.points - self.axis_point[:, None])

    def from_axis(self) -> np.ndarray:
        """Distance of each tip from the first joint's axis."""
        rel = self.points - self.axis_point[:, None]
        perp = rel - np.outer(self.axis, self.axis @ rel)
        return np.linalg.norm(perp, axis=0)

    def figures(self) -> dict[str, tuple[float, float]]:
        """(min, max) of: distance from the origin, from the first axis, height along it, x, y, z."""
        out = {}
        for key, v in (("origin", self.from_origin()), ("axis", self.from_axis()),
                       ("height", self.along_axis()), ("x", self.points[0]), ("y", self.points[1]),
                       ("z", self.points[2])):
            out[key] = (float(v.min()), float(v.max()))
        return out


def joint_ranges(robot, given: dict[str, tuple[float, float]] | None = None) -> list[JointRange]:
    """Each joint's sampled range: ``given`` (by joint name), the file's limits, a full turn
    (R) or :data:`PRISMATIC_DEFAULT` (P)."""
    given = dict(given or {})
    unknown = sorted(set(given) - set(robot.joint_names))
    if unknown:
        raise InputError(note("workspace.no_joint", names=", ".join(unknown),
                              known=", ".join(robot.joint_names)))
    out = []
    for j in robot.joints:
        if j.name in given:
            lo, hi = given[j.name]
            src = "given"
        elif j.limits is not None:
            lo, hi = j.limits
            src = "limits"
        elif j.revolute:
            lo, hi = -math.pi, math.pi
            src = "full_turn"
        else:
            lo, hi = PRISMATIC_DEFAULT
            src = "default"
        if not (math.isfinite(lo) and math.isfinite(hi)) or hi < lo:
            raise InputError(note("workspace.bad_range", joint=j.name))
        out.append(JointRange(j.name, j.revolute, float(lo), float(hi), src))
    return out


def tips(robot, q: np.ndarray) -> np.ndarray:
    """Tip positions (3, S) of configurations ``q`` (n, S): base·A_1…A_n·tool applied to the
    origin, by :func:`chain_frames` in chunks."""
    tab = robot.numeric_table()
    q = np.asarray(q, dtype=float)
    S = q.shape[1]
    out = np.empty((3, S))
    tool = None if robot.tool is None else np.asarray(robot.tool, float)[:3, 3]
    for a in range(0, S, CHUNK):
        b = min(S, a + CHUNK)
        R, p = chain_frames(tab, q[:, a:b], robot.types, robot.convention, robot.base)
        tip = p[-1]
        if tool is not None and np.any(tool):
            # the tool point in frame n: columns of R[n] times its coordinates
            tip = tip + R[-1, 0] * tool[0] + R[-1, 1] * tool[1] + R[-1, 2] * tool[2]
        out[:, a:b] = tip
    return out


def _moving_joints(robot, ranges: list[JointRange], rng: np.random.Generator, tol: float = 1e-9) -> list[bool]:
    """Which joints move the tip: joint i is varied over its range at a few random settings of
    the others (a wrist joint of an arm without a tool offset moves none)."""
    n, k = robot.n, 16
    lo = np.array([r.lo for r in ranges])[:, None]
    hi = np.array([r.hi for r in ranges])[:, None]
    base = lo + (hi - lo) * rng.random((n, k))
    p0 = tips(robot, base)
    scale = max(1.0, float(np.abs(p0).max()))
    moves = []
    for i in range(n):
        if ranges[i].hi == ranges[i].lo:
            moves.append(False)
            continue
        q = base.copy()
        q[i] = ranges[i].lo + (ranges[i].hi - ranges[i].lo) * rng.random(k)
        moves.append(bool(np.abs(tips(robot, q) - p0).max() > tol * scale))
    return moves


def sample_configurations(ranges: list[JointRange], samples: int, method: str = "random",
                          seed: int = 0, moving: list[bool] | None = None) -> np.ndarray:
    """Configurations (n, S): ``random`` draws ``samples`` uniformly (seeded); ``grid`` puts
    k = ⌊samples^(1/m)⌋ ≥ 2 equally spaced values (ends included) on each of the m joints that move
    the tip and holds the others at the middle of their ranges."""
    if method not in METHODS:
        raise InputError(note("workspace.method", given=method, known=", ".join(METHODS)))
    if samples < 1:
        raise InputError(note("workspace.samples", n=MAX_SAMPLES, got=samples))
    if samples > MAX_SAMPLES:
        raise LimitError(note("workspace.samples", n=MAX_SAMPLES, got=samples))
    n = len(ranges)
    lo = np.array([r.lo for r in ranges])
    hi = np.array([r.hi for r in ranges])
    if method == "random":
        rng = np.random.default_rng(seed)
        return lo[:, None] + (hi - lo)[:, None] * rng.random((n, samples))
    moving = list(moving) if moving is not None else [True] * n
    free = [i for i in range(n) if moving[i]]
    q = np.repeat(((lo + hi) / 2)[:, None], 1, axis=1)
    if not free:
        return q
    k = max(2, int(math.floor(samples ** (1.0 / len(free)) + 1e-9)))
    axes = [np.linspace(lo[i], hi[i], k) for i in free]
    mesh = np.meshgrid(*axes, indexing="ij")
    out = np.repeat(q, k ** len(free), axis=1)
    for i, m in zip(free, mesh):
        out[i] = m.ravel()
    return out


def planar_annulus(robot, ranges: list[JointRange]) -> tuple[float, float] | None:
    """The exact reach [max(0, 2·max a_i − Σa_i), Σa_i] of a planar arm of revolute joints that
    turn fully (all α = 0, no base/tool offset in the plane, §1.12), else None."""
    if robot.types != "R" * robot.n or robot.tool is not None:
        return None
    if any(r.source != "full_turn" and (r.hi - r.lo) < 2 * math.pi - 1e-12 for r in ranges):
        return None
    tab = robot.numeric_table()
    if robot.convention != "standard" or np.any(np.abs(np.sin(tab[:, 3])) > 1e-12):
        return None
    a = np.abs(tab[:, 2])
    total = float(a.sum())
    return (max(0.0, 2.0 * float(a.max()) - total), total)


def workspace(robot, samples: int = 10_000, method: str = "random", seed: int = 0,
              given: dict[str, tuple[float, float]] | None = None) -> Workspace:
    """Sample the workspace of ``robot``: joint ranges, configurations, tips and reach (§1.12)."""
    ranges = joint_ranges(robot, given)
    rng = np.random.default_rng(seed)
    moving = _moving_joints(robot, ranges, rng)
    ranges = [JointRange(r.name, r.revolute, r.lo, r.hi, r.source, m) for r, m in zip(ranges, moving)]
    q = sample_configurations(ranges, samples, method, seed, moving)
    pts = tips(robot, q)
    notes: list[Note] = []
    full = [r.name for r in ranges if r.source == "full_turn"]
    if full:
        notes.append(note("workspace.full_turn", names=", ".join(full)))
    for r in ranges:
        if r.source == "default":
            notes.append(note("workspace.prismatic_default", joint=r.name, lo=r.lo, hi=r.hi))
    still = [r.name for r in ranges if not r.moves_tip]
    if still and len(still) < len(ranges):
        notes.append(note("workspace.still", names=", ".join(still)))
    elif still:
        notes.append(note("workspace.no_motion"))
    B = np.eye(4) if robot.base is None else np.asarray(robot.base, float)
    origin = B[:3, 3].copy()
    if robot.convention == "standard":
        axis, axis_point = B[:3, 2].copy(), origin
    else:
        # modified D-H: joint 1 turns about z1 = Rot(x, α0)·Trans(a0) of the base frame
        R, p = chain_frames(robot.numeric_table()[:1], np.zeros((1, 1)), robot.types[:1], robot.convention,
                            robot.base)
        axis, axis_point = R[1, 2, :, 0].copy(), p[1, :, 0].copy()
    h = axis @ (pts - axis_point[:, None])
    span = float(np.abs(pts - pts.mean(axis=1, keepdims=True)).max()) if pts.size else 0.0
    planar = bool(np.ptp(h) <= 1e-9 * max(1.0, span))
    ann = planar_annulus(robot, ranges) if planar and any(moving) else None
    if ann is not None:
        notes.append(note("workspace.annulus", lo=ann[0], hi=ann[1]))
    return Workspace(pts, q, ranges, method, origin, axis, axis_point, planar, ann, notes)
