"""§4.5–4.6: ``robocalc statics ROBOT Q WRENCH`` (τ = JᵀF, (4.171); ``--inverse TAU`` for the wrench
the torques hold) and ``robocalc wrench WRENCH --to FRAME`` (the wrench in another frame, (4.180)
and F = (ᴮJ)ᵀ·ᴮF (4.179)).

ROBOT as ``fk`` reads it (a shipped robot, a .toml file, or ``--dh``), or ``--jacobian J`` for a
given J (6×n, or planar 2×n / 3×n). F = [Fx Fy Fz Mx My Mz] (4.164) in the frame of J:
``--frame base`` (J0: the force at the hand origin and the moment about it, in base axes) or
``tool`` (Paul's ᵀJ: the same in the hand's axes n, o, a). ``--rows dx,dy`` keeps rows of J (a
planar task); F then has one entry per row. τ_i is a torque for a revolute joint, a force for a
prismatic one. Numbers are in the units typed (N, N·m or N·cm: the book's example 4.11 mixes them).
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt_sig
from robocalc.cli.read import joint_values, read_robot, user_q
from robocalc.core.notes import note
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative forces (-2, -250) are values, not options

i18n.register({
    "st.title": {"en": "τ = JᵀF (4.171) of {robot}", "mk": "τ = JᵀF (4.171) на {robot}"},
    "st.title_given": {"en": "τ = JᵀF (4.171)", "mk": "τ = JᵀF (4.171)"},
    "st.title_inverse": {"en": "the wrench F that τ holds: JᵀF = τ (4.171) of {robot}",
                         "mk": "векторот на сили и моменти F што го држи τ: JᵀF = τ (4.171) на {robot}"},
    "st.title_inverse_given": {"en": "the wrench F that τ holds: JᵀF = τ (4.171)",
                               "mk": "векторот на сили и моменти F што го држи τ: JᵀF = τ (4.171)"},
    "st.given_J": {"en": "the given J", "mk": "дадениот J"},
    "st.frame_base": {"en": "F in the base frame: the force at the hand origin and the moment about it, in base axes (J0, §3.7)",
                      "mk": "F во основниот координатен систем: силата во почетокот на раката и моментот околу него, "
                            "во основните оски (J0, §3.7)"},
    "st.frame_tool": {"en": "F in the hand frame H (4.164): force and moment in the hand's axes n, o, a (Paul's ᵀJ, §3.8)",
                      "mk": "F во координатниот систем на раката H (4.164): сила и момент во оските на раката n, o, a "
                            "(ᵀJ на Paul, §3.8)"},
    "st.frame_given": {"en": "F must be in the frame of the given J (the rows pair as F·D (4.168))",
                       "mk": "F мора да биде во координатниот систем на дадениот J (редовите се спаруваат како во F·D (4.168))"},
    "st.units": {"en": "τ_i: a torque (force × length) for a revolute joint, a force for a prismatic one (4.5)–(4.6); "
                       "in the units of F",
                 "mk": "τ_i: вртлив момент (сила × должина) за ротациски зглоб, сила за транслациски (4.5)–(4.6); "
                       "во единиците на F"},
    "st.units_untyped": {"en": "τ_i: a torque for a revolute joint, a force for a prismatic one (4.5)–(4.6); "
                               "--types RRP… names them",
                         "mk": "τ_i: вртлив момент за ротациски зглоб, сила за транслациски (4.5)–(4.6); "
                               "--types RRP… ги именува"},
    "st.rows": {"en": "rows of J and F: {rows}", "mk": "редови на J и F: {rows}"},
    "st.step_J": {"en": "J ({frame}), rows {rows}", "mk": "J ({frame}), редови {rows}"},
    "st.step_JT": {"en": "Jᵀ", "mk": "Jᵀ"},
    "st.step_F": {"en": "F", "mk": "F"},
    "st.step_tau": {"en": "τ", "mk": "τ"},
    "st.step_inverse": {"en": "J⁻ᵀ (square J)", "mk": "J⁻ᵀ (квадратен J)"},
    "st.step_min_norm": {"en": "J(JᵀJ)⁻¹ (more rows than joints: the minimum-norm wrench)",
                         "mk": "J(JᵀJ)⁻¹ (повеќе редови од зглобови: вектор со најмала норма)"},
    "st.step_least_squares": {"en": "(JJᵀ)⁻¹J (fewer rows than joints: least squares)",
                              "mk": "(JJᵀ)⁻¹J (помалку редови од зглобови: најмали квадрати)"},
    "st.step_achieved": {"en": "JᵀF: the torques this wrench needs", "mk": "JᵀF: моментите што ги бара овој вектор"},
    "st.frame_word_base": {"en": "base frame, J0", "mk": "основен систем, J0"},
    "st.frame_word_tool": {"en": "hand frame, ᵀJ", "mk": "систем на раката, ᵀJ"},
    "st.frame_word_given": {"en": "given", "mk": "даден"},
    # wrench
    "wr.title": {"en": "ᴮF = [ᴮf; ᴮm] in B by (4.180)", "mk": "ᴮF = [ᴮf; ᴮm] во B според (4.180)"},
    "wr.title_jacobian": {"en": "ᴮF from F = (ᴮJ)ᵀ·ᴮF (4.179)", "mk": "ᴮF од F = (ᴮJ)ᵀ·ᴮF (4.179)"},
    "wr.title_both": {"en": "the wrench in B, both routes", "mk": "векторот на сили и моменти во B, на двата начини"},
    "wr.moment_about": {"en": "ᴮm is the moment about B's origin p, in B's axes n, o, a",
                        "mk": "ᴮm е моментот околу почетокот p на B, во оските n, o, a на B"},
    "wr.agree": {"en": "the two routes differ by at most {d}", "mk": "двата начини се разликуваат најмногу за {d}"},
    "wr.step_fxp": {"en": "f × p", "mk": "f × p"},
    "wr.step_fxpm": {"en": "(f × p) + m: the moment about B's origin, in the reference axes",
                     "mk": "(f × p) + m: моментот околу почетокот на B, во референтните оски"},
    "wr.step_nf": {"en": "ᴮf = (n·f, o·f, a·f)", "mk": "ᴮf = (n·f, o·f, a·f)"},
    "wr.step_nm": {"en": "ᴮm = (n·((f×p)+m), o·((f×p)+m), a·((f×p)+m))",
                   "mk": "ᴮm = (n·((f×p)+m), o·((f×p)+m), a·((f×p)+m))"},
    "wr.step_BJ": {"en": "ᴮJ = [[Rᵀ, −RᵀS(p)], [0, Rᵀ]] (4.176)", "mk": "ᴮJ = [[Rᵀ, −RᵀS(p)], [0, Rᵀ]] (4.176)"},
    "wr.step_BJT": {"en": "(ᴮJ)ᵀ", "mk": "(ᴮJ)ᵀ"},
    "wr.step_back": {"en": "(ᴮJ)ᵀ·ᴮF: back in the reference frame (= F)", "mk": "(ᴮJ)ᵀ·ᴮF: назад во референтниот систем (= F)"},
    # errors of the command line
    "st.give": {"en": "give a robot, its joint values and the wrench (robocalc statics ROBOT Q WRENCH), or --jacobian J WRENCH",
                "mk": "дадете роботска рака, вредностите на зглобовите и векторот на сили (robocalc statics ROBOT Q WRENCH), "
                      "или --jacobian J WRENCH"},
    "st.give_q": {"en": "give the joint values of {robot} ({names}) and the wrench (or --inverse TAU)",
                  "mk": "дадете ги вредностите на зглобовите на {robot} ({names}) и векторот на сили (или --inverse TAU)"},
    "st.too_many": {"en": "too many values: {extra} (with --jacobian give only the wrench; with --inverse no wrench)",
                    "mk": "премногу вредности: {extra} (со --jacobian дадете само вектор на сили; со --inverse без вектор на сили)"},
    "st.both": {"en": "give the wrench or --inverse TAU, not both", "mk": "дадете вектор на сили или --inverse TAU, не двете"},
    "st.no_wrench": {"en": "give the wrench [Fx Fy Fz Mx My Mz] (or --inverse TAU)",
                     "mk": "дадете го векторот на сили и моменти [Fx Fy Fz Mx My Mz] (или --inverse TAU)"},
    "st.jacobian_robot": {"en": "--jacobian takes no robot (J is given)", "mk": "--jacobian не прима роботска рака (J е даден)"},
    "st.jacobian_frame": {"en": "--frame applies to a robot's J; with --jacobian F is in the frame of J",
                          "mk": "--frame важи за J на роботска рака; со --jacobian F е во координатниот систем на J"},
    "st.types": {"en": "--types needs one letter R or P per column of J ({n}), got '{types}'",
                 "mk": "--types бара по една буква R или P за секоја колона на J ({n}), добиено '{types}'"},
    "st.rows_count": {"en": "--rows names {k} rows, J has {m}", "mk": "--rows именува {k} редови, J има {m}"},
    "st.types_robot": {"en": "--types is for --jacobian: a robot's joint types come from its table",
                       "mk": "--types е за --jacobian: типовите на зглобовите на роботската рака се од нејзината табела"},
    "wr.method": {"en": "--method is projection, jacobian or both, not '{method}'",
                  "mk": "--method е projection, jacobian или both, а не '{method}'"},
    "wr.shape": {"en": "FRAME must be a 4×4 frame [n o a p; 0 0 0 1], not {shape}",
                 "mk": "FRAME мора да биде координатен систем 4×4 [n o a p; 0 0 0 1], а не {shape}"},
})

_FORCE = {"dx": "Fx", "dy": "Fy", "dz": "Fz", "δx": "Mx", "δy": "My", "δz": "Mz"}
#: the rows of a given J by its height: planar 2×n (dx, dy), 3×n (dx, dy, δz), spatial 6×n
_DEFAULT_ROWS = {2: [0, 1], 3: [0, 1, 5], 6: list(range(6))}


def _split(text: str | None) -> list[str]:
    return [p for p in (text or "").replace(";", ",").replace(" ", ",").split(",") if p.strip()]


def _vector(text: str) -> np.ndarray:
    from robocalc import parsing

    return np.asarray(parsing.parse_vector(parsing.read_input(text)), float)


def _exact_vector(text: str):
    """The values as typed, exact (√2/2 stays √2/2); None when they cannot be read so."""
    try:
        from robocalc import parsing

        return list(parsing.parse_matrix_exact(parsing.read_input(text)))
    except Exception:  # noqa: BLE001 - --exact is best effort; the numeric answer stands
        return None


def _torque_labels(types: str | None, n: int) -> list[str]:
    if types is None:
        return [f"τ{i + 1}" for i in range(n)]
    return [f"τ{i + 1}" if c == "R" else f"F{i + 1}" for i, c in enumerate(types)]


def _simplify(M):
    import sympy

    return M.applyfunc(sympy.simplify)


# ---------------------------------------------------------------- statics

def _robot_J(robot, q, wrench, dh, convention, param, frame, rows, inverse):
    """(J, context) for a robot at q: the arguments shift with --dh as in rates."""
    from robocalc.core.jacobian import ROW_NAMES, row_indices
    from robocalc.core.statics import FRAMES, robot_jacobian

    name, qtext, wtext = robot, q, wrench
    if dh is not None:
        if wrench is not None:
            raise InputError(t("st.too_many", extra=wrench))
        name, qtext, wtext = None, robot, q
    r = read_robot(name, dh, convention, param)
    if qtext is None or (wtext is None and inverse is None):
        raise InputError(t("st.give_q", robot=r.name, names=",".join(r.joint_names)))
    missing = r.missing_params()
    if missing:
        raise InputError(note("fk.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
    frame = frame.strip().lower()
    if frame not in FRAMES:
        raise InputError(note("jacobian.unknown_frame", frame=frame, choices=", ".join(FRAMES)))
    qv = joint_values(qtext, r)
    idx = row_indices(_split(rows)) if rows and rows.strip().lower() != "all" else list(range(6))
    J = robot_jacobian(r, qv, frame, idx)
    ctx = {"robot": r, "q": qv, "qtext": qtext, "frame": frame, "rows": [ROW_NAMES[i] for i in idx], "idx": idx,
           "types": r.types, "names": r.joint_names, "wtext": wtext}
    return J, ctx


def _given_J(jtext, robot, q, wrench, types, rows, frame_given):
    from robocalc.cli.read import read_matrix
    from robocalc.core.jacobian import ROW_NAMES, row_indices

    if frame_given:
        raise InputError(t("st.jacobian_frame"))
    positional = [x for x in (robot, q, wrench) if x is not None]
    wtext = positional[0] if positional else None
    if len(positional) > 1:
        raise InputError(t("st.too_many", extra=" ".join(positional[1:])))
    J = read_matrix(jtext)
    if J.ndim != 2:
        J = np.atleast_2d(J)
    m, n = J.shape
    if types is not None:
        types = types.strip().upper()
        if len(types) != n or set(types) - set("RP"):
            raise InputError(t("st.types", n=n, types=types))
    if rows and rows.strip().lower() != "all":
        idx = row_indices(_split(rows))
        if len(idx) != m:
            raise InputError(t("st.rows_count", k=len(idx), m=m))
    else:
        idx = _DEFAULT_ROWS.get(m)
    names = [ROW_NAMES[i] for i in idx] if idx is not None else [f"r{i + 1}" for i in range(m)]
    ctx = {"robot": None, "frame": "given", "rows": names, "idx": idx, "types": types,
           "names": [f"q{i + 1}" for i in range(n)], "wtext": wtext, "jtext": jtext}
    return J, ctx


def _wrench_labels(ctx, m: int) -> list[str]:
    return [_FORCE.get(r, f"F{i + 1}") for i, r in enumerate(ctx["rows"])] if len(ctx["rows"]) == m \
        else [f"F{i + 1}" for i in range(m)]


def _exact_J(ctx):
    """J with exact values: the given J as typed, or the symbolic J of the robot at exact q."""
    import sympy

    from robocalc import parsing

    try:
        if ctx["robot"] is None:
            return sympy.Matrix(parsing.parse_matrix_exact(parsing.read_input(ctx["jtext"])))
        from robocalc.cli.read import joint_values_exact
        from robocalc.core import symbolic
        from robocalc.core.symbolic_jacobian import symbolic_jacobian, symbolic_jacobian_tool

        r = ctx["robot"]
        qe = joint_values_exact(ctx["qtext"], r)
        if qe is None:
            return None
        build = symbolic_jacobian_tool if ctx["frame"] == "tool" else symbolic_jacobian
        J = build(r, params=r.params).xreplace(dict(zip(symbolic.joint_symbols(r), qe)))
        if J.free_symbols:
            return None
        return _simplify(J.extract(ctx["idx"], list(range(J.shape[1]))))
    except Exception:  # noqa: BLE001 - --exact is best effort; the numeric answer stands
        return None


def _context_notes(ctx) -> list:
    notes = [t(f"st.frame_{ctx['frame']}") if ctx["frame"] in ("base", "tool") else t("st.frame_given")]
    notes.append(t("st.rows", rows=" ".join(ctx["rows"])))
    notes.append(t("st.units") if ctx["types"] else t("st.units_untyped"))
    return notes


def _meta(ctx, J) -> dict:
    meta = {"frame": ctx["frame"], "rows": ctx["rows"], "shape": list(J.shape), "types": ctx["types"],
            "joint_quantities": [("torque" if c == "R" else "force") for c in ctx["types"]] if ctx["types"] else None}
    r = ctx["robot"]
    if r is not None:
        meta.update(robot=r.name, joints=r.joint_names, q=user_q(r, ctx["q"]))
    return meta


def cmd_statics(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    q: Optional[str] = typer.Argument(None, help="Joint values q1,q2,...: degrees for R joints (unless --rad or a unit), lengths for P."),
    wrench: Optional[str] = typer.Argument(None, help="F = [Fx Fy Fz Mx My Mz] in the frame of J (or one entry per row kept)."),
    jacobian: Optional[str] = typer.Option(None, "--jacobian", help="A given J (6×n, or planar 2×n / 3×n) instead of a robot; then give only WRENCH."),
    types: Optional[str] = typer.Option(None, "--types", help="With --jacobian: the joint types, e.g. RRPRRR (P entries of τ are forces)."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table, as fk --dh takes it; then give only Q and WRENCH."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
    frame: Optional[str] = typer.Option(None, "--frame", help="The frame of J and F: base (J0, the default) or tool (the hand frame H, Paul's ᵀJ, as the book's (4.164))."),
    rows: Optional[str] = typer.Option(None, "--rows", help="Rows of J kept, e.g. dx,dy for a planar arm (F has one entry per row); with --jacobian, names J's rows."),
    inverse: Optional[str] = typer.Option(None, "--inverse", help="Joint torques τ: the wrench they hold (JᵀF = τ solved; pseudo-inverse when J is not square)."),
) -> None:
    """Joint torques and forces τ = JᵀF (4.171) that hold the wrench F at the hand (static forces, §4.5)."""
    from robocalc.core.statics import joint_torques, singular_note

    if jacobian is not None:
        J, ctx = _given_J(jacobian, robot, q, wrench, types, rows, frame is not None)
    else:
        if robot is None:
            raise InputError(t("st.give"))
        if types is not None:
            raise InputError(t("st.types_robot"))
        J, ctx = _robot_J(robot, q, wrench, dh, convention, param, frame or "base", rows, inverse)
    m, n = J.shape
    if inverse is not None:
        if ctx["wtext"] is not None:
            raise InputError(t("st.both"))
        _inverse(J, ctx, inverse)
        return
    if ctx["wtext"] is None:
        raise InputError(t("st.no_wrench"))
    F = _vector(ctx["wtext"])
    tau = joint_torques(J, F)
    notes = _context_notes(ctx)
    sing = singular_note(J)
    if sing is not None:
        notes.append(sing)
    labels = _torque_labels(ctx["types"], n)
    r = ctx["robot"]
    title = t("st.title", robot=r.name) if r is not None else t("st.title_given")
    meta = {**_meta(ctx, J), "wrench": F, "wrench_labels": _wrench_labels(ctx, m)}
    res = Result("vector", tau, title=title, labels=labels, notes=notes, meta=meta)
    if options.current.exact:
        Je, Fe = _exact_J(ctx), _exact_vector(ctx["wtext"])
        if Je is not None and Fe is not None and len(Fe) == Je.shape[0]:
            from robocalc.core.statics import joint_torques_exact

            res.exact = list(joint_torques_exact(Je, Fe))
    if options.current.steps:
        res.step(t("st.step_J", frame=t(f"st.frame_word_{ctx['frame']}"), rows=" ".join(ctx["rows"])), "matrix", J)
        res.step(t("st.step_JT"), "matrix", J.T)
        res.step(t("st.step_F"), "vector", F, labels=_wrench_labels(ctx, m))
    emit(res)


def _inverse(J, ctx, ttext: str) -> None:
    from robocalc.core.statics import wrench_from_torques

    tau = _vector(ttext)
    m, n = J.shape
    sol = wrench_from_torques(J, tau, joint_names=ctx["names"], row_names=ctx["rows"] if len(ctx["rows"]) == m else None)
    notes = [*_context_notes(ctx)[:2], *sol.notes]
    r = ctx["robot"]
    title = t("st.title_inverse", robot=r.name) if r is not None else t("st.title_inverse_given")
    meta = {**_meta(ctx, J), "torques": tau, "method": sol.method, "rank": sol.rank,
            "condition": sol.cond if math.isfinite(sol.cond) else None, "achieved": sol.achieved,
            "residual": sol.residual}
    res = Result("vector", sol.F, title=title, labels=_wrench_labels(ctx, m), notes=notes, meta=meta)
    if options.current.exact:
        Je, te = _exact_J(ctx), _exact_vector(ttext)
        if Je is not None and te is not None and len(te) == n:
            import sympy

            te = sympy.Matrix(te)
            G = {"inverse": lambda: Je.T.inv(), "min_norm": lambda: Je * (Je.T * Je).inv(),
                 "least_squares": lambda: (Je * Je.T).inv() * Je}[sol.method]()
            res.exact = list(_simplify(G * te))
    if options.current.steps:
        res.step(t("st.step_J", frame=t(f"st.frame_word_{ctx['frame']}"), rows=" ".join(ctx["rows"])), "matrix", J)
        res.step(t(f"st.step_{sol.method}"), "matrix", sol.inverse)
        res.step(t("st.step_tau"), "vector", tau, labels=_torque_labels(ctx["types"], n))
        res.step(t("st.step_achieved"), "vector", sol.achieved, labels=_torque_labels(ctx["types"], n))
    emit(res)


# ---------------------------------------------------------------- wrench

WRENCH_LABELS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


def _read_frame(text: str) -> np.ndarray:
    """B as given: no rotation check here (a left-handed or rounded B is the core's note, not exit 3)."""
    from robocalc.cli.read import read_matrix

    B = np.asarray(read_matrix(text), float)
    if B.shape != (4, 4):
        raise InputError(t("wr.shape", shape="×".join(map(str, B.shape))))
    if np.max(np.abs(B[3] - [0, 0, 0, 1])) > 1e-9:
        from robocalc.errors import InvalidValueError

        raise InvalidValueError(note("transform.last_row", row=B[3].tolist()))
    return B


def _exact_frame(text: str, B):
    try:
        from robocalc.cli.read import exact_input, read

        return exact_input(read(text), B)
    except Exception:  # noqa: BLE001 - --exact is best effort; the numeric answer stands
        return None


def cmd_wrench(
    wrench: str = typer.Argument(..., help="F = [Fx Fy Fz Mx My Mz] in the reference frame (moment about its origin)."),
    to: str = typer.Option(..., "--to", help="The frame B = [n o a p; 0 0 0 1] (4×4, in the reference frame; motion steps too)."),
    method: str = typer.Option("projection", "--method", help="projection ((4.180), the default), jacobian (F = (ᴮJ)ᵀ·ᴮF (4.179) solved) or both."),
) -> None:
    """The wrench F re-expressed in the frame B: ᴮF by (4.180), or by F = (ᴮJ)ᵀ·ᴮF (4.179) (§4.6)."""
    from robocalc.core import wrench as W

    meth = method.strip().lower()
    if meth not in ("projection", "jacobian", "both"):
        raise InputError(t("wr.method", method=method))
    F = _vector(wrench)
    B = _read_frame(to)
    if F.size != 6:
        raise InputError(note("wrench.n_values", got=F.size))
    notes = [*W.frame_notes(B), t("wr.moment_about")]
    meta = {"frame": B, "wrench": F, "method": meth}
    exact = None
    if options.current.exact:
        Be, Fe = _exact_frame(to, B), _exact_vector(wrench)
        if Be is not None and Fe is not None and len(Fe) == 6 and Be.shape == (4, 4):
            fB, mB, _, _ = W.wrench_in_frame_exact(Be, Fe)
            exact = list(fB) + list(mB)

    def projection() -> Result:
        res = Result("vector", W.wrench_in_frame(B, F), title=t("wr.title"), labels=WRENCH_LABELS, exact=exact)
        if options.current.steps:
            fxp, mm = W.projection_terms(B, F)
            res.step(t("wr.step_fxp"), "vector", fxp)
            res.step(t("wr.step_fxpm"), "vector", mm)
            res.step(t("wr.step_nf"), "vector", res.value[:3])
            res.step(t("wr.step_nm"), "vector", res.value[3:])
        return res

    def by_jacobian() -> Result:
        FB = W.wrench_in_frame_jacobian(B, F)
        orthonormal = not any(n.code in ("wrench.rounded", "wrench.not_orthonormal") for n in W.frame_notes(B))
        res = Result("vector", FB, title=t("wr.title_jacobian"), labels=WRENCH_LABELS,
                     exact=exact if orthonormal else None)
        if options.current.steps:
            BJ = W.wrench_jacobian(B)
            res.step(t("wr.step_BJ"), "matrix", BJ)
            res.step(t("wr.step_BJT"), "matrix", BJ.T)
            res.step(t("wr.step_back"), "vector", W.wrench_to_reference(B, FB), labels=WRENCH_LABELS)
        return res

    if meth == "both":
        a, b = projection(), by_jacobian()
        notes.append(t("wr.agree", d=fmt_sig(float(np.max(np.abs(a.value - b.value))))))
        res = Result("record", {"projection": a, "jacobian": b}, title=t("wr.title_both"), notes=notes, meta=meta)
        if options.current.steps:
            res.steps = a.steps + b.steps
            a.steps, b.steps = [], []
        emit(res)
        return
    res = projection() if meth == "projection" else by_jacobian()
    res.notes, res.meta = notes, meta
    emit(res)


def register(app: typer.Typer) -> None:
    app.command("statics", context_settings=CTX)(cmd_statics)
    app.command("wrench", context_settings=CTX)(cmd_wrench)
