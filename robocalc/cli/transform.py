"""Commands for §2.2–2.6: point, trans, rot, chain, apply, inverse, axis-angle.

Wherever a transform is read (``--start``, ``apply T``, ``inverse T``, ``frame solve --let``)
it may be a matrix, robocalc JSON, ``I``, motion steps in time order like ``'rot(z,90) trans(4,-3,7)'``,
or a product in matrix order like ``'trans(4,-3,7)·rot(z,90)'`` (the same transform).
"""

from __future__ import annotations

from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_angle, fmt_sig, fmt_vec
from robocalc.cli.read import (CTX, angle, book_product, exact_input, exact_of, exact_product, exact_rot, exact_trans,
                               looks_like_steps, axis_vector, parse_steps, read, read_matrix, read_transform,
                               require_rotation, require_transform, scalar, split_top, values_from, vector)
from robocalc.core import transforms as tf
from robocalc.core.notes import note
from robocalc.messages import render
from robocalc.errors import InputError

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
    "tf.check_ti": {"en": "T·T⁻¹ = I to {e} (the entries are rounded)",
                    "mk": "T·T⁻¹ = I до {e} (елементите се заокружени)"},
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
        parts = values_from(p, 3, note("read.what_point"))
    except InputError as e3:
        try:
            parts = values_from(p, 4, note("read.what_homogeneous_point"))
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
                raise InputError(note("transform.zero_direction"))
            vals = (vals / m) / (n / m)
            notes.append(t("tf.norm", n=fmt(n)))
        value, title = np.r_[vals, 0.0], t("tf.unit" if unit else "tf.direction")
    else:
        wv = 1.0 if w is None else float(scalar(w))
        with np.errstate(over="ignore", invalid="ignore"):   # an overflow is reported by emit
            h = np.r_[vals * (wv if wv != 0 else 1.0), wv]
        value, title = h, (t("tf.point", w=fmt(wv)) if wv != 0 else t("tf.direction"))
    r = Result("vector", value, title=title, labels=["x", "y", "z", "w"], notes=notes)
    if options.current.exact:
        import sympy as sp

        ex = [scalar(x, exact=True) for x in values_from(p, 3, note("read.what_point"))]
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
        raise InputError(note("transform.homogeneous_point_options"))
    h = np.array([float(scalar(x)) for x in parts])
    if h[3] == 0:
        r = Result("vector", h[:3], title=t("tf.direction"), labels=["x", "y", "z"],
                   notes=[t("tf.no_point")])
    else:
        r = Result("point", h[:3] / h[3], title=t("tf.dehom", w=fmt(h[3])), labels=["p_x", "p_y", "p_z"])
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
    parts = values_from(d, 3, note("read.what_trans"))
    vals = [float(scalar(x)) for x in parts]
    r = Result("transform", tf.trans(*vals), title=f"Trans({', '.join(fmt(x) for x in vals)})")
    if options.current.exact:
        r.exact = exact_trans([scalar(x, exact=True) for x in parts])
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
        raise InputError(note("transform.point_not_3x3"))
    axl = axis.strip().lower()
    r = Result("transform", None, notes=notes)
    if axl in tf.AXES:
        k = np.eye(3)[tf.AXES[axl]]
        title = f"R({axl}, {fmt_angle(th)})"
        exact_axis = axl
    else:
        k = axis_vector(axis)
        ku, n = tf.unit_axis(k)
        if abs(n - 1) > 1e-12:
            notes.append(t("tf.normalised", k=fmt_vec(ku), n=fmt(n)))
        title = f"R(k, {fmt_angle(th)}), k = [{fmt_vec(ku)}]"
        exact_axis = k
        a, b = tf.axis_decomposition(k)
        r.step(t("tf.decomp", a=fmt_angle(a), b=fmt_angle(b)), "rotation", tf.matrix_from_axis_angle(k, th))
    if p0 is not None:
        notes.append(t("tf.through", p=fmt_vec(p0)))
        M = tf.rot_about_axis(k, th, p0)
    else:
        M = tf.rot3(axl, th) if axl in tf.AXES else tf.matrix_from_axis_angle(k, th)
        if not three:
            M = tf.homogeneous(M)
    r.value, r.kind, r.title = M, _kind(M), title
    if options.current.exact:
        ex = exact_rot(exact_axis, angle(theta, exact=True), p0)
        r.exact = ex[:3, :3] if three else ex
    emit(r)


