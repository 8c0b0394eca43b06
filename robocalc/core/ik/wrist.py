"""Spherical wrist: θ4, θ5, θ6 from 3R6 = (0R3)⁻¹·0R6 (2.214), Example 2.28 (2.218)–(2.226).

With α4 = ∓90°, α5 = ±90° (a4 = a5 = d5 = 0) the wrist rotation is
Rot(z,θ4)·Rot(y, s·θ5)·Rot(z,θ6)·Rot(x,α6), s = −sin α4: the ZYZ form (2.218) for the
Stanford arm (s = +1), its mirror for the Puma 560 (s = −1).
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import FK_TOL, chain_rot, zyz_branches
from robocalc.core.notes import note
from robocalc.core.solutions import Solution, wrap_angle
from robocalc.core.transforms import rot3
from robocalc.errors import InputError


def check_wrist(tab: np.ndarray, solver: str) -> float:
    """The sign s of the wrist form; raises if joints 4–6 are not a spherical wrist."""
    a4, a5, d5 = tab[3, 2], tab[4, 2], tab[4, 1]
    al4, al5 = tab[3, 3], tab[4, 3]
    if (abs(a4) > 1e-12 or abs(a5) > 1e-12 or abs(d5) > 1e-12
            or abs(abs(math.sin(al4)) - 1) > 1e-12 or abs(math.sin(al4) + math.sin(al5)) > 1e-12):
        raise InputError(note("ik.needs_spherical_wrist", solver=solver))
    return -math.sin(al4)


def decoupled_wrist(T: np.ndarray, th123: list[np.ndarray], tab: np.ndarray, s: float):
    """Wrist angles for every arm branch (2.214): θ4, θ5, θ6 of shape (N, B, 2), and codes (N, B).

    ``th123`` are the D-H θ of joints 1–3 (N, B) (a P joint's constant θ broadcast).
    """
    R03 = chain_rot(th123, tab[:3, 3])                                  # (N, B, 3, 3)
    R06 = T[:, None, :3, :3] @ rot3("x", -tab[5, 3])
    R36 = np.swapaxes(R03, -1, -2) @ R06
    a, b, c, code = zyz_branches(R36)
    return a, s * b, c, code, R36


def solve_spherical_wrist(R, sign: float = 1.0) -> list[Solution]:
    """(θ4, θ5, θ6) with Rot(z,θ4)·Rot(y, sign·θ5)·Rot(z,θ6) = R (2.218)–(2.226), both branches.

    At θ5 = 0 only θ4 + θ6 is determined, at θ5 = 180° only θ4 − θ6 (the book's (2.226) gives
    the first, with two wrong entries): one Solution with ``family`` and ``free = (0,)``.
    """
    from robocalc.core.transforms import check_rotation

    R, _ = check_rotation(R)
    a, b, c, code = zyz_branches(R[None])
    code = int(code[0])
    if code:
        combo = c[0, 0] if code > 0 else -c[0, 0]
        what = "θ4 + θ6" if code > 0 else "θ4 − θ6"
        names = {"j4": "θ4", "j5": "θ5", "j6": "θ6", "value": float(combo)}
        fam = note("ik.family.wrist_sum", **names) if code > 0 else note("ik.family.wrist_difference", **names)
        return [Solution(np.array([0.0, sign * b[0, 0], wrap_angle(c[0, 0])]), "θ5 = 0" if code > 0
                         else "θ5 = 180°", family=fam, free=(0,), meta={"combination": what,
                                                                         "value": float(combo)})]
    out = []
    for k, lab in ((0, "S5 > 0"), (1, "S5 < 0")):
        v = np.array([wrap_angle(a[0, k]), wrap_angle(sign * b[0, k]), wrap_angle(c[0, k])])
        Rk = rot3("z", v[0]) @ rot3("y", sign * v[1]) @ rot3("z", v[2])
        res = float(np.max(np.abs(Rk - R)))
        if res <= FK_TOL * 10:
            out.append(Solution(v, lab if sign > 0 else ("θ5 < 0" if k == 0 else "θ5 > 0"),
                                meta={"residual": res}))
    return out

