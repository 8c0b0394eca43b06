"""Operations of §2.7.1: the position parameters of Cartesian, cylindrical and spherical
coordinates (forward and inverse) and the position of a pose."""

from __future__ import annotations

from typing import Any

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.checker.values import Computed, angle, scalar

OPERATIONS, op = table()


def _coord_params(system: str, params: Any) -> np.ndarray:
    if isinstance(params, Computed):           # already internal units (radians)
        return np.asarray(params.value, dtype=float)
    angle_idx = {"cartesian": (), "cylindrical": (1,), "spherical": (1, 2)}.get(system, ())
    if isinstance(params, str):
        params = [x for x in params.strip().strip("[]").split(",")]
    return np.array([angle(v) if i in angle_idx else scalar(v) for i, v in enumerate(params)])


@op("coords.forward", system="str", params="raw")
def _coords_forward(system, params):
    """T_pos of a coordinate system: cartesian (2.97), cylindrical (2.99), spherical (2.103);
    ``params`` in the system's order, angles as angles (bare numbers are degrees)."""
    from robocalc.core import coordinates

    vals = _coord_params(system, params)
    return coordinates.forward(system, vals)


@op("coords.unrotated", system="str", params="raw")
def _coords_unrotated(system, params):
    """T_cyl·R(a,−α) (2.100) or T_sph·R(o,−β)·R(a,−γ) (2.104)."""
    from robocalc.core import coordinates

    vals = _coord_params(system, params)
    if system == "cylindrical":
        return coordinates.cylindrical_unrotated(*vals)
    if system == "spherical":
        return coordinates.spherical_unrotated(*vals)
    return coordinates.forward(system, vals)


@op("coords.inverse", solutions=True, system="str", p="vector")
def _coords_inverse(system, p):
    """Position parameters from p: (r, α, l) Ex. 2.15, (r, β, γ) both branches Ex. 2.16."""
    from robocalc.core import coordinates

    return coordinates.inverse(system, np.asarray(p, dtype=float)[:3])


@op("coords.inverse_of", solutions=True, system="str", T="matrix")
def _coords_inverse_of(system, T):
    """Position parameters from the p column of a pose T (Ex. 2.17–2.20, exercises 2.2–2.5)."""
    from robocalc.core import coordinates

    return coordinates.inverse(system, np.asarray(T, dtype=float)[:3, 3])


@op("coords.forward_each", system="str", params="raw")
def _coords_forward_each(system, params):
    """T_pos for each parameter tuple of a list (e.g. both spherical branches)."""
    from robocalc.core import coordinates

    items = params.value if isinstance(params, Computed) else params
    return [coordinates.forward(system, _coord_params(system, Computed(v) if isinstance(params, Computed) else v))
            for v in items]


@op("pose.position", T="matrix")
def _pose_position(T):
    """The translations of a pose: the p column (2.97)/(2.124)."""
    return np.asarray(T, dtype=float)[:3, 3].copy()
