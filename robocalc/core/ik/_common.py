"""Shared pieces of the inverse-kinematics solvers: candidates, geometry checks, the wrist.

Solvers work with the D-H variables themselves (θ_i of an R joint including its offset, d_i
of a P joint); :mod:`robocalc.core.ik` turns them into joint values, applies limits and
verifies every branch by forward kinematics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.core.transforms import rot3
from robocalc.errors import InputError

# A branch is kept only if FK reproduces the target this closely (max |ΔT| entry).
FK_TOL = 1e-9
# |sin θ5| below this is treated as the wrist singularity (θ4, θ6 no longer separate).
SING_TOL = 1e-10
# acos/sqrt arguments this far outside their domain are rounding, not unreachability.
DOMAIN_TOL = 1e-12

MODES = ("pose", "xyz", "xy", "xyphi")


@dataclass
class Cand:
    """One unverified branch: D-H variables, label, optional degenerate family."""

    values: np.ndarray
    label: Note | str
    family: Note | None = None
    free: tuple[int, ...] = ()
    notes: list[Note] = field(default_factory=list)
    meta: dict = field(default_factory=dict)


def chain_rot(thetas, alphas) -> np.ndarray:
    """Rotation part of A_1…A_k: Π Rot(z,θ_i)·Rot(x,α_i), batched over θ's leading axes."""
    R = None
    for th, al in zip(thetas, alphas):
        M = rot3("z", th) @ rot3("x", al)
        R = M if R is None else R @ M
    return R


