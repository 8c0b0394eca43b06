"""§3.10: ``robocalc velocity ROBOT Q QDOT`` ([v; ω] = J·q̇, (3.27)) and
``robocalc joint-rates ROBOT Q TWIST`` (q̇ = J⁻¹·[v; ω], (3.119), rows deleted as (3.134),
pseudo-inverse for a J that is not square, damped least squares with ``--damped``).

ROBOT as ``fk`` reads it (a shipped robot, a .toml file, or ``--dh``). Q in degrees for R joints
(unless a unit or ``--rad``), lengths for P; rates per second: revolute rates and ω in °/s
(``--rad``: rad/s), prismatic rates and v in the robot's length unit per second. J is the
Jacobian of core/jacobian.py in ``--frame base`` (the default: the velocity of the hand origin and ω
in base axes), ``tool`` (Paul's ᵀⁿJ: the same twist in hand axes, q̇ = ᵀⁿJ⁻¹·ᵀⁿD (3.120)) or
``spatial`` ([[I, [p]×], [0, I]]·J0: the velocity of the point at the base origin, the d of Δ·T, §3.9).
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt_sig
from robocalc.cli.read import joint_values, read_robot
from robocalc.core.notes import note
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative rates (-0.2,0.1) are values, not options

i18n.register({
    "rates.velocity_title": {"en": "[v; ω] = J·q̇ (3.27) of {robot}", "mk": "[v; ω] = J·q̇ (3.27) на {robot}"},
    "rates.rates_title": {"en": "q̇ = J⁻¹·[v; ω] (3.119) of {robot}", "mk": "q̇ = J⁻¹·[v; ω] (3.119) на {robot}"},
    "rates.equations_title": {"en": "q̇ of {robot} by the equations of example 3.16",
                              "mk": "q̇ на {robot} според равенките од примерот 3.16"},
    "rates.units_v": {"en": "v in length/s (the robot's length unit), ω in {w}",
                      "mk": "v во должина/s (единицата за должина на раката), ω во {w}"},
    "rates.units_q": {"en": "revolute rates in {w}, prismatic rates in length/s",
                      "mk": "брзините на ротациските зглобови во {w}, на транслациските во должина/s"},
    "rates.step_J": {"en": "J (3.77), (3.97): base frame, rows dx dy dz δx δy δz, per rad and per length",
                     "mk": "J (3.77), (3.97): основен координатен систем, редови dx dy dz δx δy δz, по rad и по должина"},
    "rates.step_J_tool": {"en": "ᵀJ (3.106)–(3.110), (3.108) corrected: hand frame, rows dx dy dz δx δy δz, per rad and per length",
                          "mk": "ᵀJ (3.106)–(3.110), (3.108) поправена: координатен систем на раката, редови dx dy dz δx δy δz, "
                                "по rad и по должина"},
    "rates.step_J_spatial": {"en": "[[I, [p]×], [0, I]]·J (§3.9): rows d = v − ω×p, δ = ω, per rad and per length",
                             "mk": "[[I, [p]×], [0, I]]·J (§3.9): редови d = v − ω×p, δ = ω, по rad и по должина"},
    "rates.frame_tool": {"en": "tool frame: [v; ω] in the hand's axes (n, o, a), q̇ = ᵀJ⁻¹·ᵀD (3.120)",
                         "mk": "координатен систем на раката: [v; ω] во оските на раката (n, o, a), q̇ = ᵀJ⁻¹·ᵀD (3.120)"},
    "rates.frame_spatial": {"en": "spatial form: v is the velocity of the point at the base origin (d of Δ·T, §3.9)",
                            "mk": "просторна форма: v е брзината на точката во координатниот почеток на основата "
                                  "(d од Δ·T, §3.9)"},
    "rates.step_qdot_si": {"en": "q̇ in rad/s (and length/s)", "mk": "q̇ во rad/s (и должина/s)"},
    "rates.step_rows": {"en": "J with the rows kept: {rows} (3.134)", "mk": "J со задржаните редови: {rows} (3.134)"},
    "rates.step_twist_si": {"en": "[v; ω] of the rows kept, ω in rad/s", "mk": "[v; ω] на задржаните редови, ω во rad/s"},
    "rates.step_inverse": {"en": "J⁻¹ (3.119)", "mk": "J⁻¹ (3.119)"},
    "rates.step_right": {"en": "J⁺ = Jᵀ(JJᵀ)⁻¹ (redundant arm; not (3.135))",
                         "mk": "J⁺ = Jᵀ(JJᵀ)⁻¹ (редуваност; не (3.135))"},
    "rates.step_left": {"en": "J⁺ = (JᵀJ)⁻¹Jᵀ (fewer joints than rows: least squares)",
                        "mk": "J⁺ = (JᵀJ)⁻¹Jᵀ (помалку зглобови од редови: најмали квадрати)"},
    "rates.step_damped": {"en": "Jᵀ(JJᵀ + λ²I)⁻¹ (damped least squares)",
                          "mk": "Jᵀ(JJᵀ + λ²I)⁻¹ (пригушени најмали квадрати)"},
    "rates.step_achieved": {"en": "J·q̇: the twist these rates give", "mk": "J·q̇: просторната брзина што ја даваат"},
    "rates.step_T": {"en": "T of the hand (2.202)", "mk": "T на раката (2.202)"},
    "rates.step_dT": {"en": "dT/dt: ṅ = ω×n, ȯ = ω×o, ȧ = ω×a, ṗ = v", "mk": "dT/dt: ṅ = ω×n, ȯ = ω×o, ȧ = ω×a, ṗ = v"},
    "rates.default_rows": {"en": "rows kept: {rows} (3.134), the ones {robot} controls; choose others with --rows",
                           "mk": "задржани редови: {rows} (3.134), оние што {robot} ги управува; други со --rows"},
    "rates.equation_order": {"en": "the order of example 3.16: (3.122) θ̇1; (3.124) θ̇2 + θ̇3 + θ̇4; (3.126) θ̇3; "
                                    "(3.128), the differential of the S2 equation (3.127), gives θ̇2 (the book says "
                                    "θ̇4); θ̇4 = (θ̇2 + θ̇3 + θ̇4) − θ̇2 − θ̇3; (3.130) θ̇5; (3.132) θ̇6",
                              "mk": "редоследот од примерот 3.16: (3.122) θ̇1; (3.124) θ̇2 + θ̇3 + θ̇4; (3.126) θ̇3; "
                                    "(3.128), диференцијалот на равенката за S2 (3.127), дава θ̇2 (во книгата: "
                                    "θ̇4); θ̇4 = (θ̇2 + θ̇3 + θ̇4) − θ̇2 − θ̇3; (3.130) θ̇5; (3.132) θ̇6"},
    "rates.check_equations": {"en": "example 3.16's equations and J⁻¹·[v; ω] agree to {d}",
                              "mk": "равенките од примерот 3.16 и J⁻¹·[v; ω] се совпаѓаат до {d}"},
})


# ---------------------------------------------------------------- readers

def _parsing():
    from robocalc import parsing

    return parsing


def _typed_values(text: str, types: str, what) -> np.ndarray:
    """Rates or twist entries typed R (°/s unless a unit or --rad) or P, as fk's joint values."""
    from robocalc.cli.read import typed_values

    out = typed_values(text, types)
    if len(out) != len(types):
        raise InputError(note("rates.n_values", what=what, n=len(types), got=len(out)))
    return np.asarray(out, float)


