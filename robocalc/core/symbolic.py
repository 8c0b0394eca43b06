"""Symbolic D-H forward kinematics, printed in the book's notation (C1, S23, C234 ...).

The A_i of (2.189) with symbols θi (R) or di (P), and 0T_n = A_1·…·A_n (2.195) simplified the
way the book does it by hand: a run of revolute joints with parallel axes (α = 0 between them)
is one rotation by the angle sum, so C1C2 − S1S2 never appears and C12 is built directly; the
rest of the chain is multiplied right to left without expanding, which gives the nested form
of (2.202)/(2.204), e.g. C1[C2(C4C5C6 − S4S6) − S2S5C6] − S1(S4C5C6 + C4S6).

sympy is imported inside the functions: the numeric commands never load it.
"""

from __future__ import annotations

import math
import numbers
import re
from fractions import Fraction
from typing import Any

from robocalc.core.robot import Robot, _SYMBOL

_SUPERSCRIPT = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")


def _as_sympy(v: Any):
    """A number or sympy object as sympy; never text (text goes through robocalc.parsing)."""
    import sympy

    if isinstance(v, sympy.Basic):
        return v
    if isinstance(v, Fraction):
        return sympy.Rational(v.numerator, v.denominator)
    if isinstance(v, numbers.Integral) and not isinstance(v, bool):
        return sympy.Integer(int(v))
    if isinstance(v, numbers.Real):
        return sympy.Float(float(v))
    raise TypeError(f"expected a number or a sympy object, got {type(v).__name__}"
                    " (text is read by robocalc.parsing)")


# a name short enough to print its cos/sin as the book does: Cθ, Sα, Cα2 (not "Calpha")
_SHORT_NAME = re.compile(r"^[^\W\d_a-zA-Z]\d*$|^[A-Za-z]\d*$")


# ------------------------------------------------------------ building blocks

def _exact_angle(rad: float):
    """A table angle (radians) as an exact multiple of π when it is a round number of degrees."""
    import sympy

    deg = math.degrees(rad)
    fr = Fraction(deg).limit_denominator(1000)
    if abs(float(fr) - deg) < 1e-9:
        return sympy.pi * sympy.Rational(fr.numerator, fr.denominator) / 180
    return sympy.Float(rad)


def _exact_number(x: float):
    import sympy

    if float(x).is_integer():
        return sympy.Integer(int(x))
    r = sympy.Rational(repr(float(x)))
    return r if r.q <= 10 ** 6 else sympy.Float(x)


def length_symbol(name: str):
    import sympy

    return sympy.Symbol(name, real=True)


def joint_symbols(robot: Robot) -> list:
    """θ1, θ2, d3, ...: the joint variables (symbols named as the robot's joints)."""
    import sympy

    return [sympy.Symbol(j.name, real=True) for j in robot.joints]


def _entry(robot: Robot, v, params: dict, angle: bool):
    if isinstance(v, str):
        m = _SYMBOL.match(v)
        sign, name = m.groups()
        if name in params:
            # a named angle's value is radians, as every angle of a Robot
            val = _exact_angle(float(params[name])) if angle else _exact_number(float(params[name]))
        else:
            val = length_symbol(name)
        return -val if sign == "-" else val
    return _exact_angle(float(v)) if angle else _exact_number(float(v))


def _rows(robot: Robot, params: dict | None):
    """(θ, d, a, α) of each joint as sympy expressions, joint variable included."""
    params = params or {}
    qs = joint_symbols(robot)
    rows = []
    for j, q in zip(robot.joints, qs):
        a = _entry(robot, j.a, params, False)
        alpha = _entry(robot, j.alpha, params, True)
        if j.revolute:
            theta = q + _exact_angle(j.offset) if j.offset else q
            d = _entry(robot, j.d, params, False)
        else:
            theta = _entry(robot, j.theta, params, True)
            d = q + _exact_number(j.offset) if j.offset else q
        rows.append((theta, d, a, alpha))
    return rows


def _A(theta, d, a, alpha, convention: str):
    import sympy

    ct, st, ca, sa = sympy.cos(theta), sympy.sin(theta), sympy.cos(alpha), sympy.sin(alpha)
    if convention == "standard":
        return sympy.Matrix([[ct, -st * ca, st * sa, a * ct],
                             [st, ct * ca, -ct * sa, a * st],
                             [0, sa, ca, d],
                             [0, 0, 0, 1]])
    return sympy.Matrix([[ct, -st, 0, a],
                         [st * ca, ct * ca, -sa, -sa * d],
                         [st * sa, ct * sa, ca, ca * d],
                         [0, 0, 0, 1]])


