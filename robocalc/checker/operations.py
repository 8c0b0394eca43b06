"""Named operations that compute exercise keys: each is a call of robocalc's core.

An exercise file names an operation and its arguments (``key = { op = "transform.trans",
args = { d = "$d" } }``); this registry maps the name to a function and declares the type of
each argument, so that given values (calculator text, TOML numbers or arrays) are parsed by
``robocalc.parsing`` — never evaluated. Angles are radians inside (a bare number is degrees).

Argument types: ``scalar``, ``int``, ``angle``, ``angles``, ``vector``, ``matrix``,
``matrices`` (a list of matrices), ``steps`` (a motion sequence), ``unknown_matrix``
(a matrix with ``"?"`` entries), ``str``, ``bool``, ``any`` (passed as is), ``robot``
(a shipped robot name, or a table ``{name, params, joints}`` in the robot TOML format).
A trailing ``?`` marks an optional argument.

Operations that return several branches (``list[Solution]`` in the core) return a list of
value arrays; every such operation also takes ``branch`` (one branch) and ``component``
(an index, or a list of indices, into each branch's values).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from robocalc.checker.values import Computed, _unwrap
from robocalc.checker.values import angle as _angle
from robocalc.checker.values import angles as _angles
from robocalc.checker.values import matrix as _matrix
from robocalc.checker.values import scalar as _scalar
from robocalc.checker.values import unknown_matrix as _unknown_matrix
from robocalc.checker.values import vector as _vector
from robocalc.errors import InputError


@dataclass(frozen=True)
class Operation:
    name: str
    func: Callable[..., Any]
    params: dict[str, str]          # name -> type ("?" suffix = optional)
    solutions: bool = False         # returns branches: takes branch/component
    doc: str = ""


OPS: dict[str, Operation] = {}
TYPES = {"scalar", "int", "angle", "angles", "vector", "matrix", "matrices", "steps",
         "unknown_matrix", "str", "bool", "any", "robot", "strings", "raw"}


def op(name: str, *, solutions: bool = False, **params: str):
    """Register ``func`` as operation ``name`` with typed parameters."""
    for p, t in params.items():
        if t.rstrip("?") not in TYPES:
            raise ValueError(f"operation {name}: unknown argument type {t!r} for {p}")

    def deco(func):
        OPS[name] = Operation(name, func, dict(params), solutions, (func.__doc__ or "").strip())
        return func
    return deco


# ---------------------------------------------------------------- argument parsing

@_unwrap
def _robot(v: Any):
    from robocalc import robots as core_robot

    if isinstance(v, str):
        return core_robot.load_robot(v)
    if isinstance(v, dict):
        if "joints" in v:
            return core_robot.robot_from_dict(v, source="exercise")
        base = core_robot.load_robot(str(v["name"]))
        params = {k: _scalar(x) for k, x in (v.get("params") or {}).items()}
        return base.with_params(**params) if params else base
    raise InputError(f"a robot is a name or a table, got {v!r}")


@_unwrap
def _steps(v: Any) -> list[tuple[str, np.ndarray]]:
    """Motions in time order: ``{rot = "y", angle = 90, frame = "fixed"}`` or
    ``{trans = [5, 0, 0], frame = "moving"}``; axes n, o, a imply frame = "moving"."""
    from robocalc.core import transforms

    if not isinstance(v, (list, tuple)):
        raise InputError("steps are a list of motions")
    out = []
    for st in v:
        if not isinstance(st, dict):
            raise InputError(f"a step is a table, got {st!r}")
        if "rot" in st:
            axis = str(st["rot"])
            frame = st.get("frame", "moving" if axis in "noa" else "fixed")
            M = transforms.rot(axis, _angle(st["angle"]))
        elif "trans" in st:
            frame = st.get("frame", "fixed")
            M = transforms.trans(*_vector(st["trans"]))
        else:
            raise InputError(f"a step has rot (with angle) or trans: {st!r}")
        out.append((str(frame), M))
    return out


_PARSERS: dict[str, Callable[[Any], Any]] = {
    "scalar": _scalar, "angle": _angle, "angles": _angles, "vector": _vector, "matrix": _matrix,
    "matrices": _unwrap(lambda v: [_matrix(m) for m in v]), "steps": _steps, "unknown_matrix": _unknown_matrix,
    "str": _unwrap(str), "bool": _unwrap(bool), "any": _unwrap(lambda v: v), "robot": _robot, "raw": lambda v: v,
    "int": _unwrap(lambda v: int(_scalar(v))), "strings": _unwrap(lambda v: [str(x) for x in v]),
}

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


def call(name: str, args: dict) -> Any:
    """Run operation ``name`` with ``args`` (references already resolved)."""
    problems = check_call(name, args)
    if problems:
        raise InputError("; ".join(problems))
    o = OPS[name]
    kw = {}
    for p, t in o.params.items():
        if p in args:
            v = args[p]
            kw[p] = _PARSERS[t.rstrip("?")](v)
    out = o.func(**kw)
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
    kw = {p: _PARSERS[t.rstrip("?")](args[p]) for p, t in o.params.items() if p in args}
    out = o.func(**kw)
    labels = [s.label for s in out if isinstance(s, Solution)]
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


# ================================================================ operations
# Each body is a call of the core; the docstring cites the book.

# ---------------------------------------------------------------- transforms (§2.2–2.6)

@op("transform.trans", d="vector")
def _trans(d):
    """Trans(dx, dy, dz) (2.29)."""
    from robocalc.core import transforms

    return transforms.trans(*d)


@op("transform.rot", axis="str", angle="angle")
def _rot(axis, angle):
    """Rot(axis, θ), 4x4 (2.44)–(2.46)."""
    from robocalc.core import transforms

    return transforms.rot(axis, angle)


@op("transform.rot3", axis="str", angle="angle")
def _rot3(axis, angle):
    """R(axis, θ), 3x3 (2.44)–(2.46)."""
    from robocalc.core import transforms

    return transforms.rot3(axis, angle)


@op("transform.compose", steps="steps", start="matrix?")
def _compose(steps, start=None):
    """Motions in time order: fixed pre-multiplies, moving post-multiplies (2.69), §2.5."""
    from robocalc.core import transforms

    return transforms.compose(steps, start)[0]


@op("transform.compose_reversed_rule", steps="steps", start="matrix?")
def _compose_wrong(steps, start=None):
    """The typical mistake: fixed steps post-multiplied and moving steps pre-multiplied."""
    from robocalc.core import transforms

    flipped = [("moving" if f == "fixed" else "fixed", M) for f, M in steps]
    return transforms.compose(flipped, start)[0]


@op("transform.product", matrices="matrices")
def _product(matrices):
    """M1·M2·…·Mn, left to right (2.67)."""
    from robocalc.core import dh

    return dh.chain(matrices)


@op("transform.inverse", T="matrix", force="bool?")
def _inverse(T, force=False):
    """T⁻¹ = [Rᵀ −Rᵀp; 0 1] (2.83)–(2.84); ``force`` for the book's rounded entries."""
    from robocalc.core import transforms

    return transforms.inverse_transform(T, tol=1e-3, force=force)


