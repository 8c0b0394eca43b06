"""Operations of §3.11: det J of a robot in symbols, the joint values of its singular families and
the rank of J there (Example 3.17, exercise 3.7a), each a call of robocalc.core.singularities."""

from __future__ import annotations

from robocalc.checker.ops.base import canonical_names, table
from robocalc.errors import InputError

OPERATIONS, op = table()


def _rows(rows):
    if rows is None:
        return None
    return [r.strip() for r in (rows.split(",") if isinstance(rows, str) else rows) if str(r).strip()]


def _canonical(expr):
    """A sympy expression as calculator text with the parser's canonical names (θ5 -> theta5)."""
    return str(canonical_names(expr))


def _analysis(robot, rows, params):
    from robocalc.core.singularities import symbolic_singularities

    return symbolic_singularities(robot, rows=_rows(rows), params=dict(params or {}))


@op("singularities.det", robot="robot", rows="any?", params="any?")
def _det(robot, rows=None, params=None):
    """det J (3.138) of the rows kept (default: the rows not identically zero), calculator text."""
    return _canonical(_analysis(robot, rows, params).det)


def _family(s, robot, joint):
    names = robot.joint_names
    if joint not in names:
        raise InputError(f"{robot.name} has joints {', '.join(names)}, not {joint!r}")
    i = names.index(joint)
    fams = [f for f in s.families if f.kind == "joint" and f.joint == i]
    if not fams:
        raise InputError(f"det J has no factor in {joint} alone")
    return fams


@op("singularities.values", robot="robot", joint="str", rows="any?", params="any?")
def _values(robot, joint, rows=None, params=None):
    """The values of ``joint`` that make det J = 0 (radians for R joints), as a list of branches."""
    import numpy as np

    s = _analysis(robot, rows, params)
    out = []
    for f in _family(s, robot, joint):
        out.extend(float(v) for v in f.values)
    return [np.array([v]) for v in sorted(set(out))]


@op("singularities.rank", robot="robot", joint="str", rows="any?", params="any?")
def _rank(robot, joint, rows=None, params=None):
    """The rank of J on the family of ``joint`` (measured at points of it)."""
    s = _analysis(robot, rows, params)
    return int(min(f.rank for f in _family(s, robot, joint)))
