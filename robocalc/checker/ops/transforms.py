"""Operations of §2.2–2.6: points and directions, Trans/Rot, motion sequences, products,
inverses, frames; and the ``steps`` argument type (a motion sequence)."""

from __future__ import annotations

from typing import Any

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.checker.values import _unwrap, angle, matrix, vector
from robocalc.errors import InputError

OPERATIONS, op = table()


@_unwrap
def read_steps(v: Any) -> list[tuple[str, np.ndarray]]:
    """Motions in time order: ``{rot = "y", angle = 90, frame = "fixed"}`` or
    ``{trans = [5, 0, 0], frame = "moving"}``; axes n, o, a imply frame = "moving"."""
    from robocalc.core import transforms

    if not isinstance(v, (list, tuple)):
        raise InputError("steps are a list of motions")
    out = []
    for st in v:
        if not isinstance(st, dict):
            raise InputError(f"a step is a table, got {st!r}")
        if "rot" in st:
            axis = str(st["rot"])
            frame = st.get("frame", "moving" if axis in "noa" else "fixed")
            M = transforms.rot(axis, angle(st["angle"]))
        elif "trans" in st:
            frame = st.get("frame", "fixed")
            M = transforms.trans(*vector(st["trans"]))
        else:
            raise InputError(f"a step has rot (with angle) or trans: {st!r}")
        out.append((str(frame), M))
    return out


ARG_TYPES = {"steps": read_steps}


# ---------------------------------------------------------------- transforms (§2.2–2.6)

@op("transform.trans", d="vector")
def _trans(d):
    """Trans(dx, dy, dz) (2.29)."""
    from robocalc.core import transforms

    return transforms.trans(*d)


@op("transform.rot", axis="str", angle="angle")
def _rot(axis, angle):
    """Rot(axis, θ), 4x4 (2.44)–(2.46)."""
    from robocalc.core import transforms

    return transforms.rot(axis, angle)


@op("transform.rot3", axis="str", angle="angle")
def _rot3(axis, angle):
    """R(axis, θ), 3x3 (2.44)–(2.46)."""
    from robocalc.core import transforms

    return transforms.rot3(axis, angle)


@op("transform.compose", steps="steps", start="matrix?")
def _compose(steps, start=None):
    """Motions in time order: fixed pre-multiplies, moving post-multiplies (2.69), §2.5."""
    from robocalc.core import transforms

    return transforms.compose(steps, start)[0]


@op("transform.compose_reversed_rule", steps="steps", start="matrix?")
def _compose_wrong(steps, start=None):
    """The typical mistake: fixed steps post-multiplied and moving steps pre-multiplied."""
    from robocalc.core import transforms

    flipped = [("moving" if f == "fixed" else "fixed", M) for f, M in steps]
    return transforms.compose(flipped, start)[0]


@op("transform.product", matrices="matrices")
def _product(matrices):
    """M1·M2·…·Mn, left to right (2.67)."""
    from robocalc.core import dh

    return dh.chain(matrices)


@op("transform.inverse", T="matrix", force="bool?")
def _inverse(T, force=False):
    """T⁻¹ = [Rᵀ −Rᵀp; 0 1] (2.83)–(2.84); the book's rounded entries within the one limit every
    command applies (core.transforms.ROUNDED_ROTATION_TOL), ``force`` beyond it."""
    from robocalc.core import transforms

    return transforms.inverse_transform(T, tol=transforms.ROUNDED_ROTATION_TOL, force=force)


@op("transform.transpose", T="matrix")
def _transpose(T):
    """Mᵀ (the typical mistake for an inverse of a transform, or a transposed answer)."""
    return np.asarray(T, dtype=float).T.copy()


@op("transform.apply", T="matrix", p="vector")
def _apply(T, p):
    """T·P for a point P, returned as (x, y, z) (2.65)."""
    from robocalc.core import transforms

    return transforms.dehomogenise(transforms.apply(T, p))[:3]


@op("transform.homogeneous_vector", p="vector", w="scalar")
def _homogeneous_vector(p, w):
    """[w·p_x, w·p_y, w·p_z, w] (2.5)–(2.6), Example 2.1."""
    from robocalc.core import transforms

    M = transforms.homogeneous()
    return transforms.apply(M, p, w=w)


@op("transform.unit_direction", p="vector")
def _unit_direction(p):
    """The unit direction vector [p/|p|, 0] (2.10)–(2.13), Example 2.1."""
    from robocalc.core import transforms

    k, _ = transforms.unit_axis(p)
    return np.concatenate([k, [0.0]])


# ---------------------------------------------------------------- frames (§2.3, §2.6)

@op("frame.complete", F="unknown_matrix")
def _frame_complete(F):
    """Every right-handed completion of a frame with unknown entries (2.20), Example 2.3."""
    from robocalc.core import frames

    return [c.matrix for c in frames.complete_frame(F, tol=1e-9)]


@op("frame.complete_all", F="unknown_matrix")
def _frame_complete_all(F):
    """Every orthonormal completion, left-handed ones included (the book's (2.26) is one)."""
    from robocalc.core import frames

    return [c.matrix for c in frames.complete_frame(F, tol=1e-9, include_left_handed=True)]


@op("frame.solve_chain", lhs="any", rhs="matrices")
def _solve_chain(lhs, rhs):
    """X from A₁⋯X⋯Aₙ = B₁⋯Bₘ (2.79)/(2.94), Example 2.13; write "X" for the unknown in lhs."""
    from robocalc.core import frames

    left = [None if (isinstance(m, str) and m.strip().upper() == "X") else matrix(m) for m in lhs]
    return frames.solve_chain(left, rhs)
