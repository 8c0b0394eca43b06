"""The CLI's shared readers: every command reads its arguments through these.

Scalars, angles (degrees unless a unit or ``--rad``), vectors, matrices, rotations and transforms
(a matrix, robocalc JSON, ``I``, motion steps in time order like ``'rot(z,90) trans(4,-3,7)'``, or a
product in matrix order like ``'trans(4,-3,7)·rot(z,90)'``), Euler angles, quaternions, axes, and the
robot argument of ``fk``/``ik`` (a shipped robot, a .toml file or an inline ``--dh`` table).
Value arguments accept ``-`` (stdin) and ``@file``. No sympy unless ``--exact``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import fmt, fmt_angle, fmt_sig, fmt_vec
from robocalc.core import transforms as tf
from robocalc.core.notes import note
from robocalc.errors import InputError, NotARotationError
from robocalc.messages import render

t = i18n.t

i18n.register({
    "tf.rounded": {"en": "orthonormal only to {e} (‖RᵀR−I‖, det = {d}): rounded entries, used as given",
                   "mk": "ортонормирана само до {e} (‖RᵀR−I‖, det = {d}): заокружени елементи, користени како што се"},
    "rot.from_transform": {"en": "4x4 transform: its rotation part is used (p = [{p}] is not part of the answer)",
                           "mk": "трансформациска матрица 4x4: се користи ротацискиот дел (p = [{p}] не влегува во одговорот)"},
    "rot.quat_normalised": {"en": "q was not a unit quaternion (‖q‖ = {n}): q/‖q‖ is used",
                            "mk": "q не е единичен кватернион (‖q‖ = {n}): се користи q/‖q‖"},
})

#: rotations entered with rounded entries pass with a note up to this ‖RᵀR − I‖_F (the core's one
#: limit, core.transforms.ROUNDED_ROTATION_TOL, for every command)
ROUNDED_TOL = tf.ROUNDED_ROTATION_TOL
#: below this the matrix is a rotation to working precision, no note
EXACT_TOL = 1e-9

CTX = {"ignore_unknown_options": True}   # negative numbers (-4, -3,5,-5) are values, not options

# ---------------------------------------------------------------- input helpers

def parsing():
    from robocalc import parsing as p

    return p


def read(text: str) -> str:
    return parsing().read_input(text)


def split_top(text: str, seps: str = ",") -> list[str]:
    """Split at ``seps`` outside brackets/parentheses (unbalanced brackets are an error)."""
    return parsing().split_top_level(text, seps)


def values_from(args: list[str], n: int, what) -> list[str]:
    """``n`` value texts from ``a b c`` or ``a,b,c`` or ``[a b c]`` (kept as text for the parser);
    ``what`` (a Note: ``note("read.what_point")``) names them in the error."""
    if len(args) == 1:
        s = read(args[0]).strip()
        if s.startswith("{"):
            vec = parsing().parse_vector(s, n=n)
            return [repr(float(x)) for x in vec]
        if s.startswith("[") and s.endswith("]"):
            s = s[1:-1]
        parts = split_top(s, ", \t")
    else:
        parts = [a.strip() for a in args]
    if len(parts) != n:
        err = note("read.needs_values", what=what, n=n, got=len(parts), args=" ".join(args))
        if n == 3 and len(parts) == 4 and parts[3].strip() in ("0", "1", "1.0", "0.0"):
            # the book writes points as homogeneous columns [x y z 1]ᵀ (2.5)
            err = note("parse.hinted", what=err, hint=note("read.drop_w", w=parts[3].strip()))
        raise InputError(err)
    return parts


def scalar(text: str, exact: bool = False):
    return parsing().parse_scalar(text, exact=exact)


def angle(text: str, exact: bool = False):
    return parsing().parse_angle(text, rad=options.current.rad, exact=exact)


def axis_vector(text: str) -> np.ndarray:
    """The vector of an axis argument; ``rot q 30`` (a word that is no axis) lists the axes too."""
    try:
        return vector(text, 3)
    except InputError as e:
        w = text.strip()
        if w.isalpha() and w.isascii() and e.note is not None:
            raise InputError(note("parse.hinted", what=e.note, hint=note("calc.axis_hint"))) from None
        raise


def vector(text: str, n: int | None = None) -> np.ndarray:
    return np.asarray(parsing().parse_vector(read(text), n=n), dtype=float)


# ---------------------------------------------------------------- rotation validity (exit 3)

def require_rotation(R, notes: list[str]) -> np.ndarray:
    """R if it is a rotation: the core decides (check_rotation with the rounded-rotation limit);
    the CLI's part is the note for rounded entries, and --force (the nearest rotation). Else exit 3."""
    try:
        Rn, warning = tf.check_rotation(R, tol=ROUNDED_TOL, force=options.current.force)
    except NotARotationError as e:
        if e.note is not None and e.note.code == "calc.reflection":
            raise
        # the core refused it at the rounded-rotation limit; --force refuses only a singular one
        fields = dict(err=e.orthonormality_error, det=e.det, tol=ROUNDED_TOL)
        why = (note("rotation.not_rotation_singular", **fields) if options.current.force
               else note("rotation.not_rotation", **fields))
        hint = tf.misprint_note(R)
        raise NotARotationError(why + hint if hint else why, e.orthonormality_error, e.det) from None
    if warning:
        notes.append(render(note("read.forced", what=warning)))
        return Rn
    err, det = tf.rotation_error(Rn)
    if err > EXACT_TOL:
        notes.append(t("tf.rounded", e=fmt_sig(err), d=fmt_sig(det, 6)))
    return Rn

