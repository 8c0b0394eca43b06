"""Reading robots: robot TOML files, the book's shipped arms, inline D-H tables -> core Robot.

The model itself (radians only, no I/O) is :mod:`robocalc.core.robot`; this module turns what
people write (degrees, calculator text, files) into it.

Robot TOML (angles in degrees, lengths in any one unit)::

    name = "stanford"
    title = "Stanford arm"
    example = "2.25, 2.28"
    convention = "standard"          # or "modified" (Craig)
    ik = "stanford"                  # analytic solver name, optional
    [params]                         # default values of the symbolic lengths (a named α: degrees)
    d2 = 0.2
    joints = [                       # one row per joint: θ, d, a, α; R varies θ, P varies d
      { type = "R", d = 0, a = 0, alpha = -90 },
      { type = "R", d = "d2", a = 0, alpha = 90 },
      { type = "P", theta = 0, a = 0, alpha = 0, limits = [0, 1] },
      ...
    ]

Optional per joint: ``offset`` (θ = q + offset for R, degrees; d = q + offset for P), ``name``,
``limits`` ([lo, hi], degrees for R). Optional ``base``/``tool``: a 4x4 list of rows, or a
list of elementary motions ``[["rotz", 90], ["trans", 0, 0, 0.1]]`` (post-multiplied).
A number written as text (``"pi/2"``, ``"sqrt(3)/2"``) goes through the safe parser.

Dynamics (§4.4, optional; every field may be left out, a file without them is a kinematic model)::

    gravity = [0, 0, -9.81]          # g in base coordinates (default [0, 0, -9.81]); (4.110)
    [[links]]                        # one table per joint, in order, in link frame i (the frame
    mass = 17.4                      #   at the link's distal end, Paul's convention)
    com = [-0.3638, 0.006, 0.2275]   # r̄_i, the centre of mass in frame i
    inertia = [0.13, 0.524, 0.539, 0, 0, 0]   # [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], or a 3x3 list
    about = "centroid"               # the tensor about the CoM (products −∫xy dm, roboticstoolbox);
                                     # "frame": the book's (4.87) moments about the frame axes,
                                     # products ∫xy dm without a minus sign
    motor_inertia = 200e-6           # J_m of the actuator (default 0)
    gear_ratio = 107.815             # G: the actuator adds G²·J_m·q̈_i to τ_i (4.115), default 1

An inertial entry (and a gravity component) may be an expression of names, ``"m1"``,
``"-l1/2"``, ``"m1*l1^2/12"``, read by the safe parser; the names get values in ``[params]`` or
``--param`` and stay symbols in ``robocalc dynamics --symbolic``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from robocalc.core.dh import SNAP
from robocalc.core.notes import note
from robocalc.core.robot import _SYMBOL, MAX_JOINTS, Joint, LinkInertia, Robot, Value, _is_var
from robocalc.core.transforms import rot
from robocalc.errors import InputError, LimitError

DATA_DIR = Path(__file__).resolve().parent / "data" / "robots"

MAX_TOML_BYTES = 64_000

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


# ------------------------------------------------------------ TOML

def _elementary(ops: list, what: str) -> np.ndarray:
    """Post-multiplied elementary motions: ["rotx"|"roty"|"rotz", deg] or ["trans", x, y, z]."""
    T = np.eye(4)
    for op in ops:
        if not isinstance(op, list) or not op or not isinstance(op[0], str):
            raise InputError(note("robots.motion_form", what=what))
        kind = op[0].strip().lower()
        if kind in ("rotx", "roty", "rotz") and len(op) == 2:
            M = rot(kind[3], _angle(op[1], f"{what} {kind}"))
            M[np.abs(M) < SNAP] = 0.0     # a base/tool of quarter turns stays exact (cos 90° = 6e-17)
        elif kind == "trans" and len(op) == 4:
            M = np.eye(4)
            M[:3, 3] = [_num(x, f"{what} {kind}") for x in op[1:]]
        else:
            for x in op[1:]:          # a bad number is named before the motion
                _num(x, f"{what} {kind}")
            raise InputError(note("robots.unknown_motion", what=what, op=op))
        T = T @ M
    return T


def _num(x: Any, what: str) -> float:
    """A number from (possibly untrusted) TOML: numbers as they are, text via the safe parser."""
    if isinstance(x, bool):
        raise InputError(note("robots.not_a_number", what=what, value=x))
    if isinstance(x, (int, float)):
        v = float(x)
        if not math.isfinite(v):
            raise InputError(note("robots.not_finite", what=what))
        return v
    if isinstance(x, str):
        from robocalc import parsing

        return float(parsing.parse_scalar(x))
    raise InputError(note("robots.not_a_number_type", what=what, type=type(x).__name__))


def _angle(x: Any, what: str) -> float:
    """An angle from TOML in radians: a number is degrees; text as the calculator reads it
    (``"90"``, ``"pi/2"``, ``"90deg"``), straight to radians."""
    if isinstance(x, str):
        from robocalc import parsing

        return float(parsing.parse_angle(x))
    return math.radians(_num(x, what))


def _length(x: Any, what: str) -> Value:
    if isinstance(x, str) and _SYMBOL.match(x):
        sign, name = _SYMBOL.match(x).groups()
        return ("-" if sign == "-" else "") + name
    return _num(x, what)


def _angle_rad(x: Any, what: str) -> Value:
    """Angles are degrees in files; a symbol name is kept (it must get a value in params)."""
    if isinstance(x, str) and _SYMBOL.match(x):
        sign, name = _SYMBOL.match(x).groups()
        return ("-" if sign == "-" else "") + name
    return _angle(x, what)


_JOINT_KEYS = {"type", "theta", "d", "a", "alpha", "offset", "name", "limits"}
_LINK_KEYS = {"mass", "com", "inertia", "about", "motor_inertia", "gear_ratio"}


class Expression:
    """An inertial entry with names (``m1*l1^2/12``): the safe parser's AST, evaluated with the
    robot's params or turned into sympy; what the core's ``Expr`` asks for."""

    __slots__ = ("node", "text", "symbols")

    def __init__(self, node, text: str):
        from robocalc import parsing

        self.node = node
        self.text = text
        self.symbols = frozenset(parsing.free_symbols(node))

    def value(self, env: dict) -> float:
        from robocalc import parsing

        return float(parsing.evaluate(self.node, env))

    def to_sympy(self):
        from robocalc import parsing

        return parsing.to_sympy(self.node)

    def __repr__(self) -> str:
        return f"Expression({self.text!r})"


def _expr(x: Any, what) -> Any:
    """An inertial entry: a number, or text read by the safe parser (a number, or an expression
    of names kept as its AST)."""
    if isinstance(x, str):
        from robocalc import parsing

        node = parsing.parse_expression(x)
        if not parsing.free_symbols(node):
            return _num(float(parsing.evaluate(node)), what)
        return Expression(node, x)
    return _num(x, what)


def _triple(x: Any, what) -> tuple:
    if not isinstance(x, list) or len(x) != 3:
        raise InputError(note("robots.vector3", what=what))
    return tuple(_expr(v, what) for v in x)


def _inertia6(x: Any, what) -> tuple:
    """[Ixx, Iyy, Izz, Ixy, Iyz, Ixz], or a symmetric 3x3 list of rows."""
    if isinstance(x, list) and len(x) == 3 and all(isinstance(r, list) and len(r) == 3 for r in x):
        m = [[_expr(v, what) for v in r] for r in x]
        for a, b in ((0, 1), (1, 2), (0, 2)):
            if isinstance(m[a][b], float) and isinstance(m[b][a], float) and abs(m[a][b] - m[b][a]) > 1e-12:
                raise InputError(note("robots.inertia_symmetric", what=what))
        return (m[0][0], m[1][1], m[2][2], m[0][1], m[1][2], m[0][2])
    if not isinstance(x, list) or len(x) != 6:
        raise InputError(note("robots.inertia_form", what=what))
    return tuple(_expr(v, what) for v in x)


def _links(data: dict, n: int) -> list | None:
    rows = data.get("links")
    if rows is None:
        return None
    if not isinstance(rows, list) or len(rows) != n:
        raise InputError(note("robots.links_count", n=n, got=len(rows) if isinstance(rows, list) else 0))
    out = []
    for i, row in enumerate(rows, 1):
        if not isinstance(row, dict):
            raise InputError(note("robots.link_form", i=i))
        extra = set(row) - _LINK_KEYS
        if extra:
            raise InputError(note("robots.link_unknown_keys", i=i, keys=", ".join(sorted(extra))))

        def w(entry: str):
            return note("robots.link_entry", i=i, entry=entry)

        about = str(row.get("about", "centroid")).strip().lower()
        if about not in ("centroid", "frame"):
            raise InputError(note("robots.link_about", i=i, about=about))
        link = LinkInertia(mass=_expr(row.get("mass", 0), w("mass")),
                           com=_triple(row.get("com", [0, 0, 0]), w("com")),
                           inertia=_inertia6(row.get("inertia", [0, 0, 0, 0, 0, 0]), w("inertia")),
                           about=about,
                           motor_inertia=_expr(row.get("motor_inertia", 0), w("motor_inertia")),
                           gear_ratio=_expr(row.get("gear_ratio", 1), w("gear_ratio")))
        if isinstance(link.mass, float) and link.mass < 0:
            raise InputError(note("robots.link_negative", i=i, entry="mass"))
        if isinstance(link.motor_inertia, float) and link.motor_inertia < 0:
            raise InputError(note("robots.link_negative", i=i, entry="motor_inertia"))
        if about == "centroid" and all(isinstance(v, float) for v in link.inertia):
            xx, yy, zz, xy, yz, xz = link.inertia
            ev = np.linalg.eigvalsh(np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]))
            # a principal moment is never negative (the triangle inequality is not asked: published
            # models keep only the moment that matters, e.g. the Puma's link 1)
            if ev[0] < -1e-12:
                raise InputError(note("robots.link_inertia_physical", i=i))
        out.append(link)
    return out


def _gravity(data: dict):
    g = data.get("gravity")
    if g is None:
        return None
    return _triple(g, "gravity")


def robot_from_dict(data: dict, *, source: str = "") -> Robot:
    """Build a Robot from parsed TOML (see the module docstring for the keys)."""
    if not isinstance(data, dict):
        raise InputError(note("robots.not_table"))
    rows = data.get("joints")
    if not isinstance(rows, list) or not rows:
        raise InputError(note("robots.joints_list", source=source) if source else note("robots.joints_list_robot"))
    if len(rows) > MAX_JOINTS:
        raise LimitError(note("robot.max_joints", n=MAX_JOINTS))
    joints = []
    for i, row in enumerate(rows, 1):
        if not isinstance(row, dict):
            raise InputError(note("robots.joint_form", i=i))
        extra = set(row) - _JOINT_KEYS
        if extra:
            raise InputError(note("robots.unknown_keys", i=i, keys=", ".join(sorted(extra))))
        jt = str(row.get("type", "R")).upper()
        if jt not in ("R", "P"):
            raise InputError(note("robots.joint_type", i=i))

        def w(entry: str):
            return note("robot.entry", i=i, entry=entry)

        offset_raw = row.get("offset", 0)
        offset = _angle(offset_raw, w("offset")) if jt == "R" else _num(offset_raw, w("offset"))
        limits = row.get("limits")
        if limits is not None:
            if not isinstance(limits, list) or len(limits) != 2:
                raise InputError(note("robots.limits_form", i=i))
            lo, hi = ((_angle if jt == "R" else _num)(v, w("limits")) for v in limits)
            if lo > hi:
                raise InputError(note("robots.limits_order", i=i))
            limits = (lo, hi)
        if jt == "R":
            if "theta" in row and not _is_var(str(row["theta"])) and row["theta"] not in (0, 0.0):
                raise InputError(note("robots.revolute_theta", i=i))
            theta: Value = 0.0
            d = _length(row.get("d", 0), w("d"))
        else:
            theta = _angle_rad(row.get("theta", 0), w("θ"))
            if "d" in row and not _is_var(str(row["d"])) and row["d"] not in (0, 0.0):
                raise InputError(note("robots.prismatic_d", i=i))
            d = 0.0
        joints.append(Joint(jt, theta, d, _length(row.get("a", 0), w("a")),
                            _angle_rad(row.get("alpha", 0), w("α")), offset,
                            str(row.get("name", "")), limits))
    params_raw = data.get("params", {}) or {}
    if not isinstance(params_raw, dict):
        raise InputError(note("robots.params_table"))
    # a named angle (an α, a prismatic joint's θ) is degrees in the file, radians in the Robot
    angles = {j.alpha for j in joints} | {j.theta for j in joints if not j.revolute}
    angles = {_SYMBOL.match(v).group(2) for v in angles if isinstance(v, str)}
    params = {}
    for k, v in params_raw.items():
        if not _IDENT.match(k):
            raise InputError(note("robots.param_name", name=k))
        params[k] = _angle(v, f"params.{k}") if k in angles else _num(v, f"params.{k}")

    def frame(key: str):
        v = data.get(key)
        if v is None:
            return None
        if isinstance(v, list) and len(v) == 4 and all(isinstance(r, list) and len(r) == 4
                                                       and not isinstance(r[0], str) for r in v):
            return np.array([[_num(x, key) for x in r] for r in v])
        if isinstance(v, list):
            return _elementary(v, key)
        raise InputError(note("robots.frame_form", key=key))

    name = str(data.get("name") or (Path(source).stem if source else "robot"))
    return Robot(
        name=name,
        joints=joints,
        convention=str(data.get("convention", "standard")),
        base=frame("base"),
        tool=frame("tool"),
        ik_solver=(str(data["ik"]) if data.get("ik") else None),
        description=str(data.get("description", "")),
        params=params,
        title=str(data.get("title", "")),
        example=str(data.get("example", "")),
        aliases=[str(a) for a in data.get("aliases", []) or []],
        notes=[str(a) for a in data.get("notes", []) or []],
        source=source,
        links=_links(data, len(joints)),
        gravity=_gravity(data),
    )


def _read_toml(path: Path) -> dict:
    import tomllib

    try:
        size = path.stat().st_size
    except OSError as e:
        raise InputError(note("robots.cannot_read", path=str(path), reason=e.strerror)) from None
    if size > MAX_TOML_BYTES:
        raise LimitError(note("robots.too_large", path=str(path), n=MAX_TOML_BYTES))
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise InputError(note("robots.not_toml", path=str(path), reason=str(e))) from None
    except OSError as e:
        raise InputError(note("robots.cannot_read", path=str(path), reason=e.strerror)) from None


def _norm(name: str) -> str:
    return name.strip().lower().replace("_", "-").replace(" ", "-")


def list_robots() -> list[str]:
    """Names of the shipped robots (robocalc/data/robots/*.toml)."""
    return sorted(p.stem for p in DATA_DIR.glob("*.toml"))


def _aliases() -> dict[str, str]:
    out = {}
    for p in DATA_DIR.glob("*.toml"):
        try:
            data = _read_toml(p)
        except InputError:  # pragma: no cover - shipped data is tested
            continue
        for a in data.get("aliases", []) or []:
            out[_norm(str(a))] = p.stem
    return out


def _is_file(path: Path) -> bool:
    """``path.is_file()``, False for a name the system refuses (over 255 bytes: ENAMETOOLONG)."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


def _shown(name: str, limit: int = 60) -> str:
    return name if len(name) <= limit else name[:limit] + "…"


def load_robot(name_or_path: str) -> Robot:
    """A shipped robot by name (or alias, e.g. ``example-2.25``) or a robot TOML file path."""
    text = str(name_or_path).strip()
    if not text:
        raise InputError(note("robots.none_given"))
    key = _norm(text)
    shipped = DATA_DIR / f"{key}.toml"
    if "/" not in text and not text.endswith(".toml"):
        if _is_file(shipped):
            return robot_from_dict(_read_toml(shipped), source=shipped.name)
        alias = _aliases().get(key)
        if alias:
            p = DATA_DIR / f"{alias}.toml"
            return robot_from_dict(_read_toml(p), source=p.name)
    path = Path(text).expanduser()
    if _is_file(path):
        return robot_from_dict(_read_toml(path), source=str(path))
    raise InputError(note("robots.unknown", name=_shown(text), names=", ".join(list_robots())))


# ------------------------------------------------------------ inline tables

_VAR = re.compile(r"^(?:q\d*|θ\d*|theta\d*|d\d*)?\*$|^q\d*$", re.IGNORECASE)
_VAR_OFFSET = re.compile(r"^(q\d*|[^\s+\-*]*\*)\s*([+-].+)$", re.IGNORECASE)


def _split_var(tok: str) -> tuple[bool, str | None]:
    """Is ``tok`` the joint variable (``q``, ``q2``, ``θ1*``, ``d3*``), and its offset text."""
    t = tok.strip()
    if _VAR.match(t):
        return True, None
    m = _VAR_OFFSET.match(t)
    if m and (m.group(1).lower().startswith("q") or m.group(1).endswith("*")):
        return True, m.group(2)
    return False, None


def robot_from_table(text: str, *, rad: bool = False, convention: str = "standard",
                     name: str = "dh") -> Robot:
    """A Robot from an inline D-H table: rows ``θ d a α`` separated by ``;`` (or new lines).

    The joint variable is written ``q`` (or ``q1``, or the book's ``θ1*`` / ``d3*``), optionally
    with an offset ``q+90``. Its column makes the joint R (θ) or P (d). Other entries: numbers
    (angles in degrees unless ``rad`` or a unit: ``pi/2``, ``0.5rad``), or length names
    (``l2``, ``-d4``) that then need values. Example: ``"q 0 0 -90; q d2 0 90; 0 q 0 0"``.
    """
    from robocalc import parsing

    if len(text) > 10_000:
        raise LimitError(note("robots.dh_too_long"))
    rows = [r for r in re.split(r"[;\n]", text) if r.strip()]
    if not rows:
        raise InputError(note("robots.dh_empty"))
    if len(rows) > MAX_JOINTS:
        raise LimitError(note("robot.max_joints", n=MAX_JOINTS))
    joints = []
    for i, row in enumerate(rows, 1):
        toks = [t for t in re.split(r"[,\s]+", row.strip().strip("[]")) if t]
        if len(toks) != 4:
            raise InputError(note("robots.dh_row_entries", i=i, row=row.strip(), got=len(toks)))
        var = [_split_var(t) for t in toks]
        which = [k for k, (is_var, _) in enumerate(var) if is_var]
        if len(which) != 1 or which[0] not in (0, 1):
            raise InputError(note("robots.dh_row_variable", i=i, row=row.strip()))
        k = which[0]
        off_text = var[k][1]

        def angle(t: str, what: str) -> Value:
            if _SYMBOL.match(t) and not _is_number_word(t):
                sign, nm = _SYMBOL.match(t).groups()
                return ("-" if sign == "-" else "") + nm
            return float(parsing.parse_angle(t, rad=rad))

        def length(t: str, what: str) -> Value:
            if _SYMBOL.match(t) and not _is_number_word(t):
                sign, nm = _SYMBOL.match(t).groups()
                return ("-" if sign == "-" else "") + nm
            return float(parsing.parse_scalar(t))

        a = length(toks[2], "a")
        alpha = angle(toks[3], "α")
        if k == 0:
            offset = float(parsing.parse_angle(off_text, rad=rad)) if off_text else 0.0
            joints.append(Joint("R", 0.0, length(toks[1], "d"), a, alpha, offset))
        else:
            offset = float(parsing.parse_scalar(off_text)) if off_text else 0.0
            th = angle(toks[0], "θ")
            if isinstance(th, str):
                raise InputError(note("robots.dh_prismatic_theta", i=i))
            joints.append(Joint("P", th, 0.0, a, alpha, offset))
    return Robot(name=name, joints=joints, convention=convention, description="inline D-H table")


def _is_number_word(t: str) -> bool:
    """Words the parser reads as numbers, not length names."""
    return t.strip().lstrip("+-").lower() in ("pi", "π", "inf", "nan", "e", "tau")
