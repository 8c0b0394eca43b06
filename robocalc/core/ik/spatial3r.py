"""Spatial 3R arm, Example 2.27 (2.207)–(2.210): all four branches (the book gives one).

θ1 = atan2(y, x) with horizontal reach +d, or θ1 + 180° with −d (2.207)–(2.208); then the
2R sub-problem in the arm's plane, θ3 = ±acos((r² − l2² − l3²)/(2·l2·l3)) (2.210) and
θ2 = atan2(z − l1, ±d) − atan2(l3·S3, l2 + l3·C3), which is α ∓ β of (2.209).
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import Cand, elbow, elbow_up, elbow_word, expect, reach_message, two_link
from robocalc.core.notes import note
from robocalc.errors import NoSolutionError


def solve(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None,
          phi: float | None = None) -> list[Cand]:
    tab = expect(robot, "spatial_3r", "RRR", [90, 0, None], [(0, "a"), (1, "d"), (2, "d")])
    l1, l2, l3 = tab[0, 1], tab[1, 2], tab[2, 2]
    x, y, z = (float(v) for v in T[:3, 3])
    d = math.hypot(x, y)
    zz = z - l1
    r = math.hypot(d, zz)
    if trace is not None:
        trace.append(("θ1 = atan2(y, x) (2.207)", "angle", math.atan2(y, x)))
        trace.append(("d = √(x² + y²) (2.208)", "scalar", d))
        trace.append(("r = √(d² + (z − l1)²)", "scalar", r))
        if r > 0:
            trace.append(("α = atan2(z − l1, d), β = acos((r² + l2² − l3²)/(2·l2·r)) (2.209)",
                          "angles", np.array([math.atan2(zz, d), math.acos(
                              max(-1.0, min(1.0, (r * r + l2 * l2 - l3 * l3) / (2 * l2 * r))))]), ["α", "β"]))
        trace.append(("cos θ3 = (r² − l2² − l3²)/(2·l2·l3) (2.210)", "scalar",
                      (r * r - l2 * l2 - l3 * l3) / (2 * l2 * l3)))
    axis = d < 1e-12
    fam, free = None, ()
    if axis and mode == "pose":
        t1 = math.atan2(T[0, 2], -T[1, 2])      # z3 = (S1, −C1, 0): the arm's plane
    elif axis:
        t1 = 0.0
        fam, free = note("ik.family.base_axis_at", joint="θ1", value=0.0), (0,)
    else:
        t1 = math.atan2(y, x)
    a, b, ok = two_link(np.array([d]), np.array([zz]), l2, l3)
    if not ok[0]:
        raise NoSolutionError(reach_message(r, abs(l2 - l3), l2 + l3))
    out = []
    for k in range(2):
        th2, th3 = float(a[0, k]), float(b[0, k])
        up = bool(elbow_up(d, zz, l2 * math.cos(th2), l2 * math.sin(th2)))
        word = elbow_word(up, th3)
        if axis and word in ("up", "down"):     # above/below the vertical line means nothing
            part = note("ik.elbow.sign", joint="θ3", rel=">" if th3 > 0 else "<")
        else:
            part = elbow(word)
        lab = note("ik.label.front", elbow=part)
        if k == 0:
            lab = note("ik.label.book", label=lab)
        out.append(Cand(np.array([t1, th2, th3]), lab, fam, free))
    if axis and mode != "pose":
        # on the axis the "back" pair (θ1 + 180°, 180° − θ2, −θ3) is the front pair's other
        # elbow turned by 180° about the axis: the same two families, nothing new
        return out
    # the base turned by 180° mirrors the arm's plane: (θ1 + 180°, 180° − θ2, −θ3)
    for k in range(2):
        th2, th3 = math.pi - float(a[0, k]), -float(b[0, k])
        up = bool(elbow_up(-d if d else -1e-300, zz, l2 * math.cos(th2), l2 * math.sin(th2)))
        lab = note("ik.label.back", elbow=elbow(elbow_word(up, th3)))
        out.append(Cand(np.array([t1 + math.pi, th2, th3]), lab, fam, free))
    return out