def require_transform(T, notes: list[str]) -> np.ndarray:
    """A rigid 4x4 (3x3 rotations are embedded); last row must be [0 0 0 1]."""
    T = np.asarray(T, dtype=float)
    if T.shape == (3, 3):
        return tf.homogeneous(require_rotation(T, notes))
    if T.shape != (4, 4):
        raise InputError(note("read.homogeneous_shape", shape="x".join(map(str, T.shape))))
    if np.max(np.abs(T[3] - [0, 0, 0, 1])) > 1e-9:
        if not options.current.force:
            from robocalc.errors import InvalidValueError

            raise InvalidValueError(note("transform.last_row", row=T[3].tolist()))
        notes.append(render(note("read.forced", what=note("transform.last_row_replaced"))))
    return tf.homogeneous(require_rotation(T[:3, :3], notes), T[:3, 3])


# ---------------------------------------------------------------- motion steps

@dataclass
class ParsedStep:
    relative_to: str
    matrix: np.ndarray
    label: str          # book notation, e.g. "R(y,180°)", "Trans(5,0,0)"
    exact: object = None
    source: str = "default"   # what decided the frame: "prefix", "axis" (x/y/z, n/o/a), "default"


_PREFIX = {"fixed": "fixed", "f": "fixed", "moving": "moving", "m": "moving"}
_ROT_NAMES = {"rot", "r"}
_TRANS_NAMES = {"trans", "t", "tr"}