def _rows(text: str | None):
    from robocalc.core.jacobian import row_indices

    if text is None or text.strip().lower() == "all":
        return None if text is None else list(range(6))
    return row_indices([x for x in text.replace(";", ",").replace(" ", ",").split(",") if x.strip()])


def _robot(robot, q, third, dh, convention, param):
    """(Robot, q text, rates text): with --dh the table is the robot and the arguments shift."""
    name, qtext, rtext = robot, q, third
    if dh is not None:
        if third is not None:
            raise InputError(note("rates.dh_values_only"))
        name, qtext, rtext = None, robot, q
    r = read_robot(name, dh, convention, param)
    if qtext is None or rtext is None:
        raise InputError(note("rates.give_values", robot=r.name, names=",".join(r.joint_names)))
    missing = r.missing_params()
    if missing:
        raise InputError(note("fk.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
    return r, qtext, rtext


def _common_checks(frame: str) -> str:
    return frame.strip().lower()


def _exact_J(r, qtext: str, frame: str):
    """J in ``frame`` at exact q (√, π kept; as ``jacobian --exact``), or None when not exact-able."""
    from robocalc.cli.jacobian import exact_jacobian

    return exact_jacobian(r, qtext, frame, list(range(6)))


def _exact_values(text: str, types: str):
    """Rates typed as joint values (R: °/s unless --rad or a unit, P: length/s) as sympy numbers in
    rad/s and length/s; None when not exact-able (--exact is best effort)."""
    from types import SimpleNamespace

    from robocalc.cli.read import joint_values_exact

    fake = SimpleNamespace(joints=[SimpleNamespace(revolute=c == "R") for c in types], n=len(types))
    return joint_values_exact(text, fake)


def _exact_shown(values, rev):
    """Exact rates as shown: revolute entries in °/s unless --rad."""
    import sympy

    k = sympy.Integer(1) if options.current.rad else 180 / sympy.pi
    return [sympy.simplify(v * k) if rv else sympy.simplify(v) for v, rv in zip(values, rev)]


def _algebraic(M) -> bool:
    """No sin/cos left (angles like 30°, not 167.028°): an exact inverse stays small."""
    import sympy

    return not any(e.has(sympy.sin, sympy.cos, sympy.tan) for e in M)


_STEP_J = {"base": "rates.step_J", "tool": "rates.step_J_tool", "spatial": "rates.step_J_spatial"}


def _frame_notes(frame: str) -> list[str]:
    return [t("rates.frame_tool")] if frame == "tool" else [t("rates.frame_spatial")] if frame == "spatial" else []


def _angle_unit() -> str:
    return "rad/s" if options.current.rad else "°/s"


def _shown(values, rev) -> np.ndarray:
    """Rates as shown: revolute (angular) entries in °/s unless --rad."""
    k = 1.0 if options.current.rad else 180.0 / math.pi
    return np.array([v * k if r else v for v, r in zip(values, rev)], float)


def _user(values, rev) -> list[float]:
    # 12 digits undo the degree-radian round trip (30 -> 29.999999999999996)
    return [float(f"{v:.12g}") for v in _shown(values, rev)]


def _dotted(name: str) -> str:
    """θ1 -> θ̇1, d3 -> ḋ3 (the dot over the letter, as the book writes rates)."""
    return name[:1] + "\u0307" + name[1:]


ROW_LABELS = ("vx", "vy", "vz", "ωx", "ωy", "ωz")
TWIST_REV = [False, False, False, True, True, True]


def _meta(r, q) -> dict:
    rev = [j.revolute for j in r.joints]
    k = 1.0 if options.current.rad else 180.0 / math.pi
    return {"robot": r.name, "joints": r.joint_names, "types": r.types,
            "q": [float(f"{(v * k if rv else v):.12g}") for v, rv in zip(q, rev)],
            "units": {"v": "length/s", "omega": "rad/s" if options.current.rad else "deg/s",
                      "revolute_rate": "rad/s" if options.current.rad else "deg/s",
                      "prismatic_rate": "length/s"}}


# ---------------------------------------------------------------- velocity

def cmd_velocity(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    q: Optional[str] = typer.Argument(None, help="Joint values q1,q2,...: degrees for R joints (unless --rad or a unit), lengths for P."),
    qdot: Optional[str] = typer.Argument(None, help="Joint rates: deg/s for R joints (rad/s with --rad, or a unit: 0.5rad), length/s for P."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table, as fk --dh takes it; then give only Q and QDOT."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
    frame: str = typer.Option("base", "--frame", help="The frame of J and of [v; ω]: base (the hand origin's velocity in base axes), tool (in hand axes, (3.120)) or spatial (§3.9's d = v − ω×p)."),
    rows: Optional[str] = typer.Option(None, "--rows", help="Show only these rows, e.g. dx,dy,δz (vx…vz, ωx…ωz also)."),
) -> None:
    """The hand's linear and angular velocity [v; ω] = J·q̇ (3.27) from the joint rates, in the base frame."""
    from robocalc.core.jacobian import jacobian_in
    from robocalc.core.joint_rates import ROW_NAMES, velocity

    frame = _common_checks(frame)
    r, qtext, rtext = _robot(robot, q, qdot, dh, convention, param)
    qv = joint_values(qtext, r)
    qd = _typed_values(rtext, r.types, note("rates.what_qdot", robot=r.name))
    J = jacobian_in(r, qv, frame)[1]
    tw = velocity(J, qd)
    keep = _rows(rows) or list(range(6))
    rev = [j.revolute for j in r.joints]
    shown = _shown(tw, TWIST_REV)
    meta = {**_meta(r, qv), "frame": frame, "qdot": _user(qd, rev), "rows": [ROW_NAMES[i] for i in keep],
            "speed": float(np.linalg.norm(tw[:3])), "angular_speed": float(_shown([np.linalg.norm(tw[3:])], [True])[0])}
    res = Result("vector", shown[keep], title=t("rates.velocity_title", robot=r.name),
                 labels=[ROW_LABELS[i] for i in keep], notes=[*_frame_notes(frame), t("rates.units_v", w=_angle_unit())],
                 meta=meta)
    if options.current.exact:
        import sympy

        Je, qe = _exact_J(r, qtext, frame), _exact_values(rtext, r.types)
        if Je is not None and qe is not None:
            tw_e = Je * sympy.Matrix(qe)
            res.exact = [e for i, e in enumerate(_exact_shown(list(tw_e), TWIST_REV)) if i in keep]
    if options.current.steps:
        res.step(t(_STEP_J[frame]), "matrix", J)
        res.step(t("rates.step_qdot_si"), "vector", qd, labels=[_dotted(n) for n in r.joint_names])
    emit(res)


# ---------------------------------------------------------------- joint rates

def cmd_joint_rates(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    q: Optional[str] = typer.Argument(None, help="Joint values q1,q2,...: degrees for R joints (unless --rad or a unit), lengths for P."),
    twist: Optional[str] = typer.Argument(None, help="[vx vy vz ωx ωy ωz]: v in length/s, ω in deg/s (rad/s with --rad); "
                                          "or only the rows kept, in the order of --rows."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table, as fk --dh takes it; then give only Q and TWIST."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
    frame: str = typer.Option("base", "--frame", help="The frame of J and of [v; ω]: base (the hand origin's velocity in base axes), tool (in hand axes, (3.120)) or spatial (§3.9's d = v − ω×p)."),
    rows: Optional[str] = typer.Option(None, "--rows", help="The rows of [v; ω] kept (3.134), e.g. dx,dy,δz, or all; default: "
                                       "all for 6 or more joints, else the rows the arm controls (reported)."),
    damped: bool = typer.Option(False, "--damped", help="Damped least squares Jᵀ(JJᵀ + λ²I)⁻¹, λ from the smallest singular value (0 away from a singularity)."),
    damping: Optional[float] = typer.Option(None, "--damping", help="Damped least squares with this λ."),
    method: str = typer.Option("jacobian", "--method", help="jacobian (J⁻¹, the default) or equations (example 3.16's "
                               "differentiated IK equations; the 6R arm simple-6r only)."),
) -> None:
    """The joint rates q̇ = J⁻¹·[v; ω] (3.119) that give the hand the twist [v; ω], in the base frame."""
    from robocalc.core.jacobian import jacobian_in
    from robocalc.core.joint_rates import ROW_NAMES, default_rows, joint_rates

    frame = _common_checks(frame)
    r, qtext, ttext = _robot(robot, q, twist, dh, convention, param)
    qv = joint_values(qtext, r)
    keep = _rows(rows)
    notes: list = _frame_notes(frame)
    T, J = jacobian_in(r, qv, frame)
    if keep is None:
        keep = list(range(6)) if r.n >= 6 else default_rows(r, frame=frame)
        if r.n < 6:
            notes.append(t("rates.default_rows", rows=", ".join(ROW_NAMES[i] for i in keep), robot=r.name))
    p = _parsing()
    count = len(p.parse_angles(p.read_input(ttext), rad=True)) if len(keep) < 6 else 6
    if count == 6:
        x = _typed_values(ttext, "PPPRRR", note("rates.what_twist"))
    elif count == len(keep):
        x = np.zeros(6)
        x[keep] = _typed_values(ttext, "".join("R" if TWIST_REV[i] else "P" for i in keep), note("rates.what_twist"))
    else:
        raise InputError(note("rates.twist_values", n=len(keep), got=count))
    rev = [j.revolute for j in r.joints]
    labels = [_dotted(n) for n in r.joint_names]
    meth = method.strip().lower()
    if meth not in ("jacobian", "equations"):
        raise InputError(note("rates.method", method=method))
    if meth == "equations":
        if frame != "base":
            raise InputError(note("rates.equations_frame"))
        if options.current.exact:
            raise InputError(note("rates.no_exact_equations"))
        _by_equations(r, qv, T, J, x, labels, rev)
        return
    if options.current.exact and (damped or damping is not None):
        raise InputError(note("rates.no_exact_damped"))
    sol = joint_rates(J, x, keep, damped=damped, damping=damping, joint_names=r.joint_names, asked_all=count == 6)
    notes.extend(sol.notes)
    notes.append(t("rates.units_q", w=_angle_unit()))
    meta = {**_meta(r, qv), "frame": frame, "twist": _user(x, TWIST_REV), "rows": [ROW_NAMES[i] for i in keep],
            "method": sol.method, "damping": sol.damping, "rank": sol.rank,
            "condition": sol.cond if math.isfinite(sol.cond) else None,
            "singular_values": sol.singular_values, "achieved": _user(sol.achieved, TWIST_REV),
            "residual": sol.residual}
    res = Result("vector", _shown(sol.qdot, rev), title=t("rates.rates_title", robot=r.name), labels=labels,
                 notes=notes, meta=meta)
    if options.current.exact:
        res.exact = _exact_rates(r, qtext, frame, ttext, keep, count, sol.method, rev)
    if options.current.steps:
        res.step(t(_STEP_J[frame]), "matrix", J)
        res.step(t("rates.step_rows", rows=", ".join(ROW_NAMES[i] for i in keep)), "matrix", sol.J)
        key = {"inverse": "rates.step_inverse", "right_pseudo": "rates.step_right", "left_pseudo": "rates.step_left",
               "damped": "rates.step_damped"}[sol.method]
        res.step(t(key), "matrix", sol.inverse)
        res.step(t("rates.step_twist_si"), "vector", x[keep], labels=[ROW_LABELS[i] for i in keep])
        res.step(t("rates.step_qdot_si"), "vector", sol.qdot, labels=labels)
        res.step(t("rates.step_achieved"), "vector", _shown(sol.achieved, TWIST_REV), labels=list(ROW_LABELS))
    emit(res)


def _exact_rates(r, qtext, frame, ttext, keep, count, method, rev):
    """q̇ exactly by the formula the numbers used: J⁻¹, Jᵀ(JJᵀ)⁻¹ or (JᵀJ)⁻¹Jᵀ of the kept rows;
    None when J or the twist is not exact-able or J keeps sin/cos of awkward angles."""
    import sympy

    Je = _exact_J(r, qtext, frame)
    types = "PPPRRR" if count == 6 else "".join("R" if TWIST_REV[i] else "P" for i in keep)
    xe = _exact_values(ttext, types)
    if Je is None or xe is None:
        return None
    x6 = list(xe) if count == 6 else [0] * 6
    if count != 6:
        for i, v in zip(keep, xe):
            x6[i] = v
    Jr = Je.extract(keep, list(range(r.n)))
    if not _algebraic(Jr):
        return None
    xr = sympy.Matrix([x6[i] for i in keep])
    if method == "inverse":
        qd = Jr.LUsolve(xr)
    elif method == "right_pseudo":
        qd = Jr.T * (Jr * Jr.T).LUsolve(xr)
    elif method == "left_pseudo":
        qd = (Jr.T * Jr).LUsolve(Jr.T * xr)
    else:
        return None
    return _exact_shown([sympy.radsimp(sympy.simplify(e)) for e in qd], rev)


def _by_equations(r, qv, T, J, x, labels, rev) -> None:
    """Example 3.16: q̇ from the differentiated IK equations of the 6R arm, checked against J⁻¹."""
    from robocalc.core.joint_rates import differential_ik_6r, frame_rate

    if r.ik_solver != "paul_6r" or r.base is not None or r.tool is not None:
        raise InputError(note("rates.equations_robot", robot=r.name))
    tab = r.numeric_table()
    dT = frame_rate(T, x)
    qd = differential_ik_6r(qv, tab[1, 2], tab[2, 2], tab[3, 2], T, dT)
    notes = []
    try:
        ref = np.linalg.solve(J, x)
        notes.append(t("rates.check_equations", d=fmt_sig(float(np.max(np.abs(qd - ref))))))
    except np.linalg.LinAlgError:
        pass
    notes.append(t("rates.units_q", w=_angle_unit()))
    meta = {**_meta(r, qv), "frame": "base", "twist": _user(x, TWIST_REV), "method": "equations", "rows": None}
    res = Result("vector", _shown(qd, rev), title=t("rates.equations_title", robot=r.name), labels=labels,
                 notes=notes, meta=meta)
    if options.current.steps:
        res.notes.insert(0, t("rates.equation_order"))
        res.step(t("rates.step_T"), "transform", T)
        res.step(t("rates.step_dT"), "matrix", dT)
        res.step(t("rates.step_qdot_si"), "vector", qd, labels=labels)
    emit(res)


def register(app: typer.Typer) -> None:
    app.command("velocity", context_settings=CTX)(cmd_velocity)
    app.command("joint-rates", context_settings=CTX)(cmd_joint_rates)
