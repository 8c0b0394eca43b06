"""The 6R arm of Examples 2.24/2.29 by Paul's algebraic method (2.227)–(2.235): up to 8 branches.

θ1 from p_x·S1 − p_y·C1 = 0 (two values), θ234 from (2.230) (two values), θ3 = ±acos of
(2.228) (the book keeps only one sign), θ2 by atan2 (2.231), θ4 (2.232), θ5 (2.233), θ6 (2.235).
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import Cand, clip_domain, elbow, elbow_up, elbow_word, expect
from robocalc.core.notes import joined, note
from robocalc.core.solutions import wrap_angle
from robocalc.errors import NoSolutionError

SING = 1e-10


def _geometry(robot):
    return expect(robot, "paul_6r", "RRRRRR", [90, 0, 0, -90, 90, 0],
                  [(0, "a"), (1, "d"), (2, "d"), (3, "d"), (4, "d"), (4, "a"), (5, "a")])


def batch(robot, T: np.ndarray, th234_override: np.ndarray | None = None):
    """D-H θ (N, 8, 6) ordered θ1 × θ234 × sign θ3, reachable mask, labels, elbow-up mask."""
    tab = _geometry(robot)
    a2, a3, a4, d1, d6 = tab[1, 2], tab[2, 2], tab[3, 2], tab[0, 1], tab[5, 1]
    n, o, a = T[:, :3, 0], T[:, :3, 1], T[:, :3, 2]
    p = T[:, :3, 3] - d6 * a
    px, py, pz = p[:, 0], p[:, 1], p[:, 2] - d1
    t1 = np.arctan2(py, px)[:, None] + np.array([0.0, np.pi])               # θ1, θ1 + 180°
    C1, S1 = np.cos(t1), np.sin(t1)                                         # (N, 2)
    k = C1 * a[:, 0, None] + S1 * a[:, 1, None]
    t234 = np.arctan2(a[:, 2, None], k)[..., None] + np.array([0.0, np.pi])  # (2.230): (N, 2, 2)
    if th234_override is not None:
        t234 = np.broadcast_to(th234_override, t234.shape)
    C234, S234 = np.cos(t234), np.sin(t234)
    U = (px[:, None] * C1 + py[:, None] * S1)[..., None] - C234 * a4
    V = pz[:, None, None] - S234 * a4
    c3 = (U * U + V * V - a2 * a2 - a3 * a3) / (2 * a2 * a3)               # (2.228)
    c3, ok = clip_domain(c3)
    t3 = np.arccos(c3)[..., None] * np.array([1.0, -1.0])                 # (N, 2, 2, 2)
    C3, S3 = np.cos(t3), np.sin(t3)
    U4, V4 = U[..., None], V[..., None]
    num2 = (C3 * a3 + a2) * V4 - S3 * a3 * U4                              # (2.231)
    den2 = (C3 * a3 + a2) * U4 + S3 * a3 * V4
    t2 = np.arctan2(num2, den2)
    T234 = np.broadcast_to(t234[..., None], t3.shape)
    t4 = T234 - t2 - t3                                                    # (2.232)
    C1b, S1b = C1[:, :, None], S1[:, :, None]
    kb = k[:, :, None]
    s5 = C234 * kb + S234 * a[:, 2, None, None]                            # (2.233)
    c5 = np.broadcast_to(-C1b * a[:, 1, None, None] + S1b * a[:, 0, None, None], s5.shape)
    t5 = np.arctan2(s5, c5)
    num6 = -S234 * (C1b * n[:, 0, None, None] + S1b * n[:, 1, None, None]) + C234 * n[:, 2, None, None]
    den6 = -S234 * (C1b * o[:, 0, None, None] + S1b * o[:, 1, None, None]) + C234 * o[:, 2, None, None]
    t6 = np.arctan2(num6, den6)                                            # (2.235)
    N = T.shape[0]
    Q = np.empty((N, 2, 2, 2, 6))
    Q[..., 0] = t1[:, :, None, None]
    Q[..., 1], Q[..., 2], Q[..., 3] = t2, t3, t4
    Q[..., 4] = t5[..., None]
    Q[..., 5] = t6[..., None]
    up = elbow_up(U4, V4, a2 * np.cos(t2), a2 * np.sin(t2))
    okm = np.broadcast_to(ok[..., None], t3.shape)
    # the elbow (up/down per pose, see the returned mask) is filled in by `solve`
    labels = [note("ik.label.triple", a=sh, b=w, c=note("ik.elbow.either"))
              for sh in (note("ik.shoulder.front"), note("ik.shoulder.back"))
              for w in ("θ234 (2.230)", "θ234 + 180°") for _ in (0, 1)]
    return Q.reshape(N, 8, 6), okm.reshape(N, 8), labels, up.reshape(N, 8)


def solve(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None) -> list[Cand]:
    """Example 2.29: every θ1..θ6 (up to 8), θ1 / θ234 families where they are undetermined."""
    tab = _geometry(robot)
    a2, a3, a4, d1, d6 = tab[1, 2], tab[2, 2], tab[3, 2], tab[0, 1], tab[5, 1]
    Tb = T[None]
    a = T[:3, 2]
    p = T[:3, 3] - d6 * a
    fam_notes: list[tuple] = []
    if math.hypot(p[0], p[1]) < SING:
        fam_notes.append((note("ik.family.p_base_axis", joint="θ1", equation="p_x·S1 − p_y·C1 = 0"), (0,)))
    Q, ok, labels, up = batch(robot, Tb)
    t1 = Q[0, ::4, 0]
    k = np.cos(t1) * a[0] + np.sin(t1) * a[1]
    override = None
    if abs(k[0]) < SING and abs(a[2]) < SING:
        # S5 = 0: θ234 is free; point the last link along the reach so the 2R part fits
        reach = np.arctan2(p[2] - d1, p[0] * np.cos(t1) + p[1] * np.sin(t1))
        override = reach[None, :, None] + np.array([0.0, np.pi])
        Q, ok, labels, up = batch(robot, Tb, override)
        fam_notes.append((note("ik.family.theta234_free"), ()))
    if trace is not None:
        trace.append((note("ik.step.theta1_pair"), "angles", t1, ["θ1", "θ1 + 180°"]))
        t234 = Q[0, [0, 2, 4, 6], 1] + Q[0, [0, 2, 4, 6], 2] + Q[0, [0, 2, 4, 6], 3]
        front, back = note("ik.step.front"), note("ik.step.back")
        names = [front, note("ik.step.plus_180", side=front), back, note("ik.step.plus_180", side=back)]
        trace.append((note("ik.step.theta234"), "angles", wrap_angle(t234), names))
        C1, S1 = np.cos(t1), np.sin(t1)
        c3 = []
        for i in range(2):
            for j in range(2):
                tt = t234[2 * i + j]
                U = p[0] * C1[i] + p[1] * S1[i] - math.cos(tt) * a4
                V = p[2] - d1 - math.sin(tt) * a4
                c3.append((U * U + V * V - a2 * a2 - a3 * a3) / (2 * a2 * a3))
        trace.append((note("ik.step.c3"), "vector", np.array(c3)))

        trace.append(("θ5 = atan2(S5, C5), S5 = C234(C1·a_x + S1·a_y) + S234·a_z, C5 = S1·a_x − C1·a_y (2.233)",
                      "angles", wrap_angle(Q[0, [0, 2, 4, 6], 4]), names))
        trace.append(("θ6 = atan2(−S234(C1·n_x + S1·n_y) + C234·n_z, −S234(C1·o_x + S1·o_y) + C234·o_z) (2.235)",
                      "angles", wrap_angle(Q[0, [0, 2, 4, 6], 5]), names))
        reach = [k for k in range(8) if ok[0, k]]
        if reach:
            labs = [note("ik.label.pair", a=names[k // 2], b="+acos" if k % 2 == 0 else "−acos") for k in reach]
            trace.append(("θ3 = ±acos C3 (2.228)", "angles", wrap_angle(Q[0, reach, 2]), labs))
            trace.append(("θ2 = atan2((C3·a3 + a2)(p_z − S234·a4) − S3·a3(p_x·C1 + p_y·S1 − C234·a4), "
                          "(C3·a3 + a2)(p_x·C1 + p_y·S1 − C234·a4) + S3·a3(p_z − S234·a4)) (2.231)",
                          "angles", wrap_angle(Q[0, reach, 1]), labs))
            trace.append(("θ4 = θ234 − θ2 − θ3 (2.232)", "angles", wrap_angle(Q[0, reach, 3]), labs))
    if not ok.any():
        raise NoSolutionError(note("ik.reach_c3", reach=float(a2 + a3 + a4)))
    out = []
    for kk in range(8):
        if not ok[0, kk]:
            continue
        v = Q[0, kk].copy()
        lab = note("ik.label.triple", **{**labels[kk].fields, "c": elbow(elbow_word(bool(up[0, kk]), float(v[2])))})
        if abs(np.sin(v[4])) > 1e-12:
            lab = note("ik.label.pair", a=lab, b="θ5 > 0" if np.sin(v[4]) > 0 else "θ5 < 0")
        fam, free = None, ()
        if fam_notes:
            fam = fam_notes[0][0] if len(fam_notes) == 1 else joined(*(f for f, _ in fam_notes))
            free = tuple(sorted({i for _, fr in fam_notes for i in fr}))
        out.append(Cand(v, lab, fam, free))
    return out
