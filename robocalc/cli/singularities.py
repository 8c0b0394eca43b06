"""``robocalc singularities``: the singular configurations of an arm (§3.11).

``robocalc singularities stanford`` solves det J = 0 (3.138) in symbols: the factorised det in the
book's notation and each factor's zero set as joint values (S5 = 0 → θ5 = 0°, 180°), with the rank
of J there; ``--rows dx,dy`` keeps the task's rows (Example 3.17). ``--at Q`` gives the numbers at
one configuration: det, rank, σ, condition, manipulability and the joint motions that do not move
the hand. ``--at`` never imports sympy.
"""

from __future__ import annotations

import math
from typing import List, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_joint, fmt_vec
from robocalc.cli.read import joint_values, read_params, read_robot, user_q
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}

i18n.register({
    "sing.title": {"en": "singularities of {robot}: {form} = 0 (3.138)",
                   "mk": "сингуларитети на {robot}: {form} = 0 (3.138)"},
    "sing.title_at": {"en": "J of {robot} at {q}: how near a singularity (§3.11)",
                      "mk": "J на {robot} при {q}: колку близу до сингуларитет (§3.11)"},
    "sing.col.factor": {"en": "factor", "mk": "фактор"},
    "sing.col.zero": {"en": "zero at", "mk": "нула при"},
    "sing.col.rank": {"en": "rank J", "mk": "ранг J"},
    "sing.det": {"en": "{form} = {det}", "mk": "{form} = {det}"},
    "sing.gcd": {"en": "common factor of the minors: {g}", "mk": "заеднички фактор на минорите: {g}"},
    "sing.block": {"en": "det J = det J11 · det J22 (J is block triangular in 3×3 blocks: a wrist-partitioned arm)",
                   "mk": "det J = det J11 · det J22 (J е блок-триаголна во блокови 3×3: раката е поделена на рака и дланка)"},
    "sing.minors": {"en": "J is {m}×{n}: singular where all its {k}×{k} minors vanish (Cauchy–Binet: {form} = Σ minors²); "
                          "the families are the zeros of their common factor",
                    "mk": "J е {m}×{n}: сингуларна каде сите нејзини минори {k}×{k} се нула (Коши–Бине: {form} = Σ минори²); "
                          "фамилиите се нулите на нивниот заеднички фактор"},
    "sing.rows": {"en": "rows {rows} (identically zero rows dropped, (3.134)); columns {cols}",
                  "mk": "редови {rows} (редовите што се секогаш нула се отстранети, (3.134)); колони {cols}"},
    "sing.rows_given": {"en": "rows {rows}; columns {cols}", "mk": "редови {rows}; колони {cols}"},
    "sing.param": {"en": "a length: zero only for a degenerate arm", "mk": "должина: нула само за изродена рака"},
    "sing.never": {"en": "no real joint value", "mk": "нема реална вредност на зглобовите"},
    "sing.surface": {"en": "{eq} = 0 (a surface in {joints})", "mk": "{eq} = 0 (површина во {joints})"},
    "sing.rank_of": {"en": "{rank} of {full}", "mk": "{rank} од {full}"},
    "sing.null": {"en": "null direction {k}: D_q = [{v}] ({cols}) moves the hand not at all (J·D_q = 0)",
                  "mk": "нулта насока {k}: D_q = [{v}] ({cols}) воопшто не ја поместува раката (J·D_q = 0)"},
    "sing.weakest": {"en": "weakest joint motion (smallest σ): D_q = [{v}] ({cols})",
                     "mk": "најслабо движење на зглобовите (најмала σ): D_q = [{v}] ({cols})"},
    "sing.measures": {"en": "det J = {det}, rank {rank}, σ = [{sv}], condition {cond}, manipulability w = {w} (√det({form}))",
                      "mk": "det J = {det}, ранг {rank}, σ = [{sv}], условен број {cond}, манипулабилност w = {w} (√det({form}))"},
    "sing.measures_tall": {"en": "rank {rank}, σ = [{sv}], condition {cond}, manipulability w = {w} (√det({form}))",
                           "mk": "ранг {rank}, σ = [{sv}], условен број {cond}, манипулабилност w = {w} (√det({form}))"},
    "sing.J": {"en": "J0 (rows {rows})", "mk": "J0 (редови {rows})"},
    "sing.factorised": {"en": "{form} factorised", "mk": "{form} разложена на фактори"},
    "sing.minor": {"en": "minor of columns/rows {which}", "mk": "минор од колони/редови {which}"},
    "sing.time": {"en": "solving det J = 0 took longer than {s} s of CPU: use --rows, fewer symbolic lengths "
                        "(--param), or --at Q for the numbers at a configuration",
                  "mk": "решавањето на det J = 0 трае подолго од {s} s процесорско време: користете --rows, помалку "
                        "симболички должини (--param), или --at Q за бројките при една конфигурација"},
    "sing.no_value": {"en": "{robot} has no value for {names}: give it with --param {first}=...",
                      "mk": "{robot} нема вредност за {names}: задајте ја со --param {first}=..."},
    "sing.give_robot": {"en": "give a robot (robocalc singularities ROBOT [--at q1,q2,...])",
                        "mk": "дадете роботска рака (robocalc singularities ROBOT [--at q1,q2,...])"},
})


