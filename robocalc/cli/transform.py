"""Commands for §2.2–2.6: point, trans, rot, chain, apply, inverse, axis-angle.

Wherever a transform is read (``--start``, ``apply T``, ``inverse T``, ``frame solve --let``)
it may be a matrix, robocalc JSON, ``I``, motion steps in time order like ``'rot(z,90) trans(4,-3,7)'``,
or a product in matrix order like ``'trans(4,-3,7)·rot(z,90)'`` (the same transform).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit as _emit
from robocalc.core import transforms as tf
from robocalc.errors import InputError, LimitError, NotARotationError

t = i18n.t

i18n.register({
    "tf.point": {"en": "homogeneous vector (w = {w})", "mk": "хомоген вектор (нормирачки фактор w = {w})"},
    "tf.direction": {"en": "direction vector (w = 0)", "mk": "вектор на правец (w = 0)"},
    "tf.unit": {"en": "unit direction vector (w = 0)", "mk": "единичен вектор на правец (w = 0)"},
    "tf.dehom": {"en": "point p = (x/w, y/w, z/w) (2.6), w = {w}", "mk": "точка p = (x/w, y/w, z/w) (2.6), w = {w}"},
    "tf.no_point": {"en": "w = 0: a direction vector, not a point (x/w is undefined)",
                    "mk": "w = 0: вектор на правец, не точка (x/w не е дефинирано)"},
    "tf.norm": {"en": "|p| = {n}", "mk": "|p| = {n}"},
    "tf.trans": {"en": "pure translation", "mk": "чиста транслација"},
    "tf.rot": {"en": "rotation matrix", "mk": "матрица на ротација"},
    "tf.homog": {"en": "homogeneous transformation matrix", "mk": "хомогена трансформациска матрица"},
    "tf.normalised": {"en": "axis normalised: k = [{k}] (|k| was {n})",
                      "mk": "оската е нормирана: k = [{k}] (|k| беше {n})"},
    "tf.decomp": {"en": "(2.50) R(k,θ) = R(z,α)·R(y,β)·R(z,θ)·R(y,−β)·R(z,−α), α = {a}, β = {b}",
                  "mk": "(2.50) R(k,θ) = R(z,α)·R(y,β)·R(z,θ)·R(y,−β)·R(z,−α), α = {a}, β = {b}"},
    "tf.through": {"en": "axis through P0 = [{p}]: Trans(P0)·R(k,θ)·Trans(−P0) (2.49)",
                   "mk": "оска низ P0 = [{p}]: Trans(P0)·R(k,θ)·Trans(−P0) (2.49)"},
    "tf.start": {"en": "start frame", "mk": "почетен координатен систем"},
    "tf.step": {"en": "{i}. {m} ({rel}): T = {prod}", "mk": "{i}. {m} ({rel}): T = {prod}"},
    "tf.fixed": {"en": "fixed frame, pre-multiply", "mk": "референтен систем, множење од лево"},
    "tf.moving": {"en": "moving frame, post-multiply", "mk": "подвижен систем, множење оддесно"},
    "tf.applied": {"en": "P_xyz = {prod}·P_noa", "mk": "P_xyz = {prod}·P_noa"},
    "tf.direction_note": {"en": "w = 0: a direction; the translation does not act on it",
                          "mk": "w = 0: вектор на правец; транслацијата не дејствува"},
    "tf.inverse": {"en": "inverse matrix", "mk": "инверзна матрица"},
    "tf.inv_row": {"en": "row {i}: −p·{c} = {expr}", "mk": "ред {i}: −p·{c} = {expr}"},
    "tf.check_ti": {"en": "T·T⁻¹ = I to {e:.2g} (the entries are rounded)",
                    "mk": "T·T⁻¹ = I до {e:.2g} (елементите се заокружени)"},
    "tf.rounded": {"en": "orthonormal only to {e:.2g} (‖RᵀR−I‖, det = {d:.6g}): rounded entries, used as given",
                   "mk": "ортонормирана само до {e:.2g} (‖RᵀR−I‖, det = {d:.6g}): заокружени елементи, користени како што се"},
    "tf.forced": {"en": "--force: {msg}", "mk": "--force: {msg}"},
    "tf.aa": {"en": "axis and angle of rotation", "mk": "произволна оска и агол на ротација"},
    "tf.aa_trace": {"en": "(2.60) Trag R = {tr}, cos θ = (Trag R − 1)/2 = {c}, θ ∈ [0°, 180°]",
                    "mk": "(2.60) Trag R = {tr}, cos θ = (Trag R − 1)/2 = {c}, θ ∈ [0°, 180°]"},
    "tf.aa_skew": {"en": "(2.62) sin θ = {s}, 2 sin θ · k = [r32−r23, r13−r31, r21−r12]",
                   "mk": "(2.62) sin θ = {s}, 2 sin θ · k = [r32−r23, r13−r31, r21−r12]"},
    "tf.aa_180": {"en": "θ = 180°: sin θ = 0, k from R + I = 2·k·kᵀ; k and −k give the same rotation",
                  "mk": "θ = 180°: sin θ = 0, k од R + I = 2·k·kᵀ; k и −k ја даваат истата ротација"},
    "tf.aa_same": {"en": "(k, θ) and (−k, −θ) are the same rotation", "mk": "(k, θ) и (−k, −θ) се истата ротација"},
    "tf.aa_4x4": {"en": "the rotation part of the 4x4 matrix was used", "mk": "искористен е ротацискиот дел од матрицата 4x4"},
})

# the core's branch labels and family sentences, in Macedonian
_LABELS_MK = {
    "θ = 0": "θ = 0",
    "θ = 0: the identity, every axis k gives it": "θ = 0: единична матрица, секоја оска k ја дава",
    "r ≥ 0": "r ≥ 0",
    "r = 0": "r = 0",
    "r < 0 (α + 180°)": "r < 0 (α + 180°)",
    "r = 0 (point on the z-axis): α is arbitrary": "r = 0 (точка на z-оската): α е произволен",
    "on the z-axis": "на z-оската",
    "point on the z-axis: γ is arbitrary": "точка на z-оската: γ е произволен",
    "point on the z-axis: θ1 is arbitrary": "точка на z-оската: θ1 е произволен",
    "r = 0 (the origin): β and γ are arbitrary": "r = 0 (координатниот почеток): β и γ се произволни",
    "front, elbow up": "напред, лактот горе", "front, elbow down": "напред, лактот долу",
    "back, elbow up": "назад, лактот горе", "back, elbow down": "назад, лактот долу",
    "front, elbow stretched": "напред, лактот испружен", "front, elbow folded": "напред, лактот свиткан",
    "back, elbow stretched": "назад, лактот испружен", "back, elbow folded": "назад, лактот свиткан",
    "at the shoulder, elbow folded": "во рамото, лактот свиткан",
    "wrist point at the shoulder: θ1 and θ2 are arbitrary, θ3 = 180°":
        "точката е во рамото: θ1 и θ2 се произволни, θ3 = 180°",
    "p_x, p_y, p_z": "p_x, p_y, p_z",
}
i18n.register({f"label:{k}": {"en": k, "mk": v} for k, v in _LABELS_MK.items()})


def _numbers(x):
    """Every float in a result's value (arrays, lists, records, solutions, axis-angle pairs)."""
    if isinstance(x, Result):
        yield from _numbers(x.value)
        for st in x.steps:
            yield from _numbers(st.value)
    elif isinstance(x, dict):
        for v in x.values():
            yield from _numbers(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            yield from _numbers(v)
    elif isinstance(x, (np.ndarray, float, int, np.floating)) and not isinstance(x, bool):
        yield from np.asarray(x, dtype=float).ravel()


def emit(r: Result) -> None:
    """output.emit, except that a result which overflowed (∞ or nan from an input such as 1e308)
    is an error (exit 6), not numbers printed as nan."""
    if not all(np.isfinite(v) for v in _numbers(r)):
        raise LimitError("the numbers overflow (a value is too large for double precision, ~1.8e308): "
                         "use smaller inputs")
    _emit(r)


def tl(text: str) -> str:
    """A core label in the current language (unknown labels pass through)."""
    if not text:
        return text
    out = t(f"label:{text}")
    return text if out == f"label:{text}" else out


#: rotations entered with rounded entries pass with a note up to this ‖RᵀR − I‖_F (one limit
#: for every command, see core.transforms)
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
    """Split at ``seps`` outside brackets/parentheses (a tiny splitter, no evaluation)."""
    out, depth, cur = [], 0, []
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth < 0:
                raise InputError(f"unbalanced ')' in {text!r}")
        if depth == 0 and ch in seps:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    if depth != 0:
        raise InputError(f"unbalanced brackets in {text!r}")
    out.append("".join(cur))
    return [s.strip() for s in out if s.strip()]


def values_from(args: list[str], n: int, what: str) -> list[str]:
    """``n`` value texts from ``a b c`` or ``a,b,c`` or ``[a b c]`` (kept as text for the parser)."""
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
        raise InputError(f"{what} needs {n} values, got {len(parts)}: {' '.join(args)}")
    return parts


def scalar(text: str, exact: bool = False):
    return parsing().parse_scalar(text, exact=exact)


def angle(text: str, exact: bool = False):
    return parsing().parse_angle(text, rad=options.current.rad, exact=exact)


def vector(text: str, n: int | None = None) -> np.ndarray:
    return np.asarray(parsing().parse_vector(read(text), n=n), dtype=float)


def fmt_deg(theta: float) -> str:
    from robocalc.cli.output import fmt_angle

    return fmt_angle(theta)


def fmtv(v) -> str:
    from robocalc.cli.output import fmt

    return ", ".join(fmt(x) for x in np.asarray(v, float).ravel())


# ---------------------------------------------------------------- rotation validity (exit 3)

def require_rotation(R, notes: list[str]) -> np.ndarray:
    """R if it is a rotation (rounded entries pass with a note); --force repairs; else exit 3."""
    R = np.asarray(R, dtype=float)
    err, det = tf.rotation_error(R)
    if det > 0 and err <= EXACT_TOL:
        return R
    if det > 0 and err <= ROUNDED_TOL:
        notes.append(t("tf.rounded", e=err, d=det))
        return R
    try:
        Rn, warning = tf.check_rotation(R, tol=ROUNDED_TOL, force=options.current.force)
    except NotARotationError as e:
        raise NotARotationError(str(e).replace("tolerance", "rounding tolerance"),
                                e.orthonormality_error, e.det) from None
    if warning:
        notes.append(t("tf.forced", msg=warning))
    return Rn


def require_transform(T, notes: list[str]) -> np.ndarray:
    """A rigid 4x4 (3x3 rotations are embedded); last row must be [0 0 0 1]."""
    T = np.asarray(T, dtype=float)
    if T.shape == (3, 3):
        return tf.homogeneous(require_rotation(T, notes))
    if T.shape != (4, 4):
        raise InputError(f"a homogeneous transform is 4x4 (or a 3x3 rotation), got {'x'.join(map(str, T.shape))}")
    if np.max(np.abs(T[3] - [0, 0, 0, 1])) > 1e-9:
        if not options.current.force:
            from robocalc.errors import InvalidValueError

            raise InvalidValueError(f"not a homogeneous transform: last row {T[3].tolist()} is not [0 0 0 1]")
        notes.append(t("tf.forced", msg="last row replaced by [0 0 0 1]"))
    return tf.homogeneous(require_rotation(T[:3, :3], notes), T[:3, 3])


# ---------------------------------------------------------------- motion steps

@dataclass
class ParsedStep:
    relative_to: str
    matrix: np.ndarray
    label: str          # book notation, e.g. "R(y,180°)", "Trans(5,0,0)"
    exact: object = None


_PREFIX = {"fixed": "fixed", "f": "fixed", "moving": "moving", "m": "moving"}
_ROT_NAMES = {"rot", "r"}
_TRANS_NAMES = {"trans", "t", "tr"}


def _num_label(x: float) -> str:
    from robocalc.cli.output import fmt

    return fmt(x)


def parse_step(text: str, default: str = "fixed") -> ParsedStep:
    """``[fixed:|moving:]rot(axis, angle)`` / ``trans(dx,dy,dz)`` / a matrix; n,o,a imply moving."""
    s = text.strip()
    rel = None
    head, sep, tail = s.partition(":")
    if sep and head.strip().lower() in _PREFIX and "(" not in head and "[" not in head:
        rel, s = _PREFIX[head.strip().lower()], tail.strip()
    exact = options.current.exact
    if s[:1] in "[{" or s.lower() in ("i", "eye"):
        M = np.eye(4) if s.lower() in ("i", "eye") else np.asarray(parsing().parse_matrix(s), float)
        M = require_transform(M, [])
        return ParsedStep(rel or default, M, "T", _exact_of(M) if exact else None)
    i = s.find("(")
    if i <= 0 or not s.endswith(")"):
        raise InputError(f"cannot read the step {text!r}: write rot(z,90), trans(4,-3,7) or moving:rot(a,-90)")
    name, inner = s[:i].strip().lower(), s[i + 1:-1]
    args = split_top(inner, ",")
    if name in _TRANS_NAMES:
        if len(args) == 1:
            args = values_from(args, 3, "trans")
        if len(args) != 3:
            raise InputError(f"trans needs 3 values (dx, dy, dz), got {len(args)} in {text!r}")
        d = [float(scalar(a)) for a in args]
        ex = None
        if exact:
            ex = _exact_trans([scalar(a, exact=True) for a in args])
        return ParsedStep(rel or default, tf.trans(*d), f"Trans({','.join(_num_label(x) for x in d)})", ex)
    if name in _ROT_NAMES:
        if len(args) not in (2, 3):
            raise InputError(f"rot needs (axis, angle) or (axis, angle, point), got {len(args)} in {text!r}")
        ax, th_text = args[0], args[1]
        th = float(angle(th_text))
        point = vector(args[2], 3) if len(args) == 3 else None
        axl = ax.strip().lower()
        if axl in tf.AXES:
            implied = "moving" if axl in tf.MOVING_AXES else "fixed"
            if rel is not None and rel != implied:
                other = "xyz"["noa".index(axl)] if axl in "noa" else "noa"["xyz".index(axl)]
                raise InputError(f"{axl} is an axis of the {implied} frame; write {rel}:rot({other},...)"
                                 f" or rot({axl},...) without the prefix")
            rel = implied
            M = tf.rot(axl, th) if point is None else tf.rot_about_axis(np.eye(3)[tf.AXES[axl]], th, point)
            label = f"R({axl},{fmt_deg(th)})"
            ex = _exact_rot(axl, angle(th_text, exact=True), point) if exact else None
        else:
            k = vector(ax, 3)
            M = tf.rot_about_axis(k, th, point)
            label = f"R([{fmtv(tf.unit_axis(k)[0])}],{fmt_deg(th)})"
            ex = _exact_rot(k, angle(th_text, exact=True), point) if exact else None
        return ParsedStep(rel or default, M, label, ex)
    raise InputError(f"unknown step {name!r} in {text!r}: use rot(...) or trans(...)")


def parse_product(text: str, default: str = "fixed") -> ParsedStep:
    """``A·B·C`` (or ``A*B*C``): the matrix product in the order written, as the book prints it
    (``Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)``, Ex. 2.10), one step of the sequence."""
    s = text.strip()
    rel = None
    head, sep, tail = s.partition(":")
    if sep and head.strip().lower() in _PREFIX and "(" not in head and "[" not in head:
        rel, s = _PREFIX[head.strip().lower()], tail
    factors = split_top(s, "·*")
    if any(len(split_top(f, " \t\n;")) != 1 for f in factors):
        raise InputError(f"{text.strip()!r} mixes a product (·, *) with a list of steps: write either the "
                         "product in matrix order, rot(y,90)·trans(1,0,0), or the steps in time order, "
                         "'trans(1,0,0) rot(y,90)'")
    parsed = [parse_step(f, default) for f in factors]
    M = np.eye(4)
    for p in parsed:
        M = M @ p.matrix
    ex = None
    if options.current.exact:
        import sympy as sp

        ex = sp.eye(4)
        for p in parsed:
            ex = ex * p.exact
    return ParsedStep(rel or default, M, "·".join(p.label for p in parsed), ex)


def parse_steps(args: list[str], default: str = "fixed") -> list[ParsedStep]:
    """Steps in time order (separated by spaces, newlines or ';'); a product ``A·B`` is one step."""
    steps: list[ParsedStep] = []
    for a in args:
        text = read(a)
        if len(split_top(text, "·*")) > 1:
            steps.append(parse_product(text, default))
            continue
        for piece in split_top(text, " \t\n;"):
            steps.append(parse_step(piece, default))
    if not steps:
        raise InputError("no steps given: e.g. robocalc chain 'rot(z,90)' 'trans(4,-3,7)'")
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

def _exact_trans(d):
    import sympy as sp

    M = sp.eye(4)
    M[0, 3], M[1, 3], M[2, 3] = d
    return M


def _exact_rot(axis, theta, point=None):
    import sympy as sp

    c, s = sp.cos(theta), sp.sin(theta)
    if isinstance(axis, str):
        i = tf.AXES[axis]
        j, k = (i + 1) % 3, (i + 2) % 3
        R = sp.eye(3)
        R[j, j], R[j, k], R[k, j], R[k, k] = c, -s, s, c
    else:
        kv = sp.Matrix([sp.nsimplify(float(x), rational=True) for x in axis])
        kv = kv / sp.sqrt(sum(x ** 2 for x in kv))
        K = sp.Matrix([[0, -kv[2], kv[1]], [kv[2], 0, -kv[0]], [-kv[1], kv[0], 0]])
        R = c * sp.eye(3) + s * K + (1 - c) * kv * kv.T
    M = sp.eye(4)
    M[:3, :3] = R
    if point is not None:
        p = [sp.nsimplify(float(x), rational=True) for x in point]
        M = _exact_trans(p) * M * _exact_trans([-x for x in p])
    return sp.simplify(M)


def _exact_of(M):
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
        return _exact_of(M)
    E = sp.Matrix(parsing().parse_matrix_exact(text))
    if any(isinstance(e, sp.Rational) and e.q > 10 ** 6 for e in E):
        return _exact_of(np.array(E.evalf(), dtype=float))
    return E


def _exact_product(steps: list[ParsedStep], start=None):
    import sympy as sp

    T = sp.eye(4) if start is None else start
    for s in steps:
        T = s.exact * T if s.relative_to == "fixed" else T * s.exact
    return sp.simplify(T)


# ---------------------------------------------------------------- commands

def _kind(M) -> str:
    return "rotation" if np.asarray(M).shape == (3, 3) else "transform"


def cmd_point(
    p: List[str] = typer.Argument(..., metavar="P", help="The point: 4,6,7 or '[4 6 7]' or 4 6 7."),
    w: Optional[str] = typer.Option(None, "--w", help="Scale factor w (2.6): stored components are w·p."),
    direction: bool = typer.Option(False, "--direction", help="A direction vector (w = 0)."),
    unit: bool = typer.Option(False, "--unit", help="Normalise to a unit direction vector (w = 0)."),
) -> None:
    """Homogeneous column of a point or direction (2.5)–(2.6), Example 2.1.

    robocalc point 4,6,7 --w 3      robocalc point 4,6,7 --unit      robocalc point 12,18,21,3
    """
    if len(p) == 1:
        p = [read(p[0])]         # stdin is read once, for both tries
    try:
        parts = values_from(p, 3, "a point")
    except InputError as e3:
        try:
            parts = values_from(p, 4, "a homogeneous point")
        except InputError:
            raise e3 from None
        _point_from_homogeneous(parts, w is not None or direction or unit)
        return
    vals = np.array([float(scalar(x)) for x in parts])
    notes: list[str] = []
    m = float(np.max(np.abs(vals)))
    n = m * float(np.linalg.norm(vals / m)) if 0 < m < np.inf else m   # no overflow for 1e300
    if unit or direction:
        if unit:
            if m == 0:
                raise InputError("the zero vector has no direction")
            vals = (vals / m) / (n / m)
            notes.append(t("tf.norm", n=_num_label(n)))
        value, title = np.r_[vals, 0.0], t("tf.unit" if unit else "tf.direction")
    else:
        wv = 1.0 if w is None else float(scalar(w))
        with np.errstate(over="ignore", invalid="ignore"):   # an overflow is reported by emit
            h = np.r_[vals * (wv if wv != 0 else 1.0), wv]
        value, title = h, (t("tf.point", w=_num_label(wv)) if wv != 0 else t("tf.direction"))
    r = Result("vector", value, title=title, labels=["x", "y", "z", "w"], notes=notes)
    if options.current.exact:
        import sympy as sp

        ex = [scalar(x, exact=True) for x in values_from(p, 3, "a point")]
        if unit:
            nn = sp.sqrt(sum(e ** 2 for e in ex))
            r.exact = [sp.nsimplify(e / nn) for e in ex] + [0]
        elif direction:
            r.exact = ex + [0]
        else:
            we = scalar(w, exact=True) if w is not None else sp.Integer(1)
            r.exact = ([e * we for e in ex] if we != 0 else ex) + [we]
    emit(r)


def _point_from_homogeneous(parts: list[str], other_options: bool) -> None:
    """[x y z w] -> the point (x/w, y/w, z/w) (2.6); w = 0 is a direction (2.5)."""
    if other_options:
        raise InputError("a point of 4 entries is already homogeneous: drop --w, --direction and --unit")
    h = np.array([float(scalar(x)) for x in parts])
    if h[3] == 0:
        r = Result("vector", h[:3], title=t("tf.direction"), labels=["x", "y", "z"],
                   notes=[t("tf.no_point")])
    else:
        r = Result("point", h[:3] / h[3], title=t("tf.dehom", w=_num_label(h[3])), labels=["p_x", "p_y", "p_z"])
    if options.current.exact:
        ex = [scalar(x, exact=True) for x in parts]
        r.exact = ex[:3] if ex[3] == 0 else [e / ex[3] for e in ex[:3]]
    emit(r)


def cmd_trans(
    d: List[str] = typer.Argument(..., metavar="DX DY DZ", help="Displacements (also '4,-3,7')."),
) -> None:
    """Trans(dx, dy, dz), a pure translation (2.29).

    robocalc trans 5 7 4
    """
    parts = values_from(d, 3, "trans")
    vals = [float(scalar(x)) for x in parts]
    r = Result("transform", tf.trans(*vals), title=f"Trans({', '.join(_num_label(x) for x in vals)})")
    if options.current.exact:
        r.exact = _exact_trans([scalar(x, exact=True) for x in parts])
    emit(r)


def cmd_rot(
    axis: str = typer.Argument(..., help="x, y, z (fixed frame), n, o, a (moving frame) or a vector '1,1,1'."),
    theta: str = typer.Argument(..., metavar="ANGLE", help="Angle: 30 (degrees), 30deg, pi/6, 0.5rad."),
    point: Optional[str] = typer.Option(None, "--point", help="The axis passes through this point (2.49)."),
    three: bool = typer.Option(False, "--3x3", help="Print the 3x3 rotation matrix, not the 4x4."),
) -> None:
    """Rot(axis, θ): elementary rotation (2.44)–(2.46) or about any axis k (2.59), (2.49).

    robocalc rot y 90 --3x3        robocalc rot 1,1,1 120        robocalc rot z 90 --point 1,0,0
    """
    th = float(angle(theta))
    notes: list[str] = []
    p0 = vector(point, 3) if point is not None else None
    if three and p0 is not None:
        raise InputError("--point gives a 4x4 transform; drop --3x3")
    axl = axis.strip().lower()
    r = Result("transform", None, notes=notes)
    if axl in tf.AXES:
        k = np.eye(3)[tf.AXES[axl]]
        title = f"R({axl}, {fmt_deg(th)})"
        exact_axis = axl
    else:
        k = vector(axis, 3)
        ku, n = tf.unit_axis(k)
        if abs(n - 1) > 1e-12:
            notes.append(t("tf.normalised", k=fmtv(ku), n=_num_label(n)))
        title = f"R(k, {fmt_deg(th)}), k = [{fmtv(ku)}]"
        exact_axis = k
        a, b = tf.axis_decomposition(k)
        r.step(t("tf.decomp", a=fmt_deg(a), b=fmt_deg(b)), "rotation", tf.rot_axis3(k, th))
    if p0 is not None:
        notes.append(t("tf.through", p=fmtv(p0)))
        M = tf.rot_about_axis(k, th, p0)
    else:
        M = tf.rot3(axl, th) if axl in tf.AXES else tf.rot_axis3(k, th)
        if not three:
            M = tf.homogeneous(M)
    r.value, r.kind, r.title = M, _kind(M), title
    if options.current.exact:
        ex = _exact_rot(exact_axis, angle(theta, exact=True), p0)
        r.exact = ex[:3, :3] if three else ex
    emit(r)


def cmd_chain(
    steps: List[str] = typer.Argument(..., metavar="STEP...",
                                      help="Motions in time order: rot(z,90) trans(4,-3,7) rot([1,1,0],30) "
                                           "moving:trans(0,0,5). x/y/z steps are about the fixed frame "
                                           "(pre-multiply), n/o/a about the moving one (post-multiply)."),
    start: Optional[str] = typer.Option(None, "--start", help="Initial frame (default I): matrix or steps."),
    apply_to: Optional[str] = typer.Option(None, "--apply", help="Transform this attached point P_noa."),
    w: Optional[str] = typer.Option(None, "--w", help="Scale factor of the --apply point (0 = direction)."),
    default: str = typer.Option("fixed", "--default", help="Frame of trans(...)/vector-axis steps "
                                                            "without a prefix: fixed or moving."),
    inverse: bool = typer.Option(False, "--inverse", help="Print the inverse of the product (2.83)."),
) -> None:
    """Compose motions (2.67)–(2.69), §2.5; Examples 2.7–2.10.

    Quote each step (the shell treats parentheses specially).

    A step: rot(axis,angle[,point]), trans(dx,dy,dz) or a 4x4 matrix; prefix fixed: or moving:.
    A product A·B·C (or A*B*C) is the matrix product in the order written, as the book prints it.

    robocalc chain 'trans(-4,-2,0)' 'rot(x,180)' 'rot(y,90)' --apply 4,2,6
    robocalc chain 'rot(y,pi)' 'rot(a,-pi/2)' 'trans(5,0,0)' 'moving:trans(0,0,5)' --apply -3,5,-5
    """
    default = default.strip().lower()
    if default not in ("fixed", "moving"):
        raise InputError("--default is fixed or moving")
    opts = options.current
    notes: list[str] = []
    parsed = parse_steps(steps, default)
    T0 = read_transform(start, notes) if start is not None else None
    start_label = "T₀" if start is not None else None
    T, partial = tf.compose([(p.relative_to, p.matrix) for p in parsed], start=T0)
    product = book_product(parsed, start_label)
    steps_out: list[Result] = []
    if T0 is not None:
        steps_out.append(Result("transform", T0, title=t("tf.start")))
    for i, (p, M) in enumerate(zip(parsed, partial), 1):
        rel = t("tf.fixed") if p.relative_to == "fixed" else t("tf.moving")
        steps_out.append(Result("transform", M, title=t("tf.step", i=i, rel=rel, m=p.label,
                                                          prod=book_product(parsed[:i], start_label))))
    exact_T = None
    if opts.exact:
        exact_T = _exact_product(parsed, _exact_of(T0) if T0 is not None else None)
    if inverse:
        Ti = tf.inverse_transform(T)
        r = Result("transform", Ti, title=f"({product})⁻¹", notes=notes, steps=steps_out,
                   meta={"product": product, "transform": T})
        steps_out.append(Result("transform", T, title=product))
        if exact_T is not None:
            import sympy as sp

            r.exact = sp.simplify(exact_T.inv())
        emit(r)
        return
    if apply_to is None:
        r = Result("transform", T, title=product, notes=notes, steps=steps_out, meta={"product": product})
        r.exact = exact_T
        emit(r)
        return
    apply_to = read(apply_to)    # stdin once: the exact form below reads the text again
    pv = vector(apply_to)
    _check_w(pv, w)
    wv = 1.0 if w is None else float(scalar(w))
    steps_out.append(Result("transform", T, title=product))
    h = tf.apply(T, pv, w=wv)
    if (pv.size == 4 and pv[3] == 0) or (pv.size == 3 and wv == 0):
        notes.append(t("tf.direction_note"))
        r = Result("vector", h[:3], title=t("tf.applied", prod=product), notes=notes, steps=steps_out,
                   labels=None, meta={"homogeneous": h, "transform": T, "product": product})
    else:
        r = Result("point", tf.dehomogenise(h), title=t("tf.applied", prod=product), notes=notes,
                   steps=steps_out, meta={"homogeneous": h, "transform": T, "product": product})
    if exact_T is not None and pv.size == 3 and wv == 1:
        import sympy as sp

        pe = sp.Matrix([scalar(x, exact=True) for x in split_top(read(apply_to).strip().strip("[]"), ", ")] + [1])
        r.exact = list(sp.simplify(exact_T * pe)[:3])
    emit(r)


def _check_w(pv: np.ndarray, w: str | None) -> None:
    if w is not None and pv.size == 4:
        raise InputError("--w goes with a 3-coordinate point; a point of 4 entries is already homogeneous "
                         "(its last entry is w)")


def cmd_apply(
    T: str = typer.Argument(..., help="The transform: a 4x4 (or 3x3) matrix, JSON, or steps 'rot(y,90)'."),
    p: List[str] = typer.Argument(..., metavar="POINT", help="The point: 3,1,5 (or 4 homogeneous entries)."),
    w: Optional[str] = typer.Option(None, "--w", help="Scale factor w (0 = direction vector)."),
) -> None:
    """T·P for an attached point or direction (2.5)–(2.6), (2.35); Example 2.5.

    robocalc apply 'rot(y,90)' 3,1,5
    """
    notes: list[str] = []
    M = read_transform(T, notes)
    pv = vector(p[0]) if len(p) == 1 else np.array([float(scalar(x)) for x in p])
    _check_w(pv, w)
    wv = 1.0 if w is None else float(scalar(w))
    h = tf.apply(M, pv, w=wv)
    r = Result("point", tf.dehomogenise(h), title="T·P", notes=notes, meta={"homogeneous": h})
    if (pv.size == 4 and pv[3] == 0) or (pv.size == 3 and wv == 0):
        r.kind, r.value = "vector", h[:3]
        notes.append(t("tf.direction_note"))
    r.step("T", "transform", M)
    r.step("T·[w·p; w]", "vector", h, labels=["x", "y", "z", "w"])
    emit(r)


def cmd_inverse(
    T: str = typer.Argument(..., help="A rigid 4x4 transform, a 3x3 rotation, JSON, or steps."),
) -> None:
    """Inverse of a homogeneous transform (2.83)–(2.84) or rotation (2.80)–(2.82); Ex. 2.11–2.12.

    robocalc inverse '[1 0 0 4; 0 0.707 -0.707 5; 0 0.707 0.707 7; 0 0 0 1]'
    """
    notes: list[str] = []
    s = read(T)
    raw = read_matrix(s)
    if raw.shape == (3, 3):
        R = require_rotation(raw, notes)
        r = Result("rotation", R.T.copy(), title=t("tf.inverse") + " = Rᵀ", notes=notes)
        if options.current.exact:
            r.exact = exact_input(s, raw).T
        emit(r)
        return
    M = require_transform(raw, notes) if not looks_like_steps(s) else raw
    Rm, pv = M[:3, :3], M[:3, 3]
    Ti = tf.homogeneous(Rm.T, -Rm.T @ pv)
    r = Result("transform", Ti, title=t("tf.inverse"), notes=notes)
    from robocalc.cli.output import fmt

    for i, c in enumerate("noa"):
        col = Rm[:, i]
        # the book writes it out as −4(1) − 5(0) − 7(0) (Ex. 2.12)
        expr = " ".join(f"{'−' if j == 0 else '− '}{fmt(pv[j])}({fmt(col[j])})" for j in range(3))
        r.step(t("tf.inv_row", i=i + 1, c=c, expr=expr), "scalar", Ti[i, 3])
    e = float(np.max(np.abs(M @ Ti - np.eye(4))))
    if e > 1e-9:
        notes.append(t("tf.check_ti", e=e))
    if options.current.exact:
        import sympy as sp

        E = exact_input(s, M)
        Re, pe = E[:3, :3], E[:3, 3]
        Ie = sp.eye(4)
        Ie[:3, :3] = Re.T
        Ie[:3, 3] = -Re.T * pe
        r.exact = sp.simplify(Ie)
    emit(r)


def cmd_axis_angle(
    R: str = typer.Argument(..., help="A rotation matrix (3x3, or the rotation part of a 4x4); "
                                      "with --to-matrix the axis k."),
    theta: Optional[str] = typer.Argument(None, metavar="[THETA]", help="With --to-matrix: the angle."),
    to_matrix: bool = typer.Option(False, "--to-matrix", help="The other way: k, θ -> R(k, θ) (2.59), "
                                                              "same as 'rot K THETA --3x3'."),
) -> None:
    """Axis k and angle θ of a rotation (2.60)–(2.63), both (k, θ) and (−k, −θ); Example 2.6.

    robocalc axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]'
    robocalc axis-angle --to-matrix 1,-2,-2 73.74
    """
    from robocalc.core.axis_angle import angle_from_trace, axis_angle_from_matrix, skew_vector
    from robocalc.cli.output import fmt

    if to_matrix or theta is not None:
        if not (to_matrix and theta is not None):
            raise InputError("k and θ go with --to-matrix: robocalc axis-angle --to-matrix 1,1,0 30")
        cmd_rot(R, theta, point=None, three=True)
        return
    notes: list[str] = []
    s = read(R)
    M = read_matrix(s)
    if M.shape == (4, 4):
        notes.append(t("tf.aa_4x4"))
        M = M[:3, :3]
    if M.shape != (3, 3):
        raise InputError(f"a rotation matrix is 3x3, got {'x'.join(map(str, M.shape))}")
    M = require_rotation(M, notes)
    sols = axis_angle_from_matrix(M, tol=1.0)   # validity was decided above
    out = Result("solutions", [], title=t("tf.aa"), notes=notes)
    tr = float(np.trace(M))
    out.step(t("tf.aa_trace", tr=fmt(tr), c=fmt((tr - 1) / 2)), "angle", angle_from_trace(M), labels=["θ"])
    v = skew_vector(M)
    out.step(t("tf.aa_skew", v=fmtv(v), s=fmt(np.linalg.norm(v) / 2)), "vector", v)
    for sol in sols:
        k, th = sol.values[:3], float(sol.values[3])
        sub = Result("axis_angle", (k, th), title=tl(sol.label))
        if sol.family:
            sub.notes.append(tl(sol.family))
            sub.meta.update(family=sol.family, free=list(sol.free))
        out.value.append(sub)
    if len(sols) == 2 and abs(abs(sols[0].values[3]) - np.pi) < 1e-9:
        out.notes.append(t("tf.aa_180"))
    elif len(sols) == 2:
        out.notes.append(t("tf.aa_same"))
    if options.current.exact:
        _exact_axis_angle(exact_input(s, read_matrix(s)), out)
    emit(out)


def _exact_axis_angle(E, out: Result) -> None:
    import sympy as sp

    if E.shape == (4, 4):
        E = E[:3, :3]
    c = sp.nsimplify((E.trace() - 1) / 2)
    v = sp.Matrix([E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]])
    sn = sp.sqrt(sp.nsimplify(1 - c ** 2))
    th = sp.acos(c)
    # exact angles stay radian expressions (acos(7/25), pi) in either unit: read back, an
    # expression with pi or acos is radians (the parser's rule), so 180*acos(7/25)/pi would not be
    deg = sp.simplify
    if sn == 0:
        if c == -1 and len(out.value) == 2:
            # θ = 180°: (R + Rᵀ)/2 + I = 2·k·kᵀ, the column of the largest diagonal entry gives k
            B = ((E + E.T) / 2 + sp.eye(3)) / 2
            i = max(range(3), key=lambda j: float(B[j, j]))
            k = [sp.simplify(B[j, i] / sp.sqrt(B[i, i])) for j in range(3)]
            num = np.asarray(out.value[0].value[0], dtype=float)
            if float(np.dot([float(x) for x in k], num)) < 0:
                k = [-x for x in k]
            for sub, sign in zip(out.value, (1, -1)):
                sub.exact = ([sign * x for x in k], deg(sp.pi))
        return
    k = [sp.simplify(x / (2 * sn)) for x in v]
    for sub, sign in zip(out.value, (1, -1)):
        sub.exact = ([sign * x for x in k], deg(sign * th))


def register(app: typer.Typer) -> None:
    app.command("point", context_settings=CTX)(cmd_point)
    app.command("trans", context_settings=CTX)(cmd_trans)
    app.command("rot", context_settings=CTX)(cmd_rot)
    app.command("chain", context_settings=CTX)(cmd_chain)
    app.command("apply", context_settings=CTX)(cmd_apply)
    app.command("inverse", context_settings=CTX)(cmd_inverse)
    app.command("axis-angle", context_settings=CTX)(cmd_axis_angle)
