"""``robocalc lagrange``: the equations of motion from K and P (§4.2–4.5, route A).

``robocalc lagrange --K EXPR --P EXPR --q q1,q2`` gives τ_i = d/dt ∂L/∂q̇_i − ∂L/∂q_i (4.3) and the
standard form τ = M(q)q̈ + V(q, q̇) + G(q) (4.67): M (Hessian of K in q̇, (4.89)), V (4.132), G
(4.133), C by Christoffel symbols (4.155), in the book's notation (C1, S12, θ̇1). ``--links`` builds
K and P of a planar arm from its links, ``--robot`` of any arm from a robot file's [[links]];
``--check`` the properties of M and C (§4.5), ``--bounds`` μ₁, μ₂ over the joint range (4.135) and k_c1 (4.156); ``--at`` numbers. Symbolic by nature:
bounded by the time limit of ``--symbolic`` (exit 6).
"""

from __future__ import annotations

from typing import List, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_joint
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}

i18n.register({
    "lag.title": {"en": "equations of motion τ = d/dt ∂L/∂q̇ − ∂L/∂q (4.3) in {q}",
                  "mk": "равенки на движењето τ = d/dt ∂L/∂q̇ − ∂L/∂q (4.3) во {q}"},
    "lag.M": {"en": "M(q): inertia matrix, the Hessian of K in q̇ (4.89)",
              "mk": "M(q): матрица на инерции, Хесијанот на K по q̇ (4.89)"},
    "lag.V": {"en": "V(q, q̇) = Ṁq̇ − ½∂(q̇ᵀMq̇)/∂q (4.132)", "mk": "V(q, q̇) = Ṁq̇ − ½∂(q̇ᵀMq̇)/∂q (4.132)"},
    "lag.G": {"en": "G(q) = ∂P/∂q (4.133)", "mk": "G(q) = ∂P/∂q (4.133)"},
    "lag.C": {"en": "C(q, q̇) by Christoffel symbols (4.155), V = C q̇",
              "mk": "C(q, q̇) со Кристофелови симболи (4.155), V = C q̇"},
    "lag.Ck": {"en": "C_{k} = [c_ij{k}] (4.154): (C q̇)_{k} = q̇ᵀ C_{k} q̇", "mk": "C_{k} = [c_ij{k}] (4.154): (C q̇)_{k} = q̇ᵀ C_{k} q̇"},
    "lag.standard": {"en": "τ = M(q)q̈ + V(q, q̇) + G(q) (4.67)", "mk": "τ = M(q)q̈ + V(q, q̇) + G(q) (4.67)"},
    "lag.K": {"en": "K (kinetic energy)", "mk": "K (кинетичка енергија)"},
    "lag.P": {"en": "P (potential energy)", "mk": "P (потенцијална енергија)"},
    "lag.L": {"en": "L = K − P (4.4)", "mk": "L = K − P (4.4)"},
    "lag.dL_ddq": {"en": "∂L/∂{v}", "mk": "∂L/∂{v}"},
    "lag.ddt": {"en": "d/dt ∂L/∂{v}", "mk": "d/dt ∂L/∂{v}"},
    "lag.dL_dq": {"en": "∂L/∂{q}", "mk": "∂L/∂{q}"},
    "lag.D": {"en": "D-terms (4.62): D_ij = M_ij, D_ijj centripetal, D_ijk (j ≠ k) Coriolis, D_i gravity",
              "mk": "D-членови (4.62): D_ij = M_ij, D_ijj центрипетални, D_ijk (j ≠ k) Кориолисови, D_i гравитациски"},
    "lag.split.paul": {"en": "Coriolis split: Paul's symmetric D_ijk = D_ikj (half the coefficient of q̇_jq̇_k each), as the "
                             "book's (4.51) and (4.126); the book's (4.61) puts it all in D_ijk, j < k (--split book). "
                             "Only the sum is meaningful",
                       "mk": "поделба на Кориолисовите членови: Пауловата симетрична D_ijk = D_ikj (по половина од коефициентот "
                             "на q̇_jq̇_k), како (4.51) и (4.126) во книгата; (4.61) го става целиот во D_ijk, j < k "
                             "(--split book). Значајна е само сумата"},
    "lag.split.book": {"en": "Coriolis split: the whole coefficient of q̇_jq̇_k in D_ijk with j < k, D_ikj = 0, as the book's "
                             "(4.61); (4.51) and (4.126) split it equally (Paul, --split paul). Only the sum is meaningful",
                       "mk": "поделба на Кориолисовите членови: целиот коефициент на q̇_jq̇_k во D_ijk со j < k, D_ikj = 0, "
                             "како (4.61) во книгата; (4.51) и (4.126) го делат на половина (Паул, --split paul). "
                             "Значајна е само сумата"},
    "lag.links": {"en": "K and P from the links: {links}; gravity {gravity}, rotor model {rotor}",
                  "mk": "K и P од сегментите: {links}; гравитација {gravity}, модел на роторот {rotor}"},
    "lag.check": {"en": "properties (§4.5)", "mk": "својства (§4.5)"},
    "lag.check.symmetric": {"en": "M = Mᵀ", "mk": "M = Mᵀ"},
    "lag.check.pd": {"en": "M > 0 (eigenvalues, Cholesky; least λ_min seen {lam})",
                     "mk": "M > 0 (сопствени вредности, Холески; најмала λ_min {lam})"},
    "lag.check.skew": {"en": "Ṁ − 2C skew-symmetric (4.151)", "mk": "Ṁ − 2C косо-симетрична (4.151)"},
    "lag.check.energy": {"en": "q̇ᵀ(½Ṁ − C)q̇ = 0 (4.152)", "mk": "q̇ᵀ(½Ṁ − C)q̇ = 0 (4.152)"},
    "lag.check.c_zero": {"en": "C(q, 0) = 0 (4.150)", "mk": "C(q, 0) = 0 (4.150)"},
    "lag.check.v": {"en": "V = C q̇", "mk": "V = C q̇"},
    "lag.yes": {"en": "yes", "mk": "да"},
    "lag.no": {"en": "no", "mk": "не"},
    "lag.bounds": {"en": "bounds μ₁I ≤ M(q) ≤ μ₂I (4.135) over {ranges}",
                   "mk": "граници μ₁I ≤ M(q) ≤ μ₂I (4.135) во {ranges}"},
    "lag.mu1": {"en": "μ₁ = min λ_min(M), at {at}", "mk": "μ₁ = min λ_min(M), при {at}"},
    "lag.mu2": {"en": "μ₂ = max λ_max(M), at {at}", "mk": "μ₂ = max λ_max(M), при {at}"},
    "lag.trdet": {"en": "there tr M = {tr}, det M = {det}: μ = (tr ∓ √(tr² − 4 det))/2",
                  "mk": "таму tr M = {tr}, det M = {det}: μ = (tr ∓ √(tr² − 4 det))/2"},
    "lag.elementwise": {"en": "μ₁, μ₂ are eigenvalue bounds: the smallest and largest entries of M (example 4.8's method) are none",
                        "mk": "μ₁, μ₂ се граници на сопствените вредности: најмалиот и најголемиот елемент на M (постапката "
                              "од пример 4.8) не се граници"},
    "lag.kc1": {"en": "k_c1 = n²·max|C_kij| (4.156)", "mk": "k_c1 = n²·max|C_kij| (4.156)"},
    "lag.tight": {"en": "tight sup ‖C q̇‖/‖q̇‖² ≈ {v} (numeric, over the joint range and unit q̇; (4.156) is conservative)",
                  "mk": "точен sup ‖C q̇‖/‖q̇‖² ≈ {v} (нумерички, во опсегот на зглобовите и единечни q̇; (4.156) е "
                        "конзервативна)"},
    "lag.at": {"en": "at {values}", "mk": "при {values}"},
    "lag.at_units": {"en": "angles in degrees unless --rad or a unit; rates in rad/s, accelerations in rad/s²",
                     "mk": "аглите во степени освен со --rad или единица; брзините во rad/s, забрзувањата во rad/s²"},
    # errors
    "lag.need_energy": {"en": "give --K and --P (expressions), or --links, or --robot",
                        "mk": "задајте --K и --P (изрази), или --links, или --robot"},
    "lag.param_robot": {"en": "--param gives a value to a name of the robot file: use it with --robot (--at for --K/--P/--links)",
                        "mk": "--param дава вредност на име од датотеката на роботот: користете го со --robot (--at за --K/--P/--links)"},
    "lag.need_q": {"en": "give the coordinates with --q, e.g. --q q1,q2", "mk": "задајте ги координатите со --q, на пр. --q q1,q2"},
    "lag.q_name": {"en": "{name!r} is not a coordinate name", "mk": "{name!r} не е име на координата"},
    "lag.no_rates": {"en": "K has none of the rates {names}: write q̇ as dq1 (or qd1), q̈ as ddq1",
                     "mk": "K нема ниту една од брзините {names}: пишувајте q̇ како dq1 (или qd1), q̈ како ddq1"},
    "lag.range_needed": {"en": "{name} is a length in M or C: give its range for --bounds, e.g. --range {name}=0.2:1.5",
                         "mk": "{name} е должина во M или C: задајте го нејзиниот опсег за --bounds, на пр. --range {name}=0.2:1.5"},
    "lag.q_twice": {"en": "--q names {name!r} twice: each coordinate once", "mk": "--q го именува {name!r} двапати: секоја координата еднаш"},
    "lag.P_rates": {"en": "P must be a function of the coordinates only, P(q) (4.133); it has {names}",
                    "mk": "P мора да зависи само од координатите, P(q) (4.133); содржи {names}"},
    "lag.K_acc": {"en": "K(q, q̇) has no accelerations; it has {names}", "mk": "K(q, q̇) нема забрзувања; содржи {names}"},
    "lag.range_unknown": {"en": "--range names {name!r}, which is not a coordinate of the model ({known})",
                          "mk": "--range именува {name!r}, што не е координата на моделот ({known})"},
    "lag.at_syntax": {"en": "--at takes name=value pairs, not {part!r}", "mk": "--at прима парови име=вредност, не {part!r}"},
    "lag.at_unknown": {"en": "--at names {name!r}, which is not in the model ({known})",
                       "mk": "--at именува {name!r}, што не е во моделот ({known})"},
    "lag.range_syntax": {"en": "--range takes name=lo:hi (degrees for angles), not {part!r}",
                         "mk": "--range прима име=од:до (степени за аглите), не {part!r}"},
    "lag.time": {"en": "the symbolic model took longer than {s} s of CPU: use fewer symbolic parameters "
                       "(numbers in K and P), or fewer links",
                 "mk": "симболичкиот модел трае подолго од {s} s процесорско време: користете помалку симболички "
                       "параметри (бројки во K и P), или помалку сегменти"},
})

