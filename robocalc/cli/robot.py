"""Commands for §2.8: ``robots`` (the shipped arms and their D-H tables) and ``fk``.

``robocalc fk stanford 30,60,0.8,40,50,20`` (revolute joints in degrees, prismatic in lengths),
``--symbolic`` for A_i and 0T_n in the book's notation (C1, S23 ...), ``--steps`` for every A_i
and the partial products 0T_1, 0T_2 ..., ``--batch`` for many configurations at once.
"""

from __future__ import annotations

import math
import sys
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_angle, fmt_joint
from robocalc.cli.read import joint_values as _joint_values
from robocalc.cli.read import joint_values_exact
from robocalc.cli.read import read_params, read_robot
from robocalc.cli.read import user_q as _user_q
from robocalc.core.notes import note
from robocalc.errors import InputError

t = i18n.t

i18n.register({
    "robots.title": {"en": "Robot arms", "mk": "Роботски раце"},
    "robots.dh": {"en": "D-H parameters of {name}", "mk": "Параметри на D-H моделот на {name}"},
    "robots.col.name": {"en": "name", "mk": "име"},
    "robots.col.joints": {"en": "joints", "mk": "зглобови"},
    "robots.col.example": {"en": "book", "mk": "книга"},
    "robots.col.title": {"en": "arm", "mk": "роботска рака"},
    "robots.col.type": {"en": "type", "mk": "тип"},
    "robots.col.limits": {"en": "limits", "mk": "граници"},
    "robots.convention": {"en": "D-H convention: {c}", "mk": "D-H конвенција: {c}"},
    "robots.standard": {"en": "standard (Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α), 2.189)",
                        "mk": "стандардна (Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α), 2.189)"},
    "robots.modified": {"en": "modified (Craig: Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d))",
                        "mk": "модифицирана (Craig: Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d))"},
    "robots.params": {"en": "default lengths: {p}", "mk": "зададени должини: {p}"},
    "robots.variable": {"en": "* = joint variable", "mk": "* = променлива на зглобот"},
    "robots.ik": {"en": "inverse kinematics: {s}", "mk": "инверзна кинематика: {s}"},
    "robots.base_tool": {"en": "{what} transform: {m}", "mk": "трансформација {what}: {m}"},
    "fk.title": {"en": "0T{n} of {robot}", "mk": "0T{n} на {robot}"},
    "fk.A": {"en": "A{i} ({var} = {val})", "mk": "A{i} ({var} = {val})"},
    "fk.A_sym": {"en": "A{i}", "mk": "A{i}"},
    "fk.partial": {"en": "0T{i} = {prod}", "mk": "0T{i} = {prod}"},
    "fk.symbolic": {"en": "Forward kinematics of {robot} (book notation: Ci = cos θi, S23 = sin(θ2+θ3))",
                    "mk": "Директна кинематика на {robot} (ознаки: Ci = cos θi, S23 = sin(θ2+θ3))"},
    "fk.limits": {"en": "joint {name} = {val} is outside its limits [{lo}, {hi}]",
                  "mk": "зглобот {name} = {val} е надвор од границите [{lo}, {hi}]"},
    "fk.base": {"en": "base", "mk": "основа"},
    "fk.tool": {"en": "tool", "mk": "алат"},
    "dh.title": {"en": "A = Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α) (2.189)",
                 "mk": "A = Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α) (2.189)"},
    "dh.title_mod": {"en": "A = Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d) (modified D-H)",
                     "mk": "A = Rot(x,α)·Trans(a,0,0)·Rot(z,θ)·Trans(0,0,d) (модифицирана D-H)"},
    "fk.with_base_tool": {"en": "includes the {what} transform", "mk": "вклучена е трансформацијата {what}"},
})

CTX = {"ignore_unknown_options": True}   # negative joint values (-30,20,10) are values, not options

#: rows in one fk batch (memory does not grow with them; the time is bounded too, cli/batch.py)
MAX_BATCH_ROWS = 10_000_000


# ---------------------------------------------------------------- helpers

def _parsing():
    from robocalc import parsing

    return parsing