@op("transform.transpose", T="matrix")
def _transpose(T):
    """Mᵀ (the typical mistake for an inverse of a transform, or a transposed answer)."""
    return np.asarray(T, dtype=float).T.copy()


@op("transform.apply", T="matrix", p="vector")
def _apply(T, p):
    """T·P for a point P, returned as (x, y, z) (2.65)."""
    from robocalc.core import transforms

    return transforms.dehomogenise(transforms.apply(T, p))[:3]


@op("transform.homogeneous_vector", p="vector", w="scalar")
def _homogeneous_vector(p, w):
    """[w·p_x, w·p_y, w·p_z, w] (2.5)–(2.6), Example 2.1."""
    from robocalc.core import transforms

    M = transforms.homogeneous()
    return transforms.apply(M, p, w=w)


@op("transform.unit_direction", p="vector")
def _unit_direction(p):
    """The unit direction vector [p/|p|, 0] (2.10)–(2.13), Example 2.1."""
    from robocalc.core import transforms

    k, _ = transforms.unit_axis(p)
    return np.concatenate([k, [0.0]])


@op("frame.complete", F="unknown_matrix")
def _frame_complete(F):
    """Every right-handed completion of a frame with unknown entries (2.20), Example 2.3."""
    from robocalc.core import frames

    return [c.matrix for c in frames.complete_frame(F, tol=1e-9)]