def parse_step(text: str, default: str = "fixed", whole: bool = False) -> ParsedStep:
    """``[fixed:|moving:]rot(axis, angle)`` / ``trans(dx,dy,dz)`` / a matrix; n,o,a imply moving.
    ``whole`` (chain --frame moving): an unprefixed x/y/z rotation is about the moving frame too."""
    s = text.strip()
    rel = None
    head, sep, tail = s.partition(":")
    if sep and head.strip().lower() in _PREFIX and "(" not in head and "[" not in head:
        rel, s = _PREFIX[head.strip().lower()], tail.strip()
    exact = options.current.exact
    if s[:1] in "[{" or s.lower() in ("i", "eye"):
        M = np.eye(4) if s.lower() in ("i", "eye") else np.asarray(parsing().parse_matrix(s), float)
        M = require_transform(M, [])
        return ParsedStep(rel or default, M, "T", exact_of(M) if exact else None, "prefix" if rel else "default")
    i = s.find("(")
    if i <= 0 or not s.endswith(")"):
        raise InputError(note("read.step", text=text))
    name, inner = s[:i].strip().lower(), s[i + 1:-1]
    args = split_top(inner, ",")
    if name in _TRANS_NAMES:
        if len(args) == 1:
            args = values_from(args, 3, note("read.what_trans"))
        if len(args) != 3:
            raise InputError(note("read.step_trans", n=len(args), text=text))
        d = [float(scalar(a)) for a in args]
        ex = None
        if exact:
            ex = exact_trans([scalar(a, exact=True) for a in args])
        return ParsedStep(rel or default, tf.trans(*d), f"Trans({','.join(fmt(x) for x in d)})", ex,
                          "prefix" if rel else "default")
    if name in _ROT_NAMES:
        if len(args) not in (2, 3):
            raise InputError(note("read.step_rot", n=len(args), text=text))
        ax, th_text = args[0], args[1]
        th = float(angle(th_text))
        point = vector(args[2], 3) if len(args) == 3 else None
        axl = ax.strip().lower()
        if axl in tf.AXES:
            implied = "moving" if axl in tf.MOVING_AXES or (whole and default == "moving" and rel is None) \
                else "fixed"
            source = "prefix" if rel is not None else "axis"
            if rel is not None and rel != implied:
                other = "xyz"["noa".index(axl)] if axl in "noa" else "noa"["xyz".index(axl)]
                raise InputError(note("read.step_axis_moving", axis=axl, rel=rel, other=other)
                                 if implied == "moving" else
                                 note("read.step_axis_fixed", axis=axl, rel=rel, other=other))
            rel = implied
            M = tf.rot(axl, th) if point is None else tf.rot_about_axis(np.eye(3)[tf.AXES[axl]], th, point)
            label = f"R({axl},{fmt_angle(th)})"
            ex = exact_rot(axl, angle(th_text, exact=True), point) if exact else None
        else:
            if axl.isalpha() and axl.isascii():
                raise InputError(note("read.step_axis_unknown", axis=ax.strip(), text=text))
            k = vector(ax, 3)
            M = tf.rot_about_axis(k, th, point)
            label = f"R([{fmt_vec(tf.unit_axis(k)[0])}],{fmt_angle(th)})"
            ex = exact_rot(k, angle(th_text, exact=True), point) if exact else None
            source = "prefix" if rel is not None else "default"
        return ParsedStep(rel or default, M, label, ex, source)
    raise InputError(note("read.step_unknown", name=name, text=text))


def parse_product(text: str, default: str = "fixed", whole: bool = False) -> ParsedStep:
    """``A·B·C`` (or ``A*B*C``): the matrix product in the order written, as the book prints it
    (``Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)``, Ex. 2.10), one step of the sequence."""
    s = text.strip()
    rel = None
    head, sep, tail = s.partition(":")
    if sep and head.strip().lower() in _PREFIX and "(" not in head and "[" not in head:
        rel, s = _PREFIX[head.strip().lower()], tail
    factors = split_top(s, "·*")
    if any(len(split_top(f, " \t\n;")) != 1 for f in factors):
        raise InputError(note("read.step_mixed", text=text.strip()))
    parsed = [parse_step(f, default, whole) for f in factors]
    M = np.eye(4)
    for p in parsed:
        M = M @ p.matrix
    ex = None
    if options.current.exact:
        import sympy as sp

        ex = sp.eye(4)
        for p in parsed:
            ex = ex * p.exact
    return ParsedStep(rel or default, M, "·".join(p.label for p in parsed), ex, "prefix" if rel else "product")


