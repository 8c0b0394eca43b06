"""Denavit–Hartenberg link matrices and their chain product, numeric and vectorised.

Standard (distal) D-H, the book's (2.189)::

    A_i = Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α)

and, on request, modified (Craig, proximal) D-H: ``Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d)``.
``0T_n = A_1·A_2·…·A_n`` (2.190)/(2.195). Angles in radians.
"""

from __future__ import annotations

import math
from typing import Iterable, Sequence

import numpy as np

from robocalc.core.notes import note
from robocalc.errors import InputError

CONVENTIONS = ("standard", "modified")

# cos(π/2) is 6e-17 in floating point; the book's tables are full of ±90°, and an exact 0
# keeps printed matrices (and JSON) clean. Far below any meaningful difference.
SNAP = 1e-15


def _cs(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c, s = np.cos(x), np.sin(x)
    if c.size <= 64:   # constants and small arrays; a big batch is not worth two more passes
        c = np.where(np.abs(c) < SNAP, 0.0, c)
        s = np.where(np.abs(s) < SNAP, 0.0, s)
    return c, s


def _scalar(x) -> bool:
    return isinstance(x, (float, int, np.floating, np.integer)) or (isinstance(x, np.ndarray) and x.ndim == 0)


def _cs1(x: float) -> tuple[float, float]:
    c, s = math.cos(x), math.sin(x)
    return (0.0 if abs(c) < SNAP else c), (0.0 if abs(s) < SNAP else s)


def _dh_scalar(theta: float, d: float, a: float, alpha: float, convention: str) -> np.ndarray:
    """One A_i from plain floats: the common single-configuration case, without array overhead."""
    ct, st = _cs1(theta)
    ca, sa = _cs1(alpha)
    if convention == "standard":
        rows = [[ct, -st * ca, st * sa, a * ct],
                [st, ct * ca, -ct * sa, a * st],
                [0.0, sa, ca, d]]
    else:
        rows = [[ct, -st, 0.0, a],
                [st * ca, ct * ca, -sa, -sa * d],
                [st * sa, ct * sa, ca, ca * d]]
    A = np.array(rows + [[0.0, 0.0, 0.0, 1.0]])
    A += 0.0   # no -0.0 in printed matrices
    return A


def check_convention(convention: str) -> str:
    c = (convention or "standard").strip().lower()
    aliases = {"std": "standard", "dh": "standard", "classic": "standard", "distal": "standard",
               "mdh": "modified", "craig": "modified", "proximal": "modified"}
    c = aliases.get(c, c)
    if c not in CONVENTIONS:
        raise InputError(note("dh.convention", convention=convention))
    return c


def dh_matrix(theta, d, a, alpha, convention: str = "standard") -> np.ndarray:
    """A_i of one D-H row (2.189); arrays broadcast, giving shape (..., 4, 4).

    ``convention="modified"`` gives Craig's Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d).
    """
    if convention != "standard":
        convention = check_convention(convention)
    if _scalar(theta) and _scalar(d) and _scalar(a) and _scalar(alpha):
        return _dh_scalar(float(theta), float(d), float(a), float(alpha), convention)
    theta = np.asarray(theta, dtype=float)
    d = np.asarray(d, dtype=float)
    a = np.asarray(a, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    shape = np.broadcast_shapes(theta.shape, d.shape, a.shape, alpha.shape)
    ct, st = _cs(theta)
    ca, sa = _cs(alpha)
    A = np.zeros(shape + (4, 4))
    if convention == "standard":
        A[..., 0, 0] = ct
        A[..., 0, 1] = -st * ca
        A[..., 0, 2] = st * sa
        A[..., 0, 3] = a * ct
        A[..., 1, 0] = st
        A[..., 1, 1] = ct * ca
        A[..., 1, 2] = -ct * sa
        A[..., 1, 3] = a * st
        A[..., 2, 1] = sa
        A[..., 2, 2] = ca
        A[..., 2, 3] = d
    else:
        A[..., 0, 0] = ct
        A[..., 0, 1] = -st
        A[..., 0, 3] = a
        A[..., 1, 0] = st * ca
        A[..., 1, 1] = ct * ca
        A[..., 1, 2] = -sa
        A[..., 1, 3] = -sa * d
        A[..., 2, 0] = st * sa
        A[..., 2, 1] = ct * sa
        A[..., 2, 2] = ca
        A[..., 2, 3] = ca * d
    A[..., 3, 3] = 1.0
    if A.size <= 1024:
        A += 0.0   # -0.0 from products of snapped zeros would print as "-0"
    return A


def dh_reference(d, a, alpha, convention: str = "standard") -> np.ndarray:
    """A_i in the reference configuration θ = 0 (2.193)/(2.194)."""
    return dh_matrix(0.0, d, a, alpha, convention)


def chain(mats: Iterable[np.ndarray]) -> np.ndarray:
    """Post-multiply the matrices in order: A_1·A_2·…·A_n (2.190); batched over a leading axis."""
    out = None
    for m in mats:
        out = m if out is None else out @ m
    if out is None:
        return np.eye(4)
    return out


def partial_products(mats: Sequence[np.ndarray]) -> list[np.ndarray]:
    """0T_1, 0T_2, …, 0T_n: the running products of the A_i."""
    out: list[np.ndarray] = []
    acc = None
    for m in mats:
        acc = m if acc is None else acc @ m
        out.append(acc)
    return out


def fk_dh(table, q=None, types: str | None = None, convention: str = "standard") -> np.ndarray:
    """0T_n of a numeric D-H table ``[(θ, d, a, α), ...]`` (radians).

    With ``q`` and ``types`` ("RRP..."), q_i is added to θ_i (R) or d_i (P). ``q`` may be (n,)
    or (N, n); the result is (4, 4) or (N, 4, 4).
    """
    rows = np.asarray(table, dtype=float)
    if rows.ndim != 2 or rows.shape[1] != 4:
        raise InputError(note("dh.table_rows"))
    n = rows.shape[0]
    if q is None:
        return chain(dh_matrix(*rows[i], convention=convention) for i in range(n))
    q = np.asarray(q, dtype=float)
    if q.shape[-1] != n:
        raise InputError(note("dh.n_values", n=n, got=q.shape[-1]))
    types = (types or "R" * n).upper()
    mats = []
    for i in range(n):
        th, d, a, al = rows[i]
        if types[i] == "R":
            th = th + q[..., i]
        else:
            d = d + q[..., i]
        mats.append(dh_matrix(th, d, a, al, convention))
    return chain(mats)


def chain_frames(table, q, types: str, convention: str = "standard", base=None):
    """Every frame 0T_0 … 0T_n of a chain (2.190) for S configurations at once, batch axis last.

    ``q`` (n, S) is added to θ_i (R) or d_i (P) of the numeric ``table`` [(θ, d, a, α), ...].
    Returns R (n+1, 3, 3, S), with ``R[i, c]`` the c-th column (x, y, z) of frame i, and the
    origins p (n+1, 3, S); frame 0 is ``base`` (or the identity). Each A_i is applied as its
    factors Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α) (modified: Rot(x,α)·Trans(a,0,0)·
    Rot(z,θ)·Trans(0,0,d)) acting on the frame's columns — the same matrix as
    :func:`dh_matrix`, without building it: on many small arrays numpy's stacked 4×4 products
    cost more than the arithmetic. The cosines and sines of all joints come from one call each
    and the frames are written in place, so a 6-joint chain is ~60 numpy calls. Every
    operation is elementwise over the batch, so a configuration's frames do not depend on what
    else is in the batch.
    """
    tab = np.asarray(table, dtype=float)
    rows = tab.tolist()
    q = np.asarray(q, dtype=float)
    n, S = q.shape
    R = np.empty((n + 1, 3, 3, S))
    p = np.empty((n + 1, 3, S))
    B = np.eye(4) if base is None else np.asarray(base, dtype=float)
    R[0] = B[:3, :3].T[..., None]
    p[0] = B[:3, 3][:, None]
    std = convention == "standard"
    rev = np.array([t == "R" for t in types[:n]])[:, None]
    th = np.where(rev, tab[:, :1] + q, tab[:, :1])
    C, Sn = np.cos(th), np.sin(th)
    for i in range(n):
        _, d, a, al = rows[i]
        d = d + q[i] if types[i] != "R" else d
        ct, st = C[i], Sn[i]
        ca, sa = _cs1(al)
        x, y, z, o = R[i, 0], R[i, 1], R[i, 2], p[i]
        if not std:                          # Rot(x,α)·Trans(a,0,0) first
            y, z = ca * y + sa * z, ca * z - sa * y
            o = o + a * x if a else o
        x1, y1 = R[i + 1, 0], R[i + 1, 1]    # Rot(z,θ), written in place
        np.multiply(ct, x, out=x1)
        x1 += st * y
        if std:
            y1 = ct * y - st * x
        else:
            np.multiply(ct, y, out=y1)
            y1 -= st * x
        has_d = types[i] != "R" or d != 0.0
        if std:
            o = o + d * z if has_d else o
            if a:
                np.add(o, a * x1, out=p[i + 1])
            else:
                p[i + 1] = o
            # Rot(x,α); α = ±90° or 0° (ca or sa 0 and the other ±1) cost one copy each
            if sa and ca:
                R[i + 1, 1] = ca * y1 + sa * z
                R[i + 1, 2] = ca * z - sa * y1
            elif sa:
                _scaled(z, sa, R[i + 1, 1])
                _scaled(y1, -sa, R[i + 1, 2])
            else:
                _scaled(y1, ca, R[i + 1, 1])
                _scaled(z, ca, R[i + 1, 2])
        else:
            R[i + 1, 2] = z
            p[i + 1] = o + d * z if has_d else o
    return R, p


def _scaled(x: np.ndarray, k: float, out: np.ndarray) -> None:
    """out = k·x, a copy or a negation when k = ±1 (the same numbers as the product)."""
    if k == 1.0:
        out[...] = x
    elif k == -1.0:
        np.negative(x, out=out)
    else:
        np.multiply(k, x, out=out)
