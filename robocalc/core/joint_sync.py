"""Synchronised joint motion with a speed limit (§5.4, the unnumbered example of α 40→60°,
β −30→20° at 10°/s).

Unnormalised: every joint runs at the limit v_max and stops when it arrives, after
|Δq_i|/v_max (α after 2 s, β after 5 s). Normalised: all joints take T = max|Δq_i|/v_max and
joint i runs at v_i = |Δq_i|/T (α at 4°/s, β at 10°/s), so they start and stop together.
Linear (constant-velocity) profiles, as the book's narrative has them, or LSPB profiles with a common
blend time t_b (§5.5.5): a joint cruising at v_max then needs |Δq_i|/v_max + t_b, so the normalised
T = max|Δq_i|/v_max + t_b and joint i cruises at Δq_i/(T − t_b). Values are unit-free.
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
    speeds: list[Any]            # normalised signed (cruise) velocities Δq_i/(T − t_b), t_b = 0 for linear
    unnormalised: list[Trajectory]
    normalised: list[Trajectory]
    exact: bool


def _seg(t0, t1, coeffs, exact):
    return Segment(float(t0), float(t1), np.asarray([float(c) for c in coeffs], dtype=float),
                   tuple(coeffs) if exact else None, meta={"t0_exact": t0} if exact else {})


def synchronise(q0: Sequence[Any], qf: Sequence[Any], vmax: Any, exact: bool = False, tb: Any = None) -> Sync:
    """Both timings of the move q0 → qf with |q̇_i| ≤ vmax (§5.4); ``tb``: LSPB profiles with this
    blend time instead of linear ones (each joint then needs 0 < t_b ≤ |Δq_i|/v_max to reach v_max).

    >>> s = synchronise([40, -30], [60, 20], 10)
    >>> s.durations, s.T, s.speeds
    ([2.0, 5.0], 5.0, [4.0, 10.0])
    """
    if len(q0) != len(qf):
        raise InputError(note("sync.lengths", n=len(q0), m=len(qf)))
    vals, exact = _exact_all(list(q0) + list(qf) + [vmax] + ([tb] if tb is not None else []), exact)
    n = len(q0)
    a, b, v = vals[:n], vals[n:2 * n], vals[2 * n]
    blend = vals[2 * n + 1] if tb is not None else None
    if not v > 0:
        raise InvalidValueError(note("sync.bad_vmax", v=_txt(v)))
    deltas = [y - x for x, y in zip(a, b)]
    cruise = [abs(d) / v for d in deltas]
    if max(cruise) == 0:
        raise InvalidValueError(note("sync.no_motion"))
    if blend is not None:
        shortest = min(c for c in cruise if c > 0)
        if not 0 < blend <= shortest:
            # a joint whose |Δq_i|/v_max < t_b cannot reach v_max with this blend (t_b > T_i/2)
            raise InvalidValueError(note("sync.bad_tb", tb=_txt(blend), hi=_txt(shortest)))
        return _lspb_profiles(a, deltas, cruise, v, blend, exact)
    durations = cruise
    T = max(durations)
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


def _hold(tr: Trajectory | None, x: Any, t0: Any, T: Any, exact: bool, family: str) -> Trajectory:
    """The trajectory (or none, for a joint that does not move) held at x from t0 to T."""
    segs = list(tr.segments) if tr is not None else []
    if t0 < T:
        segs.append(_seg(t0, T, [x, 0 * T], exact))
    return Trajectory(segs, meta={"family": family})


def _lspb_profiles(a, deltas, cruise, v, blend, exact) -> Sync:
    from robocalc.core.lspb import lspb

    durations = [c + blend if c > 0 else 0 * c for c in cruise]
    T = max(durations)
    speeds = [d / (T - blend) for d in deltas]
    un, no = [], []
    for x, d, t in zip(a, deltas, durations):
        if d == 0:
            un.append(_hold(None, x, 0 * T, T, exact, "sync_unnormalised"))
            no.append(_hold(None, x, 0 * T, T, exact, "sync_normalised"))
            continue
        un.append(_hold(lspb(x, x + d, t, tb=blend, exact=exact), x + d, t, T, exact, "sync_unnormalised"))
        no.append(_hold(lspb(x, x + d, T, tb=blend, exact=exact), x + d, T, T, exact, "sync_normalised"))
    return Sync(deltas, durations, T, speeds, un, no, exact)
