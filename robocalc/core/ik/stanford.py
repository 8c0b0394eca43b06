"""Stanford arm by kinematic decoupling, Example 2.28 (2.213)–(2.226); the spherical (polar) arm.

Position (2.215)–(2.217) for the wrist centre, with both signs of √(r² − d2²) and, where the
slide's limits allow it, both signs of the extension; then the wrist (2.218)–(2.225).
"""

from __future__ import annotations

import numpy as np

from robocalc.core.ik._common import DOMAIN_TOL, Cand, chain_rot, expect, wrist_centre, wrist_family
from robocalc.core.ik.wrist import check_wrist, decoupled_wrist
from robocalc.core.notes import note
from robocalc.errors import NoSolutionError

_RIGHT, _LEFT = note("ik.shoulder.right_root"), note("ik.shoulder.left_root")
POS_LABELS = [_RIGHT, _LEFT, note("ik.label.slide_reversed", shoulder=_RIGHT),
              note("ik.label.slide_reversed", shoulder=_LEFT)]


def _with_wrist(pos, wrist: str):
    """A position branch with its wrist sign: "shoulder right (+√), S5 > 0"."""
    return note("ik.label.pair", a=pos, b=wrist)


def _geometry(robot, n: int):
    if n == 6:
        tab = expect(robot, "stanford", "RRPRRR", [-90, 90, None, None, None, None],
                     [(0, "a"), (1, "a"), (2, "a")])
        s = check_wrist(tab, "stanford")
    else:
        tab = expect(robot, "spherical", "RRP", [-90, 90, None], [(0, "a"), (1, "a"), (2, "a")])
        s = 1.0
    return tab, s


def position(wc: np.ndarray, tab: np.ndarray):
    """θ1, θ2, d3 (N, 4) for wrist centres (N, 3) (2.215)–(2.217); reachable mask (N, 4)."""
    d1, d2 = tab[0, 1], tab[1, 1]
    d4 = tab[3, 1] if tab.shape[0] > 3 else 0.0
    X, Y, Z = wc[:, 0], wc[:, 1], wc[:, 2] - d1
    h2 = X * X + Y * Y - d2 * d2
    ok = h2 >= -DOMAIN_TOL * max(1.0, d2 * d2)
    h = np.sqrt(np.maximum(h2, 0.0))
    hs = np.stack([h, -h], axis=-1)                                   # ±√(r² − d2²)
    t1 = np.arctan2(Y, X)[:, None] - np.arctan2(d2, hs)               # (2.215)
    L = np.hypot(h, Z)[:, None]
    t2 = np.arctan2(hs, Z[:, None])                                   # (2.216), extension > 0
    t1 = np.concatenate([t1, t1], axis=1)
    t2 = np.concatenate([t2, np.arctan2(-hs, -Z[:, None])], axis=1)
    d3 = np.concatenate([L, L, -L, -L], axis=1) - d4                  # (2.217)
    return t1, t2, d3, np.repeat(ok[:, None], 4, axis=1)


def batch(robot, T: np.ndarray):
    """All 8 branches for N poses: D-H variables (N, 8, 6), reachable mask, labels, wrist codes."""
    tab, s = _geometry(robot, 6)
    wc = wrist_centre(T, tab)
    t1, t2, d3, ok = position(wc, tab)
    t3 = np.full_like(t1, tab[2, 0])
    a, b, c, code, _ = decoupled_wrist(T, [t1, t2, t3], tab, s)
    N = T.shape[0]
    Q = np.empty((N, 4, 2, 6))
    for k, arr in enumerate((t1, t2, d3)):
        Q[..., k] = arr[..., None]
    Q[..., 3], Q[..., 4], Q[..., 5] = a, b, c
    labels = [_with_wrist(p, "S5 > 0" if (w == 0) == (s > 0) else "S5 < 0")
              for p in POS_LABELS for w in (0, 1)]
    return (Q.reshape(N, 8, 6), np.repeat(ok, 2, axis=1),
            labels, np.repeat(code, 2, axis=1))


