"""Named operations that compute exercise keys: each is a call of robocalc's core.

An exercise file names an operation and its arguments (``key = { op = "transform.trans",
args = { d = "$d" } }``); the table :data:`OPS` maps the name to a function and declares the type
of each argument, so that given values (calculator text, TOML numbers or arrays) are parsed by
``robocalc.parsing`` — never evaluated. Angles are radians inside (a bare number is degrees).

One module per topic declares its operations (``OPERATIONS, op = table()``, then
``@op("name", arg="type")``) and, where it needs one, its own argument types (``ARG_TYPES``):
:mod:`.transforms` (points, Trans/Rot, motion sequences, products, inverses, frames),
:mod:`.orientation` (axis-angle, Euler/RPY angles, quaternions, angle sums),
:mod:`.coordinates` (position parameters, pose position), :mod:`.robots` (D-H, FK, IK,
symbolic FK; the ``robot`` argument type), :mod:`.workspace` (chapter 1: reach of a 2-link arm),
:mod:`.differential` (§3.3–3.5: Δ, dT, ᵀΔ and their inverse problems), :mod:`.jacobian` (§3.2,
§3.7: Jacobian of a mapping, J of a robot, E_R, D = J·D_q),
:mod:`.frame_motion` (§3.9: D = J·D_q → Δ → dT → T_new),
:mod:`.rates` (§3.10: velocities, joint rates, the inverse Jacobian, example 3.16),
:mod:`.singularities` (§3.11: det J, its families, the rank there),
:mod:`.statics` (§4.5–4.6: τ = JᵀF, the wrench torques hold, a wrench in another frame),
:mod:`.dynamics` (§4.4: U_ij, U_ijk, the Uicker–Paul D-terms and τ, examples 4.5–4.7),
:mod:`.lagrange` (§4.2–4.5: τ, M, G from energies or links, μ₁/μ₂, k_c1),
:mod:`.joint_trajectory` (§5.5: polynomials from boundary conditions, cubic, quintic; exercises 5.1–5.8).
:mod:`.cartesian_path` (§5.6: the points of a line, IK along it, a joint-space cubic's deviation).
:mod:`.lspb` (§5.4, §5.5.5: LSPB values and segment formulas, synchronised joint timings).
Adding an operation is adding a function to one of them; a new topic is one more name in
:data:`MODULES`.

Argument types: ``scalar``, ``int``, ``angle``, ``angles``, ``vector``, ``matrix``,
``matrices`` (a list of matrices), ``steps`` (a motion sequence), ``unknown_matrix``
(a matrix with ``"?"`` entries), ``str``, ``strings``, ``bool``, ``any`` (passed as is),
``raw`` (not even unwrapped: the operation reads it), ``robot`` (a shipped robot name, or a table
``{name, params, joints}`` in the robot TOML format). A trailing ``?`` marks an optional argument.

Operations that return several branches (``list[Solution]`` in the core) return a list of
value arrays; every such operation also takes ``branch`` (one branch) and ``component``
(an index, or a list of indices, into each branch's values).
"""

from __future__ import annotations

from importlib import import_module
from typing import Any, Callable

import numpy as np

from robocalc.checker.ops.base import ARG_TYPES, Operation
from robocalc.errors import InputError

#: the topic modules, in the order of :data:`OPS`
MODULES = ("transforms", "coordinates", "orientation", "robots", "workspace", "differential", "jacobian",
           "frame_motion", "rates", "singularities", "statics", "dynamics", "lagrange",
           "joint_trajectory", "piecewise", "lspb", "cartesian_path")


def join(modules) -> tuple[dict[str, Operation], dict[str, Callable[[Any], Any]]]:
    """The one table of operations and of argument parsers from the topic modules' ``OPERATIONS``
    and ``ARG_TYPES``; a name declared twice, or an argument of an unknown type, is a ValueError."""
    modules = list(modules)
    parsers: dict[str, Callable[[Any], Any]] = dict(ARG_TYPES)
    for mod in modules:
        for t, parse in getattr(mod, "ARG_TYPES", {}).items():
            if t in parsers:
                raise ValueError(f"{mod.__name__}: argument type {t!r} is declared twice")
            parsers[t] = parse
    table: dict[str, Operation] = {}
    for mod in modules:
        for name, o in mod.OPERATIONS.items():
            if name in table:
                raise ValueError(f"{mod.__name__}: operation {name!r} is declared twice")
            for p, t in o.params.items():
                if t.rstrip("?") not in parsers:
                    raise ValueError(f"operation {name}: unknown argument type {t!r} for {p}")
            table[name] = o
    return table, parsers


OPS, _PARSERS = join(import_module(f"{__name__}.{m}") for m in MODULES)

#: the argument types operations may declare
TYPES = frozenset(_PARSERS)

_SOLUTION_ARGS = {"branch": "int?", "component": "any?"}


def check_call(name: str, args: dict) -> list[str]:
    """Problems with a call (unknown operation, unknown or missing arguments) without running it."""
    o = OPS.get(name)
    if o is None:
        return [f"unknown operation {name!r}"]
    if not isinstance(args, dict):
        return [f"{name}: args must be a table"]
    params = dict(o.params)
    if o.solutions:
        params.update(_SOLUTION_ARGS)
    problems = [f"{name}: unknown argument {a!r}" for a in args if a not in params]
    problems += [f"{name}: missing argument {p!r}" for p, t in params.items()
                 if not t.endswith("?") and p not in args]
    return problems


def _arguments(o: Operation, args: dict) -> dict[str, Any]:
    return {p: _PARSERS[t.rstrip("?")](args[p]) for p, t in o.params.items() if p in args}


def call(name: str, args: dict) -> Any:
    """Run operation ``name`` with ``args`` (references already resolved)."""
    problems = check_call(name, args)
    if problems:
        raise InputError("; ".join(problems))
    o = OPS[name]
    out = o.func(**_arguments(o, args))
    if o.solutions:
        return _select(out, args.get("branch"), args.get("component"))
    return out


def branch_labels(name: str, args: dict) -> list[str] | None:
    """The core's labels of the branches an operation returns, in key order (None if it returns
    no labelled branches); used to check that an exercise's ``labels`` follow the core."""
    from robocalc.core.solutions import Solution

    o = OPS[name]
    if not o.solutions:
        return None
    out = o.func(**_arguments(o, args))
    labels = [str(s.label) for s in out if isinstance(s, Solution)]   # English, as the bank writes them
    if args.get("branch") is not None:
        return [labels[int(args["branch"])]]
    return labels or None


def _values(out: Any) -> list[np.ndarray]:
    from robocalc.core.solutions import Solution

    return [np.asarray(s.values, dtype=float) if isinstance(s, Solution) else np.asarray(s, dtype=float)
            for s in out]


def _select(out: Any, branch: int | None, component: Any) -> Any:
    vals = _values(out)
    if component is not None:
        if isinstance(component, list):
            vals = [v[[int(c) for c in component]] for v in vals]
        else:
            vals = [float(v[int(component)]) for v in vals]
    if branch is not None:
        if not 0 <= int(branch) < len(vals):
            raise InputError(f"branch {branch} does not exist ({len(vals)} branch(es))")
        return vals[int(branch)]
    return vals


__all__ = ["OPS", "TYPES", "MODULES", "Operation", "call", "check_call", "branch_labels", "join"]
