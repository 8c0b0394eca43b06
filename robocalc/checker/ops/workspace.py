"""Operations of chapter 1: the reach of a 2-link arm without joint limits (§1.12)."""

from __future__ import annotations

import math

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()


@op("workspace.reach_interval", l1="scalar", l2="scalar")
def _reach(l1, l2):
    """[|l1 − l2|, l1 + l2]: distances a 2-link arm without joint limits reaches (§1.12)."""
    return np.array([abs(l1 - l2), l1 + l2])


@op("workspace.reaches_point", l1="scalar", l2="scalar", distance="scalar")
def _reaches(l1, l2, distance):
    """Whether a point at ``distance`` from the shoulder is in the annulus (§1.12)."""
    lo, hi = _reach(l1, l2)
    return bool(lo - 1e-12 <= distance <= hi + 1e-12)


@op("workspace.highest_on_plane", l1="scalar", l2="scalar", offset="scalar", top="scalar")
def _highest_on_plane(l1, l2, offset, top):
    """Highest reachable height (relative to the shoulder) on a vertical plane ``offset`` away
    whose top edge is at height ``top``: the annulus |l1 − l2| ≤ √(offset² + y²) ≤ l1 + l2."""
    lo, hi = _reach(l1, l2)
    if offset > hi:
        raise InputError("the plane is out of reach")
    y_in = math.sqrt(max(lo * lo - offset * offset, 0.0))    # |y| ≥ y_in
    y_out = math.sqrt(hi * hi - offset * offset)             # |y| ≤ y_out
    if top >= y_in:
        return float(min(top, y_out))
    if top >= -y_in:
        return -y_in
    if top >= -y_out:
        return float(top)
    raise InputError("no point of the plane is reachable")
