"""Operations of §3.3–3.5: the differential operator Δ, dT = Δ·T, T_new, ᵀΔ, and Δ recovered from
a frame and its change or from two frames (Examples 3.5–3.10, exercises 3.1–3.4). δ is radians:
a ``vector`` argument is read as plain numbers, no degrees."""

from __future__ import annotations

import numpy as np

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()

#: what the relative and inverse operations can return
_RELATIVE = ("T_Delta", "T_d", "T_delta")
_RECOVERED = ("Delta", "d", "delta", "Q") + _RELATIVE


def _pick(what: str, allowed: tuple[str, ...]) -> str:
    if what not in allowed:
        raise InputError(f"'what' is one of {', '.join(allowed)}, not {what!r}")
    return what


@op("differential.operator", d="vector", delta="vector")
def _operator(d, delta):
    """Δ of d and δ (rad) (3.56)."""
    from robocalc.core import differential as df

    return df.delta_operator(d, delta)


@op("differential.rk", delta="vector")
def _rk(delta):
    """R(k, dθ) = I + [δ]× to first order, 4x4 (3.50)."""
    from robocalc.core import differential as df

    return df.diff_rot_k(delta)


@op("differential.dT", d="vector", delta="vector", T="matrix")
def _dT(d, delta, T):
    """dT = Δ·T (3.54)."""
    from robocalc.core import differential as df

    return df.apply_operator(df.delta_operator(d, delta), T).dT


@op("differential.new_frame", d="vector", delta="vector", T="matrix")
def _new_frame(d, delta, T):
    """T_new = T + Δ·T (3.62), first order."""
    from robocalc.core import differential as df

    return df.apply_operator(df.delta_operator(d, delta), T).T_new


@op("differential.exact_motion", d="vector", delta="vector", T="matrix")
def _exact_motion(d, delta, T):
    """Trans(d)·R(k, |δ|)·T (3.52) without linearising (a typical mistake's value)."""
    from robocalc.core import differential as df

    return df.apply_operator(df.delta_operator(d, delta), T).exact


@op("differential.inverse_frame", T="matrix")
def _inverse_frame(T):
    """T⁻¹ by (3.67): rows n, o, a and −p·n, −p·o, −p·a."""
    from robocalc.core import transforms

    return transforms.homogeneous_inverse(T)


@op("differential.relative", T="matrix", d="vector", delta="vector", what="str")
def _relative(T, d, delta, what):
    """ᵀΔ, ᵀd or ᵀδ relative to the frame T by (3.69)."""
    from robocalc.core import differential as df

    return getattr(df.relative_operator(T, d, delta), _pick(what, _RELATIVE))


def _recovered(rec, what: str, T1=None, T2=None):
    what = _pick(what, _RECOVERED)
    if what == "Q":
        if T2 is None:
            raise InputError("Q needs two frames")
        return np.asarray(T2, float) @ np.linalg.inv(np.asarray(T1, float))
    if what in _RELATIVE:
        return getattr(rec.relative, what)
    if what == "Delta":
        from robocalc.core import differential as df

        return df.delta_operator(rec.d, rec.delta)
    return getattr(rec, what)


@op("differential.from_change", T="matrix", dT="matrix", what="str")
def _from_change(T, dT, what):
    """Δ, d, δ (or ᵀΔ, ᵀd, ᵀδ) from a frame and its change, Δ = dT·T⁻¹ (exercise 3.2); a single
    misprinted entry of dT that breaks the skew symmetry is corrected first."""
    from robocalc.core import differential as df

    return _recovered(df.delta_from_change(T, dT), what)


@op("differential.from_frames", T1="matrix", T2="matrix", what="str")
def _from_frames(T1, T2, what):
    """Q = T2·T1⁻¹, Δ = (T2 − T1)·T1⁻¹, d, δ, or ᵀΔ, ᵀd, ᵀδ relative to T1 (exercise 3.4)."""
    from robocalc.core import differential as df

    return _recovered(df.delta_from_frames(T1, T2), what, T1, T2)


@op("differential.from_frames_moving", T1="matrix", T2="matrix", what="str")
def _from_frames_moving(T1, T2, what):
    """The post-multiplied reading T2 = T1·Q' of exercise 3.4: Q' = T1⁻¹·T2 = I + Δ', read as an
    operator relative to T1 (d', δ' are then ᵀd, ᵀδ)."""
    from robocalc.core import differential as df

    what = _pick(what, ("Q", "Delta", "d", "delta"))
    Qm = np.linalg.inv(np.asarray(T1, float)) @ np.asarray(T2, float)
    if what == "Q":
        return Qm
    D = Qm - np.eye(4)
    if what == "Delta":
        return D
    return getattr(df.delta_operator_inverse(D), what)