@op("frame.complete_all", F="unknown_matrix")
def _frame_complete_all(F):
    """Every orthonormal completion, left-handed ones included (the book's (2.26) is one)."""
    from robocalc.core import frames

    return [c.matrix for c in frames.complete_frame(F, tol=1e-9, include_left_handed=True)]


@op("frame.solve_chain", lhs="any", rhs="matrices")
def _solve_chain(lhs, rhs):
    """X from A₁⋯X⋯Aₙ = B₁⋯Bₘ (2.79)/(2.94), Example 2.13; write "X" for the unknown in lhs."""
    from robocalc.core import frames

    left = [None if (isinstance(m, str) and m.strip().upper() == "X") else _matrix(m) for m in lhs]
    return frames.solve_chain(left, rhs)


@op("axis_angle.from_matrix", R="matrix", force="bool?")
def _axis_angle(R, force=False):
    """(k, θ) of a rotation (2.60)–(2.63), Example 2.6 (the branch with θ ≥ 0)."""
    from robocalc.core import axis_angle

    R = np.asarray(R)[:3, :3]
    s = axis_angle.axis_angle_from_matrix(R, tol=1e-3, force=force)[0]
    v = np.asarray(s.values, dtype=float)
    return v[:3], float(v[3])


@op("axis_angle.to_matrix", k="vector", angle="angle")
def _axis_angle_matrix(k, angle):
    """R(k, θ) (2.59)."""
    from robocalc.core import axis_angle

    return axis_angle.matrix_from_axis_angle(k, angle)


# ---------------------------------------------------------------- coordinates and pose (§2.7)

@op("coords.forward", system="str", params="raw")
def _coords_forward(system, params):
    """T_pos of a coordinate system: cartesian (2.97), cylindrical (2.99), spherical (2.103);
    ``params`` in the system's order, angles as angles (bare numbers are degrees)."""
    from robocalc.core import coordinates

    vals = _coord_params(system, params)
    return coordinates.forward(system, vals)


def _coord_params(system: str, params: Any) -> np.ndarray:
    if isinstance(params, Computed):           # already internal units (radians)
        return np.asarray(params.value, dtype=float)
    angle_idx = {"cartesian": (), "cylindrical": (1,), "spherical": (1, 2)}.get(system, ())
    if isinstance(params, str):
        params = [x for x in params.strip().strip("[]").split(",")]
    return np.array([_angle(v) if i in angle_idx else _scalar(v) for i, v in enumerate(params)])


@op("coords.unrotated", system="str", params="raw")
def _coords_unrotated(system, params):
    """T_cyl·R(a,−α) (2.100) or T_sph·R(o,−β)·R(a,−γ) (2.104)."""
    from robocalc.core import coordinates

    vals = _coord_params(system, params)
    if system == "cylindrical":
        return coordinates.cylindrical_unrotated(*vals)
    if system == "spherical":
        return coordinates.spherical_unrotated(*vals)
    return coordinates.forward(system, vals)