def _shown_params(robot, params: dict[str, float]) -> dict[str, float]:
    """Symbol values as robot files and --param write them: a named angle in degrees."""
    angles = robot.angle_symbols()
    # 12 digits undo the degree-radian round trip (30 -> 29.999999999999996)
    return {k: (float(f"{math.degrees(v):.12g}") if k in angles else v) for k, v in params.items()}


def _limit_notes(robot, q: np.ndarray) -> list[str]:
    notes = []
    for i in robot.out_of_limits(q):
        j = robot.joints[i]
        lo, hi = j.limits
        notes.append(t("fk.limits", name=j.name, val=fmt_joint(q[i], j.revolute),
                       lo=fmt_joint(lo, j.revolute), hi=fmt_joint(hi, j.revolute)))
    return notes


def _partial_title(i: int) -> str:
    prod = "·".join(f"A{k}" for k in range(1, i + 1)) if i <= 3 else f"A1·…·A{i}"
    return t("fk.partial", i=i, prod=prod)


#: a symbolic matrix with entries longer than this is shown element by element, like the book
WIDE_ENTRY = 16
_ELEMENTS = [[f"{c}_{ax}" for c in "noap"] for ax in "xyz"]


def _symbolic_result(title: str, rows: list[list[str]], sympy_rows: list[list[str]]) -> Result:
    """kind matrix (rows of strings); for people, a wide 4x4 is listed as n_x = ..., like (2.202)."""
    wide = max(len(e) for row in rows for e in row) > WIDE_ENTRY
    if wide and not options.current.json and len(rows) == 4 and len(rows[0]) == 4:
        elements = {_ELEMENTS[i][k]: rows[i][k] for k in range(4) for i in range(3)}
        return Result("record", elements, title=f"{title} = [n o a p; 0 0 0 1]",
                      meta={"sympy": sympy_rows})
    return Result("matrix", rows, title=title, meta={"sympy": sympy_rows})


def _meta(robot) -> dict:
    meta = {"robot": robot.name, "convention": robot.convention, "joints": robot.joint_names,
            "types": robot.types}
    used = {k: v for k, v in robot.params.items() if k in robot.symbols()}
    if used:
        meta["params"] = _shown_params(robot, used)
    return meta


# ---------------------------------------------------------------- robots

def _dh_rows(robot) -> tuple[list[dict], list[dict]]:
    """(rows for people, rows for JSON): θ, d, a, α with the variable marked like the book (θ1*)."""
    human, machine = [], []
    for i, j in enumerate(robot.joints, 1):
        if j.revolute:
            th_h = j.name + "*" + (f" + {fmt_angle(j.offset, rad=False)}" if j.offset else "")
            th_m = {"variable": j.name, "offset": math.degrees(j.offset)} if j.offset else {"variable": j.name}
            d_h, d_m = fmt(j.d), j.d
        else:
            th_h, th_m = fmt_angle(j.theta, rad=False), (j.theta if isinstance(j.theta, str) else math.degrees(j.theta))
            d_h = j.name + "*" + (f" + {fmt(j.offset)}" if j.offset else "")
            d_m = {"variable": j.name, "offset": j.offset} if j.offset else {"variable": j.name}
        alpha_m = j.alpha if isinstance(j.alpha, str) else math.degrees(j.alpha)
        lim_h, lim_m = "", None
        if j.limits is not None:
            lo, hi = j.limits
            if j.revolute:
                lim_h, lim_m = f"[{fmt_angle(lo, rad=False)}, {fmt_angle(hi, rad=False)}]", [math.degrees(lo), math.degrees(hi)]
            else:
                lim_h, lim_m = f"[{fmt(lo)}, {fmt(hi)}]", [lo, hi]
        human.append({"#": str(i), "θ": th_h, "d": d_h, "a": fmt(j.a), "α": fmt_angle(j.alpha, rad=False),
                      t("robots.col.type"): j.type, t("robots.col.limits"): lim_h})
        machine.append({"joint": i, "type": j.type, "theta": th_m, "d": d_m, "a": j.a, "alpha": alpha_m,
                        "limits": lim_m, "name": j.name})
    return human, machine


