"""``robocalc delta``: the differential operator Δ of §3.3–3.5 and its inverse problems.

``robocalc delta D DELTA`` builds Δ (3.56) from d = (dx, dy, dz) and δ = (δx, δy, δz) (radians, as
in the book), with Trans(d) (3.41) and R(k, dθ) (3.50) against the exact rotation; ``--apply T``
gives dT = Δ·T (3.54) and T_new = T + dT (3.62); ``--relative-to T`` gives ᵀΔ, ᵀd, ᵀδ by (3.69) and
by T⁻¹ΔT (3.65). ``robocalc delta --from T1 T2`` and ``robocalc delta --from T --dT DT`` solve the
inverse problem Δ = dT·T⁻¹ (exercises 3.2, 3.4), with the skew-symmetry residual.
"""

from __future__ import annotations

from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit
from robocalc.cli.read import CTX, read, read_matrix, read_transform, vector
from robocalc.core import transforms as tf
from robocalc.errors import InputError

t = i18n.t

i18n.register({
    "dl.title": {"en": "differential operator Δ (3.56)", "mk": "диференцијален оператор Δ (3.56)"},
    "dl.d": {"en": "differential translation d", "mk": "диференцијална транслација d"},
    "dl.delta": {"en": "differential rotation δ (rad)", "mk": "диференцијална ротација δ (rad)"},
    "dl.trans": {"en": "differential translation Trans(dx, dy, dz) (3.41)",
                 "mk": "диференцијална транслација Trans(dx, dy, dz) (3.41)"},
    "dl.rot_axis": {"en": "linearised Rot({axis}, {v}) (3.42)–(3.44)",
                    "mk": "линеаризирана Rot({axis}, {v}) (3.42)–(3.44)"},
    "dl.rk": {"en": "differential rotation R(k, dθ) (3.50), first order",
              "mk": "диференцијална ротација R(k, dθ) (3.50), од прв ред"},
    "dl.rk_exact": {"en": "exact R(k, dθ), k = δ/|δ|, dθ = |δ| = {a} rad (2.59)",
                    "mk": "точна R(k, dθ), k = δ/|δ|, dθ = |δ| = {a} rad (2.59)"},
    "dl.rk_product": {"en": "exact Rot(x,δx)·Rot(y,δy)·Rot(z,δz) (3.49)",
                      "mk": "точна Rot(x,δx)·Rot(y,δy)·Rot(z,δz) (3.49)"},
    "dl.rk_error": {"en": "max |R(k, dθ) (3.50) − exact R(k, dθ)|",
                    "mk": "max |R(k, dθ) (3.50) − точна R(k, dθ)|"},
    "dl.delta_formula": {"en": "Δ = Trans(d)·R(k, dθ) − I (3.55)", "mk": "Δ = Trans(d)·R(k, dθ) − I (3.55)"},
    "dl.T": {"en": "frame T", "mk": "координатен систем T"},
    "dl.dT": {"en": "differential change of the frame dT = Δ·T (3.54)",
              "mk": "диференцијална промена на координатниот систем dT = Δ·T (3.54)"},
    "dl.T_new": {"en": "T_new = T + dT (3.62)", "mk": "T_nova = T_stara + dT (3.62)"},
    "dl.norms": {"en": "|n|, |o|, |a| of T_new (1 only to first order)",
                 "mk": "|n|, |o|, |a| на T_nova (1 само до прв ред)"},
    "dl.dots": {"en": "n·o, n·a, o·a of T_new (0 only to first order)",
                "mk": "n·o, n·a, o·a на T_nova (0 само до прв ред)"},
    "dl.exact_motion": {"en": "exact motion Trans(d)·R(k, dθ)·T (3.52), not linearised",
                        "mk": "точно движење Trans(d)·R(k, dθ)·T (3.52), без линеаризација"},
    "dl.exact_error": {"en": "max |T_new − exact motion|", "mk": "max |T_nova − точно движење|"},
    "dl.T_Delta": {"en": "ᵀΔ, the operator relative to T (3.69)",
                   "mk": "ᵀΔ, диференцијален оператор во однос на T (3.69)"},
    "dl.T_d": {"en": "ᵀd = [n·(δ×p + d), o·(δ×p + d), a·(δ×p + d)] (3.69)",
               "mk": "ᵀd = [n·(δ×p + d), o·(δ×p + d), a·(δ×p + d)] (3.69)"},
    "dl.T_delta": {"en": "ᵀδ = [δ·n, δ·o, δ·a] (3.69), rad", "mk": "ᵀδ = [δ·n, δ·o, δ·a] (3.69), rad"},
    "dl.cross": {"en": "δ × p", "mk": "δ × p"},
    "dl.dp": {"en": "δ × p + d", "mk": "δ × p + d"},
    "dl.T_inv": {"en": "T⁻¹ (3.67)", "mk": "T⁻¹ (3.67)"},
    "dl.similarity": {"en": "ᵀΔ = T⁻¹·Δ·T (3.65)", "mk": "ᵀΔ = T⁻¹·Δ·T (3.65)"},
    "dl.sim_difference": {"en": "max |(3.69) − T⁻¹·Δ·T|", "mk": "max |(3.69) − T⁻¹·Δ·T|"},
    "dl.inverse_title": {"en": "differential operator Δ = dT·T⁻¹ from T and dT (inverse of (3.54))",
                         "mk": "диференцијален оператор Δ = dT·T⁻¹ од T и dT (инверзно на (3.54))"},
    "dl.frames_title": {"en": "differential operator Δ = (T2 − T1)·T1⁻¹ from two frames",
                        "mk": "диференцијален оператор Δ = (T2 − T1)·T1⁻¹ од два координатни системи"},
    "dl.T1": {"en": "initial frame T1", "mk": "почетен координатен систем T1"},
    "dl.T2": {"en": "new frame T2", "mk": "нов координатен систем T2"},
    "dl.dT_given": {"en": "change of the frame dT", "mk": "промена на координатниот систем dT"},
    "dl.dT_frames": {"en": "dT = T2 − T1", "mk": "dT = T2 − T1"},
    "dl.Q": {"en": "Q = T2·T1⁻¹ = I + Δ (T2 = Q·T1)", "mk": "Q = T2·T1⁻¹ = I + Δ (T2 = Q·T1)"},
    "dl.raw": {"en": "Δ = dT·T⁻¹ as computed (numerical inverse)",
               "mk": "Δ = dT·T⁻¹ како што е пресметана (нумеричка инверзна)"},
    "dl.skew": {"en": "skew-symmetry residual of Δ", "mk": "отстапување на Δ од кососиметричност"},
    "dl.corrected": {"en": "Δ with {entry} = {value} (the misprint corrected)",
                     "mk": "Δ со {entry} = {value} (поправена печатна грешка)"},
    "dl.need_d_delta": {"en": "give d and δ: robocalc delta 0.02,0.06,0.04 0.01,0.05,0.03 "
                              "(or --from T1 T2, --from T --dT DT)",
                        "mk": "дадете d и δ: robocalc delta 0.02,0.06,0.04 0.01,0.05,0.03 "
                              "(или --from T1 T2, --from T --dT DT)"},
    "dl.need_T2": {"en": "--from T1 T2 needs the second frame T2 (or --dT DT instead)",
                   "mk": "--from T1 T2 бара втор координатен систем T2 (или наместо тоа --dT DT)"},
    "dl.dT_needs_from": {"en": "--dT DT needs the frame it changes: --from T --dT DT",
                         "mk": "--dT DT бара координатен систем што се менува: --from T --dT DT"},
    "dl.both_T2_dT": {"en": "give T2 or --dT, not both", "mk": "дадете T2 или --dT, не двете"},
    "dl.inverse_only": {"en": "--apply and --relative-to go with D DELTA; the inverse problem (--from) "
                              "reports ᵀΔ relative to T1 itself",
                        "mk": "--apply и --relative-to одат со D DELTA; инверзниот проблем (--from) "
                              "сам го дава ᵀΔ во однос на T1"},
    "dl.shape": {"en": "{what} must be a 4x4 matrix, not {shape}", "mk": "{what} мора да биде матрица 4x4, а не {shape}"},
})