def _split(text: str | None) -> list[str]:
    if text is None:
        return []
    return [p.strip() for p in text.replace(";", ",").replace(" ", ",").split(",") if p.strip()]


def _deadline():
    from robocalc.cli import symbolic_deadline

    return symbolic_deadline("sing.time")


# ---------------------------------------------------------------- numbers at a configuration

def _at(robot, qtext: str, rows: list[str]) -> None:
    from robocalc.core.jacobian import ROW_NAMES
    from robocalc.core.singularities import singularity_at

    q = joint_values(qtext, robot)
    s = singularity_at(robot, q, rows=rows or None)
    m = s.measures
    labels = [ROW_NAMES[i] for i in s.rows]
    cols = " ".join(robot.joint_names)
    cond = fmt(m.condition) if math.isfinite(m.condition) else "∞"
    shown = ", ".join(fmt_joint(v, j.revolute) for v, j in zip(q, robot.joints))
    fields = dict(rank=m.rank, sv=fmt_vec(m.singular_values), cond=cond, w=fmt(m.manipulability),
                  form=m.manipulability_form)
    notes = [t("sing.rows_given", rows=" ".join(labels), cols=cols)]
    notes.append(t("sing.measures", det=fmt(m.det), **fields) if m.det is not None else t("sing.measures_tall", **fields))
    notes += s.notes
    for k, v in enumerate(s.null, 1):
        notes.append(t("sing.null", k=k, v=fmt_vec(v), cols=cols))
    if s.weakest is not None:
        notes.append(t("sing.weakest", v=fmt_vec(s.weakest), cols=cols))
    meta = {"robot": robot.name, "q": user_q(robot, q), "rows": labels, "columns": robot.joint_names,
            "det": m.det, "rank": m.rank, "full_rank": min(m.shape), "singular_values": m.singular_values.tolist(),
            "condition": m.condition if math.isfinite(m.condition) else None,
            "manipulability": m.manipulability, "manipulability_form": m.manipulability_form,
            "singular": m.singular, "near_singular": any(n.code == "jacobian.near_singular" for n in m.notes),
            "null_directions": s.null.tolist(),
            "weakest": None if s.weakest is None else s.weakest.tolist()}
    emit(Result("matrix", s.J, title=t("sing.title_at", robot=robot.name, q=shown), notes=notes, meta=meta))


# ---------------------------------------------------------------- symbolic

def _root(v, revolute: bool, robot, exact: bool, prec: int) -> tuple[str, object]:
    from robocalc.core.symbolic import book_text

    if v.is_number:
        x = float(v)
        shown = fmt_joint(x, revolute)
        if exact and revolute:
            import sympy

            shown = f"{sympy.nsimplify(v * 180 / sympy.pi)}°"
        return shown, (x if (not revolute or options.current.rad) else math.degrees(x))
    text = book_text(v, robot, exact=exact, precision=prec)
    return text, text


