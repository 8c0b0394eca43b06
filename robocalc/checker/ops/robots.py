"""Operations of §2.8–2.9 on a robot: the D-H table, forward kinematics (numeric and symbolic),
inverse kinematics; and the ``robot`` argument type (robot loading is :func:`read_robot`, the
module's one import of the robot loader)."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from robocalc.checker.ops.base import canonical_names, table
from robocalc.checker.values import Computed, _unwrap, angle, matrix, scalar
from robocalc.errors import InputError

OPERATIONS, op = table()


@_unwrap
def read_robot(v: Any):
    """A shipped robot by name, a table ``{name, params}`` (a shipped robot with other lengths)
    or a whole robot ``{name, params, joints}`` in the robot TOML format."""
    from robocalc import robots as core_robot

    if isinstance(v, str):
        return core_robot.load_robot(v)
    if isinstance(v, dict):
        if "joints" in v:
            return core_robot.robot_from_dict(v, source="exercise")
        base = core_robot.load_robot(str(v["name"]))
        params = {k: scalar(x) for k, x in (v.get("params") or {}).items()}
        return base.with_params(**params) if params else base
    raise InputError(f"a robot is a name or a table, got {v!r}")


ARG_TYPES = {"robot": read_robot}


def joint_values(robot, q: Any) -> np.ndarray:
    """Joint values: revolute entries are angles (bare numbers = degrees), prismatic are lengths."""
    if isinstance(q, Computed):
        return np.asarray(q.value, dtype=float)
    if isinstance(q, str):
        q = [x for x in q.strip().strip("[]").replace(";", ",").split(",") if x.strip()]
    if len(q) != robot.n:
        raise InputError(f"{robot.name} has {robot.n} joints, got {len(q)} value(s)")
    return np.array([angle(v) if j.revolute else scalar(v) for v, j in zip(q, robot.joints)])


def _lengths(params: Any) -> dict[str, float]:
    return {k: scalar(v) for k, v in (params or {}).items()}


def _canonical_symbols(M):
    """sympy matrix -> rows of text with the parser's canonical names (θ1 -> theta1, L2 -> l2)."""
    from robocalc.core.symbolic import sympy_matrix_text

    return sympy_matrix_text(canonical_names(M))


def _angle_text(rad: float) -> str:
    """An angle as exact text: 0, pi/2, -pi/2, pi, or radians when not a round fraction of π."""
    from fractions import Fraction

    fr = Fraction(math.degrees(rad) / 180).limit_denominator(360)
    if abs(float(fr) * math.pi - rad) > 1e-12:
        return repr(float(rad))
    if fr == 0:
        return "0"
    num, den = fr.numerator, fr.denominator
    head = "pi" if abs(num) == 1 else f"{abs(num)}*pi"
    return ("-" if num < 0 else "") + (head if den == 1 else f"{head}/{den}")


# ---------------------------------------------------------------- D-H table, FK (§2.8)

@op("robot.dh_table_symbolic", robot="robot")
def _dh_table(robot):
    """The D-H table rows [θ_i, d_i, a_i, α_i] (2.189), joint variables as symbols (theta1, d3),
    lengths as their names, α exact; text in calculator syntax."""
    from robocalc.parsing.shorthand import canonical

    def name(v):
        if isinstance(v, str):
            sign = "-" if v.strip().startswith("-") else ""
            c = canonical(v.strip().lstrip("+-").strip())
            return sign + (c if isinstance(c, str) else v)
        return repr(float(v)) if not float(v).is_integer() else str(int(v))

    rows = []
    for i, j in enumerate(robot.joints, 1):
        if j.revolute:
            th = f"theta{i}" + (f" + {_angle_text(j.offset)}" if j.offset else "")
            d = name(j.d)
        else:
            th = _angle_text(j.theta) if not isinstance(j.theta, str) else name(j.theta)
            d = f"d{i}" + (f" + {name(j.offset)}" if j.offset else "")
        al = _angle_text(j.alpha) if not isinstance(j.alpha, str) else name(j.alpha)
        rows.append([th, d, name(j.a), al])
    return rows