def cmd_robots(name: Optional[str] = typer.Argument(None, help="A shipped robot or a .toml file: show its D-H table.")) -> None:
    """List the shipped robot arms, or show one robot's D-H table."""
    from robocalc.robots import list_robots, load_robot

    if name is None:
        robots = [load_robot(n) for n in list_robots()]
        if options.current.json:
            rows = [{"name": r.name, "joints": r.types, "example": r.example, "title": r.title} for r in robots]
        else:
            rows = [{t("robots.col.name"): r.name, t("robots.col.joints"): r.types,
                     t("robots.col.example"): r.example, t("robots.col.title"): r.title} for r in robots]
        emit(Result("table", rows, title=t("robots.title"),
                    meta={"columns": list(rows[0].keys()) if rows else []}))
        return
    r = load_robot(name)
    human, machine = _dh_rows(r)
    notes = [t("robots.convention", c=t(f"robots.{r.convention}")), t("robots.variable")]
    shown = _shown_params(r, r.params)
    if shown:
        notes.append(t("robots.params", p=", ".join(f"{k} = {fmt(v)}" for k, v in shown.items())))
    if r.ik_solver:
        notes.append(t("robots.ik", s=r.ik_solver))
    for what, m in (("base", r.base), ("tool", r.tool)):
        if m is not None:
            import json

            notes.append(t("robots.base_tool", what=t(f"fk.{what}"), m=json.dumps(np.round(m, 6).tolist())))
    if r.description:
        notes.insert(0, r.description)
    notes.extend(r.notes)
    rows = machine if options.current.json else human
    meta = {"columns": list(rows[0].keys()), "name": r.name, "convention": r.convention,
            "params": shown, "ik": r.ik_solver, "example": r.example, "title": r.title}
    if r.base is not None:
        meta["base"] = r.base
    if r.tool is not None:
        meta["tool"] = r.tool
    emit(Result("table", rows, title=t("robots.dh", name=f"{r.name}" + (f" — {r.title}" if r.title else "")),
                notes=notes, meta=meta))


# ---------------------------------------------------------------- fk

def _fk_numeric(robot, qtext: str) -> None:
    from robocalc.core.dh import partial_products

    q = _joint_values(qtext, robot)
    mats = robot.link_transforms(q)
    T = robot.fk(q)
    res = Result("transform", T, title=t("fk.title", n=robot.n, robot=robot.name),
                 notes=_limit_notes(robot, q), meta={**_meta(robot), "q": _user_q(robot, q)})
    for what, m in (("base", robot.base), ("tool", robot.tool)):
        if m is not None:
            res.notes.append(t("fk.with_base_tool", what=t(f"fk.{what}")))
    if options.current.steps:
        for i, A in enumerate(mats, 1):
            res.step(t("fk.A", i=i, var=robot.joints[i - 1].name, val=fmt_joint(q[i - 1], robot.joints[i - 1].revolute)),
                     "transform", A)
        for i, P in enumerate(partial_products(mats)[:-1] if robot.n > 1 else [], 1):
            res.step(_partial_title(i), "transform", P)
    if options.current.exact:
        res.exact = _exact_fk(robot, qtext)
    emit(res)


def _exact_fk(robot, qtext: str):
    """0T_n with exact joint values (bare degrees -> π/180 multiples); None when not exact-able."""
    from robocalc.core import symbolic

    q = joint_values_exact(qtext, robot)
    return None if q is None else symbolic.exact_fk(robot, q)


def _fk_symbolic(robot, given_names: set[str]) -> None:
    from robocalc.core import symbolic

    exact = options.current.exact
    prec = options.current.precision
    given = {k: v for k, v in robot.params.items() if k in given_names}
    links = symbolic.symbolic_links(robot, params=given)
    T = symbolic.symbolic_fk(robot, params=given)
    record: dict[str, Result] = {}
    for i, A in enumerate(links, 1):
        record[f"A{i}"] = _symbolic_result(t("fk.A_sym", i=i), symbolic.book_matrix(A, robot, exact=exact, precision=prec),
                                           symbolic.sympy_matrix_text(A))
    key = f"0T{robot.n}"
    record[key] = _symbolic_result(key, symbolic.book_matrix(T, robot, exact=exact, precision=prec),
                                   symbolic.sympy_matrix_text(T))
    res = Result("record", record, title=t("fk.symbolic", robot=robot.name), meta=_meta(robot))
    for what, m in (("base", robot.base), ("tool", robot.tool)):
        if m is not None:     # as in the numeric fk: 0Tn here is base·A1·…·An·tool
            res.notes.append(t("fk.with_base_tool", what=t(f"fk.{what}")))
    res.meta.pop("params", None)
    if given:
        res.meta["params"] = _shown_params(robot, given)
    if options.current.steps:
        for i in range(1, robot.n):
            P = symbolic.symbolic_fk(robot, params=given, upto=i)
            res.steps.append(_symbolic_result(_partial_title(i), symbolic.book_matrix(P, robot, exact=exact, precision=prec),
                                              symbolic.sympy_matrix_text(P)))
    emit(res)


