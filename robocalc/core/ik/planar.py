"""Planar arms: 2R (both elbows; Exercise 2.6), 3R with orientation (Example 2.23), SCARA.

2R: C2 = (x² + y² − l1² − l2²)/(2·l1·l2), θ2 = ±acos C2, θ1 = atan2(y, x) − atan2(l2·S2, l1 + l2·C2).
3R: the same for the wrist point (x − l3·Cφ, y − l3·Sφ), then θ3 = φ − θ1 − θ2.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import Cand, elbow, elbow_up, elbow_word, expect, reach_message, two_link
from robocalc.core.notes import note
from robocalc.errors import InputError, NoSolutionError


def _elbows(x: float, y: float, l1: float, l2: float, trace, what="target", sideways=False):
    """Both elbows for (x, y): [(θ1, θ2, label)]; ``sideways``: the SCARA's elbow swings in the
    horizontal plane, left/right of the line to the target (seen from above), not up/down."""
    t1, t2, ok = two_link(np.array([x]), np.array([y]), l1, l2)
    dist = math.hypot(x, y)
    if trace is not None:
        trace.append(("C2 = (x² + y² − l1² − l2²)/(2·l1·l2)", "scalar",
                      (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)))
    if not ok[0]:
        raise NoSolutionError(reach_message(dist, abs(l1 - l2), l1 + l2, what))
    if trace is not None:
        trace.append(("θ2 = ±acos C2", "angles", t2[0], ["+acos", "−acos"]))
        trace.append(("θ1 = atan2(y, x) − atan2(l2·S2, l1 + l2·C2)", "angles", t1[0], ["+acos", "−acos"]))
    out = []
    for k in range(2):
        a, b = float(t1[0, k]), float(t2[0, k])
        up = bool(elbow_up(x, y, l1 * math.cos(a), l1 * math.sin(a)))
        word = elbow_word(up, b)
        if sideways:
            word = {"up": "left", "down": "right"}.get(word, word)
        if word == "folded":
            out.append((a, b, note("ik.label.elbow_folded", elbow=elbow(word), joint="θ2")))
        else:
            rel = "<" if b < 0 else ">" if b > 0 else "="
            out.append((a, b, note("ik.label.elbow_sign", elbow=elbow(word), joint="θ2", rel=rel)))
    return out


def _heading(T: np.ndarray, mode: str, phi: float | None) -> float:
    if mode == "xyphi":
        return float(phi)
    return math.atan2(T[1, 0], T[0, 0])


def solve_2r(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
             phi: float | None = None) -> list[Cand]:
    """Planar 2R: both elbows for a point; with an orientation only the matching one survives."""
    tab = expect(robot, "planar_2r", "RR", [0, 0])
    l1, l2 = tab[0, 2], tab[1, 2]
    x, y = float(T[0, 3]), float(T[1, 3])
    if mode in ("pose", "xyphi"):
        # the heading fixes the branch: θ1 = atan2(y − l2·Sφ, x − l2·Cφ), θ2 = φ − θ1 (Exercise 2.6)
        ph = _heading(T, mode, phi)
        t1 = math.atan2(y - l2 * math.sin(ph), x - l2 * math.cos(ph))
        if trace is not None:
            trace.append(("φ = θ1 + θ2 = atan2(n_y, n_x)", "angle", ph))
            trace.append(("θ1 = atan2(y − l2·Sφ, x − l2·Cφ)", "angle", t1))
        out = []
        if math.hypot(x, y) > 1e-12:
            try:
                out = [Cand(np.array([a, b]), lab) for a, b, lab in _elbows(x, y, l1, l2, None)]
            except NoSolutionError:
                if math.hypot(x, y) > l1 + l2 + 1e-9 or math.hypot(x, y) < abs(l1 - l2) - 1e-9:
                    raise
        # the heading's own solution, exact even where acos loses digits (arm stretched)
        return out + [Cand(np.array([t1, ph - t1]), note("ik.label.heading"))]
    if math.hypot(x, y) < 1e-12 and abs(l1 - l2) < 1e-12:
        return [Cand(np.array([0.0, math.pi]), note("ik.label.folded", joint="θ2"),
                     note("ik.family.shoulder", joint="θ1"), (0,))]
    return [Cand(np.array([a, b]), lab) for a, b, lab in _elbows(x, y, l1, l2, trace)]


def solve_3r(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
             phi: float | None = None) -> list[Cand]:
    """Planar 3R (Example 2.23) with orientation φ = θ1 + θ2 + θ3: two branches."""
    tab = expect(robot, "planar_3r", "RRR", [0, 0, 0])
    if mode == "xy":
        raise InputError(note("ik.planar3r_point"))
    l1, l2, l3 = tab[0, 2], tab[1, 2], tab[2, 2]
    ph = _heading(T, mode, phi)
    x, y = float(T[0, 3]) - l3 * math.cos(ph), float(T[1, 3]) - l3 * math.sin(ph)
    if trace is not None:
        trace.append(("φ = θ1 + θ2 + θ3", "angle", ph))
        trace.append((note("ik.step.wrist_point"), "point", np.array([x, y])))
    out = []
    for a, b, lab in _elbows(x, y, l1, l2, trace, "wrist_point"):
        out.append(Cand(np.array([a, b, ph - a - b]), lab))
    return out


def solve_scara(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
                phi: float | None = None) -> list[Cand]:
    """SCARA (RRPR, α2 = 180°): 2R for (x, y), d3 from z, θ4 from the heading of n."""
    tab = expect(robot, "scara", "RRPR", [0, 180, 0, 0], [(2, "a"), (3, "a")])
    if mode in ("xy", "xyphi"):
        raise InputError(note("ik.scara_height"))
    x, y, z = (float(v) for v in T[:3, 3])
    d3 = tab[0, 1] + tab[1, 1] - tab[3, 1] - z
    if trace is not None:
        trace.append(("d3 = d1 + d2 − d4 − z", "scalar", d3))
    out = []
    ph = math.atan2(T[1, 0], T[0, 0])
    for a, b, lab in _elbows(x, y, tab[0, 2], tab[1, 2], trace, sideways=True):
        if mode == "xyz":
            out.append(Cand(np.array([a, b, d3, 0.0]), lab,
                            note("ik.family.tool_axis", joint="θ4", value=0.0), (3,)))
        else:
            out.append(Cand(np.array([a, b, d3, a + b - tab[2, 0] - ph]), lab))
    return out
