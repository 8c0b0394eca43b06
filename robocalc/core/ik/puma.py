"""Puma 560 (standard D-H as Robotics Toolbox's model) by kinematic decoupling: 8 branches.

Arm right/left (sign of the wrist centre's reach u along x1), elbow up/down (elbow above or
below the shoulder–wrist line), wrist θ5 > 0 / θ5 < 0; the wrist as in Example 2.28.
"""

from __future__ import annotations

import math

import numpy as np

from robocalc.core.ik._common import (DOMAIN_TOL, Cand, elbow, elbow_up, elbow_word, expect, reach_message,
                                      two_link, wrist_centre, wrist_family)
from robocalc.core.ik.wrist import check_wrist, decoupled_wrist
from robocalc.core.notes import note
from robocalc.errors import InputError, NoSolutionError


def _geometry(robot):
    tab = expect(robot, "puma560", "RRRRRR", [90, 0, None, None, None, None], [(0, "a")])
    if abs(abs(math.sin(tab[2, 3])) - 1) > 1e-12:
        raise InputError(note("ik.needs_alpha_90", solver="puma560", i=3))
    s = check_wrist(tab, "puma560")
    return tab, s


def _arm(wc: np.ndarray, tab: np.ndarray):
    d1, a2, a3 = tab[0, 1], tab[1, 2], tab[2, 2]
    w = tab[1, 1] + tab[2, 1]                     # shoulder offset along z1
    d4 = -math.sin(tab[2, 3]) * tab[3, 1]          # forearm along ±y3
    X, Y, Z = wc[:, 0], wc[:, 1], wc[:, 2] - d1
    u2 = X * X + Y * Y - w * w
    ok_u = u2 >= -DOMAIN_TOL * max(1.0, w * w)
    u = np.sqrt(np.maximum(u2, 0.0))
    us = np.stack([u, -u], axis=-1)                                    # right, left
    t1 = np.arctan2(Y, X)[:, None] - np.arctan2(-w, us)
    L3, phi3 = math.hypot(a3, d4), math.atan2(d4, a3)
    t2, beta, ok_e = two_link(us, Z[:, None], a2, L3)                  # (N, 2, 2)
    t3 = beta - phi3
    up = elbow_up(us[..., None], Z[:, None, None], a2 * np.cos(t2), a2 * np.sin(t2))
    ok = np.broadcast_to(ok_u[:, None, None] & ok_e[..., None], t2.shape)
    return t1, t2, t3, up, ok, (X, Y, Z, w, u2, a2, L3)


def batch(robot, T: np.ndarray):
    """All 8 branches for N poses: D-H θ (N, 8, 6), reachable mask (N, 8), labels, wrist codes."""
    tab, s = _geometry(robot)
    wc = wrist_centre(T, tab)
    t1, t2, t3, up, ok, _ = _arm(wc, tab)
    N = T.shape[0]
    T1 = np.broadcast_to(t1[..., None], t2.shape)
    th = [T1.reshape(N, 4), t2.reshape(N, 4), t3.reshape(N, 4)]
    a, b, c, code, _ = decoupled_wrist(T, th, tab, s)
    # branch 0 of the wrist has sin(s·θ5) ≥ 0; put θ5 ≥ 0 first
    order = [0, 1] if s > 0 else [1, 0]
    Q = np.empty((N, 4, 2, 6))
    for k in range(3):
        Q[..., k] = th[k][..., None]
    Q[..., 3], Q[..., 4], Q[..., 5] = a[..., order], b[..., order], c[..., order]
    # the elbow (up/down per pose, see the returned mask) is filled in by `solve`
    labels = [note("ik.label.triple", a=arm, b=note("ik.elbow.either"), c=wr)
              for arm in (note("ik.arm.right"), note("ik.arm.left")) for _ in (0, 1)
              for wr in ("θ5 > 0", note("ik.wrist.flipped", joint="θ5"))]
    return (Q.reshape(N, 8, 6), np.repeat(ok.reshape(N, 4), 2, axis=1), labels,
            np.repeat(code, 2, axis=1), np.repeat(up.reshape(N, 4), 2, axis=1))


def solve(robot, T: np.ndarray, mode: str = "pose", trace: list | None = None) -> list[Cand]:
    """All Puma 560 branches for one pose (up to 8, a family at the wrist singularity)."""
    tab, s = _geometry(robot)
    Tb = T[None]
    wc = wrist_centre(Tb, tab)
    t1, t2, t3, up, ok, (X, Y, Z, w, u2, a2, L3) = _arm(wc, tab)
    if trace is not None:
        trace.append((note("ik.step.wc_formula"), "vector", wc[0].copy()))
        trace.append((note("ik.step.arms", joint="θ1"), "angles", t1[0],
                      [note("ik.step.arm_right"), note("ik.step.arm_left")]))
    if u2[0] < -DOMAIN_TOL:
        raise NoSolutionError(note("ik.reach_offset_wc", dist=math.hypot(X[0], Y[0]), offset=abs(float(w))))
    if not ok.any():
        dist = math.hypot(math.sqrt(max(u2[0], 0)), Z[0])
        raise NoSolutionError(reach_message(dist, abs(a2 - L3), a2 + L3, "wrist_centre"))
    Q, okm, labels, code, upm = batch(robot, Tb)
    if trace is not None:
        trace.append((note("ik.step.right_arm_elbows", joint="θ2"), "angles", t2[0, 0], ["+acos", "−acos"]))
        trace.append((note("ik.step.right_arm_elbows", joint="θ3"), "angles", t3[0, 0], ["+acos", "−acos"]))
    out = []
    for k in range(8):
        if not okm[0, k]:
            continue
        beta = Q[0, k, 2] + math.atan2(-math.sin(tab[2, 3]) * tab[3, 1], tab[2, 2])   # elbow angle
        word = elbow_word(bool(upm[0, k]), 0.0 if abs(beta) < 1e-15 else beta)
        parts = {**labels[k].fields, "b": elbow(word)}
        fam, free = None, ()
        if code[0, k]:
            combo = Q[0, k, 5] if code[0, k] > 0 else -Q[0, k, 5]
            fam, free = wrist_family(int(code[0, k]), combo)
            parts["c"] = note("ik.wrist.singular")
        lab = note("ik.label.triple", **parts)
        out.append(Cand(Q[0, k].copy(), lab, fam, free))
    return out
