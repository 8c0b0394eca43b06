"""Dynamics from the D-H model and pseudo-inertia matrices (§4.4, Uicker–Paul; route B).

Paul's standard D-H frames (frame i at the distal end of link i). The derivatives of ⁰T_i are
products with the constant matrices Q (4.97)/(4.99)::

    U_ij  = ⁰T_{j-1} Q_j ^{j-1}T_i                          (4.102),  U_ij = 0 for j > i (4.78)
    U_ijk = ⁰T_{j-1} Q_j ^{j-1}T_{k-1} Q_k ^{k-1}T_i  (j ≤ k ≤ i; U_ijk = U_ikj)        (4.103)

U_ijk = 0 when the earlier of joints j, k is prismatic: Q_trans·^{j-1}T_{k-1} = Q_trans (its last
row is [0 0 0 1]) and Q_trans·Q = 0 (example 4.6, U₄₃₄ of the SCARA, is identically zero).
The equations of motion (4.115)::

    τ_i = Σ_j D_ij q̈_j + J_i,act q̈_i + Σ_j Σ_k D_ijk q̇_j q̇_k + D_i
    D_ij  = Σ_{p=max(i,j)} Tr(U_pj J_p U_piᵀ)                 (4.116)
    D_ijk = Σ_{p=max(i,j,k)} Tr(U_pjk J_p U_piᵀ)              (4.117, the book prints U_pj)
    D_i   = Σ_{p=i} −m_p gᵀ U_pi r̄_p                          (4.118)

with the pseudo-inertia J_p = ∫ r rᵀ dm (4.83)/(4.87). The same code runs on numpy arrays (numbers)
and on sympy matrices (``symbolic_dynamics``, the book's notation through core/symbolic.py);
sympy is imported inside the symbolic functions only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.core.robot import DEFAULT_GRAVITY, Robot
from robocalc.errors import InputError

#: Q_rot (4.100): ∂A/∂θ = Q_rot·A (4.97)
Q_ROT = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]])
#: Q_trans (4.101): ∂A/∂d = Q_trans·A (4.99)
Q_TRANS = np.array([[0.0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]])


def q_matrix(revolute: bool) -> np.ndarray:
    """Q_rot (4.100) for a revolute joint, Q_trans (4.101) for a prismatic one."""
    return Q_ROT if revolute else Q_TRANS


def u_zero(types: str, i: int, j: int, k: int | None = None) -> Note | None:
    """Why U_ij (or U_ijk) is identically zero (1-based indices), or None when it is not.

    U_ij = 0 for j > i (4.78); U_ijk = 0 for j or k > i, and when joint min(j, k) is prismatic
    (example 4.6)."""
    if j > i or (k is not None and k > i):
        return note("dynamics.u_zero_later", i=i, j=max(j, k or 0))
    if k is not None and types[min(j, k) - 1] == "P":
        return note("dynamics.u_zero_prismatic", i=i, j=j, k=k, p=min(j, k))
    return None


# ---------------------------------------------------------------- inertial data

def _moments(m, c, I6, about: str):
    """(Σ, Ic): the second moments Σ = ∫ r rᵀ dm about the frame origin and the centroidal
    tensor, from either description (entries numbers or sympy; plain arithmetic)."""
    xx, yy, zz, xy, yz, xz = I6
    ccT = [[c[a] * c[b] for b in range(3)] for a in range(3)]
    if about == "frame":
        # (4.87): moments about the frame axes Jxx = ∫(y²+z²)dm, products ∫xy dm (no minus sign)
        S = [[(-xx + yy + zz) / 2, xy, xz], [xy, (xx - yy + zz) / 2, yz], [xz, yz, (xx + yy - zz) / 2]]
        trS = S[0][0] + S[1][1] + S[2][2]
        # I_O = tr(Σ)·1 − Σ, then the parallel-axis theorem back to the CoM
        IO = [[(trS if a == b else 0) - S[a][b] for b in range(3)] for a in range(3)]
        c2 = ccT[0][0] + ccT[1][1] + ccT[2][2]
        Ic = [[IO[a][b] - m * ((c2 if a == b else 0) - ccT[a][b]) for b in range(3)] for a in range(3)]
        return S, Ic
    Ic = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
    h = (xx + yy + zz) / 2
    S = [[(h if a == b else 0) - Ic[a][b] + m * ccT[a][b] for b in range(3)] for a in range(3)]
    return S, Ic


def pseudo_inertia(m, c, I6, about: str = "centroid") -> list[list[Any]]:
    """J = [[Σ, m r̄], [m r̄ᵀ, m]] (4.83)/(4.87) as rows (numbers or sympy entries).

    ``about="frame"``: the book's moments about the frame axes and products ∫xy dm; ``"centroid"``:
    the centroidal tensor (products −∫xy dm). A uniform rod of length l along −x of frame i:
    J[0][0] = ml²/3, J[0][3] = −ml/2 (4.124)."""
    S, _ = _moments(m, c, I6, about)
    return [S[0] + [m * c[0]], S[1] + [m * c[1]], S[2] + [m * c[2]], [m * c[0], m * c[1], m * c[2], m]]


@dataclass
class Inertial:
    """The numbers of a robot's inertial data (§4.4): masses m (n,), CoMs r̄ (n, 3) in link frames,
    centroidal tensors Ic (n, 3, 3), pseudo-inertias J (n, 4, 4), actuator inertias G²·J_m (n,),
    gravity g (3,) in base coordinates."""

    m: np.ndarray
    com: np.ndarray
    Ic: np.ndarray
    J: np.ndarray
    motor: np.ndarray
    g: np.ndarray
    notes: list = field(default_factory=list)


def _need_links(robot: Robot) -> None:
    if robot.links is None:
        raise InputError(note("dynamics.no_links", robot=robot.name))
    if robot.convention != "standard":
        raise InputError(note("dynamics.convention", robot=robot.name))


def missing_inertial(robot: Robot) -> list[str]:
    """Names the inertial data use without a value in ``robot.params``."""
    return sorted(s for s in robot.inertial_symbols() if s not in robot.params)


def _value(v, env: dict) -> float:
    if isinstance(v, (int, float)):
        return float(v)
    return float(v.value(env))


def inertial(robot: Robot) -> Inertial:
    """The inertial data as numbers (symbols from ``robot.params``)."""
    _need_links(robot)
    missing = sorted(set(missing_inertial(robot)) | set(robot.missing_params()))
    if missing:
        raise InputError(note("dynamics.no_value", robot=robot.name, names=", ".join(missing), first=missing[0]))
    env = dict(robot.params)
    n = robot.n
    m, com, Ic, J, motor = np.zeros(n), np.zeros((n, 3)), np.zeros((n, 3, 3)), np.zeros((n, 4, 4)), np.zeros(n)
    for i, link in enumerate(robot.links):
        m[i] = _value(link.mass, env)
        com[i] = [_value(v, env) for v in link.com]
        I6 = [_value(v, env) for v in link.inertia]
        S, C = _moments(m[i], list(com[i]), I6, link.about)
        Ic[i] = C
        J[i] = pseudo_inertia(m[i], list(com[i]), I6, link.about)
        motor[i] = _value(link.gear_ratio, env) ** 2 * _value(link.motor_inertia, env)
    g = np.array([_value(v, env) for v in (robot.gravity or DEFAULT_GRAVITY)])
    return Inertial(m, com, Ic, J, motor, g)


# ---------------------------------------------------------------- the U matrices and D-terms (generic)

def _products(A: list, base):
    """P[a][b] = ^aT_b (a ≤ b, 0-based frames 0..n; ^0T includes the base)."""
    n = len(A)
    P = [[None] * (n + 1) for _ in range(n + 1)]
    for a in range(n + 1):
        P[a][a] = base if a == 0 else None
        acc = None
        for b in range(a + 1, n + 1):
            acc = A[b - 1] if acc is None else acc @ A[b - 1]
            P[a][b] = acc
    # frames from the base: ⁰T_b with the base in front
    P[0] = [base] + [base @ P[0][b] for b in range(1, n + 1)]
    return P


def _chain(P, a: int, b: int, eye):
    return eye if a == b else P[a][b]


def u_matrices(A: list, types: str, base, Q: dict, eye) -> tuple[dict, dict]:
    """U[(i, j)] (4.102) and U[(i, j, k)] (4.103), 1-based, the non-zero ones only (the zero
    rules of :func:`u_zero`); U_ijk stored for j ≤ k (U_ijk = U_ikj)."""
    n = len(A)
    P = _products(A, base)
    U, U3 = {}, {}
    for i in range(1, n + 1):
        for j in range(1, i + 1):
            U[(i, j)] = P[0][j - 1] @ Q[types[j - 1]] @ _chain(P, j - 1, i, eye)
            if types[j - 1] == "P":
                continue
            for k in range(j, i + 1):
                U3[(i, j, k)] = (P[0][j - 1] @ Q[types[j - 1]] @ _chain(P, j - 1, k - 1, eye)
                                 @ Q[types[k - 1]] @ _chain(P, k - 1, i, eye))
    return U, U3


def u3(U3: dict, i: int, j: int, k: int):
    """U_ijk from the stored half (None where identically zero)."""
    return U3.get((i, min(j, k), max(j, k)))


def _tr(X, Y, Z):
    """Tr(X·Y·Zᵀ) (the trace of (4.116)/(4.117))."""
    return (X @ Y @ Z.T).trace()


def d_terms(U: dict, U3: dict, J: list, m: list, rbar: list, g4, n: int, zero=0.0):
    """D_ij (4.116), D_ijk ((4.117) with U_pjk), D_i (4.118) as nested lists (0-based)."""
    D = [[zero] * n for _ in range(n)]
    for i in range(1, n + 1):
        for j in range(i, n + 1):
            s = zero
            for p in range(j, n + 1):
                s = s + _tr(U[(p, j)], J[p - 1], U[(p, i)])
            D[i - 1][j - 1] = D[j - 1][i - 1] = s
    D3 = [[[zero] * n for _ in range(n)] for _ in range(n)]
    for i in range(1, n + 1):
        for j in range(1, n + 1):
            for k in range(j, n + 1):
                s = zero
                for p in range(max(i, j, k), n + 1):
                    X = u3(U3, p, j, k)
                    if X is not None:
                        s = s + _tr(X, J[p - 1], U[(p, i)])
                D3[i - 1][j - 1][k - 1] = D3[i - 1][k - 1][j - 1] = s
    Dg = [zero] * n
    for i in range(1, n + 1):
        s = zero
        for p in range(i, n + 1):
            s = s - m[p - 1] * (g4.T @ U[(p, i)] @ rbar[p - 1])[0, 0]
        Dg[i - 1] = s
    return D, D3, Dg


# ---------------------------------------------------------------- numbers

@dataclass
class DTerms:
    """D_ij (n, n), D_ijk (n, n, n), D_i (n,), the actuator inertias (n,) at one configuration."""

    D: np.ndarray
    D3: np.ndarray
    Dg: np.ndarray
    motor: np.ndarray

    @property
    def M(self) -> np.ndarray:
        """M(q) = [D_ij] + diag(J_act) (4.91)/(4.115)."""
        return self.D + np.diag(self.motor)

    def torque(self, dq, ddq) -> np.ndarray:
        """τ by (4.115)."""
        dq, ddq = np.asarray(dq, float), np.asarray(ddq, float)
        return self.M @ ddq + np.einsum("ijk,j,k->i", self.D3, dq, dq) + self.Dg


def numeric_u(robot: Robot, q) -> tuple[dict, dict]:
    """The numeric U_ij, U_ijk at q (n,) (base included, as the gravity is in base coordinates)."""
    _need_links(robot)
    A = robot.link_transforms(np.asarray(q, float))
    base = robot.base if robot.base is not None else np.eye(4)
    return u_matrices(A, robot.types, base, {"R": Q_ROT, "P": Q_TRANS}, np.eye(4))


def numeric_d_terms(robot: Robot, q, data: Inertial | None = None) -> DTerms:
    """All D-terms of (4.115) at the configuration q (radians / lengths)."""
    data = data or inertial(robot)
    U, U3 = numeric_u(robot, q)
    rbar = [np.append(c, 1.0)[:, None] for c in data.com]
    g4 = np.append(data.g, 0.0)[:, None]
    D, D3, Dg = d_terms(U, U3, list(data.J), list(data.m), rbar, g4, robot.n)
    return DTerms(np.array(D), np.array(D3), np.array(Dg), data.motor.copy())


# ---------------------------------------------------------------- symbols

@dataclass
class SymbolicDynamics:
    """The route-B model in sympy: A_i, U_ij, U_ijk (non-zero ones), J_p, D-terms, M, V, G and τ.

    ``q``, ``dq``, ``ddq``: the joint symbols (named as the robot's joints) and their rates."""

    q: list
    dq: list
    ddq: list
    A: list
    U: dict
    U3: dict
    J: list
    D: Any
    D3: list
    Dg: list
    motor: list
    M: Any
    V: Any
    G: Any
    tau: list
    notes: list = field(default_factory=list)


def _sym_entry(v, params: dict):
    import sympy

    from robocalc.core.symbolic import _exact_number, length_symbol

    if isinstance(v, (int, float)):
        return _exact_number(float(v))
    e = v.to_sympy()
    # robocalc's lengths are real symbols (core/symbolic.py); the same name is the same symbol here
    rep = {}
    for s in e.free_symbols:
        rep[s] = _exact_number(float(params[s.name])) if s.name in params else length_symbol(s.name)
    return sympy.nsimplify(e.xreplace(rep), rational=True) if rep or e.has(sympy.Float) else e


def simplify(e):
    """The book's form of a D-term: sums of angles folded (C12), squares cancelled."""
    from robocalc.core.symbolic_jacobian import _simplify

    return _simplify(e)


def symbolic_dynamics(robot: Robot, *, params: dict | None = None, motors: bool = True,
                      act_symbols: bool = False) -> SymbolicDynamics:
    """Route B in symbols: every U_ij, U_ijk, D_ij, D_ijk, D_i, and M, V, G, τ (4.115)–(4.118).

    ``params``: values of some names (the others stay symbols). ``act_symbols``: the actuator
    inertias as symbols I1act, I2act … (example 4.7) instead of the file's G²·J_m."""
    import sympy

    from robocalc.core.symbolic import _A, _exact_transform, _rows, joint_symbols, length_symbol
    _need_links(robot)
    params = params or {}
    n = robot.n
    qs = joint_symbols(robot)
    dq = [sympy.Symbol(f"d{s.name}", real=True) for s in qs]
    ddq = [sympy.Symbol(f"dd{s.name}", real=True) for s in qs]
    A = [_A(*row, "standard") for row in _rows(robot, params)]
    base = _exact_transform(robot.base) if robot.base is not None else sympy.eye(4)
    Q = {"R": sympy.Matrix(Q_ROT.astype(int)), "P": sympy.Matrix(Q_TRANS.astype(int))}
    U, U3 = u_matrices(A, robot.types, base, Q, sympy.eye(4))
    U = {k: v.applyfunc(simplify) for k, v in U.items()}
    U3 = {k: v.applyfunc(simplify) for k, v in U3.items()}
    J, m, rbar = [], [], []
    for link in robot.links:
        mm = _sym_entry(link.mass, params)
        c = [_sym_entry(v, params) for v in link.com]
        I6 = [_sym_entry(v, params) for v in link.inertia]
        J.append(sympy.Matrix(pseudo_inertia(mm, c, I6, link.about)).applyfunc(sympy.expand))
        m.append(mm)
        rbar.append(sympy.Matrix(c + [1]))
    g4 = sympy.Matrix([_sym_entry(v, params) for v in (robot.gravity or DEFAULT_GRAVITY)] + [0])
    D, D3, Dg = d_terms(U, U3, J, m, rbar, g4, n, zero=sympy.Integer(0))
    D = sympy.Matrix(D).applyfunc(simplify)
    D3 = [[[simplify(x) for x in row] for row in plane] for plane in D3]
    Dg = [simplify(x) for x in Dg]
    if act_symbols:
        motor = [length_symbol(f"I{i + 1}act") for i in range(n)]
    elif motors:
        motor = [simplify(_sym_entry(link.gear_ratio, params) ** 2 * _sym_entry(link.motor_inertia, params))
                 for link in robot.links]
    else:
        motor = [sympy.Integer(0)] * n
    M = D + sympy.diag(*motor)
    V = sympy.Matrix([sum((D3[i][j][k] * dq[j] * dq[k] for j in range(n) for k in range(n)), sympy.Integer(0))
                      for i in range(n)]).applyfunc(sympy.expand)
    G = sympy.Matrix(Dg)
    tau = [sympy.expand(sum((M[i, j] * ddq[j] for j in range(n)), sympy.Integer(0)) + V[i] + G[i])
           for i in range(n)]
    notes = []
    for i in range(1, n + 1):
        for j in range(1, i + 1):
            for k in range(j, i + 1):
                why = u_zero(robot.types, i, j, k)
                if why is not None and why.code == "dynamics.u_zero_prismatic" and j < k:
                    notes.append(why)
    return SymbolicDynamics(qs, dq, ddq, A, U, U3, J, D, D3, Dg, motor, M, V, G, tau, notes)