def _mixed_frames(parsed) -> list[str]:
    """The note for a chain of moving-axis rotations (n/o/a) with an unprefixed trans or matrix
    read in the reference frame (Example 2.9 typed literally); a chain that names an x/y/z axis
    mixes the frames on purpose (Example 2.10) and gets none."""
    axes = [p for p in parsed if p.source == "axis"]
    fixed = [p for p in parsed if p.source == "default" and p.relative_to == "fixed"]
    if not axes or not fixed or any(p.relative_to == "fixed" for p in axes):
        return []
    return [render(note("calc.chain_mixed", steps=", ".join(p.label for p in fixed),
                        moving=", ".join(p.label for p in axes)))]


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
    frame: Optional[str] = typer.Option(None, "--frame", help="The whole chain's frame for steps without a "
                                                             "prefix: moving (x/y/z rotations too, as "
                                                             "n/o/a) or fixed (the default)."),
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
        raise InputError(note("transform.default_frame"))
    if frame is not None:
        frame = frame.strip().lower()
        if frame not in ("fixed", "moving"):
            raise InputError(note("calc.frame_option", frame=frame))
        default = frame
    opts = options.current
    notes: list[str] = []
    parsed = parse_steps(steps, default, whole=frame == "moving")
    if frame is None:
        notes += _mixed_frames(parsed)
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
        exact_T = exact_product(parsed, exact_of(T0) if T0 is not None else None)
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
        raise InputError(note("transform.w_with_point"))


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
    for i, c in enumerate("noa"):
        col = Rm[:, i]
        # the book writes it out as −4(1) − 5(0) − 7(0) (Ex. 2.12)
        expr = " ".join(f"{'−' if j == 0 else '− '}{fmt(pv[j])}({fmt(col[j])})" for j in range(3))
        r.step(t("tf.inv_row", i=i + 1, c=c, expr=expr), "scalar", Ti[i, 3])
    e = float(np.max(np.abs(M @ Ti - np.eye(4))))
    if e > 1e-9:
        notes.append(t("tf.check_ti", e=fmt_sig(e)))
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
    if to_matrix or theta is not None:
        if not (to_matrix and theta is not None):
            raise InputError(note("transform.axis_angle_to_matrix"))
        cmd_rot(R, theta, point=None, three=True)
        return
    notes: list[str] = []
    s = read(R)
    M = read_matrix(s)
    if M.shape == (4, 4):
        notes.append(t("tf.aa_4x4"))
        M = M[:3, :3]
    if M.shape != (3, 3):
        raise InputError(note("rotation.not_3x3", shape="x".join(map(str, M.shape))))
    M = require_rotation(M, notes)
    sols = axis_angle_from_matrix(M, tol=1.0)   # validity was decided above
    out = Result("solutions", [], title=t("tf.aa"), notes=notes)
    tr = float(np.trace(M))
    out.step(t("tf.aa_trace", tr=fmt(tr), c=fmt((tr - 1) / 2)), "angle", angle_from_trace(M), labels=["θ"])
    v = skew_vector(M)
    out.step(t("tf.aa_skew", v=fmt_vec(v), s=fmt(np.linalg.norm(v) / 2)), "vector", v)
    for sol in sols:
        k, th = sol.values[:3], float(sol.values[3])
        sub = Result("axis_angle", (k, th), title=render(sol.label))
        if sol.family:
            sub.notes.append(render(sol.family))
            sub.meta.update(family=str(sol.family), free=list(sol.free))   # meta stays English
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