@op("coords.inverse", solutions=True, system="str", p="vector")
def _coords_inverse(system, p):
    """Position parameters from p: (r, α, l) Ex. 2.15, (r, β, γ) both branches Ex. 2.16."""
    from robocalc.core import coordinates

    return coordinates.inverse(system, np.asarray(p, dtype=float)[:3])


@op("coords.inverse_of", solutions=True, system="str", T="matrix")
def _coords_inverse_of(system, T):
    """Position parameters from the p column of a pose T (Ex. 2.17–2.20, exercises 2.2–2.5)."""
    from robocalc.core import coordinates

    return coordinates.inverse(system, np.asarray(T, dtype=float)[:3, 3])


@op("coords.forward_each", system="str", params="raw")
def _coords_forward_each(system, params):
    """T_pos for each parameter tuple of a list (e.g. both spherical branches)."""
    from robocalc.core import coordinates

    items = params.value if isinstance(params, Computed) else params
    return [coordinates.forward(system, _coord_params(system, Computed(v) if isinstance(params, Computed) else v))
            for v in items]


@op("pose.position", T="matrix")
def _pose_position(T):
    """The translations of a pose: the p column (2.97)/(2.124)."""
    return np.asarray(T, dtype=float)[:3, 3].copy()


# ---------------------------------------------------------------- orientation (§2.7.2)

def _rotation_part(R, force: bool) -> np.ndarray:
    from robocalc.core import transforms

    R = np.asarray(R, dtype=float)
    R = R[:3, :3] if R.shape == (4, 4) else R
    # the book's matrices are rounded to 3-4 decimals: used as printed within the one limit
    # every command applies (core.transforms.ROUNDED_ROTATION_TOL)
    tol = transforms.ROUNDED_ROTATION_TOL
    err, det = transforms.rotation_error(R)
    if err > tol or det <= 0:
        Rn, _ = transforms.check_rotation(R, tol=tol, force=force)
        return Rn
    return R


@op("euler.from_matrix", solutions=True, R="matrix", seq="str", axes="str?", force="bool?", names="strings?")
def _euler_from_matrix(R, seq, axes="moving", force=False, names=None):
    """All angle triples of R for a sequence (2.112 ZYZ, 2.120–2.122 ZXZ, 2.128 RPY, 2.138 ZXY),
    applied to the printed entries (rounded matrices within ROUNDED_ROTATION_TOL); ``names`` word
    the branch labels (e.g. φ, ϑ, η for RPY)."""
    from robocalc.core import euler

    return euler.matrix_to_angles(_rotation_part(R, force), seq, axes, names=names)


@op("euler.to_matrix", angles="angles", seq="str", axes="str?")
def _euler_to_matrix(angles, seq, axes="moving"):
    """R of an angle triple (2.110, 2.115, 2.127, 2.135)."""
    from robocalc.core import euler

    return euler.angles_to_matrix(angles, seq, axes)


@op("pose.orientation_angles", solutions=True, T="matrix", system="str", seq="str", axes="str?",
    force="bool?")
def _pose_orientation_angles(T, system, seq, axes="moving", force=False):
    """Angles of R_orient = R_posᵀ·R, T = T_pos·R_orient (§2.7.3), e.g. Ex. 2.20 (θ1 = θ1' − α).

    For every position branch, every orientation branch (position branch 1 first)."""
    from robocalc.core import coordinates, euler

    T = np.asarray(T, dtype=float)
    R = _rotation_part(T, force)
    out = []
    for s in coordinates.inverse(system, T[:3, 3]):
        Rp = coordinates.orientation_part(system, s.values)
        out.extend(euler.matrix_to_angles(Rp.T @ R, seq, axes))
    return out


# ---------------------------------------------------------------- quaternions (§2.7.2.3)

@op("quaternion.from_axis_angle", k="vector", angle="angle")
def _quat_axis_angle(k, angle):
    """q = cos(θ/2) + u·sin(θ/2) (2.182), scalar first."""
    from robocalc.core import quaternion

    return quaternion.from_axis_angle(k, angle)


