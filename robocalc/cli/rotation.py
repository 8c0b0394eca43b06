"""Orientation commands (§2.7.2): ``euler``, ``rpy``, ``angles`` (matrix → angles, every branch) and
``convert FROM TO VALUE`` between matrix, Euler ZYZ, ZXZ, RPY, any of the 12 sequences, quaternion and
axis-angle.

A matrix may be 3x3 or a 4x4 homogeneous transform (its rotation part is used). It must be a rotation
to within ‖RᵀR − I‖_F ≤ 5e-3, which accepts the book's matrices printed to 3–4 decimals (a 3-decimal
rounding of a rotation stays below 2.5e-3) and is then used as printed, as the book does, with a note;
a larger error is exit 3 unless ``--force`` (then the nearest rotation, by SVD, is used). No sympy here unless ``--exact`` is given.
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, angle_value, emit, fmt_angle, fmt_sig
from robocalc.cli.read import CTX, parsing, read_angles, read_axis, read_quaternion, read_rotation, read_seq
from robocalc.core.notes import note
from robocalc.errors import InputError
from robocalc.messages import render

#: below this |sin θ| (proper) or |cos θ| (Tait-Bryan) the answer gets a "close to gimbal lock" note
NEAR_GIMBAL = 1e-3

i18n.register({
    "rot.title.zyz": {"en": "Euler angles ZYZ (moving axes): R = Rz(φ)·Ry(θ)·Rz(ψ)",
                      "mk": "Ојлерови агли ZYZ (подвижни оски): R = Rz(φ)·Ry(θ)·Rz(ψ)"},
    "rot.title.zxz": {"en": "Euler angles ZXZ (moving axes): R = Rz(φ)·Rx(θ)·Rz(ψ)",
                      "mk": "Ојлерови агли ZXZ (подвижни оски): R = Rz(φ)·Rx(θ)·Rz(ψ)"},
    "rot.title.rpy": {"en": "RPY angles (moving axes): R = Rz(φ)·Ry(ϑ)·Rx(η)",
                      "mk": "RPY агли (подвижни оски): R = Rz(φ)·Ry(ϑ)·Rx(η)"},
    "rot.title.seq": {"en": "{kind} angles {seq} about {axes} axes: R = {product}",
                      "mk": "{kind} агли {seq} околу {axes} оски: R = {product}"},
    "rot.kind.proper": {"en": "Euler", "mk": "Ојлерови"},
    "rot.kind.tb": {"en": "Tait-Bryan", "mk": "Тејт-Брајанови"},
    "rot.axes.moving": {"en": "moving", "mk": "подвижните"},
    "rot.axes.fixed": {"en": "fixed", "mk": "неподвижните"},
    "rot.yaw": {"en": "yaw", "mk": "скршнување"},
    "rot.pitch": {"en": "pitch", "mk": "подигање"},
    "rot.roll": {"en": "roll", "mk": "валање"},
    "rot.family": {"en": "{combo} = {value}: only the {kind} is determined ({mid} = {locked}, gimbal lock); "
                         "{free} set to 0",
                   "mk": "{combo} = {value}: определен е само {kind} ({mid} = {locked}, сингуларитет на "
                         "координатите); избрано е {free} = 0"},
    "rot.sum": {"en": "sum", "mk": "збирот"},
    "rot.difference": {"en": "difference", "mk": "разликата"},
    "rot.gimbal_label": {"en": "{mid} = {locked} (gimbal lock)",
                         "mk": "{mid} = {locked} (сингуларитет на координатите)"},
    "rot.near_gimbal": {"en": "close to gimbal lock ({measure} = {value}): the angles are sensitive to rounding",
                        "mk": "блиску до сингуларитет ({measure} = {value}): аглите се чувствителни на заокружување"},
    "rot.steps.differs": {"en": "on this rounded matrix the book's sequential formulas differ from the result "
                                "(general formula) by up to {d}",
                          "mk": "за оваа заокружена матрица формулите од книгата се разликуваат од резултатот "
                                "(општата формула) до {d}"},
    "rot.steps.branch": {"en": "atan2 arguments, {label}", "mk": "аргументи на atan2, {label}"},
    "rot.steps.book": {"en": "the book's formulas {eq}", "mk": "формулите од книгата {eq}"},
    "rot.steps.general": {"en": "general formula for {seq} (moving axes {mseq})",
                          "mk": "општа формула за {seq} (подвижни оски {mseq})"},
    "rot.steps.gimbal": {"en": "gimbal lock: R·R{axis}({locked})ᵀ = R{first}({combo})",
                         "mk": "сингуларитет: R·R{axis}({locked})ᵀ = R{first}({combo})"},
    "rot.exact": {"en": "exact", "mk": "точно"},
    "rot.col.angle": {"en": "angle", "mk": "агол"},
    "rot.col.formula": {"en": "formula", "mk": "формула"},
    "rot.col.value": {"en": "value", "mk": "вредност"},
    "rot.exact_none": {"en": "no exact form: the matrix is not exactly a rotation",
                       "mk": "нема точна форма: матрицата не е точно ротациска"},
    "rot.matrix": {"en": "rotation matrix R", "mk": "ротациска матрица R"},
    "rot.quat": {"en": "unit quaternion q = w + xi + yj + zk (w ≥ 0 chosen; −q is the same rotation)",
                 "mk": "единичен кватернион q = w + xi + yj + zk (избран w ≥ 0; −q е истата ротација)"},
    "rot.axis_angle": {"en": "axis k and angle θ: R = Rot(k, θ)", "mk": "оска k и агол θ: R = Rot(k, θ)"},
})

BOOK_EQ = {"zyz": "(2.112)", "zxz": "(2.120)–(2.122)", "zyx": "(2.128)", "zxy": "(2.138)"}


# ---------------------------------------------------------------- naming

def angle_names(seq: str) -> tuple[str, str, str]:
    from robocalc.core.euler import RPY_NAMES

    if seq == "zyx":
        return RPY_NAMES
    return ("φ", "θ", "ψ") if seq[0] == seq[2] else ("θ1", "θ2", "θ3")


def angle_labels(seq: str, axes: str, rpy: bool = False) -> list[str]:
    names = angle_names(seq)
    if rpy:
        return [f"{names[0]} ({i18n.t('rot.yaw')})", f"{names[1]} ({i18n.t('rot.pitch')})",
                f"{names[2]} ({i18n.t('rot.roll')})"]
    return list(names)


def _title(seq: str, axes: str, rpy: bool = False) -> str:
    if axes == "moving" and seq == "zyz":
        return i18n.t("rot.title.zyz")
    if axes == "moving" and seq == "zxz":
        return i18n.t("rot.title.zxz")
    if axes == "moving" and seq == "zyx" and rpy:
        return i18n.t("rot.title.rpy")
    names = angle_names(seq)
    factors = [f"R{seq[n]}({names[n]})" for n in range(3)]
    product = "·".join(factors if axes == "moving" else factors[::-1])
    kind = i18n.t("rot.kind.proper" if seq[0] == seq[2] else "rot.kind.tb")
    return i18n.t("rot.title.seq", kind=kind, seq=seq.upper(), axes=i18n.t(f"rot.axes.{axes}"), product=product)


# ---------------------------------------------------------------- matrix → angles

def angles_result(R: np.ndarray, seq: str, axes: str, *, rpy: bool = False, notes: list[str] | None = None,
                  raw: str | None = None) -> Result:
    """All branches of ``R`` as a ``solutions`` Result with steps (and exact angles with --exact)."""
    from robocalc.core import euler

    names = angle_names(seq)
    sols = euler.angles_from_matrix(R, seq, axes, names=names)
    labels = angle_labels(seq, axes, rpy)
    out = Result("solutions", [], title=_title(seq, axes, rpy), notes=list(notes or []),
                 meta={"sequence": seq, "axes": axes, "names": list(names)})
    exact = _exact_angles(raw, seq, axes, len(sols), out.notes) if options.current.exact and raw else None
    for n, s in enumerate(sols):
        sub_notes: list[str] = []
        meta: dict = {}
        if s.family:
            c = s.meta["combination"]
            mid = names[1]
            text = i18n.t("rot.family", combo=c["text"], value=fmt_angle(c["value"]),
                          kind=i18n.t("rot.sum" if c["kind"] == "sum" else "rot.difference"),
                          mid=mid, locked=fmt_angle(c["middle"]), free=names[0])
            sub_notes.append(text)
            meta = {"family": text, "free": list(s.free),
                    "combination": {"angles": c["text"], "coefficients": c["coefficients"],
                                    "value": angle_value(c["value"])}}
            title = i18n.t("rot.gimbal_label", mid=mid, locked=fmt_angle(c["middle"]))
            axis_letter = (seq if axes == "moving" else seq[::-1])[1]
            first_letter = (seq if axes == "moving" else seq[::-1])[0]
            out.step(i18n.t("rot.steps.gimbal", axis=axis_letter, locked=fmt_angle(c["middle"]),
                            first=first_letter, combo=c["text"]), "angle", c["value"], labels=[c["text"]])
        else:
            title = render(s.label)
            if s.meta.get("middle_measure", 1.0) < NEAR_GIMBAL:
                measure = f"|sin {names[1]}|" if seq[0] == seq[2] else f"|cos {names[1]}|"
                sub_notes.append(i18n.t("rot.near_gimbal", measure=measure, value=fmt_sig(s.meta['middle_measure'])))
            if s.meta.get("near_gimbal") is not None:   # the family these branches approach (issue 8)
                sub_notes.append(render(s.meta["near_gimbal"]))
            _steps_for_branch(out, R, seq, axes, s, names)
        sub = Result("angles", s.values, title=title, labels=labels, notes=sub_notes, meta=meta)
        if exact is not None and _agrees(exact[n], s.values):
            sub.exact = exact[n]   # shown after each angle: φ = 30° (π/6)
        out.value.append(sub)
    return out


def _steps_for_branch(out: Result, R, seq: str, axes: str, s, names) -> None:
    from robocalc.core import euler

    book = euler.book_atan2_arguments(R, seq, s.values) if axes == "moving" else None
    args = book if book is not None else s.meta["atan2"]
    how = (i18n.t("rot.steps.book", eq=BOOK_EQ[seq]) if book is not None else
           i18n.t("rot.steps.general", seq=seq.upper(), mseq=(seq if axes == "moving" else seq[::-1]).upper()))
    from robocalc.core.solutions import wrap_angle

    rows = []
    worst = 0.0
    for nm, (y, x, yt, xt), v in zip(names, args, s.values):
        a = math.atan2(y, x)
        worst = max(worst, abs(wrap_angle(a - float(v))))
        rows.append({"angle": nm, "formula": f"atan2({yt}, {xt})", "y": float(y), "x": float(x),
                     "value": angle_value(a)})
    notes = [i18n.t("rot.steps.differs", d=fmt_angle(worst))] if worst > 1e-9 else []
    out.step(f"{i18n.t('rot.steps.branch', label=render(s.label))} — {how}", "table", rows, notes=notes,
             meta={"columns": ["angle", "formula", "y", "x", "value"], "unit": "rad" if options.current.rad else "deg",
                   "headers": {"angle": i18n.t("rot.col.angle"), "formula": i18n.t("rot.col.formula"),
                               "value": i18n.t("rot.col.value") + (" (rad)" if options.current.rad else " (°)")}})


def _agrees(exact_values, values) -> bool:
    """The exact triple evaluates to the numeric one (mod 2π): a guard on the symbolic path."""
    try:
        d = np.array([float(e) for e in exact_values]) - np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        return False
    return bool(np.all(np.abs((d + math.pi) % (2 * math.pi) - math.pi) < 1e-9))


def _exact_angles(raw: str, seq: str, axes: str, count: int, notes: list[str]):
    """Exact angles for an exactly orthonormal input (sympy, only with --exact)."""
    from robocalc.core import euler

    p = parsing()
    try:
        M = p.parse_matrix_exact(raw)
    except Exception:  # noqa: BLE001 - exact form is best effort
        return None
    res = euler.angles_from_matrix_exact(M, seq, axes)
    if res is None or len(res) != count:
        notes.append(i18n.t("rot.exact_none"))
        return None
    return res


def exact_angle(x: float):
    """A float angle (radians) as an exact multiple of π when its degree value is a simple fraction
    (denominator ≤ 100): 30° -> π/6. Best effort for --exact; ``None`` otherwise. Imports sympy."""
    from fractions import Fraction

    import sympy as sp

    deg = math.degrees(x)
    f = Fraction(deg).limit_denominator(100)
    if abs(float(f) - deg) > 1e-9:
        return None
    return sp.Rational(f.numerator, f.denominator) * sp.pi / 180


def _exact_euler_matrix(ang, seq: str, axes: str):
    import sympy as sp

    from robocalc.core.symbolic import rot3_symbolic

    ex = [exact_angle(float(a)) for a in ang]
    if any(e is None for e in ex):
        return None
    M = [rot3_symbolic(seq[n], ex[n]) for n in range(3)]
    out = M[0] * M[1] * M[2] if axes == "moving" else M[2] * M[1] * M[0]
    return out.applyfunc(sp.nsimplify).applyfunc(sp.simplify)


def _exact_axis_angle_matrix(k, th):
    import sympy as sp

    t = exact_angle(float(th))
    kk = [sp.nsimplify(float(c)) for c in k]
    if t is None or any(abs(float(e) - float(c)) > 1e-12 for e, c in zip(kk, k)):
        return None
    u = sp.Matrix(kk) / sp.sqrt(sum(e * e for e in kk))
    K = sp.Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return (sp.eye(3) + sp.sin(t) * K + (1 - sp.cos(t)) * K * K).applyfunc(sp.simplify)


# ---------------------------------------------------------------- commands

def _matrix_arg(help_: str = "Rotation matrix (3x3) or homogeneous transform (4x4): "
                             "'\\[r11 r12 r13; r21 r22 r23; r31 r32 r33]', JSON, '-' (stdin) or @file."):
    return typer.Argument(..., help=help_, show_default=False)


def cmd_euler(
    matrix: str = _matrix_arg(),
    seq: str = typer.Option("zyz", "--seq", help="A proper Euler sequence: zyz (the book's default), zxz, ..."),
) -> None:
    """Matrix → Euler angles, ZYZ by default (2.112), both branches; gimbal lock (θ = 0, 180°) explained.

    Example 2.17:  robocalc euler '[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]'
    """
    seq_n = read_seq(seq, "moving")
    if seq_n[0] != seq_n[2]:
        raise InputError(note("rotation.tait_bryan_for_euler", seq=seq, fixed=seq_n))
    notes: list[str] = []
    R, raw = read_rotation(matrix, notes)
    emit(angles_result(R, seq_n, "moving", notes=notes, raw=raw))


def cmd_rpy(matrix: str = _matrix_arg()) -> None:
    """Matrix → the book's RPY angles (2.128): φ yaw about a, ϑ pitch about o, η roll about n; both branches.

    Example 2.19:  robocalc rpy '[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]'
    """
    notes: list[str] = []
    R, raw = read_rotation(matrix, notes)
    emit(angles_result(R, "zyx", "moving", rpy=True, notes=notes, raw=raw))


def cmd_angles(
    matrix: str = _matrix_arg(),
    seq: Optional[str] = typer.Option(None, "--seq", help="Any of the 12: zxz xyx yzy zyz xzx yxy xyz yzx zxy "
                                                          "xzy zyx yxz (i-th angle about the i-th axis)."),
    axes: str = typer.Option("moving", "--axes", help="moving (intrinsic, post-multiply: R = R1·R2·R3) or fixed "
                                                      "(extrinsic, pre-multiply: R = R3·R2·R1)."),
) -> None:
    """Matrix → angles of any of the 12 sequences about moving or fixed axes, every branch.

    Example 2.20 (ZXY):  robocalc angles '[0.233 0.255 0.939; 0.113 0.951 -0.287; -0.966 0.173 0.192]' --seq zxy
    """
    axes_n = axes.strip().lower()
    seq_n = read_seq(seq, axes_n)
    notes: list[str] = []
    R, raw = read_rotation(matrix, notes)
    emit(angles_result(R, seq_n, axes_n, notes=notes, raw=raw))


KINDS = ("matrix", "euler", "zxz", "rpy", "angles", "quat", "axis-angle")
_KIND_ALIASES = {"rotation": "matrix", "transform": "matrix", "r": "matrix", "zyz": "euler",
                 "quaternion": "quat", "q": "quat", "axisangle": "axis-angle", "axis_angle": "axis-angle",
                 "tait-bryan": "angles"}


def _kind(text: str) -> str:
    k = text.strip().lower()
    k = _KIND_ALIASES.get(k, k)
    if k not in KINDS:
        raise InputError(note("rotation.unknown_kind", kind=text, choices=", ".join(KINDS)))
    return k


def _kind_seq(kind: str, seq: str | None, axes: str) -> tuple[str, str]:
    if kind == "euler":
        return "zyz", "moving"
    if kind == "zxz":
        return "zxz", "moving"
    if kind == "rpy":
        return "zyx", "moving"
    return read_seq(seq, axes), axes


def cmd_convert(
    from_kind: str = typer.Argument(..., metavar="FROM", help=f"One of: {', '.join(KINDS)}."),
    to_kind: str = typer.Argument(..., metavar="TO", help=f"One of: {', '.join(KINDS)}."),
    value: str = typer.Argument(..., help="The value: a matrix, three angles '30,45,60', a quaternion "
                                          "'w,x,y,z', or for axis-angle the axis (x|y|z or '1,1,0')."),
    more: Optional[List[str]] = typer.Argument(None, metavar="[ANGLE]",
                                             help="axis-angle: the angle θ (e.g. 90, pi/2); three angles or "
                                                  "four quaternion components may also be written apart: 30 45 60."),
    seq: Optional[str] = typer.Option(None, "--seq", help="For 'angles': the sequence (any of the 12)."),
    axes: str = typer.Option("moving", "--axes", help="For 'angles': moving or fixed."),
    to_seq: Optional[str] = typer.Option(None, "--to-seq", help="For TO = angles when FROM is angles too."),
    to_axes: Optional[str] = typer.Option(None, "--to-axes", help="For TO = angles when FROM is angles too."),
) -> None:
    """Convert an orientation: FROM, TO ∈ matrix, euler (ZYZ), zxz, rpy, angles (--seq, --axes), quat, axis-angle.

    Examples:  robocalc convert euler matrix 30,45,60     robocalc convert rpy quat 90,0,0
               robocalc convert axis-angle quat z 90      robocalc convert matrix angles '[...]' --seq zxy
    """
    from robocalc.core import euler, quaternion as Q

    fk, tk = _kind(from_kind), _kind(to_kind)
    more = list(more or [])
    angle = None
    if fk == "axis-angle" and len(more) == 1:
        angle = more.pop()
    elif more and fk in ("euler", "zxz", "rpy", "angles", "quat") and len(more) == (3 if fk == "quat" else 2):
        value = ",".join([value, *more])      # 'convert euler matrix 30 45 60', as trans 5 7 4
        more = []
    if more:
        raise InputError(note("rotation.extra_arguments", args=" ".join(more)))
    axes_n = axes.strip().lower()
    notes: list[str] = []
    raw = None
    exact_R = None
    if fk == "matrix":
        R, raw = read_rotation(value, notes)
    elif fk == "quat":
        R = Q.matrix_from_quaternion(read_quaternion(value, notes))
    elif fk == "axis-angle":
        p = parsing()
        if angle is None:
            k, th = p.parse_axis_angle(p.read_input(value), rad=options.current.rad)
        else:
            k, th = read_axis(value), p.parse_angle(angle, rad=options.current.rad)
        R = Q.matrix_from_quaternion(Q.quaternion_from_axis_angle(k, th))
        if options.current.exact:
            exact_R = _exact_axis_angle_matrix(k, th)
    else:
        s, a = _kind_seq(fk, seq, axes_n)
        ang = read_angles(value)
        R = euler.matrix_from_angles(ang, s, a)
        if options.current.exact:
            exact_R = _exact_euler_matrix(ang, s, a)

    if tk == "matrix":
        res = Result("rotation", R, title=i18n.t("rot.matrix"), notes=notes, exact=exact_R)
    elif tk == "quat":
        q = Q.quaternion_from_matrix(R)
        res = Result("quaternion", q, title=i18n.t("rot.quat"), labels=["w", "x", "y", "z"], notes=notes)
    elif tk == "axis-angle":
        from robocalc.core.axis_angle import axis_angle_from_matrix

        sols = axis_angle_from_matrix(R, tol=1e-9, force=True)
        subs = []
        for s in sols:
            sub = Result("axis_angle", (s.values[:3], float(s.values[3])), title=render(s.label))
            if s.family:
                sub.notes.append(render(s.family))
                sub.meta = {"family": str(s.family), "free": list(s.free)}   # meta stays English
            subs.append(sub)
        res = Result("solutions", subs, title=i18n.t("rot.axis_angle"), notes=notes)
    else:
        if fk in ("euler", "zxz", "rpy", "angles") and tk == "angles" and (to_seq or to_axes):
            s, a = read_seq(to_seq or seq, (to_axes or axes_n).strip().lower()), (to_axes or axes_n).strip().lower()
        else:
            s, a = _kind_seq(tk, to_seq or seq, (to_axes or axes_n).strip().lower())
        res = angles_result(R, s, a, rpy=(tk == "rpy"), notes=notes, raw=raw)
    emit(res)


def register(app: typer.Typer) -> None:
    for name, fn in (("euler", cmd_euler), ("rpy", cmd_rpy), ("angles", cmd_angles), ("convert", cmd_convert)):
        app.command(name, help=fn.__doc__, context_settings=CTX)(fn)
