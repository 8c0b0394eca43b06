"""Analytic ↔ geometric Jacobian (§3.2, (3.35)–(3.40)): J_A = diag(E_P, E_R)·J with E_P = I.

For angles (a1, a2, a3) of a sequence about moving axes, R = R_u(a1)·R_v(a2)·R_w(a3) and
ω = B·[ȧ1, ȧ2, ȧ3] with the columns of B the axes the rates turn about, in base axes:
u, R_u(a1)·v, R_u(a1)·R_v(a2)·w. E_R = B⁻¹ maps ω to the angle rates; Example 3.4 prints it for
ZXZ. det B = ±sin a2 (proper Euler: ZXZ, ZYZ, ...) or ±cos a2 (Tait-Bryan: RPY = ZYX, ...):
there E_R does not exist (a representation singularity, not one of the arm) and a SingularError
is raised — nothing is divided by zero. Fixed axes are moving axes in reverse order (§2.7.2.1).
"""

from __future__ import annotations

import numpy as np

from robocalc.core.euler import check_sequence, is_proper
from robocalc.core.notes import note
from robocalc.core.transforms import rot3

#: |sin a2| (proper) or |cos a2| (Tait-Bryan) below this: E_R is reported singular
RATE_SINGULAR_TOL = 1e-9

#: the book's names of the sequences it uses (RPY = Rot(z,φa)Rot(y,φo)Rot(x,φn), (2.123))
NAMED = {"euler": "zyz", "rpy": "zyx"}


def sequence(seq: str) -> str:
    """"zxz", "ZYZ", "euler" (= zyz, (2.110)), "rpy" (= zyx, (2.123)), or any of the 12."""
    s = str(seq).strip().lower()
    return check_sequence(NAMED.get(s, s))


def _moving(angles, seq: str, axes: str) -> tuple[np.ndarray, str]:
    a = np.asarray(angles, dtype=float)
    if axes == "fixed":
        return a[::-1], seq[::-1]
    return a, seq


def rate_matrix(angles, seq: str = "zxz", axes: str = "moving") -> np.ndarray:
    """B with ω = B·[ȧ1, ȧ2, ȧ3] (ω in base axes), the angles in the order written (radians)."""
    seq = sequence(seq)
    check_sequence(seq, axes)
    a, s = _moving(angles, seq, axes)
    e = np.eye(3)
    u = e[:, "xyz".index(s[0])]
    R1 = rot3(s[0], a[0])
    v = R1 @ e[:, "xyz".index(s[1])]
    w = R1 @ rot3(s[1], a[1]) @ e[:, "xyz".index(s[2])]
    B = np.column_stack([u, v, w])
    return B[:, ::-1] if axes == "fixed" else B


def singularity_measure(angles, seq: str, axes: str = "moving") -> float:
    """sin a2 for proper Euler sequences, cos a2 for Tait-Bryan: E_R exists iff it is not 0."""
    seq = sequence(seq)
    a, _ = _moving(angles, seq, axes)
    return float(np.sin(a[1]) if is_proper(seq) else np.cos(a[1]))


def rate_inverse(angles, seq: str = "zxz", axes: str = "moving", *,
                 tol: float = RATE_SINGULAR_TOL) -> np.ndarray:
    """E_R = B⁻¹ (3.39 for ZXZ): the angle rates from ω. SingularError where sin a2 (proper) or
    cos a2 (Tait-Bryan) is 0."""
    seq = sequence(seq)
    m = singularity_measure(angles, seq, axes)
    if abs(m) < tol:
        from robocalc.errors import SingularError

        a, _ = _moving(angles, seq, axes)
        raise SingularError(note("jacobian.rates_singular", seq=seq.upper(), angle=float(a[1]),
                                 which="sin" if is_proper(seq) else "cos"))
    return np.linalg.inv(rate_matrix(angles, seq, axes))


def analytic_jacobian(J, angles, seq: str = "zxz", axes: str = "moving") -> np.ndarray:
    """J_A = [[I, 0], [0, E_R]]·J (3.37): rows [dx dy dz ȧ1 ȧ2 ȧ3]; J a 6×n geometric Jacobian in
    base axes, ``angles`` the orientation's angles in ``seq`` (radians)."""
    J = np.asarray(J, dtype=float)
    E = rate_inverse(angles, seq, axes)
    out = J.copy()
    out[3:, :] = E @ J[3:, :]
    return out


def rate_matrix_symbolic(seq: str = "zxz", axes: str = "moving", names=("φ", "θ", "ψ")):
    """(B, E_R) as sympy matrices in the angle symbols ``names`` (E_R simplified; 1/sin θ stays)."""
    import sympy

    from robocalc.core.symbolic import rot3_symbolic

    seq = sequence(seq)
    check_sequence(seq, axes)
    sym = [sympy.Symbol(n, real=True) for n in names]
    a, s = (sym[::-1], seq[::-1]) if axes == "fixed" else (sym, seq)
    e = sympy.eye(3)
    R1 = rot3_symbolic(s[0], a[0])
    cols = [e[:, "xyz".index(s[0])], R1 * e[:, "xyz".index(s[1])],
            R1 * rot3_symbolic(s[1], a[1]) * e[:, "xyz".index(s[2])]]
    if axes == "fixed":
        cols = cols[::-1]
    B = sympy.Matrix.hstack(*cols)
    E = sympy.simplify(B.adjugate() / sympy.trigsimp(B.det()))
    # 1/tan θ as the book writes it, Cθ/Sθ (3.39)
    E = E.applyfunc(lambda x: sympy.simplify(x).replace(sympy.tan, lambda y: sympy.sin(y) / sympy.cos(y)))
    return B, E


__all__ = ["rate_matrix", "rate_inverse", "analytic_jacobian", "singularity_measure", "sequence",
           "rate_matrix_symbolic", "RATE_SINGULAR_TOL", "NAMED"]