def _exact_transform(T):
    import sympy

    if T is None:
        return None
    return sympy.Matrix(4, 4, lambda i, k: sympy.nsimplify(float(T[i, k]), tolerance=1e-12, rational=True))


def symbolic_links(robot: Robot, *, params: dict | None = None) -> list:
    """[A_1, …, A_n] with the joint variables as symbols (2.189)."""
    return [_A(*row, robot.convention) for row in _rows(robot, params)]


def raw_fk(robot: Robot, *, params: dict | None = None, upto: int | None = None):
    """The plain product base·A_1·…·A_n·tool, unsimplified (the reference for tests)."""
    import sympy

    mats = symbolic_links(robot, params=params)[: upto or robot.n]
    T = sympy.eye(4)
    if robot.base is not None:
        T = _exact_transform(robot.base)
    for m in mats:
        T = T * m
    if robot.tool is not None and (upto is None or upto == robot.n):
        T = T * _exact_transform(robot.tool)
    return T


def _run_block(rows):
    """Product of a run of revolute joints with parallel axes (standard D-H, α = 0 inside).

    Rot(z,θk)·Trans(0,0,dk)·Trans(ak,0,0) multiply to Rot(z, θi+…+θk) with
    p = Σ ak·(cos φk, sin φk, 0) + (0, 0, Σ dk), φk the running angle sum; then the last Rot(x,α).
    """
    import sympy

    phi = 0
    px = py = pz = 0
    for theta, d, a, _ in rows:
        phi = phi + theta
        px = px + a * sympy.cos(phi)
        py = py + a * sympy.sin(phi)
        pz = pz + d
    c, s = sympy.cos(phi), sympy.sin(phi)
    alpha = rows[-1][3]
    ca, sa = sympy.cos(alpha), sympy.sin(alpha)
    return sympy.Matrix([[c, -s * ca, s * sa, px],
                         [s, c * ca, -c * sa, py],
                         [0, sa, ca, pz],
                         [0, 0, 0, 1]])


def _planar(ops) -> Any:
    """Product of Trans(x)/Rot(z)/Trans(z) motions: Rot(z, Σθ) and p built from the running angle."""
    import sympy

    phi = 0
    px = py = pz = 0
    for kind, v in ops:
        if kind == "tx":
            px = px + v * sympy.cos(phi)
            py = py + v * sympy.sin(phi)
        elif kind == "rz":
            phi = phi + v
        else:
            pz = pz + v
    c, s = sympy.cos(phi), sympy.sin(phi)
    return sympy.Matrix([[c, -s, 0, px], [s, c, 0, py], [0, 0, 1, pz], [0, 0, 0, 1]])


def rot3_symbolic(axis: str, theta):
    """R(x|y|z|n|o|a, θ) (2.44)–(2.46) as a sympy 3x3: the symbolic twin of
    :func:`robocalc.core.transforms.rot3` (same axes, same signs); θ a symbol or an exact angle."""
    import sympy

    from robocalc.core.transforms import _axis_index

    i = _axis_index(axis)
    c, s = sympy.cos(theta), sympy.sin(theta)
    j, k = (i + 1) % 3, (i + 2) % 3
    R = sympy.eye(3)
    R[j, j], R[j, k], R[k, j], R[k, k] = c, -s, s, c
    return R


def _rotx(alpha):
    """Rot(x, α) as a 4x4 (a D-H link's twist)."""
    import sympy

    T = sympy.eye(4)
    T[:3, :3] = rot3_symbolic("x", alpha)
    return T


def _blocks_modified(rows) -> list:
    """Craig's chain Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d) per joint, cut at each Rot(x,α ≠ 0);
    between the cuts the motions are planar and merge into angle sums as in the standard case."""
    out, ops = [], []
    for theta, d, a, alpha in rows:
        if alpha != 0:
            if ops:
                out.append(_planar(ops))
                ops = []
            out.append(_rotx(alpha))
        ops += [("tx", a), ("rz", theta), ("tz", d)]
    if ops:
        out.append(_planar(ops))
    return out


