"""``robocalc traj lspb|sync``: linear segments with parabolic blends (§5.5.5, example 5.6,
exercise 5.9), LSPB through via points (Craig §7.3: the book has words only) and synchronised
joint motion with a speed limit (§5.4).

Exit codes: a cruise velocity, blend time or blend acceleration outside its valid range is exit 3
(the line gives the range); valid data whose blend acceleration exceeds ``--max-acc`` is exit 4
(no such trajectory: the line gives the shortest t_f that meets the limit).
"""

from __future__ import annotations

from typing import Any, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, fmt
from robocalc.cli.trajectory import (AT, PLOT, SAMPLES, TIME, emit_trajectories, exact_number, joint_lists,
                                     number, polynomial_text, values)
from robocalc.errors import InputError

i18n.register({
    "tl.title": {"en": "LSPB (linear segment with parabolic blends, §5.5.5): t_b = {tb}, ω = {omega}, a = {acc}",
                 "mk": "LSPB (линеарен сегмент со параболични спојувања, §5.5.5): t_b = {tb}, ω = {omega}, a = {acc}"},
    "tl.title_many": {"en": "LSPB (linear segments with parabolic blends, §5.5.5), {n} joints",
                      "mk": "LSPB (линеарни сегменти со параболични спојувања, §5.5.5), {n} зглобови"},
    "tl.title_via": {"en": "LSPB through {n} via point(s), Craig's method (Introduction to Robotics §7.3; "
                           "the book describes it in words only)",
                     "mk": "LSPB низ {n} меѓуточка(и), методот на Craig (Introduction to Robotics §7.3; "
                           "книгата го опишува само со зборови)"},
    "tl.tb_omega": {"en": "{joint}: t_b = (q_i − q_f + ωt_f)/ω (5.114)", "mk": "{joint}: t_b = (q_i − q_f + ωt_f)/ω (5.114)"},
    "tl.tb_given": {"en": "{joint}: t_b given (exercise 5.9)", "mk": "{joint}: t_b е дадено (задача 5.9)"},
    "tl.tb_acc": {"en": "{joint}: t_b = t_f/2 − √(a²t_f² − 4a|q_f − q_i|)/(2a) (not in the book)",
                  "mk": "{joint}: t_b = t_f/2 − √(a²t_f² − 4a|q_f − q_i|)/(2a) (не е во книгата)"},
    "tl.omega_tb": {"en": "{joint}: ω = (q_f − q_i)/(t_f − t_b)", "mk": "{joint}: ω = (q_f − q_i)/(t_f − t_b)"},
    "tl.omega": {"en": "{joint}: ω (given)", "mk": "{joint}: ω (дадено)"},
    "tl.acc": {"en": "{joint}: blend acceleration a = ω/t_b (5.74)",
               "mk": "{joint}: забрзување на спојувањето a = ω/t_b (5.74)"},
    "tl.range": {"en": "{joint}: valid ω: {lo} < |ω| ≤ {hi}, the sign of q_f − q_i (0 < t_b ≤ t_f/2)",
                 "mk": "{joint}: дозволено ω: {lo} < |ω| ≤ {hi}, со знакот на q_f − q_i (0 < t_b ≤ t_f/2)"},
    "tl.qA": {"en": "{joint}: q_A = q(t_b) = q_i + ωt_b/2", "mk": "{joint}: q_A = q(t_b) = q_i + ωt_b/2"},
    "tl.qB": {"en": "{joint}: q_B = q(t_f − t_b) = q_f − ωt_b/2", "mk": "{joint}: q_B = q(t_f − t_b) = q_f − ωt_b/2"},
    "tl.left": {"en": "{joint}: left blend, q_i ≤ q ≤ q_A, 0 ≤ t ≤ {tb}: q = q_i + (ω/(2t_b))t² (5.75)–(5.77)",
                "mk": "{joint}: лево спојување, q_i ≤ q ≤ q_A, 0 ≤ t ≤ {tb}: q = q_i + (ω/(2t_b))t² (5.75)–(5.77)"},
    "tl.linear": {"en": "{joint}: linear segment, q_A ≤ q ≤ q_B, {tb} ≤ t ≤ {tc}: q = ωt + (q_i + q_f − ωt_f)/2 (5.113)",
                  "mk": "{joint}: линеарен сегмент, q_A ≤ q ≤ q_B, {tb} ≤ t ≤ {tc}: q = ωt + (q_i + q_f − ωt_f)/2 (5.113)"},
    "tl.right": {"en": "{joint}: right blend, q_B ≤ q ≤ q_f, {tc} ≤ t ≤ {tf}: q = q_f − (ω/(2t_b))(t_f − t)² (5.105), "
                       "q̇ = (ω/t_b)(t_f − t), q̈ = −ω/t_b (the signs of (5.106), (5.107) corrected)",
                 "mk": "{joint}: десно спојување, q_B ≤ q ≤ q_f, {tc} ≤ t ≤ {tf}: q = q_f − (ω/(2t_b))(t_f − t)² (5.105), "
                       "q̇ = (ω/t_b)(t_f − t), q̈ = −ω/t_b (знаците во (5.106), (5.107) поправени)"},
    "tl.via_needs": {"en": "--via needs the segment durations: --durations D1,…,Dn or --tf (split equally)",
                     "mk": "--via бара времиња на сегментите: --durations D1,…,Dn или --tf (поделено подеднакво)"},
    "tl.via_acc": {"en": "--via needs the blend accelerations --acc A (or A1,…,An, one per point); "
                         "--omega and --tb do not apply",
                   "mk": "--via бара забрзувања на спојувањата --acc A (или A1,…,An, по едно за точка); "
                         "--omega и --tb не важат"},
    "tl.via_one_joint": {"en": "--via plans one joint: give QI and QF as single values",
                         "mk": "--via планира еден зглоб: задајте QI и QF како по една вредност"},
    "tl.one_value": {"en": "{opt} takes one value, not {n}", "mk": "{opt} прима една вредност, а не {n}"},
    "tl.needs_tf": {"en": "--tf is needed (the motion lasts from t = 0 to t_f)",
                    "mk": "потребно е --tf (движењето трае од t = 0 до t_f)"},
    "tl.durations_tf": {"en": "give --durations or --tf, not both", "mk": "задајте --durations или --tf, не двете"},
    "tl.via_point": {"en": "point {k}: θ = {q} at T = {T}: blend time t_{k} = {tb}, θ̈_{k} = {acc}",
                     "mk": "точка {k}: θ = {q} при T = {T}: време на спојување t_{k} = {tb}, θ̈_{k} = {acc}"},
    "tl.via_segment": {"en": "segment {j}–{k}: θ̇ = {v}, linear time {t}",
                       "mk": "сегмент {j}–{k}: θ̇ = {v}, време на линеарниот дел {t}"},
    "tl.via_rules": {"en": "inner points: θ̇_jk = (θ_k − θ_j)/t_djk, θ̈_k = SGN(θ̇_kl − θ̇_jk)|θ̈_k|, t_k = (θ̇_kl − θ̇_jk)/θ̈_k; "
                           "first: t_1 = t_d12 − √(t_d12² − 2(θ_2 − θ_1)/θ̈_1), θ̇_12 = (θ_2 − θ_1)/(t_d12 − t_1/2); "
                           "last: t_n = t_d − √(t_d² + 2(θ_n − θ_n−1)/θ̈_n), θ̇ = (θ_n − θ_n−1)/(t_d − t_n/2) (Craig §7.3)",
                     "mk": "внатрешни точки: θ̇_jk = (θ_k − θ_j)/t_djk, θ̈_k = SGN(θ̇_kl − θ̇_jk)|θ̈_k|, t_k = (θ̇_kl − θ̇_jk)/θ̈_k; "
                           "прв: t_1 = t_d12 − √(t_d12² − 2(θ_2 − θ_1)/θ̈_1), θ̇_12 = (θ_2 − θ_1)/(t_d12 − t_1/2); "
                           "последен: t_n = t_d − √(t_d² + 2(θ_n − θ_n−1)/θ̈_n), θ̇ = (θ_n − θ_n−1)/(t_d − t_n/2) (Craig §7.3)"},
    "tl.via_miss": {"en": "the motion passes via point {k} ({q}) at a distance {d} (= |θ̈_k|t_k²/8): blends round "
                          "the corners, they do not go through the via points",
                    "mk": "движењето минува покрај меѓуточката {k} ({q}) на растојание {d} (= |θ̈_k|t_k²/8): "
                          "спојувањата ги заобиколуваат аглите, не минуваат низ меѓуточките"},
    "ts.title": {"en": "synchronised joint motion with |q̇| ≤ {v} (§5.4): {which}",
                 "mk": "синхронизирано движење на зглобовите со |q̇| ≤ {v} (§5.4): {which}"},
    "ts.normalised": {"en": "normalised (all joints start and stop together)",
                      "mk": "нормализирано (сите зглобови тргнуваат и запираат заедно)"},
    "ts.unnormalised": {"en": "unnormalised (every joint at the limit, each stops when it arrives)",
                        "mk": "ненормализирано (секој зглоб со максималната брзина, запира кога ќе стигне)"},
    "ts.lspb": {"en": "LSPB profiles with t_b = {tb}", "mk": "LSPB профили со t_b = {tb}"},
    "ts.no_line_tb": {"en": "normalised: T = max|Δq_i|/v_max + t_b = {T}; {items}",
                      "mk": "нормализирано: T = max|Δq_i|/v_max + t_b = {T}; {items}"},
    "ts.durations_tb": {"en": "unnormalised durations |Δq_i|/v_max + t_b", "mk": "ненормализирани времиња |Δq_i|/v_max + t_b"},
    "ts.T_tb": {"en": "T = max|Δq_i|/v_max + t_b", "mk": "T = max|Δq_i|/v_max + t_b"},
    "ts.speeds_tb": {"en": "normalised cruise velocities Δq_i/(T − t_b)", "mk": "нормализирани брзини на линеарните делови Δq_i/(T − t_b)"},
    "ts.un_line": {"en": "unnormalised: {items}", "mk": "ненормализирано: {items}"},
    "ts.un_item": {"en": "{joint} done after {t}", "mk": "{joint} завршува по {t}"},
    "ts.no_line": {"en": "normalised: T = max|Δq_i|/v_max = {T}; {items}",
                   "mk": "нормализирано: T = max|Δq_i|/v_max = {T}; {items}"},
    "ts.no_item": {"en": "{joint} at {v}", "mk": "{joint} со {v}"},
    "ts.delta": {"en": "Δq = q_f − q_0", "mk": "Δq = q_f − q_0"},
    "ts.durations": {"en": "unnormalised durations |Δq_i|/v_max", "mk": "ненормализирани времиња |Δq_i|/v_max"},
    "ts.T": {"en": "T = max|Δq_i|/v_max", "mk": "T = max|Δq_i|/v_max"},
    "ts.speeds": {"en": "normalised velocities Δq_i/T", "mk": "нормализирани брзини Δq_i/T"},
    "ts.names": {"en": "--names gives {n} names for {m} joints", "mk": "--names дава {n} имиња за {m} зглобови"},
})


