"""``robocalc quat ...``: unit quaternions (§2.7.2.3), scalar first q = [w, x, y, z], Hamilton product.

Sub-commands: mul, conj, inv, norm, normalize, rotate, from-matrix, to-matrix, from-axis-angle,
to-axis-angle, from-euler, to-euler. No sympy unless ``--exact``.
"""

from __future__ import annotations

from typing import List

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt_sig
from robocalc.cli.read import CTX, parsing, read_angles, read_axis, read_rotation, read_seq
from robocalc.cli.rotation import angles_result, exact_angle
from robocalc.core.notes import note
from robocalc.errors import InputError
from robocalc.messages import render

QLABELS = ["w", "x", "y", "z"]

i18n.register({
    "q.product": {"en": "Hamilton product q1·q2·… (2.151)–(2.156)", "mk": "производ на кватерниони q1·q2·… (2.151)–(2.156)"},
    "q.partial": {"en": "q1·…·q{n}", "mk": "q1·…·q{n}"},
    "q.conj": {"en": "conjugate q* = w − xi − yj − zk (2.148)", "mk": "конјугиран кватернион q* (2.148)"},
    "q.inv": {"en": "inverse q⁻¹ = q*/‖q‖² (2.149)", "mk": "инверзен кватернион q⁻¹ = q*/‖q‖² (2.149)"},
    "q.norm": {"en": "norm ‖q‖ (2.147)", "mk": "норма ‖q‖ (2.147)"},
    "q.unit": {"en": "versor q/‖q‖ (2.150)", "mk": "версор q/‖q‖ (2.150)"},
    "q.rotated": {"en": "rotated vector v' = q·v·q* (2.159)", "mk": "ротиран вектор v' = q·v·q* (2.159)"},
    "q.pure": {"en": "v as a pure quaternion 0 + xi + yj + zk (2.157)",
               "mk": "v како чист кватернион 0 + xi + yj + zk (2.157)"},
    "q.qv": {"en": "q·v", "mk": "q·v"},
    "q.qvq": {"en": "q·v·q*", "mk": "q·v·q*"},
    "q.not_unit": {"en": "q is not a unit quaternion (‖q‖ = {n}): q/‖q‖ is used",
                   "mk": "q не е единичен кватернион (‖q‖ = {n}): се користи q/‖q‖"},
    "q.from_matrix": {"en": "unit quaternion of R, w ≥ 0 chosen (−q is the same rotation)",
                      "mk": "единичен кватернион од R, избран w ≥ 0 (−q е истата ротација)"},
    "q.sign_rule": {"en": "the book (2.163)–(2.167) gives only magnitudes; signs: w ≥ 0, then x, y, z from "
                          "r32 − r23, r13 − r31, r21 − r12",
                    "mk": "книгата (2.163)–(2.167) ги дава само апсолутните вредности; знаци: w ≥ 0, а x, y, z "
                          "од r32 − r23, r13 − r31, r21 − r12"},
    "q.trace": {"en": "trace R = 4w² − 1 (2.163)", "mk": "траг R = 4w² − 1 (2.163)"},
    "q.magnitudes": {"en": "|w|, |x|, |y|, |z| (2.164)–(2.167)", "mk": "|w|, |x|, |y|, |z| (2.164)–(2.167)"},
    "q.to_matrix": {"en": "R(q) (2.160)", "mk": "R(q) (2.160)"},
    "q.axis_angle": {"en": "q = cos(θ/2) + u·sin(θ/2) (2.182)", "mk": "q = cos(θ/2) + u·sin(θ/2) (2.182)"},
    "q.to_axis_angle": {"en": "axis k and angle θ of q (q = cos(θ/2) + k·sin(θ/2))",
                        "mk": "оска k и агол θ на q (q = cos(θ/2) + k·sin(θ/2))"},
    "q.from_euler": {"en": "quaternion of the angles (via the matrix), w ≥ 0",
                     "mk": "кватернион на аглите (преку матрицата), w ≥ 0"},
    "q.vector": {"en": "vector", "mk": "вектор"},
})

quat_app = typer.Typer(name="quat", help="Unit quaternions, scalar first [w, x, y, z] (§2.7.2.3): "
                                         "Hamilton product, q·v·q*, conversions.",
                       no_args_is_help=True)


def _read_q(text: str) -> np.ndarray:
    p = parsing()
    return np.asarray(p.parse_vector(p.read_input(text), n=4), dtype=float)


def _unit(q: np.ndarray, notes: list[str]) -> np.ndarray:
    from robocalc.core import quaternion as Q

    n = Q.norm(q)
    qn = Q.normalise(q)
    if abs(n - 1.0) > 1e-6:
        notes.append(i18n.t("q.not_unit", n=fmt_sig(n, 6)))
    return qn