@op("quaternion.rotate", q="vector", p="vector")
def _quat_rotate(q, p):
    """v' = q·v·q̄ (2.157)–(2.159), Example 2.21."""
    from robocalc.core import quaternion

    return np.asarray(quaternion.rotate(q, p), dtype=float)[:3]


@op("quaternion.conjugate", q="vector")
def _quat_conj(q):
    """q̄ (a typical mistake: the inverse rotation)."""
    from robocalc.core import quaternion

    return quaternion.conjugate(q)


# ---------------------------------------------------------------- small helpers for typical mistakes

@op("angle.add", angle="angle", delta="angle")
def _angle_add(angle, delta):
    """θ + Δ wrapped to (−180°, 180°] (e.g. the atan-instead-of-atan2 mistake, θ ± 180°)."""
    from robocalc.core.solutions import wrap_angle

    return float(wrap_angle(angle + delta))


@op("angles.add", angles="angles", delta="angles")
def _angles_add(angles, delta):
    """Each angle plus its Δ, wrapped to (−180°, 180°]."""
    from robocalc.core.solutions import wrap_angle

    return np.asarray(wrap_angle(np.asarray(angles) + np.asarray(delta)), dtype=float)



@op("symbolic.euler_matrix", seq="str", names="strings")
def _symbolic_euler(seq, names):
    """R = R1(φ)·R2(θ)·R3(ψ) about moving axes, symbolic (2.110, 2.115, 2.123, 2.135), as rows of
    text in calculator syntax. The elementary matrices are those of (2.44)–(2.46); sympy is
    imported here only."""
    import sympy

    from robocalc.core.euler import _check_seq

    seq = _check_seq(seq, "moving")
    if len(names) != 3:
        raise InputError("three angle names are needed")

    def R(axis, t):
        c, s = sympy.cos(t), sympy.sin(t)
        i = "xyz".index(axis)
        M = sympy.eye(3)
        j, k = (i + 1) % 3, (i + 2) % 3
        M[j, j], M[j, k], M[k, j], M[k, k] = c, -s, s, c
        return M

    syms = [sympy.Symbol(n, real=True) for n in names]
    M = R(seq[0], syms[0]) * R(seq[1], syms[1]) * R(seq[2], syms[2])
    return [[str(sympy.expand(M[i, k])) for k in range(3)] for i in range(3)]


# ---------------------------------------------------------------- robots: D-H, FK, IK (§2.8–2.9)

def _joint_values(robot, q: Any) -> np.ndarray:
    """Joint values: revolute entries are angles (bare numbers = degrees), prismatic are lengths."""
    if isinstance(q, Computed):
        return np.asarray(q.value, dtype=float)
    if isinstance(q, str):
        q = [x for x in q.strip().strip("[]").replace(";", ",").split(",") if x.strip()]
    if len(q) != robot.n:
        raise InputError(f"{robot.name} has {robot.n} joints, got {len(q)} value(s)")
    return np.array([_angle(v) if j.revolute else _scalar(v) for v, j in zip(q, robot.joints)])


@op("robot.fk", robot="robot", q="raw")
def _robot_fk(robot, q):
    """⁰T_n = A_1(q_1)·…·A_n(q_n) (2.190)/(2.195)."""
    return robot.fk(_joint_values(robot, q))


def _canonical_symbols(M):
    """sympy matrix -> rows of text with the parser's canonical names (θ1 -> theta1, L2 -> l2)."""
    import sympy

    from robocalc.parsing.shorthand import canonical

    subs = {}
    for s in M.free_symbols:
        c = canonical(s.name)
        if isinstance(c, str) and c != s.name:
            subs[s] = sympy.Symbol(c, real=True)
    M = M.xreplace(subs)
    return [[str(M[i, k]) for k in range(M.shape[1])] for i in range(M.shape[0])]