def _shown(x: Any) -> str:
    """A value as people read it: a Fraction exactly with --exact, else the shared fmt."""
    from fractions import Fraction

    if options.current.exact and isinstance(x, Fraction):
        return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"
    return fmt(float(x))


def _json(x: Any) -> float:
    """A JSON number (a Fraction's exact text goes in meta.lspb.exact with --exact)."""
    return float(x)


def _steps_single(name: str, tr, exact: bool) -> list[Result]:
    from robocalc.core.lspb import book_forms

    m = tr.meta
    j = name
    steps: list[Result] = []
    lo, hi = m["omega_range"]
    steps.append(Result("formula", i18n.t("tl.range", joint=j, lo=_shown(abs(lo)), hi=_shown(abs(hi)))))
    if m["given"] == "omega":
        steps.append(Result("scalar", float(m["tb"]), title=i18n.t("tl.tb_omega", joint=j), exact=m["tb"] if exact else None))
    else:
        key = "tl.tb_given" if m["given"] == "tb" else "tl.tb_acc"
        steps.append(Result("scalar", float(m["tb"]), title=i18n.t(key, joint=j), exact=m["tb"] if exact else None))
        steps.append(Result("scalar", float(m["omega"]), title=i18n.t("tl.omega_tb", joint=j),
                            exact=m["omega"] if exact else None))
    steps.append(Result("scalar", float(m["acc"]), title=i18n.t("tl.acc", joint=j), exact=m["acc"] if exact else None))
    steps.append(Result("scalar", float(m["qA"]), title=i18n.t("tl.qA", joint=j), exact=m["qA"] if exact else None))
    steps.append(Result("scalar", float(m["qB"]), title=i18n.t("tl.qB", joint=j), exact=m["qB"] if exact else None))
    tb, tc, tf = _shown(m["tb"]), _shown(m["tf"] - m["tb"]), _shown(m["tf"])
    heads = {"left": i18n.t("tl.left", joint=j, tb=tb), "linear": i18n.t("tl.linear", joint=j, tb=tb, tc=tc),
             "right": i18n.t("tl.right", joint=j, tc=tc, tf=tf)}
    for form in book_forms(tr):
        ex = exact and m["exact"]
        lab = {"q": "q", "dq": "q̇", "ddq": "q̈"}
        value = {lab[k]: polynomial_text([float(c) for c in form[k]], "t", form[k] if ex else None)
                 for k in ("q", "dq", "ddq")}
        if form["segment"] == "right":
            # the book's own form, 60 − 5(6 − t)² and q̇ = 10(6 − t) (its (5.123) prints 10(5 − t))
            k = m["omega"] / (2 * m["tb"])
            value["q"] = f"{_shown(m['qf'])} {'-' if k > 0 else '+'} {_shown(abs(k))}({tf} - t)² = {value['q']}"
            value["q̇"] = f"{'-' if k < 0 else ''}{_shown(abs(2 * k))}({tf} - t) = {value['q̇']}"
        steps.append(Result("record", value, title=heads[form["segment"]]))
    return steps


