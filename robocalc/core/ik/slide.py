"""A base rotation followed by slides: planar RP arm (Example 2.26), cylindrical arm (R, P, P).

The tip is Rot(z,θ1)·(c + d·w) with constant c and slide direction w, read from the D-H table,
so θ1 = atan2(y, x) − atan2(q_y, q_x) with q = c + d·w (2.205, using atan2 as the book advises)
and d from |q_xy| = √(x² + y²) (2.206): both signs of d where the limits allow.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import Cand, chain_rot, expect
from robocalc.core.notes import note
from robocalc.core.transforms import rot3
from robocalc.errors import InputError, NoSolutionError


def _rot_slide(c: np.ndarray, w: np.ndarray, x: float, y: float, z: float | None, theta0: float = 0.0):
    """All (θ, d) with Rot(z,θ)(c + d·w) = (x, y[, z])."""
    rho2 = x * x + y * y
    wxy, cxy = w[:2], c[:2]
    A, B, C = wxy @ wxy, 2 * (cxy @ wxy), cxy @ cxy - rho2
    ds: list[float] = []
    if z is not None and abs(w[2]) > 1e-12:
        ds = [(z - c[2]) / w[2]]
    elif A > 1e-12:
        disc = B * B - 4 * A * C
        if disc < -1e-12 * max(1.0, B * B):
            return []
        r = math.sqrt(max(disc, 0.0))
        ds = sorted({(-B + r) / (2 * A), (-B - r) / (2 * A)}, key=lambda v: -v)
    else:
        ds = [0.0]
    out = []
    for d in ds:
        q = c + d * w
        if abs(q[0] ** 2 + q[1] ** 2 - rho2) > 1e-9 * max(1.0, rho2):
            continue
        # on the axis θ is free: the D-H θ that shows the joint value 0 (θ = offset)
        th = math.atan2(y, x) - math.atan2(q[1], q[0]) if rho2 > 0 else theta0
        out.append((th, d))
    return out


def _theta_from_orientation(robot, T: np.ndarray) -> float:
    """θ1 (D-H) from R = Rot(z,θ1)·R0, R0 the orientation at θ1 = 0 (the slides do not turn)."""
    tab = robot.numeric_table()
    R0 = chain_rot([0.0, *tab[1:, 0]], tab[:, 3])
    M = T[:3, :3] @ R0.T
    return math.atan2(M[1, 0], M[0, 0])


def solve_rp(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
             phi: float | None = None) -> list[Cand]:
    """Example 2.26: θ = atan2(y, x), d = √(x² + y²) (2.205)–(2.206), and (θ + 180°, −d)."""
    tab = expect(robot, "planar_rp", "RP", [None, None])
    c = np.array([tab[0, 2], 0.0, tab[0, 1]]) + rot3("x", tab[0, 3]) @ (
        rot3("z", tab[1, 0]) @ np.array([tab[1, 2], 0.0, 0.0]))
    w = rot3("x", tab[0, 3]) @ np.array([0.0, 0.0, 1.0])
    x, y = float(T[0, 3]), float(T[1, 3])
    if trace is not None:
        trace.append(("d = √(x² + y²) (2.206)", "scalar", math.hypot(x, y)))
        trace.append(("θ = atan2(y, x) (2.205)", "angle", math.atan2(y, x)))
    sols = _rot_slide(c, w, x, y, None, tab[0, 0])
    if not sols:
        raise NoSolutionError(note("ik.reach_slide", dist=math.hypot(x, y)))
    out = []
    for th, d in sols:
        fam, free = None, ()
        if math.hypot(x, y) < 1e-12 and mode == "pose":
            th = _theta_from_orientation(robot, T)
        elif math.hypot(x, y) < 1e-12:
            fam, free = note("ik.family.joint_axis", joint="θ"), (0,)
        out.append(Cand(np.array([th, d]), "d > 0" if d > 0 else ("d < 0 (θ + 180°)" if d < 0
                                                                   else "d = 0"), fam, free))
    return out


def solve_cylindrical(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
                      phi: float | None = None) -> list[Cand]:
    """Cylindrical arm: θ1 = atan2(y, x), height d2 = z, radius d3 = ±√(x² + y²)."""
    tab = expect(robot, "cylindrical", "RPP", [None, None, None])
    if mode in ("xy", "xyphi"):
        raise InputError(note("ik.cylindrical_height"))
    R1 = rot3("x", tab[0, 3])
    c = np.array([tab[0, 2], 0.0, tab[0, 1]]) + R1 @ rot3("z", tab[1, 0]) @ np.array([tab[1, 2], 0, 0])
    w2 = R1 @ np.array([0.0, 0.0, 1.0])
    R2 = R1 @ rot3("z", tab[1, 0]) @ rot3("x", tab[1, 3])
    c = c + R2 @ rot3("z", tab[2, 0]) @ np.array([tab[2, 2], 0.0, 0.0])
    w3 = R2 @ np.array([0.0, 0.0, 1.0])
    if abs(w3[2]) > 1e-12 or np.hypot(*w2[:2]) > 1e-12:
        raise InputError(note("ik.needs_slides", solver="cylindrical"))
    x, y, z = (float(v) for v in T[:3, 3])
    d2 = (z - c[2]) / w2[2]
    if trace is not None:
        trace.append((note("ik.step.height"), "scalar", d2))
    sols = _rot_slide(c + d2 * w2, w3, x, y, None, tab[0, 0])
    if not sols:
        raise NoSolutionError(note("ik.reach_radial"))
    out = []
    for th, d3 in sols:
        fam, free = None, ()
        if math.hypot(x, y) < 1e-12 and mode == "pose":
            th = _theta_from_orientation(robot, T)
        elif math.hypot(x, y) < 1e-12:
            fam, free = note("ik.family.base_axis", joint="θ1"), (0,)
        out.append(Cand(np.array([th, d2, d3]), "d3 > 0" if d3 >= 0 else "d3 < 0 (θ1 + 180°)",
                        fam, free))
    return out