@op("robot.fk", robot="robot", q="raw")
def _robot_fk(robot, q):
    """⁰T_n = A_1(q_1)·…·A_n(q_n) (2.190)/(2.195)."""
    return robot.fk(joint_values(robot, q))


@op("robot.fk_symbolic", robot="robot", params="any?", upto="int?")
def _robot_fk_symbolic(robot, params=None, upto=None):
    """⁰T_n with symbolic joint variables and lengths (2.197, 2.199, 2.202, 2.204), as text rows
    in calculator syntax (theta1, d3, l2 ...). ``params`` fixes some lengths (e.g. a5 = 0)."""
    from robocalc.core import symbolic

    M = symbolic.symbolic_fk(robot, params=_lengths(params), upto=upto)
    return _canonical_symbols(M)


@op("robot.link_symbolic", robot="robot", i="int", params="any?")
def _robot_link_symbolic(robot, i, params=None):
    """A_i with its joint variable as a symbol (2.189), text rows."""
    from robocalc.core import symbolic

    links = symbolic.symbolic_links(robot, params=_lengths(params))
    if not 1 <= i <= len(links):
        raise InputError(f"{robot.name} has links 1..{len(links)}")
    return _canonical_symbols(links[i - 1])


@op("robot.partial_symbolic", robot="robot", first="int", last="int?", params="any?", subs="any?",
    rotation="bool?")
def _robot_partial_symbolic(robot, first, last=None, params=None, subs=None, rotation=False):
    """A_first·…·A_last, symbolic, in the book's merged form (C234 ...): e.g. A2·…·A6, the right
    side of (2.227), or the wrist ³R₆ of (2.218) with ``rotation``. ``subs`` sets joint
    variables to angles ({theta5 = 0})."""
    from dataclasses import replace

    import sympy

    from robocalc.core import symbolic

    last = last or robot.n
    if not 1 <= first <= last <= robot.n:
        raise InputError(f"{robot.name} has links 1..{robot.n}")
    sub = replace(robot, joints=[replace(j) for j in robot.joints[first - 1:last]], base=None, tool=None)
    M = symbolic.symbolic_fk(sub, params=_lengths(params))
    if subs:
        from robocalc.parsing.shorthand import canonical

        angles = {}
        for s in M.free_symbols:
            c = canonical(s.name)
            if isinstance(c, str) and c in subs:
                angles[s] = sympy.nsimplify(angle(subs[c]) / math.pi) * sympy.pi
        M = M.xreplace(angles)
    if rotation:
        M = M[:3, :3]
    return _canonical_symbols(M)


# ---------------------------------------------------------------- IK (§2.9)

@op("ik.solve", solutions=True, robot="robot", target="any", phi="angle?", min_d="scalar?")
def _ik_solve(robot, target, phi=None, min_d=None):
    """Every IK branch (§2.9), each verified by FK; ``target`` a 4x4 pose or a point.
    ``min_d`` drops branches whose prismatic joints are shorter (e.g. d3 ≥ 0)."""
    from robocalc.core import ik

    T = target if isinstance(target, np.ndarray) else matrix(target)
    if T.ndim == 2 and T.shape[0] == 1:          # a point written as a row "[x, y]"
        T = T.ravel()
    # the bank's labels are the core's labels in English (tests/checker/test_bank.py compares them)
    sols = [replace(s, label=str(s.label)) for s in ik.solve_ik(robot, T, phi=phi, method="analytic")]
    if min_d is not None:
        pris = [i for i, j in enumerate(robot.joints) if not j.revolute]
        sols = [s for s in sols if all(s.values[i] >= min_d - 1e-12 for i in pris)]
    return sols