# ---------------------------------------------------------------- batch

#: robocalc.core.dh snaps cos/sin below 1e-15 to 0 in arrays of at most this many entries only: the
#: rows of a batch are computed in arrays larger than this (or all together when the batch is not)
#: so that a row's pose does not depend on the chunk it falls in
_SNAP_ROWS = 64


def _fk_batch(robot, source: str, out_format: str | None) -> None:
    """``fk ROBOT --batch FILE``: read a chunk of configurations, write its poses, read on
    (robocalc.cli.batch: the chunks, the fast path for plain numbers, the bounds)."""
    from robocalc.cli import batch

    opts = options.current
    b = batch.Batch(source)
    out_format = (out_format or ("csv" if b.form == "csv" and not opts.json else "jsonl")).lower()
    digits = opts.precision if opts.precision_given else None
    rev = [j.revolute for j in robot.joints]
    scale = np.array([180 / math.pi if (r and not opts.rad) else 1.0 for r in rev])
    configs = batch.Configurations(b, robot.n, rev, opts.rad, MAX_BATCH_ROWS, robot.name)
    clock = batch.Clock()
    w = sys.stdout
    written = 0
    pending: list[np.ndarray] = []          # the first rows, while there are at most _SNAP_ROWS

    def write(Q: np.ndarray, pad: bool) -> None:
        nonlocal written
        if out_format not in ("csv", "jsonl", "json"):
            raise InputError(note("fk.format", format=out_format))
        m = len(Q)
        T = robot.fk(np.vstack([Q, np.zeros((_SNAP_ROWS + 1 - m, robot.n))]) if pad else Q)[:m]
        Qu = batch.round12(Q * scale)
        if out_format == "csv":
            if not written:
                w.write(",".join([f"q{i + 1}" for i in range(robot.n)] + batch.POSE_COLUMNS) + "\n")
            flat = np.concatenate([Qu, T[:, :3, :].transpose(0, 2, 1).reshape(m, 12)], axis=1)
            if digits is not None:
                flat = np.round(flat, digits)
            w.write(batch.csv_text(flat + 0.0, digits))
        else:
            Tl = np.round(T, digits) + 0.0 if digits is not None else T + 0.0
            Ql = np.round(Qu, digits) + 0.0 if digits is not None else Qu
            w.write(batch.jsonl_text(Ql, Tl))
        written += m

    for Q in configs:
        if not len(Q):
            continue
        if written:
            clock.check(written)
        if configs.rows <= _SNAP_ROWS:
            pending.append(Q)
            continue
        if pending:
            Q = np.vstack(pending + [Q])
            pending = []
        write(Q, pad=len(Q) <= _SNAP_ROWS)
    if pending:
        write(np.vstack(pending), pad=False)
    if not configs.rows:
        raise InputError(note("fk.batch_no_rows"))


