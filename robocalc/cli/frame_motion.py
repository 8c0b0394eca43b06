"""``robocalc diff-motion``: joint motion → frame motion (§3.9, Example 3.15, exercise 3.5).

``robocalc diff-motion ROBOT Q DQ`` (J0 at q) or ``robocalc diff-motion --jacobian J --T T DQ`` (a
given J, as the book gives it): D = J·D_q, Δ (3.56), dT = Δ·T (3.54), T_new = T + dT (3.62), by the
book's recipe (default) or the exact one (``--recipe exact``), ``--rows`` naming D's rows. D_q is
radians for R joints (as the book's differentials; a unit, 0.1deg, is converted), lengths for P.
Numeric only: no sympy unless --exact.
"""

from __future__ import annotations

import re
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit
from robocalc.cli.read import joint_values, read, read_matrix, read_robot, read_transform, user_q
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative values (-0.02) are values, not options

i18n.register({
    "fm.title.book": {"en": "frame motion from joint motion (§3.9), the book's recipe: D = J·D_q into Δ",
                      "mk": "движење на координатниот систем од движења на зглобовите (§3.9), рецепт од книгата: D = J·D_q во Δ"},
    "fm.title.exact": {"en": "frame motion from joint motion (§3.9), exact recipe: D = [[I, [p]×], [0, I]]·J·D_q into Δ",
                       "mk": "движење на координатниот систем од движења на зглобовите (§3.9), точен рецепт: D = [[I, [p]×], [0, I]]·J·D_q во Δ"},
    "fm.D": {"en": "differential motions D = J·D_q (3.26)", "mk": "диференцијални движења D = J·D_q (3.26)"},
    "fm.D_exact": {"en": "D = [[I, [p]×], [0, I]]·J·D_q (d = J_v·D_q + p × δ)",
                   "mk": "D = [[I, [p]×], [0, I]]·J·D_q (d = J_v·D_q + p × δ)"},
    "fm.Delta": {"en": "differential operator Δ (3.56)", "mk": "диференцијален оператор Δ (3.56)"},
    "fm.dT": {"en": "differential change of the frame dT = Δ·T (3.54)",
              "mk": "диференцијална промена на координатниот систем dT = Δ·T (3.54)"},
    "fm.T_new": {"en": "T_new = T + dT (3.62)", "mk": "T_nova = T_stara + dT (3.62)"},
    "fm.T_Delta": {"en": "ᵀΔ relative to T (3.69), dT = T·ᵀΔ (3.63)",
                   "mk": "ᵀΔ во однос на T (3.69), dT = T·ᵀΔ (3.63)"},
    "fm.other_T_new": {"en": "T_new by the other recipe ({recipe})", "mk": "T_nova според другиот рецепт ({recipe})"},
    "fm.difference": {"en": "max |T_new(book) − T_new(exact)| = max |δ × p|",
                      "mk": "max |T_nova(книга) − T_nova(точно)| = max |δ × p|"},
    "fm.v": {"en": "J_v·D_q (motion of the hand origin if J is the §3.7 Jacobian)",
             "mk": "J_v·D_q (поместување на почетокот на раката ако J е Јакобијанот од §3.7)"},
    "fm.norms": {"en": "|n|, |o|, |a| of T_new (1 only to first order)", "mk": "|n|, |o|, |a| на T_nova (1 само до прв ред)"},
    "fm.fk": {"en": "FK(q + D_q), the true new frame", "mk": "FK(q + D_q), вистинскиот нов координатен систем"},
    "fm.fk_error": {"en": "max |T_new − FK(q + D_q)| by recipe", "mk": "max |T_nova − FK(q + D_q)| според рецептот"},
    "fm.T": {"en": "frame T", "mk": "координатен систем T"},
    "fm.J": {"en": "J (rows {rows}; columns {cols})", "mk": "J (редови {rows}; колони {cols})"},
    "fm.J_exact": {"en": "[[I, [p]×], [0, I]]·J, p = hand origin", "mk": "[[I, [p]×], [0, I]]·J, p = почеток на раката"},
    "fm.dq": {"en": "D_q (rad for R joints, length for P)", "mk": "D_q (rad за ротациски, должина за транслациски зглобови)"},
    "fm.cross": {"en": "δ × p", "mk": "δ × p"},
    "fm.recipe_line": {"en": "recipe: {recipe}; D_q in rad (R joints) and lengths (P)",
                       "mk": "рецепт: {recipe}; D_q во rad (ротациски) и должини (транслациски)"},
    "fm.give": {"en": "give a robot, its joint values and D_q (robocalc diff-motion ROBOT Q DQ), "
                      "or --jacobian J --T T DQ",
                "mk": "дадете роботска рака, вредности на зглобовите и D_q (robocalc diff-motion ROBOT Q DQ), "
                      "или --jacobian J --T T DQ"},
    "fm.need_T": {"en": "--jacobian J needs the current frame: --T T", "mk": "--jacobian J бара тековен координатен систем: --T T"},
    "fm.T_alone": {"en": "--T goes with --jacobian (a robot gives its own T)",
                   "mk": "--T оди со --jacobian (роботската рака сама го дава T)"},
    "fm.jacobian_alone": {"en": "with --jacobian give only D_q", "mk": "со --jacobian дадете само D_q"},
    "fm.no_value": {"en": "{robot} has no value for {names}: give it with --param {first}=...",
                    "mk": "{robot} нема вредност за {names}: задајте ја со --param {first}=..."},
})