# ---------------------------------------------------------------- exact (sympy, only with --exact)

def _sp():
    import sympy as sp

    return sp


def _exact_vec(text: str):
    from robocalc.cli.read import parsing, split_top

    s = read(text).strip()
    if s.startswith("{"):
        return [_sp().nsimplify(float(x), rational=True) for x in vector(text, 3)]
    if s.startswith("[") and s.endswith("]"):
        s = s[1:-1]
    return [parsing().parse_scalar(p, exact=True) for p in split_top(s, ", \t")]


def _exact_operator(d, delta):
    sp = _sp()
    x, y, z = delta
    return sp.Matrix([[0, -z, y, d[0]], [z, 0, -x, d[1]], [-y, x, 0, d[2]], [0, 0, 0, 0]])


def _exact_matrix(text: str, M):
    from robocalc.cli.read import exact_input

    return exact_input(read(text), M)


# ---------------------------------------------------------------- the command

def _read4(text: str, what: str) -> np.ndarray:
    M = read_matrix(text)
    if M.shape != (4, 4):
        raise InputError(t("dl.shape", what=what, shape="x".join(map(str, M.shape))))
    return M


def _rk_steps(r: Result, dv: np.ndarray, rv: np.ndarray) -> df.RotationComparison:
    from robocalc.cli.output import fmt
    from robocalc.core import differential as df

    c = df.compare_rotation(rv)
    r.step(t("dl.trans"), "matrix", df.diff_trans(dv))
    for axis, v in zip("xyz", rv):
        if v != 0:
            r.step(t("dl.rot_axis", axis=axis, v=fmt(v)), "matrix", df.diff_rot(axis, v))
    r.step(t("dl.rk"), "matrix", df.diff_rot_k(rv))
    r.step(t("dl.rk_exact", a=fmt(c.angle)), "matrix", tf.homogeneous(c.exact))
    r.step(t("dl.rk_product"), "matrix", tf.homogeneous(c.product))
    return c