def _deadline():
    from robocalc.cli import symbolic_deadline

    return symbolic_deadline("lag.time")


def _expr(text: str):
    from robocalc import parsing

    return parsing.to_sympy(parsing.parse_expression(parsing.read_input(text), shorthand=True))


def _coord(name: str) -> str:
    from robocalc.parsing import shorthand

    c = shorthand.canonical(name.strip())
    if not isinstance(c, str) or not c.isidentifier():
        raise InputError(t("lag.q_name", name=name))
    return c


def _links(text: str, qnames: list[str] | None):
    """--links read by robocalc's parser (the core's reader takes the parser as callables)."""
    from robocalc import parsing
    from robocalc.core.energy import read_links
    from robocalc.parsing.shorthand import canonical

    return read_links(parsing.read_input(text), qnames,
                      expr=lambda v: parsing.to_sympy(parsing.parse_expression(v, shorthand=True)),
                      angle=lambda v: parsing.parse_angle(v, rad=options.current.rad, exact=True), name=canonical)


def _pairs(items: list[str] | None, what: str) -> list[tuple[str, str]]:
    out = []
    for item in items or []:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part:
                raise InputError(t("lag.at_syntax" if what == "at" else "lag.range_syntax", part=part))
            a, b = (s.strip() for s in part.split("=", 1))
            out.append((a, b))
    return out