def clip_domain(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(x clipped to [-1, 1], mask of values really inside) for acos arguments.

    Within DOMAIN_TOL of ±1 (arm stretched or folded) x is snapped to ±1: acos would turn the
    rounding into ±1e-8 rad, two "elbows" that are one configuration.
    """
    x = np.asarray(x, dtype=float)
    ok = np.abs(x) <= 1.0 + DOMAIN_TOL
    x = np.where(np.abs(np.abs(x) - 1.0) <= DOMAIN_TOL, np.sign(x), x)
    return np.clip(x, -1.0, 1.0), ok


def elbow_up(u, v, eu, ev) -> np.ndarray:
    """Is the elbow e above the line from the shoulder to the wrist w = (u, v)?

    ``u`` is the horizontal coordinate in the arm's plane (either direction), ``v`` the height.
    """
    u = np.asarray(u, dtype=float)
    cross = u * ev - v * eu
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(u) > 1e-12, cross / np.where(u == 0, 1.0, u) > 0, ev > 0)


def elbow_word(up: bool, theta: float) -> str:
    """"up"/"down", or "stretched"/"folded" when the elbow angle is exactly 0/180° (the two
    elbows coincide there, and above/below the shoulder–wrist line means nothing)."""
    if theta == 0:
        return "stretched"
    if abs(abs(theta) - math.pi) < 1e-15:
        return "folded"
    return "up" if up else "down"


_ELBOWS = {"up": note("ik.elbow.up"), "down": note("ik.elbow.down"), "left": note("ik.elbow.left"),
           "right": note("ik.elbow.right"), "stretched": note("ik.elbow.stretched"),
           "folded": note("ik.elbow.folded")}


def elbow(word: str) -> Note:
    """The label part "elbow up" (… down, left, right, stretched, folded) for a word of :func:`elbow_word`."""
    return _ELBOWS[word]


def two_link(u, v, l1, l2):
    """Planar 2R on (u, v): both elbows. Returns θ1 (…, 2), θ2 (…, 2), reachable mask (…).

    C2 = (u² + v² − l1² − l2²)/(2·l1·l2), θ2 = ±acos C2, θ1 = atan2(v, u) − atan2(l2·S2, l1 + l2·C2).
    """
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    c2 = (u * u + v * v - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    c2, ok = clip_domain(c2)
    t2 = np.arccos(c2)
    t2 = np.stack([t2, -t2], axis=-1)
    t1 = np.arctan2(v, u)[..., None] - np.arctan2(l2 * np.sin(t2), l1 + l2 * np.cos(t2))
    return t1, t2, ok


def reach_message(dist: float, lo: float, hi: float, what: str = "target") -> Note:
    """Why a point is out of an arm's annulus lo ≤ r ≤ hi; ``what`` a term ("target", "wrist_centre")."""
    if dist > hi:
        return note("ik.reach_beyond", what=what, dist=float(dist), excess=float(dist - hi), reach=float(hi))
    return note("ik.reach_inside", what=what, dist=float(dist), inner=float(lo))


def table(robot) -> np.ndarray:
    return robot.numeric_table()


def scale(robot) -> float:
    """The arm's length scale Σ|d| + Σ|a| (at least 1): tolerances and seed ranges grow with it."""
    tab = robot.numeric_table()
    return float(max(1.0, np.sum(np.abs(tab[:, 1])) + np.sum(np.abs(tab[:, 2]))))


def expect(robot, solver: str, types: str, alphas_deg: list[float | None],
           zero: list[tuple[int, str]] = ()) -> np.ndarray:
    """Check the D-H structure a closed-form solver relies on; return the numeric table.

    ``alphas_deg`` entries of None are not checked; ``zero`` lists (row, "a"|"d"|"theta") that
    must vanish.
    """
    if robot.convention != "standard":
        raise InputError(note("ik.needs_standard", solver=solver))
    if robot.types != types:
        raise InputError(note("ik.needs_joints", solver=solver, types=types, robot=robot.name, has=robot.types))
    tab = robot.numeric_table()
    for i, al in enumerate(alphas_deg):
        if al is not None and abs(math.degrees(tab[i, 3]) - al) > 1e-9:
            # the solver's structure is written in degrees (α = 90°, as the book's tables)
            raise InputError(note("ik.needs_alpha", solver=solver, i=i + 1, alpha_deg=al))
    col = {"theta": 0, "d": 1, "a": 2}
    for i, what in zero:
        if abs(tab[i, col[what]]) > 1e-12:
            raise InputError(note("ik.needs_zero", solver=solver, what=what, i=i + 1))
    return tab


# ------------------------------------------------------------ spherical wrist (2.218)–(2.226)

def zyz_branches(R: np.ndarray):
    """All ZYZ-type angle pairs of R = Rot(z,a)·Rot(y,b)·Rot(z,c), batched (…, 3, 3).

    Returns a, b, c of shape (…, 2) — branch 0 with sin b > 0 (2.220)–(2.222), branch 1 with
    sin b < 0 (2.223)–(2.225) — and ``code`` (…): 0 regular, +1 for b = 0 (only a + c fixed),
    −1 for b = 180° (only a − c fixed), where both branches hold the representative a = 0.
    """
    R = np.asarray(R, dtype=float)
    r13, r23, r33 = R[..., 0, 2], R[..., 1, 2], R[..., 2, 2]
    r31, r32 = R[..., 2, 0], R[..., 2, 1]
    sb = np.hypot(r13, r23)
    b = np.arctan2(sb, r33)
    a = np.stack([np.arctan2(r23, r13), np.arctan2(-r23, -r13)], axis=-1)
    bb = np.stack([b, -b], axis=-1)
    c = np.stack([np.arctan2(r32, -r31), np.arctan2(-r32, r31)], axis=-1)
    # Near b = 0 (or 180°) a and c from (2.220)/(2.222) are each noisy, but their sum (difference)
    # is well defined: (1 + Cb)·(S(a+c), C(a+c)) = (r21 − r12, r11 + r22) and
    # (1 − Cb)·(S(a−c), C(a−c)) = (−r21 − r12, r22 − r11). Take c from the better one.
    r11, r12, r21, r22 = R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1]
    sig = np.arctan2(r21 - r12, r11 + r22)
    dlt = np.arctan2(-r21 - r12, r22 - r11)
    c = np.where((r33 >= 0)[..., None], sig[..., None] - a, a - dlt[..., None])
    sing = sb < SING_TOL
    up = r33 > 0
    s_sum = np.arctan2(R[..., 1, 0], R[..., 0, 0])      # a + c at b = 0, from (2.226) corrected
    s_dif = np.arctan2(-R[..., 1, 0], R[..., 1, 1])     # a − c at b = 180°
    code = np.where(sing, np.where(up, 1, -1), 0)
    if np.any(sing):
        a = np.where(sing[..., None], 0.0, a)
        bb = np.where(sing[..., None], np.where(up, 0.0, np.pi)[..., None], bb)
        c = np.where(sing[..., None], np.where(up, s_sum, -s_dif)[..., None], c)
    return a, bb, c, code


def wrist_family(code: int, combo: float, i4: int = 3, i6: int = 5) -> tuple[Note, tuple[int, ...]]:
    """The family for a singular spherical wrist (θ5 = 0 or 180°): only θ4 ± θ6 = ``combo`` is fixed."""
    names = {"j4": f"θ{i4 + 1}", "j5": f"θ{i4 + 2}", "j6": f"θ{i6 + 1}", "value": float(combo)}
    if code > 0:
        return note("ik.family.wrist_sum", **names), (i4,)
    return note("ik.family.wrist_difference", **names), (i4,)


def wrist_centre(T: np.ndarray, tab: np.ndarray) -> np.ndarray:
    """Wrist centre (2.213): p − d6·z5 − a6·x6, with z5 = 0R6·Rot(x,−α6)·[0 0 1]ᵀ; batched."""
    d6, a6, al6 = tab[5, 1], tab[5, 2], tab[5, 3]
    R = T[..., :3, :3]
    z5 = R @ np.array([0.0, math.sin(al6), math.cos(al6)])
    return T[..., :3, 3] - d6 * z5 - a6 * R[..., :, 0]