def cmd_delta(
    args: Optional[List[str]] = typer.Argument(None, metavar="D DELTA | T2",
                                               help="d = dx,dy,dz and δ = δx,δy,δz (radians; 1deg is "
                                                    "read as degrees); "
                                                    "with --from T1: the new frame T2."),
    apply_to: Optional[str] = typer.Option(None, "--apply", metavar="T",
                                           help="dT = Δ·T (3.54) and T_new = T + dT (3.62)."),
    relative_to: Optional[str] = typer.Option(None, "--relative-to", metavar="T",
                                              help="ᵀΔ, ᵀd, ᵀδ relative to the frame T: (3.69) and T⁻¹ΔT."),
    from_: Optional[str] = typer.Option(None, "--from", metavar="T1",
                                        help="Inverse problem: Δ, d, δ from T1 and T2 (--from T1 T2) "
                                             "or from T and its change (--from T --dT DT)."),
    dT_text: Optional[str] = typer.Option(None, "--dT", metavar="DT",
                                          help="The change dT of the frame given with --from."),
) -> None:
    """The differential operator Δ (3.56): from d and δ, applied to a frame, relative to a frame,
    or recovered from two frames (§3.3–3.5, Examples 3.5–3.10, exercises 3.1–3.4).

    robocalc delta 0.02,0.06,0.04 0.01,0.05,0.03      robocalc delta 0,0.08,0.04 0.02,0,0 --apply 'trans(6,4,8)'
    robocalc delta --from T1 T2      robocalc delta --from T --dT DT
    """
    args = list(args or [])
    if from_ is not None:
        if apply_to is not None or relative_to is not None:
            raise InputError(t("dl.inverse_only"))
        _inverse(from_, args, dT_text)
        return
    if dT_text is not None:
        raise InputError(t("dl.dT_needs_from"))
    if len(args) != 2:
        raise InputError(t("dl.need_d_delta"))
    _forward(args[0], args[1], apply_to, relative_to)


