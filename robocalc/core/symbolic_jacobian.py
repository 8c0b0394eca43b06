"""The symbolic base-frame Jacobian J0 of a D-H arm (§3.7), in the book's notation (C1, S12).

J_v,i = ∂p/∂q_i (3.77) of the symbolic 0T_n (the block form of core/symbolic.py, so the sums of
parallel joints are already C12, S234), J_ω,i = ρ_i z_{i-1} (3.97), the third column of 0T_{i-1}
(modified D-H: of 0T_i). sympy is imported inside the functions.
"""

from __future__ import annotations

from robocalc.core.robot import Robot


def _simplify(e):
    import sympy

    from robocalc.core.symbolic import _tidy

    from sympy.simplify.fu import TR5

    if not e.has(sympy.sin, sympy.cos):
        return sympy.expand(e)
    # S² → 1 − C² first, so that C1² + S1² (from products of rotations) cancels
    e = sympy.expand(TR5(sympy.expand(e)))
    return _tidy(e)


def symbolic_jacobian(robot: Robot, *, params: dict | None = None):
    """The 6×n J0 as a sympy Matrix, rows [dx dy dz δx δy δz], joint symbols as
    :func:`robocalc.core.symbolic.joint_symbols` (base and tool included)."""
    import sympy

    from robocalc.core.symbolic import joint_symbols, symbolic_fk

    qs = joint_symbols(robot)
    T = symbolic_fk(robot, params=params)
    p = T[:3, 3]
    J = sympy.zeros(6, robot.n)
    std = robot.convention == "standard"
    for i, j in enumerate(robot.joints):
        k = i if std else i + 1            # z_{i-1} (standard) or z_i (modified), 1-based i
        if k == 0:
            z = sympy.Matrix([0, 0, 1]) if robot.base is None else \
                sympy.Matrix(robot.base[:3, 2].tolist()).applyfunc(lambda x: sympy.nsimplify(x, rational=True))
        else:
            Tk = symbolic_fk(robot, params=params, upto=k)
            if robot.tool is not None and k == robot.n:
                from robocalc.core.symbolic import _exact_transform

                Tk = Tk * _exact_transform(robot.tool).inv()
            z = Tk[:3, 2]
        for r in range(3):
            J[r, i] = _simplify(sympy.diff(p[r], qs[i]))
            J[3 + r, i] = _simplify(z[r]) if j.revolute else sympy.Integer(0)
    return J


def symbolic_jacobian_tool(robot: Robot, *, params: dict | None = None):
    """Paul's ᵀⁿJ (3.106)–(3.110) in symbols: column i from the n, o, a, p of ^{i-1}T_n (modified D-H:
    ^iT_n), each built as the sub-chain's symbolic FK (so it reads C4C5C6 − S4S6 as (2.202)), with
    the (3.108) sign corrected: [−n_x p_y + n_y p_x, −o_x p_y + o_y p_x, −a_x p_y + a_y p_x, n_z, o_z, a_z];
    prismatic [n_z, o_z, a_z, 0, 0, 0] (3.109)."""
    from dataclasses import replace

    import sympy

    from robocalc.core.symbolic import _exact_transform, symbolic_fk

    J = sympy.zeros(6, robot.n)
    std = robot.convention == "standard"
    for i, j in enumerate(robot.joints):
        rest = robot.joints[i:] if std else robot.joints[i + 1:]
        if rest:
            sub = replace(robot, joints=list(rest), base=None)
            T = symbolic_fk(sub, params=params)
        else:
            T = sympy.eye(4) if robot.tool is None else _exact_transform(robot.tool)
        n, o, a, p = (T[:3, k] for k in range(4))
        if j.revolute:
            col = [-n[0] * p[1] + n[1] * p[0], -o[0] * p[1] + o[1] * p[0], -a[0] * p[1] + a[1] * p[0],
                   n[2], o[2], a[2]]
        else:
            col = [n[2], o[2], a[2], 0, 0, 0]
        for r in range(6):
            J[r, i] = _simplify(sympy.Integer(col[r]) if isinstance(col[r], int) else col[r])
    return J


#: a full symbolic det is expanded only up to this size (a 6×6 trigonometric det takes minutes)
MAX_FULL_DET = 4


def symbolic_det(J):
    """det J of a square symbolic J, simplified (Example 3.17: l1 l2 S2; exercise 3.7a: −S5).

    A 6×6 J that is block triangular in 3×3 blocks (a zero [J_v of the wrist] or [J_ω of the
    P joints] block) is det J11·det J22; any other J larger than :data:`MAX_FULL_DET` gives None.
    """
    import sympy

    n = J.shape[0]
    if J.shape[1] != n:
        return None

    def one(M):
        from robocalc.core.singularities import _joints_in, _poly_det

        # sin, cos as polynomial variables reduced modulo S² + C² = 1: the Stanford wrist in 0.04 s
        # instead of trigsimp's 0.8 s; kept when its factors hold one joint each (else trigsimp,
        # which factorises the Puma's shoulder term)
        d = _poly_det(M)
        if all(len(_joints_in(a)) <= 1 for a in sympy.Mul.make_args(d)):
            return d
        return sympy.factor(sympy.trigsimp(sympy.expand(M.det(method="berkowitz"))))

    if n == 6 and (J[:3, 3:].is_zero_matrix or J[3:, :3].is_zero_matrix):
        return sympy.factor(one(J[:3, :3]) * one(J[3:, 3:]))
    if n > MAX_FULL_DET:
        return None
    return one(J)


__all__ = ["symbolic_jacobian", "symbolic_jacobian_tool", "symbolic_det", "MAX_FULL_DET"]
