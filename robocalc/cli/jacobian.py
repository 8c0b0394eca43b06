"""``robocalc jacobian``: the Jacobian of a robot (§3.7–3.8) or of a mapping (§3.2).

``robocalc jacobian puma560 10,20,30,40,50,60`` (J0, rows [dx dy dz δx δy δz]), ``--frame tool``
(Paul's ᵀⁿJ, (3.108) with its sign corrected), ``--frame spatial`` ([[I,[p]×],[0,I]]·J0, the one
dT = Δ·T of §3.9 needs), ``--rows dx,dy,δz`` (3.134), ``--analytic zxz`` (J_A = diag(I, E_R)·J,
(3.37)), ``--symbolic`` (J0 in the book's notation), and ``--of 'f1; f2' --wrt q1,q2 [--at ...]``
(J = ∂f/∂q, (3.4)–(3.7)). Numeric robot Jacobians never import sympy.
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_joint, fmt_vec
from robocalc.cli.read import joint_values, joint_values_exact, read_params, read_robot, user_q
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative joint values (-30,20,10) are values, not options

i18n.register({
    "jac.title.base": {"en": "J of {robot} in the base frame (§3.7)",
                       "mk": "J на {robot} во основниот координатен систем (§3.7)"},
    "jac.title.tool": {"en": "ᵀJ of {robot} in the hand frame (Paul, (3.108) sign corrected)",
                       "mk": "ᵀJ на {robot} во координатниот систем на раката (Paul, (3.108) со поправен знак)"},
    "jac.title.spatial": {"en": "spatial J of {robot}: [[I, [p]×], [0, I]]·J0 (for dT = Δ·T, §3.9)",
                          "mk": "просторен J на {robot}: [[I, [p]×], [0, I]]·J0 (за dT = Δ·T, §3.9)"},
    "jac.title.analytic": {"en": "analytic Jacobian J_A = diag(I, E_R)·J of {robot}, {seq} angles (3.37)",
                           "mk": "аналитички Јакобијан J_A = diag(I, E_R)·J на {robot}, агли {seq} (3.37)"},
    "jac.title.symbolic": {"en": "J0 of {robot} (book notation: Ci = cos θi, S12 = sin(θ1+θ2))",
                           "mk": "J0 на {robot} (ознаки: Ci = cos θi, S12 = sin(θ1+θ2))"},
    "jac.title.mapping": {"en": "J = ∂({f})/∂({q}) (3.4)", "mk": "J = ∂({f})/∂({q}) (3.4)"},
    "jac.title.E_R": {"en": "E_R for {seq} angles ({axes} axes): rates = E_R·ω (3.35), E_R = B⁻¹",
                      "mk": "E_R за агли {seq} ({axes} оски): брзини = E_R·ω (3.35), E_R = B⁻¹"},
    "jac.B": {"en": "B: ω = B·[{rates}]", "mk": "B: ω = B·[{rates}]"},
    "jac.rows": {"en": "rows {rows}; columns {cols}", "mk": "редови {rows}; колони {cols}"},
    "jac.measures": {"en": "det J = {det}, rank {rank}, σ = [{sv}], condition {cond}, manipulability w = {w} (√det({form}))",
                     "mk": "det J = {det}, ранг {rank}, σ = [{sv}], условен број {cond}, манипулабилност w = {w} (√det({form}))"},
    "jac.measures_tall": {"en": "rank {rank}, σ = [{sv}], condition {cond}, manipulability w = {w} (√det({form}))",
                          "mk": "ранг {rank}, σ = [{sv}], условен број {cond}, манипулабилност w = {w} (√det({form}))"},
    "jac.det": {"en": "det J = {det}", "mk": "det J = {det}"},
    "jac.rates_singular_at": {"en": "E_R is singular where {cond} = 0", "mk": "E_R е сингуларна каде {cond} = 0"},
    "jac.analytic_angles": {"en": "orientation {seq}: {angles}", "mk": "ориентација {seq}: {angles}"},
    "jac.with_base_tool": {"en": "includes the {what} transform", "mk": "вклучена е трансформацијата {what}"},
    "jac.base": {"en": "base", "mk": "основа"},
    "jac.tool": {"en": "tool", "mk": "алат"},
    "jac.T0": {"en": "0T{i} (z{i} and p{i} are its 3rd and 4th columns)",
               "mk": "0T{i} (z{i} и p{i} се нејзината 3. и 4. колона)"},
    "jac.p": {"en": "p = hand origin (4th column of 0T{n})", "mk": "p = почеток на раката (4. колона од 0T{n})"},
    "jac.col_R": {"en": "J{i} = [z{k} × (p − p{k}); z{k}] (3.77), (3.97)", "mk": "J{i} = [z{k} × (p − p{k}); z{k}] (3.77), (3.97)"},
    "jac.col_P": {"en": "J{i} = [z{k}; 0] (3.97)", "mk": "J{i} = [z{k}; 0] (3.97)"},
    "jac.paul_T": {"en": "{k}T{n} = {prod} (3.110): n, o, a, p give column {i}",
                   "mk": "{k}T{n} = {prod} (3.110): n, o, a, p ја даваат колоната {i}"},
    "jac.J0": {"en": "J0 (base frame, §3.7)", "mk": "J0 (основен координатен систем, §3.7)"},
    "jac.shift": {"en": "[[I, [p]×], [0, I]] with p = [{p}]", "mk": "[[I, [p]×], [0, I]] со p = [{p}]"},
    "jac.E_R_at": {"en": "E_R (3.39) at {angles}", "mk": "E_R (3.39) при {angles}"},
    "jac.symbolic_det_skipped": {"en": "det J not expanded symbolically for {n} joints (use --rows, or a configuration)",
                                 "mk": "det J не е пресметана симболички за {n} зглобови (користете --rows, или конфигурација)"},
    "jac.mapping_angles": {"en": "angles (inside sin/cos): {names}, in degrees unless --rad or a unit",
                           "mk": "агли (во sin/cos): {names}, во степени освен со --rad или единица"},
    "jac.mapping_at": {"en": "at {values}", "mk": "при {values}"},
    "jac.symbolic_J": {"en": "J symbolic (3.4)", "mk": "J симболички (3.4)"},
    # errors of the command line
    "jac.give_robot": {"en": "give a robot and its joint values (robocalc jacobian ROBOT q1,q2,...), or --of EXPRS --wrt VARS",
                       "mk": "дадете роботска рака и вредности на зглобовите (robocalc jacobian ROBOT q1,q2,...), или --of ИЗРАЗИ --wrt ПРОМЕНЛИВИ"},
    "jac.give_q": {"en": "give the joint values of {robot}: {names} ({n} values), or --symbolic",
                   "mk": "дадете ги вредностите на зглобовите на {robot}: {names} ({n} вредности), или --symbolic"},
    "jac.dh_values_only": {"en": "with --dh give only the joint values (the table is the robot)",
                           "mk": "со --dh дадете само вредности на зглобовите (табелата е роботот)"},
    "jac.no_value": {"en": "{robot} has no value for {names}: give it with --param {first}=...",
                     "mk": "{robot} нема вредност за {names}: задајте ја со --param {first}=..."},
    "jac.symbolic_no_values": {"en": "--symbolic takes no joint values", "mk": "--symbolic не прима вредности на зглобовите"},
    "jac.of_needs_wrt": {"en": "--of needs --wrt: the variables, e.g. --wrt q1,q2",
                         "mk": "--of бара --wrt: променливите, на пр. --wrt q1,q2"},
    "jac.of_alone": {"en": "--of takes no robot or joint values", "mk": "--of не прима роботска рака ни вредности на зглобовите"},
    "jac.wrt_name": {"en": "'{name}' is not a variable name for --wrt", "mk": "'{name}' не е име на променлива за --wrt"},
    "jac.at_syntax": {"en": "--at takes NAME=VALUE pairs, e.g. --at q1=30,q2=45 (got '{part}')",
                      "mk": "--at прима парови ИМЕ=ВРЕДНОСТ, на пр. --at q1=30,q2=45 (добиено '{part}')"},
    "jac.analytic_frame": {"en": "--analytic works on the base-frame J (ω in base axes, (3.37)): drop --frame {frame}",
                           "mk": "--analytic работи со J во основниот систем (ω во основните оски, (3.37)): отстранете --frame {frame}"},
    "jac.empty": {"en": "--of has no function", "mk": "--of нема функција"},
    "jac.axes": {"en": "moving", "mk": "подвижни"},
    "jac.axes_fixed": {"en": "fixed", "mk": "фиксни"},
})


# ---------------------------------------------------------------- helpers

def _meta(robot) -> dict:
    meta = {"robot": robot.name, "convention": robot.convention, "joints": robot.joint_names,
            "types": robot.types}
    used = {k: v for k, v in robot.params.items() if k in robot.symbols()}
    if used:
        angles = robot.angle_symbols()
        meta["params"] = {k: (math.degrees(v) if k in angles else v) for k, v in used.items()}
    return meta


def _split(text: str | None) -> list[str]:
    if text is None:
        return []
    return [p.strip() for p in text.replace(";", ",").replace(" ", ",").split(",") if p.strip()]


def _base_tool_notes(robot) -> list[str]:
    return [t("jac.with_base_tool", what=t(f"jac.{what}"))
            for what, m in (("base", robot.base), ("tool", robot.tool)) if m is not None]


def _measures_notes(J) -> tuple[list, dict]:
    from robocalc.core.jacobian import jacobian_measures

    m = jacobian_measures(J)
    cond = fmt(m.condition) if math.isfinite(m.condition) else "∞"
    fields = dict(rank=m.rank, sv=fmt_vec(m.singular_values), cond=cond, w=fmt(m.manipulability),
                  form=m.manipulability_form)
    line = t("jac.measures", det=fmt(m.det), **fields) if m.det is not None else t("jac.measures_tall", **fields)
    meta = {"det": m.det, "rank": m.rank, "singular_values": m.singular_values.tolist(),
            "condition": m.condition if math.isfinite(m.condition) else None,
            "manipulability": m.manipulability, "manipulability_form": m.manipulability_form,
            "singular": m.singular, "near_singular": any(n.code == "jacobian.near_singular" for n in m.notes)}
    return [line, *m.notes], meta


def _rate_names(seq: str) -> tuple[str, str, str]:
    from robocalc.core.euler import RPY_NAMES

    return RPY_NAMES if seq == "zyx" else ("φ", "θ", "ψ")


def _axes_word(axes: str) -> str:
    return t("jac.axes") if axes == "moving" else t("jac.axes_fixed")


# ---------------------------------------------------------------- numeric robot Jacobian

def _steps(res: Result, robot, q, T, frame: str) -> None:
    from robocalc.core.dh import partial_products
    from robocalc.core.jacobian import jacobian

    mats = robot.link_transforms(q)
    std = robot.convention == "standard"
    if frame in ("base", "spatial"):
        B = robot.base if robot.base is not None else np.eye(4)
        frames = [B] + [B @ P for P in partial_products(mats)]
        for i in range(robot.n if std else robot.n + 1):
            if i == 0 and not std:
                continue
            res.step(t("jac.T0", i=i), "transform", frames[i])
        p = T[:3, 3]
        res.step(t("jac.p", n=robot.n), "vector", p)
        J0 = jacobian(robot, q)
        for i, j in enumerate(robot.joints, 1):
            k = i - 1 if std else i
            res.step(t("jac.col_R" if j.revolute else "jac.col_P", i=i, k=k), "vector", J0[:, i - 1])
        if frame == "spatial":
            res.step(t("jac.J0"), "matrix", J0)
            S = np.eye(6)
            S[0:3, 3:6] = [[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]]
            res.step(t("jac.shift", p=fmt_vec(p)), "matrix", S)
    else:
        F = robot.tool if robot.tool is not None else np.eye(4)
        chain = []
        for i in range(robot.n, 0, -1):
            if std:
                F = mats[i - 1] @ F
            k = i - 1 if std else i
            names = [f"A{m}" for m in range(k + 1, robot.n + 1)] + (["tool"] if robot.tool is not None else [])
            chain.append((i, k, "·".join(names) or "I", F.copy()))
            if not std:
                F = mats[i - 1] @ F
        for i, k, prod, M in reversed(chain):
            res.step(t("jac.paul_T", k=k, n=robot.n, prod=prod, i=i), "transform", M)


def _numeric(robot, qtext: str, frame: str, rows: list[str], analytic: str | None, axes: str) -> None:
    from robocalc.core.jacobian import ROW_NAMES, jacobian_in, row_indices

    q = joint_values(qtext, robot)
    T, J = jacobian_in(robot, q, frame)
    labels = list(ROW_NAMES)
    notes: list = []
    meta = {**_meta(robot), "frame": frame, "q": user_q(robot, q)}
    title = t(f"jac.title.{frame}", robot=robot.name)
    E = angles = None
    if analytic is not None:
        from robocalc.core.analytic_jacobian import analytic_jacobian, rate_inverse, sequence
        from robocalc.core.euler import angles_from_matrix

        seq = sequence(analytic)
        if frame != "base":
            raise InputError(t("jac.analytic_frame", frame=frame))
        sol = angles_from_matrix(T[:3, :3], seq, axes)[0]
        angles = np.asarray(sol.values, dtype=float)
        E = rate_inverse(angles, seq, axes)          # SingularError (exit 5) at sin/cos θ = 0
        J = analytic_jacobian(J, angles, seq, axes)
        names = _rate_names(seq)
        labels = labels[:3] + [f"d{n}" for n in names]
        title = t("jac.title.analytic", robot=robot.name, seq=seq.upper())
        shown = ", ".join(f"{n} = {fmt_joint(a, True)}" for n, a in zip(names, angles))
        notes.append(t("jac.analytic_angles", seq=seq.upper(), angles=shown))
        meta["analytic"] = {"sequence": seq, "axes": axes, "angles": [float(a) for a in angles],
                            "unit": "rad" if options.current.rad else "deg"}
        if not options.current.rad:
            meta["analytic"]["angles"] = [math.degrees(a) for a in angles]
    idx = list(range(6))
    if rows:
        if analytic is not None:
            # the rate rows by their own names too: dφ, dtheta, dη ... (δx δy δz are the same rows)
            ascii_ = {"φ": "phi", "θ": "theta", "ψ": "psi", "ϑ": "vartheta", "η": "eta"}
            own = {}
            for k, n in enumerate(_rate_names(sequence(analytic))):
                own[f"d{n}"] = own[f"d{ascii_[n]}"] = ROW_NAMES[3 + k]
            rows = [own.get(r.strip(), own.get(r.strip().lower(), r)) for r in rows]
        idx = row_indices(rows)
        J = J[idx]
        labels = [labels[i] for i in idx]
    notes.insert(0, t("jac.rows", rows=" ".join(labels), cols=" ".join(robot.joint_names)))
    mnotes, mmeta = _measures_notes(J)
    notes += mnotes + _base_tool_notes(robot)
    meta.update(rows=labels, columns=robot.joint_names, **mmeta)
    res = Result("matrix", J, title=title, notes=notes, meta=meta)
    if options.current.steps:
        _steps(res, robot, q, T, frame)
        if E is not None:
            names = _rate_names(sequence(analytic))
            res.step(t("jac.E_R_at", angles=", ".join(f"{n} = {fmt_joint(a, True)}" for n, a in zip(names, angles))),
                     "matrix", E)
    if options.current.exact and analytic is None:
        res.exact = exact_jacobian(robot, qtext, frame, idx)
    emit(res)


def exact_jacobian(robot, qtext: str, frame: str, idx: list[int]):
    """J with exact joint values (√, π kept); None when the values are not exact-able."""
    import sympy

    from robocalc.core import symbolic
    from robocalc.core.symbolic_jacobian import symbolic_jacobian, symbolic_jacobian_tool

    qe = joint_values_exact(qtext, robot)
    if qe is None:
        return None
    build = symbolic_jacobian_tool if frame == "tool" else symbolic_jacobian
    J = build(robot, params=robot.params)
    J = J.xreplace(dict(zip(symbolic.joint_symbols(robot), qe)))
    if frame == "spatial":
        p = symbolic.exact_fk(robot, qe)[:3, 3]
        S = sympy.eye(6)
        S[0:3, 3:6] = sympy.Matrix([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        J = S * J
    J = J.applyfunc(lambda e: sympy.expand(e) if e.is_number else sympy.simplify(e))
    return J.extract(idx, list(range(J.shape[1])))


# ---------------------------------------------------------------- symbolic robot Jacobian

def _symbolic(robot, given_names: set[str], frame: str, rows: list[str], analytic: str | None, axes: str) -> None:
    import sympy

    from robocalc.core import symbolic
    from robocalc.core.jacobian import ROW_NAMES, row_indices
    from robocalc.core.symbolic import _tidy
    from robocalc.core.symbolic_jacobian import symbolic_det, symbolic_jacobian, symbolic_jacobian_tool

    exact, prec = options.current.exact, options.current.precision
    given = {k: v for k, v in robot.params.items() if k in given_names}
    if frame == "tool":
        J = symbolic_jacobian_tool(robot, params=given)          # Paul's method, (3.110)
    else:
        J = symbolic_jacobian(robot, params=given)
    if frame == "spatial":
        p = symbolic.symbolic_fk(robot, params=given)[:3, 3]
        S = sympy.eye(6)
        S[0:3, 3:6] = sympy.Matrix([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        J = (S * J).applyfunc(lambda e: _tidy(sympy.trigsimp(sympy.expand(e))))
    labels = list(ROW_NAMES)
    idx = row_indices(rows) if rows else list(range(6))
    J = J.extract(idx, list(range(robot.n)))
    labels = [labels[i] for i in idx]
    meta = {**_meta(robot), "frame": frame, "rows": labels, "columns": robot.joint_names,
            "sympy": symbolic.sympy_matrix_text(J)}
    meta.pop("params", None)
    if given:
        meta["params"] = given
    notes = [t("jac.rows", rows=" ".join(labels), cols=" ".join(robot.joint_names)), *_base_tool_notes(robot)]
    if J.shape[0] == J.shape[1]:
        d = symbolic_det(J)
        if d is not None:
            text = symbolic.book_text(d, robot, exact=exact, precision=prec)
            notes.append(t("jac.det", det=text))
            meta["det"], meta["det_sympy"] = text, str(d)
        else:
            notes.append(t("jac.symbolic_det_skipped", n=J.shape[0]))
    title = t("jac.title.symbolic", robot=robot.name)
    if frame != "base":
        title = t(f"jac.title.{frame}", robot=robot.name)
    res = Result("matrix", symbolic.book_matrix(J, robot, exact=exact, precision=prec), title=title,
                 notes=notes, meta=meta)
    if analytic is not None:
        if frame != "base":
            raise InputError(t("jac.analytic_frame", frame=frame))
        res = Result("record", {"J": res, "E_R": _E_R_result(analytic, axes)},
                     title=t("jac.title.analytic", robot=robot.name, seq=analytic.upper()), meta={"frame": frame})
    emit(res)


def _E_R_result(analytic: str, axes: str) -> Result:
    from robocalc.core.analytic_jacobian import rate_matrix_symbolic, sequence
    from robocalc.core.euler import check_sequence, is_proper
    from robocalc.core.mapping import book_printer, book_text

    seq = sequence(analytic)
    check_sequence(seq, axes)
    names = _rate_names(seq)
    B, E = rate_matrix_symbolic(seq, axes, names)
    exact, prec = options.current.exact, options.current.precision
    pr = book_printer(set(), prec, exact)
    rows = [[book_text(E[i, k], pr, exact) for k in range(3)] for i in range(3)]
    cond = f"{'sin' if is_proper(seq) else 'cos'} {names[1]}"     # the middle angle, (3.39)
    res = Result("matrix", rows, title=t("jac.title.E_R", seq=seq.upper(), axes=_axes_word(axes)),
                 notes=[t("jac.rates_singular_at", cond=cond)],
                 meta={"sequence": seq, "axes": axes, "angles": list(names), "singular_when": f"{cond} = 0",
                       "sympy": [[str(E[i, k]) for k in range(3)] for i in range(3)],
                       "B": [[str(B[i, k]) for k in range(3)] for i in range(3)]})
    if options.current.steps:
        res.step(t("jac.B", rates=", ".join(f"d{n}/dt" for n in names)), "matrix",
                 [[book_text(B[i, k], pr, exact) for k in range(3)] for i in range(3)])
    return res


# ---------------------------------------------------------------- Jacobian of a mapping

def _mapping(of: str, wrt: str, at: list[str] | None) -> None:
    import sympy

    from robocalc import parsing
    from robocalc.core import mapping
    from robocalc.parsing import shorthand

    text = parsing.read_input(of)
    parts = [p.strip() for p in parsing.split_top_level(text, ";\n") if p.strip()]
    if not parts:
        raise InputError(t("jac.empty"))
    exprs = [parsing.to_sympy(parsing.parse_expression(p, shorthand=True)) for p in parts]
    wrt_syms = []
    for name in _split(wrt):
        c = shorthand.canonical(name)
        if not isinstance(c, str) or not c.isidentifier():
            raise InputError(t("jac.wrt_name", name=name))
        wrt_syms.append(sympy.Symbol(c))
    if not wrt_syms:
        raise InputError(t("jac.of_needs_wrt"))
    sub = mapping.book_symbols(exprs + wrt_syms)
    exprs = [e.xreplace(sub) for e in exprs]
    qs = [sub[s] for s in wrt_syms]
    J = mapping.jacobian_of_mapping(exprs, qs)
    exact, prec = options.current.exact, options.current.precision
    pr = mapping.book_printer(set(sub.values()), prec, exact)
    rows = [[mapping.book_text(J[i, k], pr, exact) for k in range(J.shape[1])] for i in range(J.shape[0])]
    title = t("jac.title.mapping", f=", ".join(f"f{i + 1}" for i in range(len(exprs))),
              q=", ".join(s.name for s in qs))
    angles = sorted(s.name for s in mapping.angle_variables(exprs))
    meta = {"functions": [mapping.book_text(e, pr, exact) for e in exprs], "variables": [s.name for s in qs],
            "angles": angles, "sympy": [[str(J[i, k]) for k in range(J.shape[1])] for i in range(J.shape[0])]}
    notes = []
    sym_det = None
    if J.shape[0] == J.shape[1]:
        sym_det = sympy.factor(sympy.trigsimp(sympy.expand(J.det())))
        meta["det"] = mapping.book_text(sym_det, pr, exact)
        notes.append(t("jac.det", det=meta["det"]))
    if not at:
        if angles:
            notes.append(t("jac.mapping_angles", names=", ".join(angles)))
        emit(Result("matrix", rows, title=title, notes=notes, meta=meta))
        return
    # numbers at given values: angles in degrees unless --rad or a unit, lengths as given
    by_name = {s.name: s for s in sub.values()}
    values, exact_values, shown = {}, {}, []
    for item in at:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part:
                raise InputError(t("jac.at_syntax", part=part))
            name, val = (s.strip() for s in part.split("=", 1))
            c = shorthand.canonical(name)
            disp = mapping.display_name(c) if isinstance(c, str) else name
            sym = by_name.get(disp, sympy.Symbol(disp, real=True))
            is_angle = disp in angles
            rad = options.current.rad
            v = float(parsing.parse_angle(val, rad=rad)) if is_angle else float(parsing.parse_scalar(val))
            values[sym] = v
            if exact:
                exact_values[sym] = parsing.parse_angle(val, rad=rad, exact=True) if is_angle \
                    else parsing.parse_scalar(val, exact=True)
            shown.append(f"{disp} = {fmt_joint(v, is_angle)}")
    N = mapping.evaluate_matrix(J, values)
    mnotes, mmeta = _measures_notes(N)
    meta.update(at={s.name: (v if s.name not in angles or options.current.rad else math.degrees(v))
                    for s, v in values.items()}, **mmeta)
    res = Result("matrix", N, title=title, notes=[t("jac.mapping_at", values=", ".join(shown)), *mnotes],
                 meta=meta)
    res.step(t("jac.symbolic_J"), "matrix", rows)
    if exact:
        res.exact = J.xreplace(exact_values).applyfunc(sympy.simplify)
    emit(res)


# ---------------------------------------------------------------- the command

def cmd_jacobian(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    q: Optional[str] = typer.Argument(None, help="Joint values q1,q2,...: degrees for R joints (unless --rad or a unit), lengths for P."),
    frame: str = typer.Option("base", "--frame", help="base (§3.7, J0), tool (Paul's ᵀJ, §3.8) or spatial (J0 with d = v + p × ω, for dT = Δ·T, §3.9)."),
    rows: Optional[str] = typer.Option(None, "--rows", help="Rows to keep by name: dx,dy,dz,δx,δy,δz (also vx.., rx.., deltax.., wx..)."),
    analytic: Optional[str] = typer.Option(None, "--analytic", help="Analytic Jacobian diag(I, E_R)·J for angles SEQ: zxz, zyz (euler), rpy (zyx) or any of the 12."),
    axes: str = typer.Option("moving", "--axes", help="For --analytic: the angles about moving (default) or fixed axes."),
    symbolic_: bool = typer.Option(False, "--symbolic", help="Symbolic J0 in the book's notation (C1, S12); with --analytic, E_R too."),
    of: Optional[str] = typer.Option(None, "--of", help="Jacobian of a mapping: the functions, separated by ';' (e.g. 'l1*cos(q1) + l2*cos(q1+q2); ...')."),
    wrt: Optional[str] = typer.Option(None, "--wrt", help="With --of: the variables, e.g. q1,q2."),
    at: Optional[List[str]] = typer.Option(None, "--at", help="With --of: values, e.g. --at q1=30,q2=45,l1=0.5 (angles in degrees unless --rad)."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' as fk takes it."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
) -> None:
    """The Jacobian: of a robot, D = J·D_q (3.25), in the base, hand or spatial frame; or of a mapping (3.4)."""
    from robocalc.core.jacobian import FRAMES

    frame = frame.strip().lower()
    if frame not in FRAMES:
        from robocalc.core.jacobian import jacobian_in

        jacobian_in(None, None, frame)        # raises the core's InputError naming the frames
    axes = axes.strip().lower()
    if of is not None:
        if robot is not None or q is not None or dh is not None:
            raise InputError(t("jac.of_alone"))
        if wrt is None:
            raise InputError(t("jac.of_needs_wrt"))
        _mapping(of, wrt, at)
        return
    if robot is None and dh is None and analytic is not None and symbolic_:
        emit(_E_R_result(analytic, axes))       # Example 3.4: E_R alone
        return
    name, qtext = robot, q
    if dh is not None and qtext is None:
        name, qtext = None, robot
    elif dh is not None:
        raise InputError(t("jac.dh_values_only"))
    if name is None and dh is None:
        raise InputError(t("jac.give_robot"))
    r = read_robot(name, dh, convention, param)
    row_list = _split(rows)
    if symbolic_:
        if qtext is not None:
            raise InputError(t("jac.symbolic_no_values"))
        _symbolic(r, set(read_params(param)), frame, row_list, analytic, axes)
        return
    if qtext is None:
        raise InputError(t("jac.give_q", robot=r.name, names=",".join(r.joint_names), n=r.n))
    missing = r.missing_params()
    if missing:
        raise InputError(t("jac.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
    _numeric(r, qtext, frame, row_list, analytic, axes)


def register(app: typer.Typer) -> None:
    app.command("jacobian", context_settings=CTX)(cmd_jacobian)
