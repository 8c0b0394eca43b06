"""Synchronised joint motion with a speed limit (§5.4, the unnumbered example of α 40→60°,
β −30→20° at 10°/s).

Unnormalised: every joint runs at the limit v_max and stops when it arrives, after
|Δq_i|/v_max (α after 2 s, β after 5 s). Normalised: all joints take T = max|Δq_i|/v_max and
joint i runs at v_i = |Δq_i|/T (α at 4°/s, β at 10°/s), so they start and stop together.
Linear (constant-velocity) profiles, as the book's narrative has them; values are unit-free.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from robocalc.core.lspb import _exact_all, _txt
from robocalc.core.notes import note
from robocalc.core.trajectory import Segment, Trajectory
from robocalc.errors import InputError, InvalidValueError


@dataclass
class Sync:
    """The two timings of a multi-joint move (§5.4)."""

    deltas: list[Any]            # Δq_i = q_f,i − q_0,i
    durations: list[Any]         # unnormalised: |Δq_i|/v_max
    T: Any                       # normalised duration max_i |Δq_i|/v_max
    speeds: list[Any]            # normalised signed velocities Δq_i/T (|v_i| = |Δq_i|/T)
    unnormalised: list[Trajectory]
    normalised: list[Trajectory]
    exact: bool


def _seg(t0, t1, coeffs, exact):
    return Segment(float(t0), float(t1), np.asarray([float(c) for c in coeffs], dtype=float),
                   tuple(coeffs) if exact else None, meta={"t0_exact": t0} if exact else {})


def synchronise(q0: Sequence[Any], qf: Sequence[Any], vmax: Any, exact: bool = False) -> Sync:
    """Both timings of the move q0 → qf with |q̇_i| ≤ vmax (§5.4).

    >>> s = synchronise([40, -30], [60, 20], 10)
    >>> s.durations, s.T, s.speeds
    ([2.0, 5.0], 5.0, [4.0, 10.0])
    """
    if len(q0) != len(qf):
        raise InputError(note("sync.lengths", n=len(q0), m=len(qf)))
    vals, exact = _exact_all(list(q0) + list(qf) + [vmax], exact)
    n = len(q0)
    a, b, v = vals[:n], vals[n:2 * n], vals[-1]
    if not v > 0:
        raise InvalidValueError(note("sync.bad_vmax", v=_txt(v)))
    deltas = [y - x for x, y in zip(a, b)]
    durations = [abs(d) / v for d in deltas]
    T = max(durations)
    if T == 0:
        raise InvalidValueError(note("sync.no_motion"))
    speeds = [d / T for d in deltas]
    un, no = [], []
    for x, d, t in zip(a, deltas, durations):
        segs = []
        if t > 0:
            segs.append(_seg(0 * T, t, [x, d / t], exact))
        if t < T:
            segs.append(_seg(t, T, [x + d, 0 * T], exact))   # arrived: it waits for the others
        un.append(Trajectory(segs, meta={"family": "sync_unnormalised"}))
        no.append(Trajectory([_seg(0 * T, T, [x, d / T], exact)], meta={"family": "sync_normalised"}))
    return Sync(deltas, durations, T, speeds, un, no, exact)