def _qres(q, title: str, **kw) -> Result:
    return Result("quaternion", np.asarray(q, dtype=float), title=title, labels=QLABELS, **kw)


def _cmd(name: str):
    return quat_app.command(name, context_settings=CTX)


@_cmd("mul")
def q_mul(quats: List[str] = typer.Argument(..., help="Two or more quaternions 'w,x,y,z'.")) -> None:
    """Hamilton product q1·q2·… (2.151)–(2.156); q1·q2 ↔ R(q1)·R(q2).

    Example:  robocalc quat mul 0,1,0,0 0,0,1,0      (i·j = k)
    """
    from robocalc.core import quaternion as Q

    if len(quats) < 2:
        raise InputError(note("quaternion.mul_two"))
    qs = [_read_q(t) for t in quats]
    res = _qres(qs[0], i18n.t("q.product"))
    acc = qs[0]
    for n, q in enumerate(qs[1:], 2):
        with np.errstate(over="ignore", invalid="ignore"):   # an overflow is reported by emit
            acc = Q.multiply(acc, q)
        res.step(i18n.t("q.partial", n=n), "quaternion", acc, labels=QLABELS)
    res.value = acc
    emit(res)


@_cmd("conj")
def q_conj(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'.")) -> None:
    """Conjugate q* (2.148).  Example:  robocalc quat conj 0.7071,0,0,0.7071"""
    from robocalc.core import quaternion as Q

    emit(_qres(Q.conjugate(_read_q(q)), i18n.t("q.conj")))


@_cmd("inv")
def q_inv(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'.")) -> None:
    """Inverse q⁻¹ = q*/‖q‖² (2.149).  Example:  robocalc quat inv 1,1,0,0"""
    from robocalc.core import quaternion as Q

    emit(_qres(Q.inverse(_read_q(q)), i18n.t("q.inv")))


@_cmd("norm")
def q_norm(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'.")) -> None:
    """Norm ‖q‖ (2.147).  Example:  robocalc quat norm 1,1,1,1"""
    from robocalc.core import quaternion as Q

    n = Q.norm(_read_q(q))
    emit(Result("scalar", n, title=i18n.t("q.norm")))


@_cmd("normalize")
def q_normalize(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z' (not zero).")) -> None:
    """Versor q/‖q‖ (2.150).  Example:  robocalc quat normalize 1,1,0,0"""
    from robocalc.core import quaternion as Q

    emit(_qres(Q.normalise(_read_q(q)), i18n.t("q.unit")))


@_cmd("rotate")
def q_rotate(q: str = typer.Argument(..., help="Rotation quaternion 'w,x,y,z'."),
             v: str = typer.Argument(..., help="Vector or point 'x,y,z'.")) -> None:
    """Rotate a vector: v' = q·v·q* (2.157)–(2.159), Example 2.21.

    Example 2.21:  robocalc quat rotate 0.70710678,0,0,0.70710678 1,0,0
    """
    from robocalc.core import quaternion as Q

    notes: list[str] = []
    qn = _unit(_read_q(q), notes)
    p = parsing()
    vec = np.asarray(p.parse_vector(p.read_input(v), n=3), dtype=float)
    pv = np.concatenate(([0.0], vec))
    qv = Q.multiply(qn, pv)
    qvq = Q.multiply(qv, Q.conjugate(qn))
    res = Result("vector", qvq[1:], title=i18n.t("q.rotated"), notes=notes)
    res.step(i18n.t("q.pure"), "quaternion", pv, labels=QLABELS)
    res.step(i18n.t("q.qv"), "quaternion", qv, labels=QLABELS)
    res.step(i18n.t("q.qvq"), "quaternion", qvq, labels=QLABELS)
    emit(res)


@_cmd("from-matrix")
def q_from_matrix(matrix: str = typer.Argument(..., help="Rotation matrix 3x3 or transform 4x4.")) -> None:
    """Matrix → unit quaternion (2.163)–(2.167) with the sign rule w ≥ 0.

    Example:  robocalc quat from-matrix '[0 -1 0; 1 0 0; 0 0 1]'
    """
    from robocalc.core import quaternion as Q

    notes: list[str] = []
    R, _raw = read_rotation(matrix, notes)
    q = Q.quaternion_from_matrix(R)
    res = _qres(q, i18n.t("q.from_matrix"), notes=notes + [i18n.t("q.sign_rule")])
    tr = float(np.trace(R))
    res.step(i18n.t("q.trace"), "scalar", tr)
    mags = np.sqrt(np.maximum([(tr + 1) / 4, R[0, 0] / 2 + (1 - tr) / 4, R[1, 1] / 2 + (1 - tr) / 4,
                               R[2, 2] / 2 + (1 - tr) / 4], 0.0))
    res.step(i18n.t("q.magnitudes"), "vector", mags, labels=["|w|", "|x|", "|y|", "|z|"])
    emit(res)


@_cmd("to-matrix")
def q_to_matrix(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'.")) -> None:
    """Quaternion → rotation matrix R(q) (2.160) = (2.185).  Example:  robocalc quat to-matrix 0.5,0.5,0.5,0.5"""
    from robocalc.core import quaternion as Q

    notes: list[str] = []
    qn = _unit(_read_q(q), notes)
    emit(Result("rotation", Q.matrix_from_quaternion(qn), title=i18n.t("q.to_matrix"), notes=notes))


@_cmd("from-axis-angle")
def q_from_axis_angle(k: str = typer.Argument(..., help="Axis: x, y, z or a vector '1,1,0' (normalised)."),
                      theta: str = typer.Argument(..., help="Angle (degrees unless a unit or --rad).")) -> None:
    """Axis k and angle θ → q = cos(θ/2) + u·sin(θ/2) (2.171)–(2.173), (2.182).

    Example 2.21:  robocalc quat from-axis-angle z 90
    """
    from robocalc.core import quaternion as Q

    axis = read_axis(k)
    th = float(parsing().parse_angle(theta, rad=options.current.rad))
    q = Q.quaternion_from_axis_angle(axis, th)
    res = _qres(q, i18n.t("q.axis_angle"))
    if options.current.exact:
        res.exact = _exact_axis_quat(axis, th)
    emit(res)


def _exact_axis_quat(axis, th):
    import sympy as sp

    t = exact_angle(th)
    kk = [sp.nsimplify(float(c)) for c in axis]
    if t is None or any(abs(float(e) - float(c)) > 1e-12 for e, c in zip(kk, axis)):
        return None
    norm = sp.sqrt(sum(e * e for e in kk))
    return [sp.simplify(sp.cos(t / 2))] + [sp.simplify(e / norm * sp.sin(t / 2)) for e in kk]


@_cmd("to-axis-angle")
def q_to_axis_angle(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'.")) -> None:
    """Quaternion → axis k and angle θ (inverse of (2.182)): (k, θ) and (−k, −θ).

    Example:  robocalc quat to-axis-angle 0.7071,0,0,0.7071
    """
    from robocalc.core import quaternion as Q

    notes: list[str] = []
    qn = _unit(_read_q(q), notes)
    subs = []
    for s in Q.axis_angle_from_quaternion(qn):
        sub = Result("axis_angle", (s.values[:3], float(s.values[3])), title=render(s.label))
        if s.family:
            sub.notes.append(render(s.family))
            sub.meta = {"family": str(s.family), "free": list(s.free)}   # meta stays English
        subs.append(sub)
    emit(Result("solutions", subs, title=i18n.t("q.to_axis_angle"), notes=notes))


@_cmd("from-euler")
def q_from_euler(angles: str = typer.Argument(..., help="Three angles '30,45,60'."),
                 seq: str = typer.Option("zyz", "--seq", help="Any of the 12 sequences (zyz = the book's Euler, "
                                                             "zyx = RPY)."),
                 axes: str = typer.Option("moving", "--axes", help="moving or fixed.")) -> None:
    """Angles → quaternion via the matrix; (2.174) is ZYZ moving, (2.175) is fixed xyz.

    Example:  robocalc quat from-euler 30,45,60 --seq zyz
    """
    from robocalc.core import quaternion as Q

    axes_n = axes.strip().lower()
    s = read_seq(seq, axes_n)
    emit(_qres(Q.quaternion_from_angles(read_angles(angles), s, axes_n), i18n.t("q.from_euler")))


@_cmd("to-euler")
def q_to_euler(q: str = typer.Argument(..., help="Quaternion 'w,x,y,z'."),
               seq: str = typer.Option("zyz", "--seq", help="Any of the 12 sequences."),
               axes: str = typer.Option("moving", "--axes", help="moving or fixed.")) -> None:
    """Quaternion → angles of a sequence, every branch (via R(q)); (2.176) is ``--seq xyz --axes fixed``.

    Example:  robocalc quat to-euler 0.9239,0,0.3827,0 --seq zyx
    """
    from robocalc.core import quaternion as Q

    axes_n = axes.strip().lower()
    s = read_seq(seq, axes_n)
    notes: list[str] = []
    qn = _unit(_read_q(q), notes)
    emit(angles_result(Q.matrix_from_quaternion(qn), s, axes_n, rpy=(s == "zyx" and axes_n == "moving"), notes=notes))


def register(app: typer.Typer) -> None:
    app.add_typer(quat_app, name="quat")
