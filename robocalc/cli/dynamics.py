"""``robocalc dynamics ROBOT`` and ``robocalc simulate ROBOT``: dynamics from the D-H model (§4.4).

``dynamics ROBOT`` (or ``--symbolic``) gives the Uicker–Paul D-terms D_ij (4.116), D_ijk ((4.117)
with U_pjk), D_i (4.118) and the equations τ_i (4.115) in the book's notation (C1, S12);
``--steps`` adds U_ij (4.102), U_ijk (4.103) and the pseudo-inertia matrices J_p (4.87).
``--at Q;DQ;DDQ`` gives the numbers: τ = M q̈ + V + G by recursive Newton–Euler with M, V, G
(``--inverse`` is that default), ``--forward TAU`` q̈ = M⁻¹(τ − V − G); ``--check`` the numeric
checks (M symmetric and positive definite, route B = Newton–Euler). ``simulate ROBOT`` integrates
the arm (RK4, fixed step) and reports the energy drift. Only ``--symbolic`` imports sympy.
Units: q in degrees for R joints (unless a unit or --rad), q̇ in °/s, q̈ in °/s² (rad/s, rad/s²
with --rad); lengths, masses and τ in the robot file's units (SI for the shipped arms).
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_sig
from robocalc.cli.read import joint_values, read_params, read_robot, typed_values, user_q
from robocalc.core.notes import note
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative values (-10,5) are values, not options

i18n.register({
    "dyn.title_sym": {"en": "dynamics of {robot} from D-H and pseudo-inertia (4.115)–(4.118)",
                      "mk": "динамика на {robot} од D-H и псевдоинерциски матрици (4.115)–(4.118)"},
    "dyn.title_tau": {"en": "τ = M(q)q̈ + V(q, q̇) + G(q) (4.67) of {robot}",
                      "mk": "τ = M(q)q̈ + V(q, q̇) + G(q) (4.67) на {robot}"},
    "dyn.title_fwd": {"en": "q̈ = M(q)⁻¹(τ − V − G) (§4.1) of {robot}", "mk": "q̈ = M(q)⁻¹(τ − V − G) (§4.1) на {robot}"},
    "dyn.title_check": {"en": "numeric checks of the dynamics of {robot} at {k} state(s)",
                        "mk": "нумерички проверки на динамиката на {robot} во {k} состојба(и)"},
    "dyn.col.term": {"en": "term", "mk": "член"},
    "dyn.col.value": {"en": "expression", "mk": "израз"},
    "dyn.col.check": {"en": "check", "mk": "проверка"},
    "dyn.col.result": {"en": "result", "mk": "резултат"},
    "dyn.col.worst": {"en": "worst value", "mk": "најлоша вредност"},
    "dyn.check.symmetric": {"en": "M = Mᵀ (§4.5.1)", "mk": "M = Mᵀ (§4.5.1)"},
    "dyn.check.pd": {"en": "M positive definite: smallest eigenvalue > 0 (Cholesky)",
                     "mk": "M позитивно определена: најмала сопствена вредност > 0 (Cholesky)"},
    "dyn.check.routes": {"en": "route B (Uicker–Paul D-terms) = Newton–Euler: max |Δτ|",
                         "mk": "пат Б (Uicker–Paul D-членови) = Њутн–Ојлер: max |Δτ|"},
    "dyn.check.forward": {"en": "forward after inverse gives q̈ back: max |Δq̈| (rad/s²)",
                          "mk": "директната по инверзната ја враќа q̈: max |Δq̈| (rad/s²)"},
    "dyn.pass": {"en": "yes", "mk": "да"},
    "dyn.fail": {"en": "NO", "mk": "НЕ"},
    "dyn.units": {"en": "τ in N·m for R joints, N for P (the robot file's units); q̇ in {w}, q̈ in {a}",
                  "mk": "τ во N·m за ротациските зглобови, N за транслациските (единиците на датотеката); q̇ во {w}, q̈ во {a}"},
    "dyn.units_fwd": {"en": "q̈ in {a} for R joints, length/s² for P", "mk": "q̈ во {a} за ротациските зглобови, должина/s² за транслациските"},
    "dyn.step_M": {"en": "M(q) (4.91), actuators on the diagonal (4.115)", "mk": "M(q) (4.91), актуаторите на дијагоналата (4.115)"},
    "dyn.step_V": {"en": "V(q, q̇) = Σ D_ijk q̇_j q̇_k: Coriolis and centrifugal", "mk": "V(q, q̇) = Σ D_ijk q̇_j q̇_k: Кориолисови и центрифугални"},
    "dyn.step_G": {"en": "G(q) = [D_i] (4.118): gravity", "mk": "G(q) = [D_i] (4.118): гравитација"},
    "dyn.step_Mddq": {"en": "M(q)q̈", "mk": "M(q)q̈"},
    "dyn.step_D3": {"en": "D_{i}jk (4.117 with U_pjk): rows j, columns k", "mk": "D_{i}jk (4.117 со U_pjk): редови j, колони k"},
    "dyn.step_state": {"en": "q (rad / length), q̇ (rad/s), q̈ (rad/s²)", "mk": "q (rad / должина), q̇ (rad/s), q̈ (rad/s²)"},
    "dyn.step_A": {"en": "A{i} (2.189)", "mk": "A{i} (2.189)"},
    "dyn.step_U": {"en": "U{i}{j} = ∂⁰T{i}/∂q{j} (4.102)", "mk": "U{i}{j} = ∂⁰T{i}/∂q{j} (4.102)"},
    "dyn.step_U3": {"en": "U{i}{j}{k} = ∂U{i}{j}/∂q{k} (4.103)", "mk": "U{i}{j}{k} = ∂U{i}{j}/∂q{k} (4.103)"},
    "dyn.step_J": {"en": "J{i}: pseudo-inertia of link {i} (4.87)", "mk": "J{i}: псевдоинерциска матрица на кракот {i} (4.87)"},
    "dyn.step_Msym": {"en": "M(q) = [D_ij] + diag(J_act) (4.91), (4.115)", "mk": "M(q) = [D_ij] + diag(J_act) (4.91), (4.115)"},
    "dyn.step_Gsym": {"en": "G(q) = [D_i] (4.118)", "mk": "G(q) = [D_i] (4.118)"},
    "dyn.zero_rules": {"en": "U_ij = 0 for j > i (4.78); U_ijk = U_ikj, and 0 for j or k > i",
                       "mk": "U_ij = 0 за j > i (4.78); U_ijk = U_ikj, и 0 за j или k > i"},
    "dyn.coriolis_split": {"en": "Coriolis split: Paul's symmetric D_ijk = D_ikj (as (4.126)); only the total V is unique",
                           "mk": "поделба на Кориолисовите членови: Пауловата симетрична D_ijk = D_ikj (како (4.126)); "
                                 "единствен е само вкупниот V"},
    "dyn.rates": {"en": "dθ1, ddθ1 are q̇1, q̈1", "mk": "dθ1, ddθ1 се q̇1, q̈1"},
    "dyn.time": {"en": "the symbolic model took longer than {s} s of CPU: too large, use --at (numeric), or fewer "
                       "symbols (--param)",
                 "mk": "симболичкиот модел трае подолго од {s} s процесорско време: преголем, користете --at "
                       "(нумерички), или помалку симболи (--param)"},
    "dyn.give_robot": {"en": "give a robot (robocalc dynamics ROBOT [--at Q;DQ;DDQ])",
                       "mk": "дадете роботска рака (robocalc dynamics ROBOT [--at Q;DQ;DDQ])"},
    "dyn.inverse_needs_at": {"en": "--inverse needs the state: --at Q;DQ;DDQ", "mk": "--inverse бара состојба: --at Q;DQ;DDQ"},
    "dyn.forward_needs_at": {"en": "--forward TAU needs the state: --at Q;DQ", "mk": "--forward TAU бара состојба: --at Q;DQ"},
    "dyn.what_q": {"en": "q", "mk": "q"},
    "dyn.what_dq": {"en": "q̇", "mk": "q̇"},
    "dyn.what_ddq": {"en": "q̈", "mk": "q̈"},
    "dyn.what_tau": {"en": "τ", "mk": "τ"},
    "dyn.pd_note": {"en": "M is positive definite here: eigenvalues {lo} … {hi}",
                    "mk": "M тука е позитивно определена: сопствени вредности {lo} … {hi}"},
    "sim.title": {"en": "simulation of {robot}: RK4, dt = {dt} s, {k} steps, τ = [{tau}]",
                  "mk": "симулација на {robot}: RK4, dt = {dt} s, {k} чекори, τ = [{tau}]"},
    "sim.col.t": {"en": "t (s)", "mk": "t (s)"},
    "sim.col.E": {"en": "E = K + P", "mk": "E = K + P"},
    "sim.drift": {"en": "energy drift max|H − H₀| = {d} (relative {r}), H = K + P − τᵀ(q − q₀), conserved by the exact motion",
                  "mk": "отстапување на енергијата max|H − H₀| = {d} (релативно {r}), H = K + P − τᵀ(q − q₀), "
                        "која точното движење ја чува"},
    "sim.units": {"en": "q in {u}, q̇ in {w} for R joints", "mk": "q во {u}, q̇ во {w} за ротациските зглобови"},
    "sim.steps_or_duration": {"en": "give --steps-count or --duration, not both",
                              "mk": "дадете --steps-count или --duration, не двете"},
    "sim.duration": {"en": "--duration must be positive and finite", "mk": "--duration мора да биде позитивно и конечно"},
    "dyn.no_exact": {"en": "--exact is not offered with {what} (a numeric method: floating point); the D-terms in symbols are "
                           "robocalc dynamics ROBOT --symbolic",
                     "mk": "--exact не е достапно со {what} (нумерички метод: бројки со подвижна запирка); D-членовите во "
                           "симболи се robocalc dynamics ROBOT --symbolic"},
    "sim.samples": {"en": "--samples must be at least 2 (the first and the last state are always rows), got {n}",
                    "mk": "--samples мора да биде најмалку 2 (првата и последната состојба се секогаш редови), дадено {n}"},
    "sim.give_robot": {"en": "give a robot (robocalc simulate ROBOT [--q0 Q] [--tau TAU])",
                       "mk": "дадете роботска рака (robocalc simulate ROBOT [--q0 Q] [--tau TAU])"},
})


# ---------------------------------------------------------------- readers

def _robot(name: str | None, param: list[str] | None, key: str):
    from robocalc.core.dynamics import _need_links

    if name is None:
        raise InputError(t(key))
    r = read_robot(name, None, None, param)
    _need_links(r)
    return r


def _numeric_ready(r) -> None:
    from robocalc.core.dynamics import missing_inertial

    missing = sorted(set(r.missing_params()) | set(missing_inertial(r)))
    if missing:
        raise InputError(note("dynamics.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))


def _parts(text: str, r, count: int, key: str) -> list[np.ndarray]:
    """Q;DQ;DDQ (or count·n values in one list): each part typed as the joints (angles for R)."""
    from robocalc import parsing

    s = parsing.read_input(text)
    pieces = [p for p in s.split(";") if p.strip()]
    if len(pieces) == 1:
        flat = typed_values(pieces[0], r.types * count)
        if len(flat) != count * r.n:
            raise InputError(note(key, got=len(flat)))
        return [flat[k * r.n:(k + 1) * r.n] for k in range(count)]
    if len(pieces) != count:
        raise InputError(note(key, got=len(pieces)))
    whats = ["dyn.what_q", "dyn.what_dq", "dyn.what_ddq"]
    out = []
    for p, w in zip(pieces, whats):
        v = typed_values(p, r.types)
        if len(v) != r.n:
            raise InputError(note("dynamics.n_values", what=t(w), robot=r.name, n=r.n,
                                  names=", ".join(r.joint_names), got=len(v)))
        out.append(v)
    return out


def _rate_units() -> tuple[str, str]:
    return ("rad/s", "rad/s²") if options.current.rad else ("°/s", "°/s²")


def _user_rates(r, v) -> list[float]:
    """Rates as the user gives them: °/s (rad/s with --rad) for R joints."""
    rad = options.current.rad
    return [float(x if (rad or not j.revolute) else math.degrees(x)) for x, j in zip(v, r.joints)]


# ---------------------------------------------------------------- numbers

def _inverse(r, at: str) -> None:
    from robocalc.core.dynamics import inertial, numeric_d_terms
    from robocalc.core.newton_euler import gravity_torque, mass_matrix, rne, velocity_torque

    q, dq, ddq = _parts(at, r, 3, "dynamics.state_parts")
    data = inertial(r)
    tau = rne(r, q, dq, ddq, data=data)
    M = mass_matrix(r, q, data=data)
    V = velocity_torque(r, q, dq, data=data)
    G = gravity_torque(r, q, data=data)
    w, a = _rate_units()
    labels = [f"τ{i + 1}" for i in range(r.n)]
    notes = [t("dyn.units", w=w, a=a), note("dynamics.motor_model")] if np.any(data.motor) else [t("dyn.units", w=w, a=a)]
    meta = {"robot": r.name, "q": user_q(r, q), "dq": _user_rates(r, dq), "ddq": _user_rates(r, ddq),
            "tau": tau.tolist(), "M": M.tolist(), "V": V.tolist(), "G": G.tolist(), "Mddq": (M @ ddq).tolist()}
    res = Result("vector", tau, title=t("dyn.title_tau", robot=r.name), labels=labels, notes=notes, meta=meta)
    if options.current.steps:
        res.step(t("dyn.step_state"), "matrix", np.array([q, dq, ddq]))
        terms = numeric_d_terms(r, q, data)
        res.step(t("dyn.step_M"), "matrix", M)
        res.step(t("dyn.step_Mddq"), "vector", M @ ddq)
        for i in range(r.n):
            res.step(t("dyn.step_D3", i=i + 1), "matrix", terms.D3[i])
        res.step(t("dyn.step_V"), "vector", V)
        res.step(t("dyn.step_G"), "vector", G)
    emit(res)


def _forward(r, at: str, tau_text: str) -> None:
    from robocalc import parsing
    from robocalc.core.dynamics import inertial
    from robocalc.core.newton_euler import gravity_torque, mass_matrix, velocity_torque, forward_dynamics

    q, dq = _parts(at, r, 2, "dynamics.state_parts_forward")
    tau = np.asarray(parsing.parse_vector(parsing.read_input(tau_text)), float)
    if len(tau) != r.n:
        raise InputError(note("dynamics.n_values", what=t("dyn.what_tau"), robot=r.name, n=r.n,
                              names=", ".join(r.joint_names), got=len(tau)))
    data = inertial(r)
    ddq = forward_dynamics(r, q, dq, tau, data=data)
    M = mass_matrix(r, q, data=data)
    V = velocity_torque(r, q, dq, data=data)
    G = gravity_torque(r, q, data=data)
    w, a = _rate_units()
    shown = np.array(_user_rates(r, ddq))
    meta = {"robot": r.name, "q": user_q(r, q), "dq": _user_rates(r, dq), "tau": tau.tolist(),
            "ddq": shown.tolist(), "ddq_si": ddq.tolist(), "M": M.tolist(), "V": V.tolist(), "G": G.tolist()}
    res = Result("vector", shown, title=t("dyn.title_fwd", robot=r.name),
                 labels=[f"q̈{i + 1}" for i in range(r.n)], notes=[t("dyn.units_fwd", a=a)], meta=meta)
    if options.current.steps:
        res.step(t("dyn.step_M"), "matrix", M)
        res.step(t("dyn.step_V"), "vector", V)
        res.step(t("dyn.step_G"), "vector", G)
    emit(res)


def _check(r, at: str | None) -> None:
    from robocalc.core.dynamics import inertial, numeric_d_terms
    from robocalc.core.newton_euler import forward_dynamics, mass_matrix, rne

    data = inertial(r)
    if at is not None:
        states = [_parts(at, r, 3, "dynamics.state_parts")]
    else:
        rng = np.random.default_rng(4)        # seeded: the same states on every run
        states = [tuple(rng.uniform(-1, 1, (3, r.n))) for _ in range(20)]
    sym, lam, route, back = 0.0, math.inf, 0.0, 0.0
    for q, dq, ddq in states:
        M = mass_matrix(r, q, data=data)
        raw = rne(r, np.repeat(np.asarray(q)[None], r.n, 0), np.zeros((r.n, r.n)), np.eye(r.n),
                  gravity=False, data=data).T
        sym = max(sym, float(np.max(np.abs(raw - raw.T))))
        lam = min(lam, float(np.linalg.eigvalsh(M)[0]))
        tau = rne(r, q, dq, ddq, data=data)
        route = max(route, float(np.max(np.abs(numeric_d_terms(r, q, data).torque(dq, ddq) - tau))))
        back = max(back, float(np.max(np.abs(forward_dynamics(r, q, dq, tau, data=data) - ddq))))
    scale = max(1.0, float(np.max(np.abs(M))))
    ok = {"symmetric": sym <= 1e-9 * scale, "pd": lam > 0, "routes": route <= 1e-9 * scale, "forward": back <= 1e-6}
    yes, no = t("dyn.pass"), t("dyn.fail")
    rows = [{"check": t("dyn.check.symmetric"), "result": yes if ok["symmetric"] else no, "worst": fmt_sig(sym, 3)},
            {"check": t("dyn.check.pd"), "result": yes if ok["pd"] else no, "worst": fmt_sig(lam, 4)},
            {"check": t("dyn.check.routes"), "result": yes if ok["routes"] else no, "worst": fmt_sig(route, 3)},
            {"check": t("dyn.check.forward"), "result": yes if ok["forward"] else no, "worst": fmt_sig(back, 3)}]
    meta = {"robot": r.name, "states": len(states), "columns": ["check", "result", "worst"],
            "headers": {"check": t("dyn.col.check"), "result": t("dyn.col.result"), "worst": t("dyn.col.worst")},
            "passed": ok, "asymmetry": sym, "min_eigenvalue": lam, "route_difference": route,
            "forward_difference": back}
    if options.current.json:
        for row, key in zip(rows, ["symmetric", "pd", "routes", "forward"]):
            row["result"] = ok[key]
    notes = [] if ok["pd"] else [note("dynamics.not_pd", value=lam)]
    emit(Result("table", rows, title=t("dyn.title_check", robot=r.name, k=len(states)), notes=notes, meta=meta))


# ---------------------------------------------------------------- symbols

def _deadline():
    from robocalc.cli import symbolic_deadline

    return symbolic_deadline("dyn.time")


def _idx(*k) -> str:
    return "".join(str(x) for x in k)


def _symbolic(r, given_names: set[str]) -> None:
    from robocalc.core.dynamics import symbolic_dynamics, u_zero
    from robocalc.core.symbolic import book_matrix, book_text, sympy_matrix_text

    prec = options.current.precision
    given = {k: v for k, v in r.params.items() if k in given_names}
    n = r.n
    with _deadline():
        s = symbolic_dynamics(r, params=given)

        def bt(e):
            return book_text(e, r, exact=True, precision=prec)

        def bm(M):
            return book_matrix(M, r, exact=True, precision=prec)

        rows = []

        def add(term, e):
            row = {"term": term, "value": bt(e)}
            if options.current.json:
                row["sympy"] = str(e)
            rows.append(row)

        for i in range(n):
            for j in range(i, n):
                add(f"D{_idx(i + 1, j + 1)}", s.D[i, j])
        for i in range(n):
            for j in range(n):
                for k in range(n):
                    if n <= 3 or s.D3[i][j][k] != 0:
                        add(f"D{_idx(i + 1, j + 1, k + 1)}", s.D3[i][j][k])
        for i in range(n):
            add(f"D{i + 1}", s.Dg[i])
        for i in range(n):
            if s.motor[i] != 0:
                add(f"J{i + 1}act", s.motor[i])
        for i in range(n):
            add(f"τ{i + 1}", s.tau[i])
        steps = []
        if options.current.steps:
            for i, A in enumerate(s.A, 1):
                steps.append((t("dyn.step_A", i=i), bm(A), A))
            for (i, j), U in sorted(s.U.items()):
                steps.append((t("dyn.step_U", i=i, j=j), bm(U), U))
            for i in range(1, n + 1):
                for j in range(1, i + 1):
                    for k in range(1, i + 1):
                        X = s.U3.get((i, min(j, k), max(j, k)))
                        if X is not None:
                            steps.append((t("dyn.step_U3", i=i, j=j, k=k), bm(X), X))
            for p, J in enumerate(s.J, 1):
                steps.append((t("dyn.step_J", i=p), bm(J), J))
            steps.append((t("dyn.step_Msym"), bm(s.M), s.M))
            steps.append((t("dyn.step_Gsym"), bm(s.G), s.G))
    notes = [t("dyn.zero_rules"), t("dyn.coriolis_split"), t("dyn.rates")]
    zero_notes = [z for z in s.notes]
    notes += zero_notes
    if any(v != 0 for v in s.motor):
        notes.append(note("dynamics.motor_model"))
    meta = {"robot": r.name, "joints": r.joint_names, "columns": ["term", "value"],
            "headers": {"term": t("dyn.col.term"), "value": t("dyn.col.value")},
            "M": [[str(x) for x in row] for row in s.M.tolist()], "G": [str(x) for x in s.G],
            "V": [str(x) for x in s.V], "tau": [str(x) for x in s.tau]}
    if given:
        meta["params"] = given
    res = Result("table", rows, title=t("dyn.title_sym", robot=r.name), notes=notes, meta=meta)
    for title, rows_text, M in steps:
        res.step(title, "matrix", rows_text, meta={"sympy": sympy_matrix_text(M)})
    emit(res)


# ---------------------------------------------------------------- the commands

def cmd_dynamics(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot with inertial data (planar-2r, puma560) or a robot .toml file with [[links]]."),
    symbolic: bool = typer.Option(False, "--symbolic", help="D-terms, M, G and τ in the book's notation (the default without --at)."),
    at: Optional[str] = typer.Option(None, "--at", help="The state 'Q;DQ;DDQ' (or 3n values): q in degrees for R joints (unless --rad), q̇ in °/s, q̈ in °/s²; with --forward only 'Q;DQ'."),
    inverse: bool = typer.Option(False, "--inverse", help="τ = M q̈ + V + G at --at (the default with --at)."),
    forward: Optional[str] = typer.Option(None, "--forward", help="Joint torques/forces τ1,τ2,...: q̈ = M⁻¹(τ − V − G) at --at Q;DQ."),
    check: bool = typer.Option(False, "--check", help="Numeric checks at 20 seeded states (or --at): M symmetric and positive definite, route B = Newton–Euler, forward after inverse."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbol of the robot file (a length, a mass, g), e.g. --param m2=2 (repeatable); with --symbolic the others stay symbols."),
) -> None:
    """Dynamics from D-H and pseudo-inertia (§4.4): D-terms in symbols, or τ, M, V, G at --at."""
    r = _robot(robot, param, "dyn.give_robot")
    numeric = check or forward is not None or (at is not None and not symbolic)
    if numeric and options.current.exact:       # the numbers would be floats all the same
        raise InputError(t("dyn.no_exact", what="--check" if check else "--forward" if forward is not None else "--at"))
    if check:
        _numeric_ready(r)
        _check(r, at)
        return
    if forward is not None:
        if at is None:
            raise InputError(t("dyn.forward_needs_at"))
        _numeric_ready(r)
        _forward(r, at, forward)
        return
    if at is not None and not symbolic:
        _numeric_ready(r)
        _inverse(r, at)
        return
    if inverse:
        raise InputError(t("dyn.inverse_needs_at"))
    _symbolic(r, set(read_params(param)))


def cmd_simulate(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot with inertial data (planar-2r, puma560) or a robot .toml file with [[links]]."),
    q0: Optional[str] = typer.Option(None, "--q0", help="Initial joint values (degrees for R joints unless --rad); default 0."),
    dq0: Optional[str] = typer.Option(None, "--dq0", help="Initial joint rates (°/s for R joints, rad/s with --rad); default 0."),
    tau: Optional[str] = typer.Option(None, "--tau", help="Constant joint torques/forces τ1,τ2,...; default 0 (the free arm)."),
    dt: float = typer.Option(0.01, "--dt", help="Time step in s (RK4)."),
    steps_count: Optional[int] = typer.Option(None, "--steps-count", help="Number of steps (default: --duration / --dt)."),
    duration: Optional[float] = typer.Option(None, "--duration", help="Simulated time in s (default 1)."),
    samples: int = typer.Option(11, "--samples", help="Rows of the table (evenly spaced samples, ends included)."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbol of the robot file, e.g. --param m2=2 (repeatable)."),
) -> None:
    """Simulate the arm (§4.1): q̈ = M⁻¹(τ − V − G) integrated by RK4, a table of samples and the energy drift."""
    from robocalc import parsing
    from robocalc.core.simulate import simulate

    r = _robot(robot, param, "sim.give_robot")
    if options.current.exact:
        raise InputError(t("dyn.no_exact", what="simulate"))
    if samples < 2:
        raise InputError(t("sim.samples", n=samples))
    _numeric_ready(r)
    if steps_count is not None and duration is not None:
        raise InputError(t("sim.steps_or_duration"))
    if not (math.isfinite(dt) and dt > 0):
        raise InputError(note("simulate.dt"))
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise InputError(t("sim.duration"))
    k = steps_count if steps_count is not None else max(1, int(round((1.0 if duration is None else duration) / dt)))
    q = joint_values(q0, r) if q0 else np.zeros(r.n)
    dq = _rates(dq0, r) if dq0 else np.zeros(r.n)
    tv = np.zeros(r.n)
    if tau:
        tv = np.asarray(parsing.parse_vector(parsing.read_input(tau)), float)
        if len(tv) != r.n:
            raise InputError(note("dynamics.n_values", what=t("dyn.what_tau"), robot=r.name, n=r.n,
                                  names=", ".join(r.joint_names), got=len(tv)))
    sim = simulate(r, q, dq, tv, dt=dt, steps=k)
    idx = sorted(set(np.linspace(0, k, max(2, min(samples, k + 1))).round().astype(int).tolist()))
    rad = options.current.rad
    cols = ["t"] + [f"q{i + 1}" for i in range(r.n)] + [f"dq{i + 1}" for i in range(r.n)] + ["E"]
    names = r.joint_names
    headers = {"t": t("sim.col.t"), "E": t("sim.col.E")}
    for i, nm in enumerate(names):
        headers[f"q{i + 1}"] = nm
        headers[f"dq{i + 1}"] = f"d{nm}/dt"
    rows = []
    for s in idx:
        row = {"t": float(sim.t[s])}
        for i, j in enumerate(r.joints):
            qv, dv = float(sim.q[s, i]), float(sim.dq[s, i])
            row[f"q{i + 1}"] = qv if (rad or not j.revolute) else math.degrees(qv)
            row[f"dq{i + 1}"] = dv if (rad or not j.revolute) else math.degrees(dv)
        row["E"] = float(sim.energy[s])
        rows.append(row)
    w, _ = _rate_units()
    notes = [t("sim.drift", d=fmt_sig(sim.drift, 3), r=fmt_sig(sim.relative_drift, 3)),
             t("sim.units", u="rad" if rad else "°", w=w)]
    meta = {"robot": r.name, "dt": dt, "steps": k, "tau": tv.tolist(), "columns": cols, "headers": headers,
            "drift": sim.drift, "relative_drift": sim.relative_drift, "q_final": user_q(r, sim.q[-1]),
            "dq_final": _user_rates(r, sim.dq[-1])}
    emit(Result("table", rows, title=t("sim.title", robot=r.name, dt=fmt(dt), k=k, tau=", ".join(fmt(x) for x in tv)),
                notes=notes, meta=meta))


def _rates(text: str, r) -> np.ndarray:
    v = typed_values(text, r.types)
    if len(v) != r.n:
        raise InputError(note("dynamics.n_values", what=t("dyn.what_dq"), robot=r.name, n=r.n,
                              names=", ".join(r.joint_names), got=len(v)))
    return v


def register(app: typer.Typer) -> None:
    app.command("dynamics", context_settings=CTX)(cmd_dynamics)
    app.command("simulate", context_settings=CTX)(cmd_simulate)