def _is_angle(name: str, model) -> bool:
    """A coordinate that stands inside sin/cos of K or P (or is named θ): read in degrees."""
    import re

    import sympy
    from sympy.functions.elementary.trigonometric import TrigonometricFunction

    if re.fullmatch(r"theta\d*", name):
        return True
    s = sympy.Symbol(name)
    return any(s in f.free_symbols for e in (model.K, model.P) for f in e.atoms(TrigonometricFunction))


def _values(items, model, nt) -> tuple[dict, list[str]]:
    """--at name=value: {parser name: float} (angles in radians) and the shown pairs."""
    from robocalc import parsing
    from robocalc.core.dynamic_model import parameters

    known = {s.name for s in parameters(model)} | {s.name for s in model.q + model.dq + model.ddq}
    out, shown = {}, []
    for name, val in _pairs(items, "at"):
        c = _coord(name)
        if c not in known:
            raise InputError(t("lag.at_unknown", name=name, known=", ".join(sorted(known))))
        ang = c in {s.name for s in model.q} and _is_angle(c, model)
        v = float(parsing.parse_angle(val, rad=options.current.rad)) if ang else float(parsing.parse_scalar(val))
        out[c] = v
        shown.append(f"{nt.shown.get(c, c)} = {fmt_joint(v, ang)}")
    return out, shown