def _blocks(robot: Robot, rows) -> list:
    """The chain as matrices, parallel revolute runs merged into angle sums."""
    if robot.convention != "standard":
        return _blocks_modified(rows)
    out = []
    i = 0
    n = len(rows)
    while i < n:
        k = i
        if robot.joints[i].revolute:
            # joints k and k+1 are parallel when α_k = 0 (z_{k-1} ∥ z_k)
            while k + 1 < n and robot.joints[k + 1].revolute and rows[k][3] == 0:
                k += 1
        if k > i:
            out.append(_run_block(rows[i:k + 1]))
        else:
            out.append(_A(*rows[i], robot.convention))
        i = k + 1
    return out


def _tidy(expr):
    """Collapse what the block form leaves: sums of angle products of non-merged joints."""
    import sympy
    from sympy.simplify.fu import TR10i

    if not expr.has(sympy.sin, sympy.cos):
        return expr
    out = TR10i(expr)
    # keep the book's nested form unless TR10i really shortened it
    return out if sympy.count_ops(out) < sympy.count_ops(expr) else expr


def symbolic_fk(robot: Robot, *, params: dict | None = None, upto: int | None = None,
                tidy: bool = False):
    """0T_n (or 0T_upto) simplified in the book's way, (2.197)/(2.199)/(2.202)/(2.204).

    ``tidy`` runs sympy's TR10i on each entry (off by default: the block form needs none).
    """
    import sympy

    rows = _rows(robot, params)[: upto or robot.n]
    blocks = _blocks(robot, rows)
    # right to left: A1·(A2·(A3·…)), which keeps the book's nesting
    T = blocks[-1]
    if robot.tool is not None and (upto is None or upto == robot.n):
        T = T * _exact_transform(robot.tool)
    for B in reversed(blocks[:-1]):
        T = B * T
    if robot.base is not None:
        T = _exact_transform(robot.base) * T
    if tidy:
        T = T.applyfunc(_tidy)
    return sympy.Matrix(T)


# ------------------------------------------------------------ printing in the book's notation

