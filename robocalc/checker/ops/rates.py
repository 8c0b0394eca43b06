"""Operations of §3.10 on a robot: [v; ω] = J·q̇ (3.27), q̇ = J⁻¹·[v; ω] (3.119) with rows kept
(3.134), the inverse (or pseudo-inverse) of the kept rows, the symbolic rows of J, and example
3.16's differentiated IK equations. Rates are rad/s (and length/s): the book's data for rates
are radians (exercise 3.6, example 3.13), so they are plain numbers here, not angles."""

from __future__ import annotations

from typing import Any

import numpy as np

from robocalc.checker.ops.base import canonical_names, table
from robocalc.checker.ops.robots import joint_values
from robocalc.errors import InputError

OPERATIONS, op = table()


def _rows(rows: Any) -> list[int]:
    from robocalc.core.jacobian import row_indices

    return list(range(6)) if rows is None else row_indices(rows)


def _twist(twist: np.ndarray, rows: list[int]) -> np.ndarray:
    """A twist of 6 values, or of the kept rows only (the others 0)."""
    x = np.asarray(twist, float).ravel()
    if x.size == 6:
        return x
    if x.size != len(rows):
        raise InputError(f"a twist has 6 values or one per kept row ({len(rows)}), got {x.size}")
    out = np.zeros(6)
    out[rows] = x
    return out


@op("rates.velocity", robot="robot", q="raw", qdot="vector", rows="strings?")
def _velocity(robot, q, qdot, rows=None):
    """[v; ω] = J·q̇ (3.27) in the base frame; q̇ in rad/s and length/s; ``rows`` (dx … δz) picks rows."""
    from robocalc.core.jacobian import jacobian
    from robocalc.core.joint_rates import velocity

    return velocity(jacobian(robot, joint_values(robot, q)), qdot)[_rows(rows)]


@op("rates.jacobian_inverse", robot="robot", q="raw", rows="strings?")
def _jacobian_inverse(robot, q, rows=None):
    """J⁻¹ of the kept rows (3.119), (3.134); Jᵀ(JJᵀ)⁻¹ or (JᵀJ)⁻¹Jᵀ when they are not square."""
    from robocalc.core.jacobian import jacobian
    from robocalc.core.joint_rates import joint_rates

    keep = _rows(rows)
    return joint_rates(jacobian(robot, joint_values(robot, q)), np.zeros(6), keep).inverse


@op("rates.joint_rates", robot="robot", q="raw", twist="vector", rows="strings?")
def _joint_rates(robot, q, twist, rows=None):
    """q̇ = J⁻¹·[v; ω] (3.119) with the rows kept (3.134); the twist has 6 values or the kept rows'."""
    from robocalc.core.jacobian import jacobian
    from robocalc.core.joint_rates import joint_rates

    keep = _rows(rows)
    return joint_rates(jacobian(robot, joint_values(robot, q)), _twist(twist, keep), keep).qdot


@op("rates.jacobian_symbolic", robot="robot", rows="strings?")
def _jacobian_symbolic(robot, rows=None):
    """The rows of J_v = ∂p/∂q (3.77) and J_ω = z_{i-1} (3.97), symbolic, text rows in calculator
    syntax (theta1, l1); e.g. the 2×2 J_v of a planar 2R (exercise 3.6, (3.139))."""
    import sympy

    from robocalc.core import symbolic

    if robot.base is not None:
        raise InputError(f"{robot.name}: the symbolic J here starts at the base frame (no base transform)")
    keep = _rows(rows)
    qs = symbolic.joint_symbols(robot)
    T = symbolic.symbolic_fk(robot)
    p = T[:3, 3]
    Jv = p.jacobian(qs)
    Jw = sympy.zeros(3, robot.n)
    frame = sympy.eye(4)
    for i, (j, A) in enumerate(zip(robot.joints, symbolic.symbolic_links(robot))):
        if robot.convention != "standard":
            frame = frame * A
        if j.revolute:
            Jw[:, i] = frame[:3, 2]
        if robot.convention == "standard":
            frame = frame * A
    J = Jv.col_join(Jw)
    M = sympy.Matrix([[sympy.simplify(J[r, c]) for c in range(robot.n)] for r in keep])
    return [[str(e) for e in row] for row in canonical_names(M).tolist()]


@op("rates.differential_ik_6r", robot="robot", q="raw", twist="vector")
def _differential_ik_6r(robot, q, twist):
    """Example 3.16: dθ1 … dθ6 of the 6R arm from its differentiated IK equations (3.122)–(3.132),
    with dT/dt of the twist (ṅ = ω×n, ȧ = ω×a, ṗ = v)."""
    from robocalc.core.joint_rates import differential_ik_6r, frame_rate

    if robot.ik_solver != "paul_6r":
        raise InputError(f"example 3.16's equations are for the 6R arm simple-6r, not {robot.name}")
    qv = joint_values(robot, q)
    T = robot.fk(qv)
    tab = robot.numeric_table()
    return differential_ik_6r(qv, tab[1, 2], tab[2, 2], tab[3, 2], T, frame_rate(T, np.asarray(twist, float)))