def _ranges(items, model) -> tuple[dict, list[str]]:
    from robocalc import parsing

    out, shown = {}, []
    known = {s.name for s in model.q}   # a joint range: the bounds do not range over parameters
    for name, val in _pairs(items, "range"):
        c = _coord(name)
        if c not in known:
            from robocalc.core.lagrange import display_names

            shown_known = display_names([s.name for s in model.q])
            raise InputError(t("lag.range_unknown", name=name,
                               known=", ".join(shown_known.get(k, k) for k in sorted(known))))
        if ":" not in val:
            raise InputError(t("lag.range_syntax", part=f"{name}={val}"))
        lo, hi = val.split(":", 1)
        ang = _is_angle(c, model)
        rd = options.current.rad
        a, b = ((float(parsing.parse_angle(x, rad=rd)) for x in (lo, hi)) if ang
                else (float(parsing.parse_scalar(x)) for x in (lo, hi)))
        if not a < b:
            raise InputError(t("lag.range_syntax", part=f"{name}={val}"))
        out[c] = (a, b)
        from robocalc.core.lagrange import display_names

        shown.append(f"{display_names([c])[c]} ∈ [{fmt_joint(a, ang)}, {fmt_joint(b, ang)}]")
    return out, shown


def _mat(M, nt) -> list[list[str]]:
    return [[nt.text(M[i, j]) for j in range(M.shape[1])] for i in range(M.shape[0])]


def _col(V, nt) -> list[list[str]]:
    return [[nt.text(V[i])] for i in range(V.shape[0])]


def _plain_mat(M) -> list[list[str]]:
    return [[str(M[i, j]) for j in range(M.shape[1])] for i in range(M.shape[0])]