def _split(text: str | None) -> list[str] | None:
    if text is None:
        return None
    return [p.strip() for p in text.replace(";", ",").replace(" ", ",").split(",") if p.strip()]


def _decimals(*texts: str | None) -> int:
    """The most digits after a decimal point in the numbers typed (the data's precision)."""
    best = 0
    for s in texts:
        if s:
            for m in re.finditer(r"\d\.(\d+)", read(s)):
                best = max(best, len(m.group(1)))
    return best


def _tol(*texts: str | None) -> float:
    """Half a unit of the data's last digit, or of the digits shown if those are fewer."""
    return 0.5 * 10.0 ** -min(_decimals(*texts), options.current.precision)


def _dq(text: str, types: str | None) -> np.ndarray:
    """D_q: R entries radians (a bare number; a unit is converted), P entries lengths."""
    from robocalc import parsing

    s = parsing.read_input(text)
    ang = parsing.parse_angles(s, rad=True)
    if types is None or "P" not in types or len(ang) != len(types):
        return np.asarray(ang, float)
    lengths = parsing.parse_vector(s)
    return np.where(np.array([c == "R" for c in types]), ang, lengths)


def _exact(J_text: str, T_text: str, dq_text: str, idx: list[int], recipe: str):
    """D, Δ, dT, T_new exactly (sympy, only with --exact) for a given J and T."""
    import sympy as sp

    from robocalc import parsing

    Je = parsing.parse_matrix_exact(read(J_text))
    Te = parsing.parse_matrix_exact(read(T_text))
    qe = sp.Matrix(list(parsing.parse_matrix_exact(read(dq_text))))
    if Je.shape[0] != len(idx) or Je.shape[1] != qe.shape[0] or Te.shape != (4, 4):
        return None
    return _exact_pipeline(Je, Te, qe, idx, recipe, sp.nsimplify)


def _exact_dq(text: str, robot):
    """D_q as sympy numbers: R entries radians (a unit is converted), P entries lengths; None when
    not exact-able (--exact is best effort)."""
    from robocalc import parsing
    from robocalc.parsing.expr import parse_rows
    from robocalc.parsing.values import _angle, _as_vector, _exact, _grid

    try:
        nodes = _as_vector(_grid(parse_rows(parsing.read_input(text), angle=True)))
        dq = [_angle(x, True, True) if j.revolute else _exact(x) for x, j in zip(nodes, robot.joints)]
    except Exception:  # noqa: BLE001 - --exact is best effort; the numeric answer stands
        return None
    return dq if len(dq) == robot.n else None


def _exact_robot(robot, q_text: str, dq_text: str, idx: list[int], recipe: str):
    """The robot form exactly: J0 (§3.7) and T = FK(q) at exact q (√, π kept), exact D_q, then the
    same pipeline as a given J; None when q or D_q is not exact-able."""
    import sympy as sp

    from robocalc.cli.read import joint_values_exact
    from robocalc.core import symbolic
    from robocalc.core.symbolic_jacobian import symbolic_jacobian

    qe = joint_values_exact(q_text, robot)
    dqe = _exact_dq(dq_text, robot)
    if qe is None or dqe is None:
        return None
    J = symbolic_jacobian(robot, params=robot.params).xreplace(dict(zip(symbolic.joint_symbols(robot), qe)))
    J = J.applyfunc(sp.expand).extract(idx, list(range(robot.n)))
    return _exact_pipeline(J, symbolic.exact_fk(robot, qe), sp.Matrix(dqe), idx, recipe, sp.expand)