def cmd_fk(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    q: Optional[str] = typer.Argument(None, help="Joint values q1,q2,...: degrees for R joints (unless --rad or a unit), lengths for P."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' with q marking the joint "
                                     "variable, e.g. 'q 0 0 -90; q 0 l2 -90; q 0 0 0' or the book's 'θ1* 0 0 -90; ...'."),
    symbolic_: bool = typer.Option(False, "--symbolic", help="Symbolic A_i and 0T_n in the book's notation (C1, S23)."),
    batch: Optional[str] = typer.Option(None, "--batch", help="Many configurations: a CSV/JSON file or - (stdin); poses out."),
    out_format: Optional[str] = typer.Option(None, "--format", help="Batch output: csv or jsonl (default: csv for CSV input)."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
) -> None:
    """Forward kinematics 0T_n = A1·A2·…·An (2.195) of a robot's D-H table."""
    name, qtext = robot, q
    if dh is not None and qtext is None:
        name, qtext = None, robot
    elif dh is not None:
        raise InputError(note("fk.dh_values_only"))
    r = read_robot(name, dh, convention, param)
    if symbolic_:
        if qtext is not None or batch is not None:
            raise InputError(note("fk.symbolic_no_values"))
        _fk_symbolic(r, set(read_params(param)))
        return
    if batch is not None:
        if qtext is not None:
            raise InputError(note("fk.batch_no_values"))
        _fk_batch(r, batch, out_format)
        return
    if qtext is None:
        raise InputError(note("fk.give_values", robot=r.name, names=",".join(r.joint_names), n=r.n))
    missing = r.missing_params()
    if missing:
        raise InputError(note("fk.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
    _fk_numeric(r, qtext)


def _dh_entry(text: str, angle: bool):
    """A name (θ2, l2) stays a name; anything else goes through the safe parser."""
    from robocalc.robots import _is_number_word

    import re

    s = text.strip()
    if s.isidentifier() and not _is_number_word(s):
        return s
    p = _parsing()
    # a signed name and/or a name with an offset: -d4, θ1+90, q2 - 30deg
    m = re.fullmatch(r"([+-]?)\s*([^\W\d]\w*)\s*(?:([+-])\s*(\S.*))?", s)
    if m and not _is_number_word(m.group(2)) and (m.group(1) or m.group(3)):
        off = 0.0
        if m.group(3):
            v = m.group(4)
            off = float(p.parse_angle(v, rad=options.current.rad)) if angle else float(p.parse_scalar(v))
            off = -off if m.group(3) == "-" else off
        return (m.group(2), -1 if m.group(1) == "-" else 1, off)
    return float(p.parse_angle(s, rad=options.current.rad)) if angle else float(p.parse_scalar(s))


def cmd_dh(
    theta: str = typer.Argument(..., help="θ: an angle (degrees unless a unit or --rad) or a name like θ1."),
    d: str = typer.Argument(..., help="d: a length or a name like d2."),
    a: str = typer.Argument(..., help="a: a length or a name like l2."),
    alpha: str = typer.Argument(..., help="α: an angle or a name."),
    convention: str = typer.Option("standard", "--convention", help="standard (2.189) or modified (Craig)."),
) -> None:
    """One D-H link matrix A = Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α) (2.189); names give it in symbols."""
    from robocalc.core.dh import check_convention, dh_matrix

    conv = check_convention(convention)
    vals = [_dh_entry(theta, True), _dh_entry(d, False), _dh_entry(a, False), _dh_entry(alpha, True)]
    title = t("dh.title" if conv == "standard" else "dh.title_mod")
    meta = {"convention": conv, "theta": theta, "d": d, "a": a, "alpha": alpha}
    if any(isinstance(v, (str, tuple)) for v in vals):
        from robocalc.core import symbolic

        M, rows = symbolic.link_symbolic(*vals, conv, exact=options.current.exact,
                                         precision=options.current.precision)
        meta["sympy"] = symbolic.sympy_matrix_text(M)
        emit(Result("matrix", rows, title=title, meta=meta))
        return
    res = Result("transform", dh_matrix(*vals, convention=conv), title=title, meta=meta)
    if options.current.exact:
        from robocalc.core import symbolic

        p = _parsing()
        try:
            ex = [p.parse_angle(theta, rad=options.current.rad, exact=True), p.parse_scalar(d, exact=True),
                  p.parse_scalar(a, exact=True), p.parse_angle(alpha, rad=options.current.rad, exact=True)]
            res.exact = symbolic._A(*ex, conv)
        except Exception:  # noqa: BLE001 - exact view is best effort; the numbers stand
            pass
    emit(res)


def register(app: typer.Typer) -> None:
    app.command("dh", context_settings=CTX)(cmd_dh)
    app.command("robots", context_settings=CTX)(cmd_robots)
    app.command("fk", context_settings=CTX)(cmd_fk)