def parse_steps(args: list[str], default: str = "fixed", whole: bool = False) -> list[ParsedStep]:
    """Steps in time order (separated by spaces, newlines or ';'); a product ``A·B`` is one step."""
    steps: list[ParsedStep] = []
    for a in args:
        text = read(a)
        if len(split_top(text, "·*")) > 1:
            steps.append(parse_product(text, default, whole))
            continue
        for piece in split_top(text, " \t\n;"):
            steps.append(parse_step(piece, default, whole))
    if not steps:
        raise InputError(note("read.no_steps"))
    return steps


def book_product(steps: list[ParsedStep], start_label: str | None = None) -> str:
    order = tf.book_order([(s.relative_to, s.matrix) for s in steps])
    fixed = [steps[i].label for i in order if steps[i].relative_to == "fixed"]
    moving = [steps[i].label for i in order if steps[i].relative_to == "moving"]
    mid = [start_label] if start_label else []
    return "·".join(fixed + mid + moving) or "I"


def looks_like_steps(text: str) -> bool:
    s = text.strip()
    if not s or s[0] in "[{(-+0123456789.":
        return False
    low = s.lower()
    return "(" in s and any(low.startswith(p) for p in ("rot", "r(", "trans", "t(", "tr(", "fixed:", "moving:",
                                                        "f:", "m:"))


def read_transform(text: str, notes: list[str], default: str = "fixed") -> np.ndarray:
    """A 4x4 from matrix text, JSON, ``I``, or motion steps (composed in time order)."""
    s = read(text).strip()
    if is_identity(s):
        return np.eye(4)
    if looks_like_steps(s):
        return tf.compose([(p.relative_to, p.matrix) for p in parse_steps([s], default)])[0]
    M = np.asarray(parsing().parse_matrix(s), float)
    return require_transform(M, notes)


def is_identity(text: str) -> bool:
    return text.strip().lower() in ("i", "eye", "identity")


def read_matrix(text: str) -> np.ndarray:
    s = read(text).strip()
    if is_identity(s):
        return np.eye(4)
    if looks_like_steps(s):
        return tf.compose([(p.relative_to, p.matrix) for p in parse_steps([s])])[0]
    return np.asarray(parsing().parse_matrix(s), float)


# ---------------------------------------------------------------- exact (sympy, only with --exact)

def exact_trans(d):
    import sympy as sp

    M = sp.eye(4)
    M[0, 3], M[1, 3], M[2, 3] = d
    return M


def exact_rot(axis, theta, point=None):
    import sympy as sp

    c, s = sp.cos(theta), sp.sin(theta)
    if isinstance(axis, str):
        from robocalc.core.symbolic import rot3_symbolic

        R = rot3_symbolic(axis, theta)
    else:
        kv = sp.Matrix([sp.nsimplify(float(x), rational=True) for x in axis])
        kv = kv / sp.sqrt(sum(x ** 2 for x in kv))
        K = sp.Matrix([[0, -kv[2], kv[1]], [kv[2], 0, -kv[0]], [-kv[1], kv[0], 0]])
        R = c * sp.eye(3) + s * K + (1 - c) * kv * kv.T
    M = sp.eye(4)
    M[:3, :3] = R
    if point is not None:
        p = [sp.nsimplify(float(x), rational=True) for x in point]
        M = exact_trans(p) * M * exact_trans([-x for x in p])
    return sp.simplify(M)


def exact_of(M):
    """Exact form of a computed matrix: recognise √2, √3 multiples and simple fractions."""
    import sympy as sp

    def one(x):
        if abs(x) < 1e-12:
            return sp.Integer(0)
        e = sp.nsimplify(float(x), [sp.sqrt(2), sp.sqrt(3), sp.sqrt(5), sp.sqrt(6)], tolerance=1e-10)
        return e if abs(float(e) - x) < 1e-9 else sp.Float(x, 15)

    arr = np.asarray(M, float)
    return sp.Matrix(arr.shape[0], arr.shape[1] if arr.ndim > 1 else 1, [one(x) for x in arr.ravel()])