def _run(K_text, P_text, qtext, links_text, gravity, rotor, at, split, check, bounds_, range_,
         robot_text=None, param=None) -> None:
    import sympy

    from robocalc.core import lagrange as lg

    exact = True
    prec = options.current.precision
    qnames = [_coord(n) for n in qtext.replace(";", ",").split(",") if n.strip()] if qtext else None
    notes: list = []
    K = _expr(K_text) if K_text is not None else sympy.Integer(0)
    P = _expr(P_text) if P_text is not None else sympy.Integer(0)
    if robot_text is not None:
        from robocalc.cli.read import read_params, read_robot
        from robocalc.core.energy import coordinate_names, robot_energies
        from robocalc.core.notes import note
        from robocalc.core.robot import DEFAULT_GRAVITY

        if K_text is not None or P_text is not None or links_text is not None:
            raise InputError(note("energy.robot_alone"))
        r = read_robot(robot_text, None, None, param)
        given = {k: v for k, v in r.params.items() if k in read_params(param, r.angle_symbols())}
        qnames = qnames or coordinate_names(r)
        K, P, _ = robot_energies(r, qnames, params=given)
        gtext = ", ".join(fmt(v) if isinstance(v, (int, float)) else str(getattr(v, "text", v))
                          for v in (r.gravity or DEFAULT_GRAVITY))
        notes.append(note("energy.robot", robot=r.name, g=f"[{gtext}]"))
    elif links_text is not None:
        from robocalc.core.energy import energies

        links = _links(links_text, qnames)
        Kl, Pl = energies(links, gravity=gravity.strip().lower(), rotor=rotor.strip().lower())
        K, P = K + Kl, P + Pl
        qnames = [ln.q for ln in links]
        notes.append(t("lag.links", links=links_text.strip(), gravity=gravity, rotor=rotor))
    elif K_text is None or P_text is None:
        raise InputError(t("lag.need_energy"))
    if param and robot_text is None:
        raise InputError(t("lag.param_robot"))
    if not qnames:
        raise InputError(t("lag.need_q"))
    for i, c in enumerate(qnames):
        if c in qnames[:i]:
            raise InputError(t("lag.q_twice", name=lg.display_names([c])[c]))
    _, dq, ddq = lg.coordinate_symbols(qnames)
    nt = lg.Notation(qnames, prec, exact)
    # τ = d/dt ∂L/∂q̇ − ∂L/∂q (4.3) with G = ∂P/∂q (4.133) holds for K(q, q̇) and P(q) only
    for E, bad, key in ((K, ddq, "lag.K_acc"), (P, dq + ddq, "lag.P_rates")):
        if [v for v in bad if E.has(v)]:
            raise InputError(t(key, names=", ".join(nt.shown.get(v.name, v.name) for v in bad if E.has(v))))
    if not any(K.has(v) for v in dq):
        raise InputError(t("lag.no_rates", names=", ".join(s.name for s in dq)))
    model = lg.lagrange(K, P, qnames)
    n = len(qnames)
    D = lg.d_terms(model, split.strip().lower())
    notes += model.notes
    notes.append(t(f"lag.split.{split.strip().lower()}"))
    taus = [nt.equation(e, model.ddq) for e in model.tau]
    value = {f"τ{i + 1}": taus[i] for i in range(n)}
    value["M"] = Result("matrix", _mat(model.M, nt), title=t("lag.M"))
    value["V"] = Result("matrix", _col(model.V, nt), title=t("lag.V"))
    value["G"] = Result("matrix", _col(model.G, nt), title=t("lag.G"))
    value["C"] = Result("matrix", _mat(model.C, nt), title=t("lag.C"))
    d3 = {f"D{i + 1}{j + 1}{k + 1}": v for (i, j, k), v in sorted(D["D3"].items())}
    meta = {"coordinates": qnames, "rates": [s.name for s in model.dq], "accelerations": [s.name for s in model.ddq],
            "K": str(model.K), "P": str(model.P), "L": str(model.L),
            "tau": [str(e) for e in model.tau], "M": _plain_mat(model.M), "V": [str(e) for e in model.V],
            "G": [str(e) for e in model.G], "C": _plain_mat(model.C), "Ck": [_plain_mat(c) for c in model.Ck],
            "split": split.strip().lower(), "D": {k: str(v) for k, v in d3.items()},
            "quadratic": model.quadratic}
    if robot_text is not None:
        meta["robot"] = r.name
    values, shown = _values(at, model, nt) if at else ({}, [])
    ranges, rshown = _ranges(range_, model) if range_ else ({}, [])
    if check:
        from robocalc.core import dynamic_model as dm

        c = dm.check(model, values=values, ranges=ranges)
        yn = lambda b: t("lag.yes") if b else t("lag.no")      # noqa: E731
        rows = [{"property": t("lag.check.symmetric"), "holds": yn(c.symmetric)},
                {"property": t("lag.check.pd", lam=fmt(c.min_eigenvalue)), "holds": yn(c.positive_definite)},
                {"property": t("lag.check.skew"), "holds": yn(c.skew)},
                {"property": t("lag.check.energy"), "holds": yn(c.energy)},
                {"property": t("lag.check.c_zero"), "holds": yn(c.c_zero)},
                {"property": t("lag.check.v"), "holds": yn(c.v_equals_cqd)}]
        value["checks"] = Result("table", rows, title=t("lag.check"), notes=list(c.notes),
                                 meta={"columns": ["property", "holds"], "headers": {"property": "", "holds": ""}})
        meta["checks"] = {"symmetric": c.symmetric, "positive_definite": c.positive_definite,
                          "min_eigenvalue": c.min_eigenvalue, "cholesky": c.cholesky, "skew": c.skew,
                          "energy": c.energy, "c_zero": c.c_zero, "v_equals_cqd": c.v_equals_cqd,
                          "samples": c.samples, "drawn": c.drawn}
    if bounds_:
        from robocalc.core import dynamic_model as dm

        # a length has no natural range: the bounds over it are the user's to give
        inMC = {s.name for e in [*model.M, *model.C] for s in e.free_symbols} & {s.name for s in model.q}
        for c in sorted(inMC):
            if c not in ranges and not _is_angle(c, model):
                raise InputError(t("lag.range_needed", name=c))
        b = dm.bounds(model, values=values, ranges=ranges)

        def where(at):
            return ", ".join(f"{nt.shown.get(k, k)} = {fmt_joint(v, _is_angle(k, model))}"
                             for k, v in at.items()) or "—"
        brows = {}
        if b.mu1 is not None:
            brows["μ₁"] = fmt(b.mu1)
            brows["μ₂"] = fmt(b.mu2)
        elif b.trace is not None and b.at_min == b.at_max:
            tr, det = nt.text(b.trace), nt.text(b.det)
            brows["μ₁"] = f"[{tr} - √(({tr})^2 - 4·{det})]/2"
            brows["μ₂"] = f"[{tr} + √(({tr})^2 - 4·{det})]/2"
        elif b.mu1_expr is not None:
            brows["μ₁"] = nt.text(b.mu1_expr)
            brows["μ₂"] = nt.text(b.mu2_expr)
        bnotes = [t("lag.mu1", at=where(b.at_min)), t("lag.mu2", at=where(b.at_max))]
        if b.trace is not None:
            bnotes.append(t("lag.trdet", tr=nt.text(b.trace), det=nt.text(b.det)))
        bnotes.append(t("lag.elementwise"))
        bnotes += b.notes
        k = dm.kc1(model, values=values, ranges=ranges)
        ktext = nt.text(k.kc1) if not isinstance(k.kc1, float) else fmt(k.kc1)
        brows["k_c1"] = ktext
        tight = fmt(k.tight) + ("" if k.factor == 1 else "·" + nt.text(k.factor))
        bnotes.append(t("lag.kc1"))
        bnotes.append(t("lag.tight", v=tight))
        value["bounds"] = Result("record", brows, title=t("lag.bounds", ranges=", ".join(rshown) or "q ∈ [−180°, 180°]"),
                                 notes=bnotes)
        meta["bounds"] = {"mu1": str(b.mu1_expr) if b.mu1_expr is not None else None,
                          "mu2": str(b.mu2_expr) if b.mu2_expr is not None else None,
                          "mu1_value": b.mu1, "mu2_value": b.mu2, "at_min": b.at_min, "at_max": b.at_max,
                          "kc1": str(k.kc1), "tight": k.tight, "tight_factor": str(k.factor)}
    if values:
        from robocalc.core.lagrange import matrix_numpy

        import numpy as np

        env = {k2: np.array([v]) for k2, v in values.items()}
        num = {}
        for name, obj in (("M", model.M), ("V", model.V), ("G", model.G)):
            try:
                num[name] = matrix_numpy(obj, env, 1)[0]
            except KeyError:
                num[name] = None
        try:
            num["τ"] = matrix_numpy(sympy.Matrix(model.tau), env, 1)[0].ravel()
        except KeyError:
            num["τ"] = None
        for name, arr in num.items():
            if arr is not None:
                value[f"{name} ="] = Result("matrix", arr if name != "τ" else arr.reshape(-1, 1),
                                            title=f"{name} ({t('lag.at', values=', '.join(shown))})")
                meta[f"{'tau' if name == 'τ' else name}_at"] = arr.tolist()
        meta["at"] = values
        notes.append(t("lag.at_units"))
    res = Result("record", value, title=t("lag.title", q=", ".join(nt.shown[q] for q in qnames)), notes=notes,
                 meta=meta)
    if options.current.steps:
        res.step(t("lag.K"), "text", nt.text(model.K))
        res.step(t("lag.P"), "text", nt.text(model.P))
        res.step(t("lag.L"), "text", nt.text(model.L))
        for i in range(n):
            v = nt.shown[model.dq[i].name]
            res.step(t("lag.dL_ddq", v=v), "text", nt.text(model.dL_ddq[i]))
            res.step(t("lag.ddt", v=v), "text", nt.text(model.ddt[i]))
            res.step(t("lag.dL_dq", q=nt.shown[model.q[i].name]), "text", nt.text(model.dL_dq[i]))
        res.step(t("lag.M"), "matrix", _mat(model.M, nt))
        res.step(t("lag.V"), "matrix", _col(model.V, nt))
        res.step(t("lag.G"), "matrix", _col(model.G, nt))
        res.step(t("lag.C"), "matrix", _mat(model.C, nt))
        for kk, Ck in enumerate(model.Ck, 1):
            res.step(t("lag.Ck", k=kk), "matrix", _mat(Ck, nt))
        res.step(t("lag.D"), "record", {k2: nt.text(v) for k2, v in d3.items()})
        res.step(t("lag.standard"), "text", "; ".join(f"τ{i + 1} = {taus[i]}" for i in range(n)))
    emit(res)