def solve(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None) -> list[Cand]:
    """Example 2.28: every (θ1, θ2, d3, θ4, θ5, θ6) with FK = T; the spherical arm for n = 3."""
    n = robot.n
    tab, s = _geometry(robot, n)
    d2 = tab[1, 1]
    Tb = T[None]
    wc = wrist_centre(Tb, tab) if n == 6 else Tb[:, :3, 3]
    px, py, pz = wc[0]
    r = float(np.hypot(px, py))
    if trace is not None:
        trace.append((note("ik.step.wc_p") if n == 6 else "p_x, p_y, p_z",
                      "vector", wc[0].copy()))
        trace.append(("r = √(p_x² + p_y²)", "scalar", r))
    if r < abs(d2) - 1e-12:
        raise NoSolutionError(note("ik.reach_offset_d2", r=r, d2=abs(float(d2))))
    t1, t2, d3, ok = position(wc, tab)
    axis = r < 1e-12 and abs(d2) < 1e-12
    Lz = float(np.hypot(np.sqrt(max(r * r - d2 * d2, 0.0)), pz - tab[0, 1]))
    if trace is not None:
        trace.append(("θ1 = atan2(p_y, p_x) − atan2(d2, ±√(r² − d2²)) (2.215)", "angles", t1[0, :2], ["+√", "−√"]))
        trace.append(("θ2 = atan2(C1·p_x + S1·p_y, p_z) (2.216)", "angles", t2[0, :2], ["+√", "−√"]))
        trace.append(("d3 = S2(C1·p_x + S1·p_y) + C2·p_z (2.217)", "scalar", float(d3[0, 0])))
    out: list[Cand] = []
    if n == 3:
        for k in range(4):
            fam, free = None, ()
            if axis and mode == "pose":
                # the position leaves θ1 free but the orientation Rot(z,θ1)·Rot(y,θ2) fixes it
                t1[0, k] = np.arctan2(T[1, 0], T[0, 0]) + (0.0 if k in (0, 2) else np.pi)
            elif axis:
                # ±√ coincide on the axis: one family per sign of the slide, shown with θ1 = 0
                fam, free = note("ik.family.base_axis", joint="θ1"), (0,)
                t1[0, k] = tab[0, 0]
            if Lz < 1e-12:
                fam, free = note("ik.family.shoulder_both", j1="θ1", j2="θ2", d="d3"), (0, 1)
                t1[0, k], t2[0, k] = tab[0, 0], tab[1, 0]
            out.append(Cand(np.array([t1[0, k], t2[0, k], d3[0, k]]), POS_LABELS[k], fam, free))
        return out
    if axis:
        # the wrist centre on the base axis (d2 = 0): θ1 turns it about itself and the wrist
        # makes up for the turn; ±√ coincide. Shown with θ1 = 0.
        t1[:] = tab[0, 0]
    if Lz < 1e-12:
        t2[:] = tab[1, 0]     # at the shoulder θ2 is free as well: shown with θ2 = 0
    t3 = np.full_like(t1, tab[2, 0])
    a, b, c, code, R36 = decoupled_wrist(Tb, [t1, t2, t3], tab, s)
    if trace is not None:
        right = note("ik.step.shoulder_right")
        trace.append((note("ik.step.r03", branch=right), "rotation", chain_rot([t1[0, 0], t2[0, 0], t3[0, 0]],
                                                                    tab[:3, 3])))
        trace.append((note("ik.step.r36", branch=right), "rotation", R36[0, 0]))
        trace.append(("S5 > 0: θ4 = atan2(r23, r13), θ5 = atan2(√(1 − r33²), r33), "
                      "θ6 = atan2(r32, −r31) (2.220)–(2.222)", "angles",
                      np.array([a[0, 0, 0], b[0, 0, 0], c[0, 0, 0]]), ["θ4", "θ5", "θ6"]))
        trace.append(("S5 < 0: θ4 = atan2(−r23, −r13), θ5 = atan2(−√(1 − r33²), r33), "
                      "θ6 = atan2(−r32, r31) (2.223)–(2.225)", "angles",
                      np.array([a[0, 0, 1], b[0, 0, 1], c[0, 0, 1]]), ["θ4", "θ5", "θ6"]))
    for k in range(4):
        for w in (0, 1):
            v = np.array([t1[0, k], t2[0, k], d3[0, k], a[0, k, w], b[0, k, w], c[0, k, w]])
            fam, free = None, ()
            if axis and Lz < 1e-12:
                fam, free = note("ik.family.wc_shoulder_both", d="d3", d4="d4", j1="θ1", j2="θ2"), (0, 1)
            elif axis:
                fam, free = note("ik.family.wc_base_axis", joint="θ1"), (0,)
            elif Lz < 1e-12:
                fam, free = note("ik.family.wc_shoulder", d="d3", d4="d4", joint="θ2"), (1,)
            cd = int(code[0, k])
            lab = _with_wrist(POS_LABELS[k], "S5 > 0" if (w == 0) == (s > 0) else "S5 < 0")
            if cd:
                combo = c[0, k, w] if cd > 0 else -c[0, k, w]
                wf, wfree = wrist_family(cd, combo)
                fam, free = (fam + wf, free + wfree) if fam else (wf, wfree)
                lab = _with_wrist(POS_LABELS[k], "S5 = 0")
            out.append(Cand(v, lab, fam, free))
    return out


__all__ = ["batch", "solve", "position"]