def exact_input(text: str, M):
    """The exact matrix the user wrote (√3/2 stays √3/2); steps, ``I`` and the floats of a JSON
    without an ``exact`` field are recognised from the numbers instead (no 8660254037844387/10¹⁶)."""
    import sympy as sp

    if looks_like_steps(text) or is_identity(text):
        return exact_of(M)
    E = sp.Matrix(parsing().parse_matrix_exact(text))
    if any(isinstance(e, sp.Rational) and e.q > 10 ** 6 for e in E):
        return exact_of(np.array(E.evalf(), dtype=float))
    return E


def exact_product(steps: list[ParsedStep], start=None):
    import sympy as sp

    T = sp.eye(4) if start is None else start
    for s in steps:
        T = s.exact * T if s.relative_to == "fixed" else T * s.exact
    return sp.simplify(T)


# ---------------------------------------------------------------- orientations

_STEPS = re.compile(r"\s*((fixed|moving|f|m)\s*:\s*)?(rot|trans|tr|r|t)\s*\(", re.IGNORECASE)


def read_rotation(text: str, notes: list[str]) -> tuple[np.ndarray, str | None]:
    """A 3x3 rotation or the rotation part of a 4x4 transform; returns (R, raw text, None for steps).
    Rounded entries are used as printed, as the book does (with a note); --force repairs."""
    p = parsing()
    raw = p.read_input(text)
    if _STEPS.match(raw):
        # motion steps such as 'rot(z,30) rot(y,45)', as every transform argument takes them
        M, raw = read_matrix(raw), None
    else:
        M = np.asarray(p.parse_matrix(raw), dtype=float)
    if M.shape == (4, 4):
        if raw is not None or np.any(M[:3, 3] != 0):
            notes.append(t("rot.from_transform", p=fmt_vec(M[:3, 3])))
        M = M[:3, :3]
    elif M.shape != (3, 3):
        raise InputError(note("rotation.shape", shape="x".join(str(n) for n in M.shape)))
    return require_rotation(M, notes), raw


def read_quaternion(text: str, notes: list[str]) -> np.ndarray:
    """A quaternion w,x,y,z made unit (a note when it was not)."""
    from robocalc.core import quaternion as Q

    p = parsing()
    q = np.asarray(p.parse_vector(p.read_input(text), n=4), dtype=float)
    n = Q.norm(q)
    if abs(n - 1.0) > 1e-6:
        qn = Q.normalise(q)   # raises for the zero quaternion
        notes.append(t("rot.quat_normalised", n=fmt_sig(n, 6)))
        return qn
    return q / n


def read_angles(text: str) -> np.ndarray:
    """Three angles '30,45,60' (degrees unless a unit or --rad) -> radians."""
    p = parsing()
    return np.asarray(p.parse_angles(p.read_input(text), rad=options.current.rad, n=3), dtype=float)


def read_axis(text: str) -> np.ndarray:
    """x, y, z, n, o, a or a vector '1,1,0'."""
    s = text.strip().lower()
    if s in ("x", "y", "z", "n", "o", "a"):
        return np.eye(3)["xyzxyz".index(s) % 3 if s in "xyz" else "noa".index(s)]
    return axis_vector(text)


def read_seq(seq: str | None, axes: str) -> str:
    """An angle sequence (--seq) checked against the axes (moving / fixed)."""
    from robocalc.core.euler import check_sequence

    if seq is None:
        raise InputError(note("read.seq_required"))
    return check_sequence(seq, axes.strip().lower())


# ---------------------------------------------------------------- robots (fk, ik)