def _forward(d_text: str, delta_text: str, apply_to: str | None, relative_to: str | None) -> None:
    # core.differential (six dataclasses) is loaded by the command, not by `robocalc --help` (issue 9 item 3)
    from robocalc.core import differential as df

    dv, rv = vector(d_text, 3), vector(delta_text, 3)
    Delta = df.delta_operator(dv, rv)
    notes: list = []
    value: dict = {}
    r = Result("record", value, title=t("dl.title"), notes=notes)
    c = _rk_steps(r, dv, rv)
    r.step(t("dl.delta_formula"), "matrix", Delta)
    small = df.small_rotation_note(rv)
    if small is not None:
        notes.append(small)
    value["Delta"] = Result("matrix", Delta, title="Δ")
    value["d"] = Result("vector", dv, title=t("dl.d"), labels=["dx", "dy", "dz"])
    value["delta"] = Result("vector", rv, title=t("dl.delta"), labels=["δx", "δy", "δz"])
    value["R"] = Result("matrix", df.diff_rot_k(rv), title=t("dl.rk"))
    value["R_error"] = Result("scalar", c.error, title=t("dl.rk_error"))
    meta: dict = {"d": dv, "delta_rad": rv, "R_error": c.error, "R_product_error": c.product_error}
    ex = None
    if options.current.exact:
        sp = _sp()
        ed, er = _exact_vec(d_text), _exact_vec(delta_text)
        ex = _exact_operator(ed, er)
        value["Delta"].exact = ex
        value["d"].exact, value["delta"].exact = ed, er
        R = sp.eye(4) + ex
        R[:3, 3] = sp.zeros(3, 1)
        value["R"].exact = R
    if apply_to is not None:
        T = read_transform(apply_to, notes)
        a = df.apply_operator(Delta, T)
        r.step(t("dl.T"), "transform", T)
        r.step(t("dl.exact_motion"), "matrix", a.exact)
        value["dT"] = Result("matrix", a.dT, title=t("dl.dT"))
        value["T_new"] = Result("matrix", a.T_new, title=t("dl.T_new"))
        value["column_norms"] = Result("vector", a.column_norms, title=t("dl.norms"), labels=["|n|", "|o|", "|a|"])
        value["dots"] = Result("vector", a.dots, title=t("dl.dots"), labels=["n·o", "n·a", "o·a"])
        value["exact_error"] = Result("scalar", a.exact_error, title=t("dl.exact_error"))
        meta["exact_error"] = a.exact_error
        if ex is not None:
            eT = _exact_matrix(apply_to, T)
            value["dT"].exact = ex * eT
            value["T_new"].exact = eT + ex * eT
    if relative_to is not None:
        T = read_transform(relative_to, notes)
        rel = df.relative_operator(T, dv, rv)
        _relative_into(r, value, rel, T, notes)
        meta["similarity_difference"] = rel.difference
        if ex is not None:
            _exact_relative(value, _exact_matrix(relative_to, T), ed, er)
    r.meta = meta
    emit(r)


def _relative_into(r: Result, value: dict, rel: df.Relative, T: np.ndarray, notes: list) -> None:
    r.step(t("dl.T"), "transform", T)
    r.step(t("dl.cross"), "vector", rel.cross, labels=["x", "y", "z"])
    r.step(t("dl.dp"), "vector", rel.dp, labels=["x", "y", "z"])
    r.step(t("dl.T_inv"), "matrix", rel.T_inv)
    r.step(t("dl.similarity"), "matrix", rel.similarity)
    notes.extend(rel.notes)
    value["T_Delta"] = Result("matrix", rel.T_Delta, title=t("dl.T_Delta"))
    value["T_d"] = Result("vector", rel.T_d, title=t("dl.T_d"), labels=["ᵀdx", "ᵀdy", "ᵀdz"])
    value["T_delta"] = Result("vector", rel.T_delta, title=t("dl.T_delta"), labels=["ᵀδx", "ᵀδy", "ᵀδz"])
    value["similarity_difference"] = Result("scalar", rel.difference, title=t("dl.sim_difference"))