def _printer_class():
    from sympy import Add, Mul, Pow, Rational, Symbol, cos, sin
    from sympy.printing.str import StrPrinter

    class BookPrinter(StrPrinter):
        """C1, S23, C234 for cos/sin of joint-angle sums; products written side by side."""

        def __init__(self, index: dict, variables: set, precision: int, exact: bool):
            super().__init__({"order": "none"})
            self.index = index            # joint symbol -> joint number
            self.variables = variables    # joint symbols
            self.precision = precision
            self.exact = exact

        # --- trig tokens
        def _trig_indices(self, arg):
            terms = Add.make_args(arg)
            idx = []
            for t in terms:
                if t in self.index:
                    idx.append(self.index[t])
                else:
                    return None
            if len(set(idx)) != len(idx) or any(i > 9 for i in idx):
                return None
            return tuple(sorted(idx))

        def _trig(self, letter: str, fname: str, expr) -> str:
            arg = expr.args[0]
            idx = self._trig_indices(arg)
            if idx is None:
                if isinstance(arg, Symbol) and _SHORT_NAME.match(arg.name):
                    return letter + arg.name          # Cθ, Sα, Cα2 as in (2.189)
                return f"{fname}({self._print(arg)})"
            return letter + "".join(str(i) for i in idx)

        def _other_trig_key(self, arg) -> tuple:
            """Trig of a non-joint argument: θ before α (SθCα, as the book writes (2.189))."""
            name = str(arg)
            return (99, 0 if name.startswith(("θ", "theta", "q")) else 1, name)

        def _print_cos(self, expr):
            return self._trig("C", "cos", expr)

        def _print_sin(self, expr):
            return self._trig("S", "sin", expr)

        # --- numbers
        def _print_Float(self, expr):
            v = float(expr)
            if v.is_integer():
                return str(int(v))
            s = f"{v:.{self.precision}f}".rstrip("0").rstrip(".")
            return "0" if s in ("-0", "") else s

        def _print_Pow(self, expr, rational=False):
            b, e = expr.args
            if e == Rational(1, 2):
                inner = self._print(b)
                return f"√{inner}" if b.is_Atom else f"√({inner})"
            if e == -1:
                return f"1/{self._wrap(b)}"
            if e.is_Integer and e > 1:
                # l1²m2, not l1^2m2: the exponent must not read as running into the next factor
                return self._wrap(b) + str(int(e)).translate(_SUPERSCRIPT)
            return f"{self._wrap(b)}^{self._print(e)}"

        def _print_Pi(self, expr):
            return "π"

        def _wrap(self, e) -> str:
            s = self._print(e)
            if isinstance(e, Add) or (isinstance(e, Mul) and len(e.args) > 1) or s.startswith("-"):
                return f"({s})"
            return s

        # --- products: coefficient, lengths, trig by joint number, joint variables, sums
        def _factor_key(self, f):
            base = f.base if isinstance(f, Pow) else f
            if isinstance(base, (cos, sin)):
                idx = self._trig_indices(base.args[0]) or self._other_trig_key(base.args[0])
                return (2, idx, 0 if isinstance(base, cos) else 1)
            if isinstance(base, Symbol):
                return (3 if base in self.variables else 1, (), str(base))
            if isinstance(base, Add):
                return (5, (), "")
            if f.is_number:
                return (0, (), "")
            return (4, (), str(f))

        def _numeric_mul(self, expr) -> str:
            """√2/2, 3π/4: a number that sympy keeps as a product."""
            coeff, rest = expr.as_coeff_Mul()
            sign = "-" if coeff.is_negative else ""
            coeff = abs(coeff)
            body = "".join(self._print(f) for f in Mul.make_args(rest)) if rest != 1 else ""
            p, q = (coeff.p, coeff.q) if isinstance(coeff, Rational) else (coeff, 1)
            if isinstance(coeff, Rational):
                head = (str(p) if p != 1 or not body else "") + body
                return sign + head + (f"/{q}" if q != 1 else "")
            return sign + self._print(coeff) + "·" + body

        def _print_Mul(self, expr):
            if expr.is_number:
                return self._numeric_mul(expr)
            coeff, rest = expr.as_coeff_Mul()
            factors = Mul.make_args(rest) if rest != 1 else ()
            sign = ""
            if coeff.is_negative:
                sign, coeff = "-", -coeff
            # numeric factors (√2/2, π) go with the coefficient
            num = [f for f in factors if f.is_number]
            sym = sorted((f for f in factors if not f.is_number), key=self._factor_key)
            # S1(-C4S6 - S4C5C6) is written -S1(C4S6 + S4C5C6), as the book does
            for k, f in enumerate(sym):
                if isinstance(f, Add) and all(t.could_extract_minus_sign() for t in f.args):
                    sym[k] = -f
                    sign = "" if sign else "-"
            parts: list[str] = []
            numeric = coeff * Mul(*num) if num else coeff
            if numeric != 1:
                plain = (numeric.is_Atom and not (isinstance(numeric, Rational) and numeric.q != 1)) \
                    or isinstance(numeric, Pow)
                parts.append(self._print(numeric) if plain else f"({self._print(numeric)})")
            for f in sym:
                if isinstance(f, Add):
                    s = self._print(f)
                    parts.append(f"[{s}]" if "(" in s else f"({s})")
                elif isinstance(f, Pow) and isinstance(f.base, (cos, sin)) and f.exp.is_Integer and f.exp > 0:
                    parts.append(f"{self._print(f.base)}^{f.exp}")
                else:
                    parts.append(self._print(f))
            if not parts:
                return sign + "1"
            out = parts[0]
            for k, p in enumerate(parts[1:]):
                # a fractional or irrational coefficient reads better with a dot: 0.5·C1, √2/2·S3
                dot = ((k == 0 and numeric != 1 and not numeric.is_Integer) or (out[-1].isdigit() and p[0].isdigit())
                       or p.startswith(("cos(", "sin(")))
                out += ("·" if dot else "") + p
            return sign + out

        # --- sums: the book's order (terms by their first C/S token)
        def _term_key(self, t):
            toks = []
            for f in Mul.make_args(t):
                base = f.base if isinstance(f, Pow) else f
                if isinstance(base, (cos, sin)):
                    idx = self._trig_indices(base.args[0]) or self._other_trig_key(base.args[0])
                    toks.append((idx, 0 if isinstance(base, cos) else 1))
            toks.sort()
            return (len(toks) > 0, toks)

        def _print_Add(self, expr, order=None):
            terms = sorted(Add.make_args(expr), key=self._term_key)
            out = ""
            for i, t in enumerate(terms):
                s = self._print(t)
                if i == 0:
                    out = s
                elif s.startswith("-"):
                    out += " - " + s[1:]
                else:
                    out += " + " + s
            return out

    return BookPrinter