def _symbolic(robot, given_names: set[str], rows: list[str]) -> None:
    from robocalc.core.jacobian import ROW_NAMES
    from robocalc.core.singularities import symbolic_singularities
    from robocalc.core.symbolic import book_matrix, book_text, sympy_matrix_text

    exact, prec = options.current.exact, options.current.precision
    given = {k: v for k, v in robot.params.items() if k in given_names}
    with _deadline():
        s = symbolic_singularities(robot, rows=rows or None, params=given)
        det_text = book_text(s.det, robot, exact=exact, precision=prec)
        table = []
        for f in s.families:
            # the power printed as the det is (d3², not d3^2)
            ftext = book_text(f.factor ** f.power, robot, exact=exact, precision=prec)
            row = {"factor": ftext, "kind": f.kind}
            if f.kind == "joint":
                j = robot.joints[f.joint]
                name = robot.joint_names[f.joint]
                pairs = [_root(v, j.revolute, robot, exact, prec) for v in f.values]
                row["zero"] = ", ".join(f"{name} = {p[0]}" for p in pairs)
                row["joint"] = name
                row["values"] = [p[1] for p in pairs]
            elif f.kind == "surface":
                names = [robot.joint_names[i] for i in f.joints]
                row["zero"] = t("sing.surface", eq=book_text(f.factor, robot, exact=exact, precision=prec),
                                joints=", ".join(names))
                row["joints"] = names
                row["equation"] = f"{book_text(f.factor, robot, exact=exact, precision=prec)} = 0"
            elif f.kind == "parameter":
                row["zero"] = t("sing.param")
            else:
                row["zero"] = t("sing.never")
            row["rank"] = t("sing.rank_of", rank=f.rank, full=s.full_rank) if f.rank is not None else "—"
            if options.current.json:
                row["rank"] = f.rank
                row["sympy"] = str(f.factor)
            table.append(row)
    labels = [ROW_NAMES[i] for i in s.rows]
    cols = " ".join(robot.joint_names)
    notes = [t("sing.rows_given" if rows else "sing.rows", rows=" ".join(labels), cols=cols)]
    m, n = s.J.shape
    if m != n:
        notes.append(t("sing.minors", m=m, n=n, k=min(m, n), form=s.form))
        notes.append(t("sing.gcd", g=det_text))
    else:
        notes.append(t("sing.det", form=s.form, det=det_text))
    if s.block:
        notes.append(t("sing.block"))
    notes += s.notes
    headers = {"factor": t("sing.col.factor"), "zero": t("sing.col.zero"), "rank": t("sing.col.rank")}
    meta = {"robot": robot.name, "convention": robot.convention, "rows": labels, "columns": robot.joint_names,
            "form": s.form, "det": det_text, "det_sympy": str(s.det), "full_rank": s.full_rank,
            "block_triangular": s.block, "headers": headers}
    meta["columns"] = ["factor", "zero", "rank"]        # the table's columns; the joints are meta.joints
    meta["joints"] = robot.joint_names
    if given:
        meta["params"] = given
    res = Result("table", table, title=t("sing.title", robot=robot.name, form=s.form), notes=notes, meta=meta)
    if options.current.steps:
        res.step(t("sing.J", rows=" ".join(labels)), "matrix", book_matrix(s.J, robot, exact=exact, precision=prec),
                 meta={"sympy": sympy_matrix_text(s.J)})
        for k, d in enumerate(s.minors, 1):
            res.step(t("sing.minor", which=k), "text", book_text(d, robot, exact=exact, precision=prec))
        res.step(t("sing.factorised", form=s.form), "text", det_text)
    emit(res)


# ---------------------------------------------------------------- the command

def cmd_singularities(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    at: Optional[str] = typer.Option(None, "--at", help="Joint values q1,q2,...: the measures of J at this configuration (degrees for R joints unless --rad)."),
    rows: Optional[str] = typer.Option(None, "--rows", help="Rows of J to keep: dx,dy,dz,δx,δy,δz (Example 3.17: dx,dy). Default: the rows that are not always zero."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' as fk takes it."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable); the others stay symbols."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
) -> None:
    """Singular configurations (§3.11): det J = 0 (3.138) solved in symbols, or the measures of J at --at Q."""
    if robot is None and dh is None:
        raise InputError(t("sing.give_robot"))
    r = read_robot(robot, dh, convention, param)
    row_list = _split(rows)
    if at is not None:
        missing = r.missing_params()
        if missing:
            raise InputError(t("sing.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
        _at(r, at, row_list)
        return
    _symbolic(r, set(read_params(param)), row_list)


def register(app: typer.Typer) -> None:
    app.command("singularities", context_settings=CTX)(cmd_singularities)
