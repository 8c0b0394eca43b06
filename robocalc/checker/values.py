"""Reading exercise-file data: a value written in an exercise (calculator text, a TOML number
or array) as robocalc's internal value (radians for angles; a bare number is degrees), through
:mod:`robocalc.parsing` only. Operation arguments (:mod:`robocalc.checker.ops`) and literal
keys (each kind's ``literal``, :mod:`robocalc.checker.kinds`) are read with these."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from robocalc.errors import InputError


@dataclass(frozen=True)
class Computed:
    """A value already in robocalc's internal units (a part's key, a student's answer, the
    result of a nested call): argument parsers pass it through unchanged (no degrees→radians)."""

    value: Any


def _unwrap(func):
    def parse(v):
        if isinstance(v, Computed):
            return v.value
        return func(v)
    parse.__name__ = func.__name__
    return parse


def _parsing():
    from robocalc import parsing

    return parsing


@_unwrap
def scalar(v: Any) -> float:
    if isinstance(v, bool):
        raise InputError("a number is needed, not a boolean")
    if isinstance(v, (int, float, np.floating, np.integer)):
        return float(v)
    if isinstance(v, str):
        return float(_parsing().parse_scalar(v))
    raise InputError(f"a number is needed, got {v!r}")


@_unwrap
def angle(v: Any) -> float:
    """Radians; a bare number (TOML or text) is degrees, as everywhere in robocalc."""
    if isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool):
        return math.radians(float(v))
    if isinstance(v, str):
        return float(_parsing().parse_angle(v))
    raise InputError(f"an angle is needed, got {v!r}")


@_unwrap
def vector(v: Any) -> np.ndarray:
    if isinstance(v, np.ndarray):
        return v.astype(float).ravel()
    if isinstance(v, (list, tuple)):
        return np.array([scalar(x) for x in v], dtype=float)
    if isinstance(v, str):
        return np.asarray(_parsing().parse_vector(v), dtype=float)
    raise InputError(f"a vector is needed, got {v!r}")


@_unwrap
def matrix(v: Any) -> np.ndarray:
    if isinstance(v, np.ndarray):
        return v.astype(float)
    if isinstance(v, (list, tuple)):
        return np.array([[scalar(x) for x in row] for row in v], dtype=float)
    if isinstance(v, str):
        return np.asarray(_parsing().parse_matrix(v), dtype=float)
    raise InputError(f"a matrix is needed, got {v!r}")


@_unwrap
def unknown_matrix(v: Any) -> np.ndarray:
    """A matrix given as rows of entries where ``"?"`` marks an unknown (NaN)."""
    if not isinstance(v, (list, tuple)):
        raise InputError("a matrix with unknowns is a list of rows; write '?' for an unknown entry")
    return np.array([[math.nan if (isinstance(x, str) and x.strip() == "?") else scalar(x)
                      for x in row] for row in v], dtype=float)


@_unwrap
def angles(v: Any) -> np.ndarray:
    if isinstance(v, np.ndarray):
        return v.astype(float).ravel()
    if isinstance(v, (list, tuple)):
        return np.array([angle(x) for x in v], dtype=float)
    if isinstance(v, str):
        return np.asarray(_parsing().parse_angles(v), dtype=float)
    raise InputError(f"angles are needed, got {v!r}")