def _printer(robot: Robot, precision: int, exact: bool):
    import re

    syms = joint_symbols(robot)
    index = {}
    for i, s in enumerate(syms):
        if robot.joints[i].revolute:
            # θ4 of a sub-chain A4·A5·A6 still prints as C4
            m = re.search(r"(\d+)$", robot.joints[i].name)
            index[s] = int(m.group(1)) if m else i + 1
    return _printer_class()(index, set(syms), precision, exact)


def book_text(expr: Any, robot: Robot, *, exact: bool = False, precision: int = 4) -> str:
    """One expression in the book's notation: C1, S23, products side by side (C1S2d3)."""
    import sympy

    e = _as_sympy(expr)
    if not exact:
        e = e.evalf(15)
        # evalf leaves 1.0*x and x + 0.0; tidy those
        e = e.xreplace({f: sympy.Integer(int(f)) for f in e.atoms(sympy.Float) if float(f).is_integer()})
    return _printer(robot, precision, exact).doprint(e)


def book_matrix(M: Any, robot: Robot, *, exact: bool = False, precision: int = 4) -> list[list[str]]:
    """A sympy matrix as rows of strings in the book's notation."""
    return [[book_text(M[i, k], robot, exact=exact, precision=precision) for k in range(M.shape[1])]
            for i in range(M.shape[0])]


def sympy_matrix_text(M: Any) -> list[list[str]]:
    """Rows of sympy's own text (cos(θ1 + θ2)), for machines to read back."""
    return [[str(M[i, k]) for k in range(M.shape[1])] for i in range(M.shape[0])]


def exact_fk(robot: Robot, q: list, *, params: dict | None = None):
    """0T_n for exact joint values (sympy numbers, θ in radians): √ and π kept (--exact).

    The joint values go into each A_i before multiplying, so sympy evaluates cos(π/6) = √3/2
    at once and each partial product is expanded while it is small.
    """
    import sympy

    if len(q) != robot.n:
        raise ValueError(f"{robot.n} joint values needed")
    syms = joint_symbols(robot)
    subs = dict(zip(syms, (_as_sympy(v) for v in q)))
    T = sympy.eye(4) if robot.base is None else _exact_transform(robot.base)
    for row in _rows(robot, params if params is not None else robot.params):
        A = _A(*(_as_sympy(x).xreplace(subs) for x in row), robot.convention)
        T = (T * A).applyfunc(sympy.expand)
    if robot.tool is not None:
        T = (T * _exact_transform(robot.tool)).applyfunc(sympy.expand)
    return T


def link_symbolic(theta, d, a, alpha, convention: str = "standard", *, exact: bool = False,
                  precision: int = 4):
    """One A_i (2.189) from entries that are numbers (radians, lengths), names ("θ2", "l2") or
    (name, sign, offset) triples (-d4, θ1 + 90°).

    Returns (sympy matrix, rows of book-notation strings); a name θk/thetak/qk prints as Ck, Sk.
    """
    import re

    import sympy

    from robocalc.core.dh import check_convention

    convention = check_convention(convention)
    index = {}

    def ent(v, angle: bool):
        if isinstance(v, tuple):      # (name, sign, offset): -d4, θ1 + 90°
            name, sign, off = v
            o = (_exact_angle(off) if angle else _exact_number(off)) if off else 0
            return sign * ent(name, angle) + o
        if isinstance(v, str):
            m = re.match(r"^(?:θ|theta|q|th)(\d+)$", v, re.IGNORECASE)
            s = sympy.Symbol(f"θ{m.group(1)}" if m else v, real=True)
            if m:
                index[s] = int(m.group(1))
            return s
        return _exact_angle(float(v)) if angle else _exact_number(float(v))

    M = _A(ent(theta, True), ent(d, False), ent(a, False), ent(alpha, True), convention)
    printer = _printer_class()(index, set(index), precision, exact)

    def text(e):
        if not exact:
            e = e.evalf(15)
            e = e.xreplace({f: sympy.Integer(int(f)) for f in e.atoms(sympy.Float) if float(f).is_integer()})
        return printer.doprint(e)

    return M, [[text(M[i, k]) for k in range(4)] for i in range(4)]