def _exact_pipeline(Je, Te, qe, idx: list[int], recipe: str, tidy):
    """D = J·D_q (rows ``idx`` of 6) into Δ (3.56), dT = Δ·T (3.54), T_new = T + dT (3.62)."""
    import sympy as sp

    J6 = sp.zeros(6, Je.shape[1])
    for k, i in enumerate(idx):
        J6[i, :] = Je[k, :]
    if recipe == "exact":
        p = Te[:3, 3]
        S = sp.eye(6)
        S[0:3, 3:6] = sp.Matrix([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        J6 = S * J6
    D = (J6 * qe).applyfunc(tidy)
    Delta = sp.Matrix([[0, -D[5], D[4], D[0]], [D[5], 0, -D[3], D[1]], [-D[4], D[3], 0, D[2]], [0, 0, 0, 0]])
    dT = (Delta * Te).applyfunc(tidy)
    return D, Delta, dT, (Te + dT).applyfunc(tidy)


def _emit(fm, *, robot=None, q=None, labels_cols: list[str], exact=None) -> None:
    from robocalc.core.jacobian import ROW_NAMES

    m = fm.chosen
    other = fm.other
    rows = [ROW_NAMES[i] for i in fm.rows]
    notes: list = [t("fm.recipe_line", recipe=fm.recipe), *fm.notes]
    value: dict = {}
    r = Result("record", value, title=t(f"fm.title.{fm.recipe}"), notes=notes)
    r.step(t("fm.T"), "transform", fm.T)
    r.step(t("fm.J", rows=" ".join(rows), cols=" ".join(labels_cols)), "matrix", fm.J[fm.rows])
    if fm.recipe == "exact":
        r.step(t("fm.J_exact"), "matrix", m.J)
    r.step(t("fm.dq"), "vector", fm.dq, labels=labels_cols)
    r.step(t("fm.v"), "vector", fm.v, labels=["x", "y", "z"])
    if fm.recipe == "exact":
        r.step(t("fm.cross"), "vector", fm.cross, labels=["x", "y", "z"])
    # the book shows D with the rows it keeps (3.115); exact adds the rows its shift fills
    # (the shift [p]×·ω fills the translation rows only: a shape that does not depend on the values)
    shown = list(fm.rows) if fm.recipe == "book" else sorted(set(fm.rows) | {0, 1, 2})
    value["D"] = Result("vector", m.D[shown], title=t("fm.D" if fm.recipe == "book" else "fm.D_exact"),
                        labels=[ROW_NAMES[i] for i in shown])
    value["Delta"] = Result("matrix", m.Delta, title=t("fm.Delta"))
    value["dT"] = Result("matrix", m.dT, title=t("fm.dT"))
    value["T_new"] = Result("matrix", m.T_new, title=t("fm.T_new"))
    value["T_Delta"] = Result("matrix", m.T_Delta, title=t("fm.T_Delta"))
    value["column_norms"] = Result("vector", m.column_norms, title=t("fm.norms"), labels=["|n|", "|o|", "|a|"])
    value["other_T_new"] = Result("matrix", other.T_new, title=t("fm.other_T_new", recipe=other.recipe))
    value["difference"] = Result("scalar", fm.difference, title=t("fm.difference"))
    meta: dict = {"recipe": fm.recipe, "rows": rows, "D6": m.D, "dq": fm.dq, "dq_unit": "rad",
                  "difference": fm.difference, "v": fm.v,
                  "T_new": {k: mm.T_new for k, mm in fm.motions.items()}}
    if robot is not None:
        meta.update(robot=robot.name, joints=robot.joint_names, types=robot.types, q=user_q(robot, q))
    if fm.fk is not None:
        r.step(t("fm.fk"), "matrix", fm.fk)
        value["fk"] = Result("matrix", fm.fk, title=t("fm.fk"))
        value["fk_error"] = Result("vector", [fm.fk_error["book"], fm.fk_error["exact"]], title=t("fm.fk_error"),
                                   labels=["book", "exact"])
        meta["fk_error"] = fm.fk_error
    if exact is not None:
        D, Delta, dT, Tn = exact
        value["D"].exact = [D[i] for i in shown]
        value["Delta"].exact, value["dT"].exact, value["T_new"].exact = Delta, dT, Tn
    r.meta = meta
    emit(r)


def cmd_diff_motion(
    args: Optional[List[str]] = typer.Argument(None, metavar="ROBOT Q DQ | DQ",
                                               help="A robot (see 'robocalc robots'), its joint values q (degrees for "
                                                    "R joints unless --rad) and D_q; or, with --jacobian, D_q alone. "
                                                    "D_q is radians for R joints (the book's differentials; 0.1deg is "
                                                    "converted), lengths for P."),
    recipe: str = typer.Option("book", "--recipe", help="book (default: D = J·D_q straight into Δ, as §3.9 and "
                                                          "Example 3.15) or exact (J read as the §3.7 point-velocity "
                                                          "Jacobian, carried to the spatial form: d = v + p × ω, right to first order)."),
    jacobian_text: Optional[str] = typer.Option(None, "--jacobian", metavar="J",
                                                help="A given numeric J (Example 3.15, exercise 3.5) instead of a robot."),
    T_text: Optional[str] = typer.Option(None, "--T", metavar="T", help="With --jacobian: the current frame T."),
    rows: Optional[str] = typer.Option(None, "--rows", help="The rows of D that J gives, by name (dx,dy,dz,δx,δy,δz; "
                                                            "the others are 0, as Example 3.15 drops δz)."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' as fk takes it."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param a1=10 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig) D-H."),
) -> None:
    """Joint motion -> frame motion (§3.9): D = J·D_q, Δ (3.56), dT = Δ·T (3.54), T_new = T + dT (3.62).

    robocalc diff-motion simple-6r 20,35,-50,25,40,60 0.001,-0.002,0.0015,0.0005,-0.001,0.002 --recipe exact
    robocalc diff-motion --jacobian J --T T DQ --rows dx,dy,dz,δx,δy
    """
    from robocalc.core import frame_motion as core

    args = list(args or [])
    recipe = core.check_recipe(recipe)
    row_list = _split(rows)
    if jacobian_text is not None:
        if T_text is None:
            raise InputError(t("fm.need_T"))
        if len(args) != 1 or dh is not None:
            raise InputError(t("fm.jacobian_alone"))
        notes: list = []
        T = read_transform(T_text, notes)
        J = read_matrix(jacobian_text)
        dq = _dq(args[0], None)
        fm = core.frame_motion(J, dq, T, recipe=recipe, rows=row_list,
                               tol=_tol(jacobian_text, T_text, args[0]))
        fm.notes[:0] = notes
        cols = [f"q{i + 1}" for i in range(fm.J.shape[1])]
        ex = _exact(jacobian_text, T_text, args[0], fm.rows, recipe) if options.current.exact and \
            not any(n.code == "frame_motion.zero_rows_dropped" for n in fm.notes if hasattr(n, "code")) else None
        _emit(fm, labels_cols=cols, exact=ex)
        return
    if T_text is not None:
        raise InputError(t("fm.T_alone"))
    if dh is not None:
        args = [None, *args]
    if len(args) != 3:
        raise InputError(t("fm.give"))
    robot = read_robot(args[0], dh, convention, param)
    missing = robot.missing_params()
    if missing:
        raise InputError(t("fm.no_value", robot=robot.name, names=", ".join(missing), first=missing[0]))
    q = joint_values(args[1], robot)
    dq = _dq(args[2], robot.types)
    fm = core.robot_frame_motion(robot, q, dq, recipe=recipe, rows=row_list, tol=_tol(args[2]))
    ex = _exact_robot(robot, args[1], args[2], fm.rows, recipe) if options.current.exact else None
    _emit(fm, robot=robot, q=q, labels_cols=list(robot.joint_names), exact=ex)


def register(app: typer.Typer) -> None:
    app.command("diff-motion", context_settings=CTX)(cmd_diff_motion)