def _meta_single(trs) -> dict:
    keys = ("tb", "omega", "acc", "qA", "qB")
    out: dict[str, Any] = {"given": trs[0].meta["given"]}
    for k in keys:
        out[k] = [_json(tr.meta[k]) for tr in trs]
    out["omega_range"] = [[_json(v) for v in tr.meta["omega_range"]] for tr in trs]
    if all(tr.meta["exact"] for tr in trs) and options.current.exact:
        out["exact"] = {k: [str(tr.meta[k]) for tr in trs] for k in keys}
    return out


def register(traj_app: typer.Typer) -> None:
    @traj_app.command("lspb")
    def lspb_cmd(
        qi: str = typer.Argument(..., metavar="QI", help="Start value(s) q_i at t = 0, e.g. 10 or 10,0."),
        qf: str = typer.Argument(..., metavar="QF", help="End value(s) q_f."),
        tf: Optional[str] = typer.Option(None, "--tf", help="End time t_f (with --via: the total, split equally "
                                                           "unless --durations)."),
        omega: Optional[str] = typer.Option(None, "--omega", metavar="W",
                                            help="Cruise velocity ω of the linear segment (5.114), per joint or one."),
        tb: Optional[str] = typer.Option(None, "--tb", metavar="TB", help="Blend time t_b (exercise 5.9)."),
        acc: Optional[str] = typer.Option(None, "--acc", metavar="A",
                                          help="Blend acceleration |q̈| (not in the book); with --via one value or "
                                               "one per point."),
        max_acc: Optional[str] = typer.Option(None, "--max-acc", metavar="A",
                                              help="Acceleration limit: exit 4 when a blend exceeds it."),
        via: Optional[str] = typer.Option(None, "--via", metavar="Q1,Q2,…",
                                          help="Via points between QI and QF (one joint): Craig's LSPB with via "
                                               "points (§7.3), blends centred on them."),
        durations: Optional[str] = typer.Option(None, "--durations", metavar="D1,D2,…",
                                                help="With --via: the duration of each segment (one more than "
                                                     "the via points)."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """LSPB from rest to rest (§5.5.5, example 5.6; exercise 5.9), or through via points (--via)."""
        from robocalc.core import lspb as L

        exact = options.current.exact
        lim = values(max_acc, exact)
        if lim is not None and len(lim) != 1:
            raise InputError(i18n.t("tl.one_value", opt="--max-acc", n=len(lim)))
        limit = lim[0] if lim else None
        if via is not None:
            _via(qi, qf, tf, omega, tb, acc, limit, via, durations, exact, samples, at, time, plot)
            return
        if tf is None:
            raise InputError(i18n.t("tl.needs_tf"))
        named = {"QI": qi, "QF": qf}
        for k, v in (("--omega", omega), ("--tb", tb), ("--acc", acc)):
            if v is not None:
                named[k] = v
        vals = joint_lists(named, exact)
        TF = exact_number(tf) if exact else number(tf)
        n = len(vals["QI"])
        trs = []
        for i in range(n):
            kw = {k.lstrip("-"): vals[k][i] for k in ("--omega", "--tb", "--acc") if k in vals}
            trs.append(L.lspb(vals["QI"][i], vals["QF"][i], TF, max_acc=limit, exact=exact, **kw))
        names = ["q"] if n == 1 else [f"q{i + 1}" for i in range(n)]
        if n == 1:
            m = trs[0].meta
            title = i18n.t("tl.title", tb=_shown(m["tb"]), omega=_shown(m["omega"]), acc=_shown(m["acc"]))
        else:
            title = i18n.t("tl.title_many", n=n)
        notes = [x for tr in trs for x in tr.meta["notes"]]
        steps = [s for name, tr in zip(names, trs) for s in _steps_single(name, tr, exact)]
        emit_trajectories(trs, title, names=names, samples=samples, at=at, time=time, plot=plot, notes=notes,
                          steps=steps, meta={"lspb": _meta_single(trs)},
                          limits={"ddq": float(limit)} if limit is not None else None)

    @traj_app.command("sync")
    def sync_cmd(
        q0: str = typer.Argument(..., metavar="Q0", help="Start values, one per joint, e.g. 40,-30."),
        qf: str = typer.Argument(..., metavar="QF", help="Goal values, e.g. 60,20."),
        vmax: str = typer.Option(..., "--vmax", metavar="V", help="The joints' speed limit |q̇| ≤ V."),
        unnormalised: bool = typer.Option(False, "--unnormalised",
                                          help="Tabulate the unnormalised motion (each joint at V) instead of the "
                                               "normalised one; both timings are always shown."),
        names: Optional[str] = typer.Option(None, "--names", metavar="N1,N2,…",
                                            help="Names of the joints, e.g. α,β (default q1, q2, …)."),
        tb: Optional[str] = typer.Option(None, "--tb", metavar="TB",
                                         help="LSPB profiles with this blend time instead of linear ones "
                                              "(§5.5.5): each joint cruises at most at V."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Synchronised joint motion with a speed limit (§5.4): unnormalised and normalised timings."""
        from robocalc.core.joint_sync import synchronise

        exact = options.current.exact
        a, b, v = values(q0, exact), values(qf, exact), values(vmax, exact)
        if len(v) != 1:
            raise InputError(i18n.t("tl.one_value", opt="--vmax", n=len(v)))
        blend = values(tb, exact)
        if blend is not None and len(blend) != 1:
            raise InputError(i18n.t("tl.one_value", opt="--tb", n=len(blend)))
        s = synchronise(a, b, v[0], exact=exact, tb=blend[0] if blend else None)
        n = len(a)
        labels = [x.strip() for x in names.split(",")] if names else [f"q{i + 1}" for i in range(n)]
        if len(labels) != n:
            raise InputError(i18n.t("ts.names", n=len(labels), m=n))
        un = i18n.t("ts.un_line", items=", ".join(i18n.t("ts.un_item", joint=j, t=_shown(t))
                                                 for j, t in zip(labels, s.durations)))
        no = i18n.t("ts.no_line_tb" if blend else "ts.no_line", T=_shown(s.T), items=", ".join(i18n.t("ts.no_item", joint=j, v=_shown(abs(x)))
                                                               for j, x in zip(labels, s.speeds)))
        steps = [Result("vector", [float(d) for d in s.deltas], title=i18n.t("ts.delta"), labels=labels),
                 Result("vector", [float(d) for d in s.durations],
                        title=i18n.t("ts.durations_tb" if blend else "ts.durations"), labels=labels),
                 Result("scalar", float(s.T), title=i18n.t("ts.T_tb" if blend else "ts.T")),
                 Result("vector", [float(d) for d in s.speeds], title=i18n.t("ts.speeds_tb" if blend else "ts.speeds"),
                        labels=labels)]
        meta = {"sync": {"names": labels, "deltas": [float(d) for d in s.deltas],
                         "unnormalised": {"durations": [float(d) for d in s.durations]},
                         "normalised": {"T": float(s.T), "speeds": [float(d) for d in s.speeds]},
                         "shown": "unnormalised" if unnormalised else "normalised",
                         "profile": "lspb" if blend else "linear"} | ({"tb": float(blend[0])} if blend else {})}
        which = i18n.t("ts.unnormalised" if unnormalised else "ts.normalised")
        if blend:
            which += ", " + i18n.t("ts.lspb", tb=_shown(blend[0]))
        emit_trajectories(s.unnormalised if unnormalised else s.normalised,
                          i18n.t("ts.title", v=_shown(v[0]), which=which), names=labels, samples=samples, at=at,
                          time=time, plot=plot, notes=[un, no], steps=steps, meta=meta)


def _via(qi, qf, tf, omega, tb, acc, limit, via, durations, exact, samples, at, time, plot) -> None:
    from robocalc.core import lspb as L

    if omega is not None or tb is not None or acc is None:
        raise InputError(i18n.t("tl.via_acc"))
    a, b, inner = values(qi, exact), values(qf, exact), values(via, exact)
    if len(a) != 1 or len(b) != 1:
        raise InputError(i18n.t("tl.via_one_joint"))
    points = a + inner + b
    if durations is not None and tf is not None:
        raise InputError(i18n.t("tl.durations_tf"))
    if durations is not None:
        td = values(durations, exact)
    elif tf is not None:
        total = exact_number(tf) if exact else number(tf)
        td = [total / (len(points) - 1)] * (len(points) - 1)
    else:
        raise InputError(i18n.t("tl.via_needs"))
    accs = values(acc, exact)
    tr = L.lspb_via(points, td, accs, max_acc=limit, exact=exact)
    m = tr.meta
    steps = [Result("formula", i18n.t("tl.via_rules"))]
    for k in range(len(points)):
        steps.append(Result("formula", i18n.t("tl.via_point", k=k + 1, q=_shown(points[k]),
                                                        T=_shown(m["via_times"][k]), tb=_shown(m["blend_times"][k]),
                                                        acc=_shown(m["accelerations"][k]))))
    for j in range(len(points) - 1):
        steps.append(Result("formula", i18n.t("tl.via_segment", j=j + 1, k=j + 2,
                                                        v=_shown(m["velocities"][j]), t=_shown(m["linear_times"][j]))))
    notes = list(m["notes"]) + [i18n.t("tl.via_miss", k=k + 2, q=_shown(points[k + 1]), d=_shown(d))
                                for k, d in enumerate(m["via_miss"]) if d != 0]
    meta = {"lspb_via": {k: [_json(x) for x in m[k]] for k in
                         ("points", "durations", "accelerations", "blend_times", "velocities", "linear_times",
                          "via_times", "via_miss")}}
    emit_trajectories([tr], i18n.t("tl.title_via", n=len(inner)), samples=samples, at=at, time=time, plot=plot,
                      notes=notes, steps=steps, meta=meta,
                      limits={"ddq": float(limit)} if limit is not None else None)
