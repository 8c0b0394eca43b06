"""Robot arms described by D-H tables: the model (joints, convention, base/tool, FK).

A :class:`Robot` is a list of :class:`Joint` rows (θ, d, a, α) in one convention, optional
constant ``base``/``tool`` transforms, and values for symbolic lengths (``a2 = "l2"``).
``fk(q) = base·A_1(q_1)·…·A_n(q_n)·tool`` (2.190)/(2.195).

Everything here is radians: the joints' θ/α/offset/limits and a named angle's value in
``params``. Reading robots (TOML files, the shipped arms, inline ``--dh`` tables) is
:mod:`robocalc.robots`; showing degrees is the CLI's business.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Any, Union

import numpy as np

from robocalc.core.dh import check_convention, dh_matrix
from robocalc.core.notes import note
from robocalc.errors import InputError, LimitError

Value = Union[float, str]
#: an inertial entry: a number, or an expression object with ``.symbols`` (a set of names),
#: ``.value(env) -> float`` and ``.to_sympy()`` (robocalc.robots.Expression wraps the safe parser's
#: AST of ``-l1/2``; the core never parses text)
Expr = Any

#: gravity in base coordinates when a robot file gives none: z0 up, 9.81 m/s²
DEFAULT_GRAVITY = (0.0, 0.0, -9.81)

MAX_JOINTS = 32

# a symbolic length, optionally negated: "l2", "-d4"
_SYMBOL = re.compile(r"^\s*([+-]?)\s*([A-Za-z_][A-Za-z0-9_]*)\s*$")


@dataclass
class Joint:
    """One D-H row. R: θ = q + offset; P: d = q + offset. θ/α in radians.

    ``d`` and ``a`` (and a P joint's θ) may be symbol names ("l2", "-d4") whose values come
    from ``Robot.params``.
    """

    type: str = "R"
    theta: Value = 0.0
    d: Value = 0.0
    a: Value = 0.0
    alpha: Value = 0.0
    offset: float = 0.0
    name: str = ""
    limits: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        t = str(self.type).upper()
        if t not in ("R", "P"):
            raise InputError(note("robot.joint_type", type=self.type))
        self.type = t
        # the variable's own column holds no constant: that is what offset is for
        var = self.theta if t == "R" else self.d
        if not (_is_var(var) or (not isinstance(var, str) and float(var) == 0.0)):
            raise InputError(note("robot.revolute_constant") if t == "R" else note("robot.prismatic_constant"))

    @property
    def revolute(self) -> bool:
        return self.type == "R"


@dataclass
class LinkInertia:
    """Inertial data of link i (§4.4), in link frame i (Paul: the frame at the link's distal end).

    ``com`` is r̄_i; ``inertia`` [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]: with ``about="centroid"`` the
    inertia tensor about the CoM (products are tensor entries, −∫xy dm, as roboticstoolbox), with
    ``about="frame"`` the book's (4.87): moments about the frame-i axes and products ∫xy dm
    without a minus sign. ``motor_inertia`` J_m and ``gear_ratio`` G give the book's diagonal
    actuator term G²·J_m·q̈_i (4.115). Entries are numbers or parsed expressions (``m1*l1^2/12``).
    """

    mass: Expr = 0.0
    com: tuple = (0.0, 0.0, 0.0)
    inertia: tuple = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    about: str = "centroid"
    motor_inertia: Expr = 0.0
    gear_ratio: Expr = 1.0

    def entries(self) -> list:
        """Every entry, for the symbols they use."""
        return [self.mass, *self.com, *self.inertia, self.motor_inertia, self.gear_ratio]


def expr_symbols(v: Expr) -> set[str]:
    """The names an inertial entry uses (none for a number)."""
    if isinstance(v, (int, float)):
        return set()
    return set(v.symbols)


@dataclass(eq=False)
class Robot:
    """A serial arm: D-H joints, convention, base/tool, IK solver name, symbolic-length values.

    ``params`` maps a symbol to its value: a length, or (for a name in :meth:`angle_symbols`)
    an angle in radians.
    """

    name: str
    joints: list[Joint]
    convention: str = "standard"
    base: np.ndarray | None = None
    tool: np.ndarray | None = None
    ik_solver: str | None = None
    description: str = ""
    params: dict[str, float] = field(default_factory=dict)
    title: str = ""
    example: str = ""
    aliases: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    source: str = ""
    #: per-link inertial data (§4.4), one per joint, or None (a kinematic model only)
    links: list | None = None
    #: gravity [gx, gy, gz] in base coordinates (the book's g = [gx gy gz 0]ᵀ of (4.110))
    gravity: tuple | None = None

    def __post_init__(self) -> None:
        self.convention = check_convention(self.convention)
        if not self.joints:
            raise InputError(note("robot.no_joints"))
        if len(self.joints) > MAX_JOINTS:
            raise LimitError(note("robot.max_joints", n=MAX_JOINTS))
        self.base = None if self.base is None else _as_transform(self.base, "base")
        self.tool = None if self.tool is None else _as_transform(self.tool, "tool")
        for i, j in enumerate(self.joints):
            if not j.name:
                j.name = (f"θ{i + 1}" if j.revolute else f"d{i + 1}")
        names = [j.name for j in self.joints]
        if len(set(names)) != len(names):
            raise InputError(note("robot.names_differ", names=", ".join(names)))
        clash = sorted(self.symbols() & set(names))
        if clash:
            raise InputError(note("robot.length_is_joint", name=clash[0]))
        if self.links is not None and len(self.links) != len(self.joints):
            # a sub-chain (dataclasses.replace with some joints, as ᵀJ's ^{i-1}T_n) is kinematic
            # only; robots.py refuses a file whose [[links]] do not match its joints
            self.links = None
        self._numeric: np.ndarray | None = None

    # ------------------------------------------------------------ description

    @property
    def n(self) -> int:
        return len(self.joints)

    @property
    def types(self) -> str:
        return "".join(j.type for j in self.joints)

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    def symbols(self) -> set[str]:
        """Names of the symbolic lengths used in the table."""
        out: set[str] = set()
        for j in self.joints:
            for v in (j.theta, j.d, j.a, j.alpha):
                if isinstance(v, str):
                    m = _SYMBOL.match(v)
                    if m:
                        out.add(m.group(2))
        return out

    def missing_params(self) -> list[str]:
        return sorted(s for s in self.symbols() if s not in self.params)

    def inertial_symbols(self) -> set[str]:
        """Names used by the inertial entries and the gravity vector (§4.4)."""
        out: set[str] = set()
        for link in self.links or []:
            for v in link.entries():
                out |= expr_symbols(v)
        for v in self.gravity or ():
            out |= expr_symbols(v)
        return out

    @property
    def has_dynamics(self) -> bool:
        return self.links is not None

    def with_params(self, **values: float) -> "Robot":
        """A copy with (some) symbols given numeric values (lengths; named angles in radians)."""
        unknown = sorted(set(values) - self.symbols() - self.inertial_symbols())
        if unknown:
            known = ", ".join(sorted(self.symbols()))
            names = ", ".join(unknown)
            raise InputError(note("robot.no_length", robot=self.name, names=names, known=known) if known
                             else note("robot.no_length_no_symbols", robot=self.name, names=names))
        params = {**self.params, **{k: float(v) for k, v in values.items()}}
        return replace(self, joints=[replace(j) for j in self.joints], params=params)

    # ------------------------------------------------------------ numbers

    def angle_symbols(self) -> set[str]:
        """Names standing for angles (an α, or a prismatic joint's θ): their values are radians."""
        out: set[str] = set()
        for j in self.joints:
            for v in ((j.alpha,) if j.revolute else (j.theta, j.alpha)):
                if isinstance(v, str) and _SYMBOL.match(v):
                    out.add(_SYMBOL.match(v).group(2))
        return out

    def _value(self, v: Value, what) -> float:
        """A table entry as a number: itself, or the value of the symbol it names (± sign)."""
        if not isinstance(v, str):
            return float(v)
        m = _SYMBOL.match(v)
        if not m:
            raise InputError(note("robot.not_number_or_length", what=what, value=v))
        sign, name = m.groups()
        if name not in self.params:
            raise InputError(note("robot.no_value", robot=self.name, name=name))
        x = float(self.params[name])
        return -x if sign == "-" else x

    def numeric_table(self) -> np.ndarray:
        """(n, 4) array of θ, d, a, α with symbols replaced by ``params`` (θ, d exclude q)."""
        if self._numeric is None:
            rows = []
            for i, j in enumerate(self.joints, 1):
                th = j.offset if j.revolute else self._value(j.theta, note("robot.entry", i=i, entry="θ"))
                d = self._value(j.d, note("robot.entry", i=i, entry="d")) if j.revolute else j.offset
                rows.append((th, d, self._value(j.a, note("robot.entry", i=i, entry="a")),
                             self._value(j.alpha, note("robot.entry", i=i, entry="α"))))
            self._numeric = np.array(rows, dtype=float)
        return self._numeric

    def _q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.ndim == 0 or q.shape[-1] != self.n or q.ndim > 2:
            got = 1 if q.ndim == 0 else q.shape[-1]
            raise InputError(note("robot.n_values", robot=self.name, n=self.n, names=", ".join(self.joint_names),
                                  got=got))
        return q

    def link_transforms(self, q) -> list[np.ndarray]:
        """[A_1(q_1), …, A_n(q_n)] (2.189); each (4, 4), or (N, 4, 4) for q of shape (N, n)."""
        q = self._q(q)
        tab = self.numeric_table()
        out = []
        for i, j in enumerate(self.joints):
            th, d, a, al = tab[i]
            if j.revolute:
                th = th + q[..., i]
            else:
                d = d + q[..., i]
            out.append(dh_matrix(th, d, a, al, self.convention))
        return out

    def fk(self, q) -> np.ndarray:
        """0T_n = base·A_1·…·A_n·tool (2.195); q (n,) -> (4, 4), q (N, n) -> (N, 4, 4)."""
        mats = self.link_transforms(q)
        T = mats[0]
        for m in mats[1:]:
            T = T @ m
        if self.base is not None:
            T = self.base @ T
        if self.tool is not None:
            T = T @ self.tool
        return T

    def out_of_limits(self, q) -> list[int]:
        """Indices of joints whose value lies outside its limits (q of shape (n,))."""
        q = self._q(q)
        bad = []
        for i, j in enumerate(self.joints):
            if j.limits is not None:
                lo, hi = j.limits
                if np.any(q[..., i] < lo - 1e-12) or np.any(q[..., i] > hi + 1e-12):
                    bad.append(i)
        return bad


def _is_var(v: Value) -> bool:
    return isinstance(v, str) and v.strip().lower() in ("q", "*")


def _as_transform(m, what: str) -> np.ndarray:
    arr = np.asarray(m, dtype=float)
    if arr.shape != (4, 4):
        raise InputError(note("robot.not_transform", what=what))
    return arr