def _exact_relative(value: dict, eT, ed, er) -> None:
    """ᵀd, ᵀδ, ᵀΔ exactly, by the same dot products (3.69) as the numbers (a rounded T's exact
    inverse would give other digits than (3.69))."""
    sp = _sp()
    n, o, a, p = (eT[:3, j] for j in range(4))
    dv, rv = sp.Matrix(ed), sp.Matrix(er)
    dp = rv.cross(p) + dv
    T_delta = [sp.nsimplify(rv.dot(c)) for c in (n, o, a)]
    T_d = [sp.nsimplify(c.dot(dp)) for c in (n, o, a)]
    value["T_Delta"].exact = _exact_operator(T_d, T_delta)
    value["T_d"].exact, value["T_delta"].exact = T_d, T_delta


def _inverse(from_text: str, args: list[str], dT_text: str | None) -> None:
    from robocalc.cli.output import fmt
    from robocalc.core import differential as df

    notes: list = []
    T1 = read_transform(from_text, notes)
    if dT_text is not None and args:
        raise InputError(t("dl.both_T2_dT"))
    frames = dT_text is None
    if frames:
        if len(args) != 1:
            raise InputError(t("dl.need_T2"))
        T2 = _read4(args[0], "T2")
        rec = df.delta_from_frames(T1, T2)
        title = t("dl.frames_title")
    else:
        dT = _read4(dT_text, "dT")
        rec = df.delta_from_change(T1, dT)
        title = t("dl.inverse_title")
    Delta = df.delta_operator(rec.d, rec.delta)
    value: dict = {}
    r = Result("record", value, title=title, notes=notes)
    r.step(t("dl.T1") if frames else t("dl.T"), "transform", T1)
    if frames:
        r.step(t("dl.T2"), "matrix", T2)
    r.step(t("dl.dT_frames") if frames else t("dl.dT_given"), "matrix", rec.dT)
    r.step(t("dl.T_inv"), "matrix", np.linalg.inv(T1))
    r.step(t("dl.raw"), "matrix", rec.Delta)
    notes.extend(rec.notes)
    if rec.misprint is not None:
        r.step(t("dl.corrected", entry=rec.misprint.entry, value=fmt(rec.misprint.value)), "matrix", Delta)
    if frames:
        value["Q"] = Result("matrix", np.eye(4) + rec.Delta, title=t("dl.Q"))
    value["Delta"] = Result("matrix", Delta, title="Δ")
    value["d"] = Result("vector", rec.d, title=t("dl.d"), labels=["dx", "dy", "dz"])
    value["delta"] = Result("vector", rec.delta, title=t("dl.delta"), labels=["δx", "δy", "δz"])
    value["skew_residual"] = Result("scalar", rec.skew_residual, title=t("dl.skew"))
    _relative_into(r, value, rec.relative, T1, notes)
    meta: dict = {"skew_residual": rec.skew_residual, "tol": rec.tol, "misprint": None,
                  "similarity_difference": rec.relative.difference}
    if rec.misprint is not None:
        m = rec.misprint
        meta["misprint"] = {"entry": m.entry, "row": m.row, "col": m.col, "given": m.given, "value": m.value}
    r.meta = meta
    if options.current.exact:
        sp = _sp()
        e1 = _exact_matrix(from_text, T1)
        e2 = _exact_matrix(args[0], T2) if frames else None
        edT = (e2 - e1) if frames else _exact_matrix(dT_text, dT)
        eD = (edT * e1.inv()).applyfunc(sp.nsimplify)
        if rec.misprint is None:
            value["Delta"].exact = eD
            value["d"].exact = [eD[0, 3], eD[1, 3], eD[2, 3]]
            value["delta"].exact = [eD[2, 1], eD[0, 2], eD[1, 0]]
            if frames:
                value["Q"].exact = sp.eye(4) + eD
    emit(r)


def register(app: typer.Typer) -> None:
    app.command("delta", context_settings=CTX)(cmd_delta)