def cmd_lagrange(
    K: Optional[str] = typer.Option(None, "--K", help="Kinetic energy K(q, q̇): dq1 (or qd1) for q̇1, parameters m1, l1, lc2, I1 ... as symbols."),
    P: Optional[str] = typer.Option(None, "--P", help="Potential energy P(q), e.g. 'm1*g*l1*sin(q1)'."),
    q: Optional[str] = typer.Option(None, "--q", help="The coordinates, e.g. q1,q2 (q1 = θ1; x, x0 for a length: its rates dx, ddx)."),
    links: Optional[str] = typer.Option(None, "--links", help="K and P of a planar arm from its links: 'R l=l1 m=m1 rod; R l=l2 m=m2' "
                                                               "(bodies point (default), rod, or lc=.. I=..; offset=90, mm= motor mass, Jm= rotor inertia; P for a slide/moving base)."),
    gravity: str = typer.Option("-y", "--gravity", help="With --links: gravity along -y (default), +y, -x, +x, or none (a horizontal plane)."),
    rotor: str = typer.Option("book", "--rotor", help="With --links: rotor inertia Jm as ½Jm q̇_i² (book, (4.92)) or at the link's absolute speed (exact)."),
    robot: Optional[str] = typer.Option(None, "--robot", help="K and P from a robot file's [[links]] (mass, CoM, inertia; planar or spatial), "
                                                               "e.g. --robot planar-2r or --robot arm.toml."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="With --robot: a value for a name of the file (a length, a mass, g), e.g. --param g=9.81; the others stay symbols."),
    at: Optional[List[str]] = typer.Option(None, "--at", help="Values: parameters, coordinates (degrees unless --rad), rates, e.g. --at m1=1,l1=1,q2=30."),
    split: str = typer.Option("paul", "--split", help="Coriolis split of the D-terms (4.62): paul (D_ijk = D_ikj, default) or book ((4.61): all in D_ijk, j < k)."),
    check: bool = typer.Option(False, "--check", help="Properties of M and C (§4.5): M = Mᵀ, M > 0, Ṁ − 2C skew (4.151), (4.152), C(q,0) = 0."),
    bounds: bool = typer.Option(False, "--bounds", help="μ₁, μ₂ with μ₁I ≤ M ≤ μ₂I over the joint range (4.135), and k_c1 (4.156) with the tight value."),
    range_: Optional[List[str]] = typer.Option(None, "--range", help="Joint range for --bounds/--check, e.g. --range q2=-90:90 (degrees for angles)."),
) -> None:
    """Lagrangian dynamics from energies (4.3): τ, M(q), V, G(q), C (Christoffel), D-terms (4.62)."""
    with _deadline():
        _run(K, P, q, links, gravity, rotor, at, split, check, bounds, range_, robot, param)


def register(app: typer.Typer) -> None:
    app.command("lagrange", context_settings=CTX)(cmd_lagrange)