@op("robot.fk_symbolic", robot="robot", params="any?", upto="int?")
def _robot_fk_symbolic(robot, params=None, upto=None):
    """⁰T_n with symbolic joint variables and lengths (2.197, 2.199, 2.202, 2.204), as text rows
    in calculator syntax (theta1, d3, l2 ...). ``params`` fixes some lengths (e.g. a5 = 0)."""
    from robocalc.core import symbolic

    p = {k: _scalar(v) for k, v in (params or {}).items()}
    M = symbolic.symbolic_fk(robot, params=p, upto=upto)
    return _canonical_symbols(M)


@op("robot.link_symbolic", robot="robot", i="int", params="any?")
def _robot_link_symbolic(robot, i, params=None):
    """A_i with its joint variable as a symbol (2.189), text rows."""
    from robocalc.core import symbolic

    p = {k: _scalar(v) for k, v in (params or {}).items()}
    links = symbolic.symbolic_links(robot, params=p)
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
    p = {k: _scalar(v) for k, v in (params or {}).items()}
    M = symbolic.symbolic_fk(sub, params=p)
    if subs:
        from robocalc.parsing.shorthand import canonical

        table = {}
        for s in M.free_symbols:
            c = canonical(s.name)
            if isinstance(c, str) and c in subs:
                table[s] = sympy.nsimplify(_angle(subs[c]) / math.pi) * sympy.pi
        M = M.xreplace(table)
    if rotation:
        M = M[:3, :3]
    return _canonical_symbols(M)


@op("ik.solve", solutions=True, robot="robot", target="any", phi="angle?", min_d="scalar?")
def _ik_solve(robot, target, phi=None, min_d=None):
    """Every IK branch (§2.9), each verified by FK; ``target`` a 4x4 pose or a point.
    ``min_d`` drops branches whose prismatic joints are shorter (e.g. d3 ≥ 0)."""
    from robocalc.core import ik

    T = target if isinstance(target, np.ndarray) else _matrix(target)
    if T.ndim == 2 and T.shape[0] == 1:          # a point written as a row "[x, y]"
        T = T.ravel()
    sols = ik.solve_ik(robot, T, phi=phi, method="analytic")
    if min_d is not None:
        pris = [i for i, j in enumerate(robot.joints) if not j.revolute]
        sols = [s for s in sols if all(s.values[i] >= min_d - 1e-12 for i in pris)]
    return sols


# ---------------------------------------------------------------- chapter 1: reach of a 2-link arm

@op("workspace.reach_interval", l1="scalar", l2="scalar")
def _reach(l1, l2):
    """[|l1 − l2|, l1 + l2]: distances a 2-link arm without joint limits reaches (§1.12)."""
    return np.array([abs(l1 - l2), l1 + l2])


@op("workspace.reaches_point", l1="scalar", l2="scalar", distance="scalar")
def _reaches(l1, l2, distance):
    """Whether a point at ``distance`` from the shoulder is in the annulus (§1.12)."""
    lo, hi = _reach(l1, l2)
    return bool(lo - 1e-12 <= distance <= hi + 1e-12)


@op("workspace.highest_on_plane", l1="scalar", l2="scalar", offset="scalar", top="scalar")
def _highest_on_plane(l1, l2, offset, top):
    """Highest reachable height (relative to the shoulder) on a vertical plane ``offset`` away
    whose top edge is at height ``top``: the annulus |l1 − l2| ≤ √(offset² + y²) ≤ l1 + l2."""
    lo, hi = _reach(l1, l2)
    if offset > hi:
        raise InputError("the plane is out of reach")
    y_in = math.sqrt(max(lo * lo - offset * offset, 0.0))    # |y| ≥ y_in
    y_out = math.sqrt(hi * hi - offset * offset)             # |y| ≤ y_out
    if top >= y_in:
        return float(min(top, y_out))
    if top >= -y_in:
        return -y_in
    if top >= -y_out:
        return float(top)
    raise InputError("no point of the plane is reachable")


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