def read_params(items: list[str] | None, angles: set[str] = frozenset()) -> dict[str, float]:
    """``--param l2=0.5`` (repeatable, or ``l1=1,l2=0.5``) -> {name: value}.

    A name in ``angles`` (an α written as a name) is read as an angle: ``90``, ``pi/2``, ``90deg``
    (``--rad`` for bare radians), kept in radians like every angle of the Robot.
    """
    out: dict[str, float] = {}
    for item in items or []:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part:
                raise InputError(note("read.param_syntax", part=part))
            name, text = (s.strip() for s in part.split("=", 1))
            if not name.isidentifier():
                raise InputError(note("read.param_name", name=name))
            if name in angles:
                out[name] = float(parsing().parse_angle(text, rad=options.current.rad))
            else:
                out[name] = float(parsing().parse_scalar(text))
    return out


def read_robot(name: str | None, dh: str | None, convention: str | None, params: list[str] | None):
    """The robot argument of fk and ik: a shipped robot or a .toml file, or an inline --dh table;
    --param gives its symbolic lengths values."""
    from robocalc.robots import load_robot, robot_from_table

    if dh is not None:
        text = parsing().read_input(dh)
        r = robot_from_table(text, rad=options.current.rad, convention=convention or "standard")
    else:
        if not name:
            raise InputError(note("read.give_robot"))
        r = load_robot(name)
        if convention is not None:
            raise InputError(note("read.convention"))
    values = read_params(params, r.angle_symbols())
    return r.with_params(**values) if values else r


def typed_values(text: str, types: str) -> np.ndarray:
    """Values typed R (an angle: degrees unless a unit or --rad) or P (a plain number, a length),
    one per letter of ``types``; the caller checks the count (its message names what they are)."""
    p = parsing()
    s = p.read_input(text)
    rad = options.current.rad
    if "P" not in types:
        return np.asarray(p.parse_angles(s, rad=rad), float)
    if "R" not in types:
        return np.asarray(p.parse_vector(s), float)
    lengths = p.parse_vector(s)
    angles = p.parse_angles(s, rad=rad)
    if len(angles) != len(types):
        return np.asarray(angles, float)
    return np.where(np.array([c == "R" for c in types]), angles, lengths)


def joint_values(text: str, robot) -> np.ndarray:
    """Revolute joints as angles (degrees unless a unit or --rad), prismatic as plain lengths."""
    out = typed_values(text, robot.types)
    if len(out) != robot.n:
        fields = {"robot": robot.name, "n": robot.n, "names": ", ".join(robot.joint_names), "got": len(out)}
        raise InputError(note("fk.n_values_1", **fields) if len(out) == 1 else note("fk.n_values", **fields))
    return out


def user_q(robot, q: np.ndarray) -> list[float]:
    """Joint values as the user gave them: degrees (or radians with --rad) and lengths."""
    rad = options.current.rad
    # 12 digits undo the degree-radian round trip (30 -> 29.999999999999996)
    return [float(f"{(float(v) if (not j.revolute or rad) else math.degrees(float(v))):.12g}")
            for v, j in zip(q, robot.joints)]


def joint_values_exact(text: str, robot):
    """The joint values as sympy numbers (bare degrees -> π/180 multiples), as the numeric path reads
    each entry (0.5rad, 30°, 180^0, pi/6 keep their units); None when not exact-able (--exact is best
    effort)."""
    import sympy

    rad = options.current.rad
    try:
        s = parsing().read_input(text)
        if s.lstrip().startswith("{"):
            vals = list(parsing().parse_matrix_exact(s))
            q = [v * sympy.pi / 180 if (j.revolute and not rad and not v.has(sympy.pi)) else v
                 for v, j in zip(vals, robot.joints)]
        else:
            from robocalc.parsing.expr import parse_rows
            from robocalc.parsing.values import _angle, _as_vector, _exact, _grid

            nodes = _as_vector(_grid(parse_rows(s, angle=True)))
            q = [_angle(x, rad, True) if j.revolute else _exact(x) for x, j in zip(nodes, robot.joints)]
    except Exception:  # noqa: BLE001 - --exact is best effort; the numeric answer stands
        return None
    return q if len(q) == robot.n else None

