"""``robocalc traj ...``: trajectory planning (chapter 5).

This module owns the ``traj`` group and what every trajectory command shares: the options
``--samples N``, ``--at T,…``, ``--time local|global``, ``--plot FILE``, reading joint values and
times, and the one rendering of a joint-space trajectory (the polynomials as the book writes them,
a table of samples, the extremes of q̇ and q̈ with their times, the jumps at via points).

The sub-commands live in ``traj_*.py`` modules (one family each), each with ``register(traj_app)``;
they build a :class:`robocalc.core.trajectory.Trajectory` and call :func:`emit_trajectories`.
Nothing here imports sympy: ``--exact`` coefficients are :class:`fractions.Fraction` where the
data are plain numbers.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import RENDERERS, Result, emit, fmt, table_renderables
from robocalc.errors import InputError

#: sub-command modules of ``traj``, in help order (each has ``register(traj_app)``)
SUBCOMMAND_MODULES = ["traj_poly", "traj_segments", "traj_lspb", "traj_cartesian"]
#: sub-command -> the module that registers it: a command line loads only the module of the
#: sub-command typed (building every traj command's options costs start-up); --help loads all
SUBCOMMANDS = {"linear": "traj_poly", "poly": "traj_poly", "cubic": "traj_poly", "quintic": "traj_poly",
               "via": "traj_segments", "piecewise": "traj_segments", "lspb": "traj_lspb", "sync": "traj_lspb",
               "line": "traj_cartesian", "taylor": "traj_cartesian"}

i18n.register({
    "traj.help": {"en": "Trajectory planning (chapter 5): polynomials from boundary conditions, via points, "
                        "LSPB, Cartesian lines, Taylor's algorithm.",
                  "mk": "Планирање траектории (глава 5): полиноми од гранични услови, меѓуточки, LSPB, "
                        "праволиниски траектории, Тајлоров алгоритам."},
    "traj.segment": {"en": "segment {k}: {t0} ≤ t ≤ {t1}", "mk": "сегмент {k}: {t0} ≤ t ≤ {t1}"},
    "traj.local": {"en": "τ = t − {t0} (local time)", "mk": "τ = t − {t0} (локално време)"},
    "traj.samples": {"en": "samples", "mk": "примероци"},
    "traj.max": {"en": "max |{what}| = {value} at t = {times}", "mk": "max |{what}| = {value} при t = {times}"},
    "traj.jump": {"en": "{what} jumps at t = {t}: {left} → {right}", "mk": "{what} скока при t = {t}: {left} → {right}"},
    "traj.continuous": {"en": "{what} is continuous at the via points", "mk": "{what} е непрекинато во меѓуточките"},
    "traj.plot_written": {"en": "plot written to {path}", "mk": "графиконот е запишан во {path}"},
    "traj.bad_samples": {"en": "--samples must be between 2 and {n}, not {got}",
                         "mk": "--samples мора да е меѓу 2 и {n}, а не {got}"},
    "tp.joints_differ": {"en": "{a} has {n} joint values and {b} has {m}",
                         "mk": "{a} има {n} вредности на зглобови, а {b} има {m}"},
    "traj.bad_time": {"en": "--time is local or global, not {got!r}", "mk": "--time е local или global, а не {got!r}"},
})

#: the most samples a table (or --json) prints; a plot samples finely on its own
MAX_SAMPLES = 100_000

traj_app = typer.Typer(name="traj", help=i18n.t("traj.help"), no_args_is_help=True)

# the options every trajectory command takes (declared once)
SAMPLES = typer.Option(11, "--samples", metavar="N",
                       help="Equally spaced samples in the table, both ends included.")
AT = typer.Option(None, "--at", metavar="T1,T2,…", help="Evaluate at these times instead (e.g. 2,4,6,8).")
TIME = typer.Option("local", "--time", metavar="local|global",
                    help="Write the polynomials in local time τ = t − t_i (the book's) or global t.")
PLOT = typer.Option(None, "--plot", metavar="FILE",
                    help="Draw q, q̇, q̈ against t into FILE.png or FILE.svg ('-': in the terminal); "
                         "needs the plot extra: pip install 'robocalc\\[plot]'.")


def _typed_subcommand() -> str | None:
    """The word after ``traj`` on the command line being run (shared options stand in front)."""
    from robocalc import cli

    args = cli.command_args
    if "traj" not in args:
        return None
    rest = args[args.index("traj") + 1:]
    return rest[0] if rest and not rest[0].startswith("-") else None


_registered: set[str] = set()


def load_more() -> None:
    """Register the sub-command modules the command line being run needs (all for --help or an
    unknown word), each once: ``main`` calls it again when it runs in the same process."""
    import importlib

    sub = _typed_subcommand()
    for name in [SUBCOMMANDS[sub]] if sub in SUBCOMMANDS else SUBCOMMAND_MODULES:
        if name not in _registered:
            importlib.import_module(f"robocalc.cli.{name}").register(traj_app)
            _registered.add(name)


def register(app: typer.Typer) -> None:
    load_more()
    app.add_typer(traj_app, name="traj")


# ---------------------------------------------------------------- reading

def number(text: str) -> float:
    """A value of the data (a joint value, a time), by the safe parser."""
    from robocalc.cli.read import scalar

    return float(scalar(text))


def exact_number(text: str) -> Any:
    """The value exactly: a Fraction for a plain number or ratio (``5.4``, ``-2/3``), else the
    parser's exact (sympy) form (``sqrt(3)``)."""
    from fractions import Fraction

    s = str(text).strip().replace("−", "-")
    try:
        return Fraction(s)
    except (ValueError, ZeroDivisionError):
        from robocalc.cli.read import scalar

        return scalar(s, exact=True)


def numbers(text: str) -> list[float]:
    """A list of values: ``2,4,6,8`` or ``[2 4 6 8]``."""
    from robocalc.cli.read import vector

    return [float(v) for v in vector(text)]


def values(text: str | None, exact: bool) -> list | None:
    """A list of values, ``15`` or ``15,0,30`` (Fractions with ``exact``); None for no text."""
    if text is None:
        return None
    from robocalc.cli.read import split_top

    parts = [p for p in split_top(text.strip().strip("[]"), ", ") if p.strip()]
    return [exact_number(p) if exact else number(p) for p in parts]


def joint_lists(named: dict[str, str], exact: bool) -> dict[str, list]:
    """Each named argument as a list of joint values, all of one length (a scalar is repeated)."""
    vals = {k: values(v, exact) for k, v in named.items()}
    n = max(len(v) for v in vals.values())
    for k, v in vals.items():
        if len(v) == 1 and n > 1:
            vals[k] = v * n
    first = next(iter(vals))
    for k, v in vals.items():
        if len(v) != n:
            raise InputError(i18n.t("tp.joints_differ", a=first, n=n, b=k, m=len(v)))
    return vals


def check_samples(n: int) -> int:
    if not 2 <= n <= MAX_SAMPLES:
        raise InputError(i18n.t("traj.bad_samples", n=MAX_SAMPLES, got=n))
    return n


def check_time(time: str) -> str:
    if time not in ("local", "global"):
        raise InputError(i18n.t("traj.bad_time", got=time))
    return time


# ---------------------------------------------------------------- the book's polynomials

_SUPER = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def _coef_text(c: Any, exact: bool) -> str:
    from fractions import Fraction

    if exact and isinstance(c, Fraction):
        return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"
    if exact and c is not None and not isinstance(c, (int, float)):
        return str(c)
    return fmt(c)


def polynomial_text(coeffs: Sequence[Any], var: str = "t", exact: Sequence[Any] | None = None) -> str:
    """The polynomial as the book prints it, highest power first: ``-0.72t³ + 5.4t² + 30``
    (exact coefficients ``-18/25·t³ + 27/5·t² + 30``)."""
    use = list(exact) if (exact is not None and options.current.exact) else [float(c) for c in coeffs]
    is_exact = exact is not None and options.current.exact
    terms: list[tuple[str, str]] = []
    for i in range(len(use) - 1, -1, -1):
        c = use[i]
        text = _coef_text(c, is_exact)
        if text in ("0", "-0"):
            continue
        sign = "-" if text.startswith("-") else "+"
        mag = text[1:] if sign == "-" else text
        power = "" if i == 0 else (var if i == 1 else var + str(i).translate(_SUPER))
        if power:
            if mag == "1":
                mag = ""
            elif is_exact and "/" in mag:
                mag = mag + "·"
        terms.append((sign, mag + power))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for sign, body in terms[1:]:
        out += f" {sign} {body}"
    return out


# ---------------------------------------------------------------- one rendering of a trajectory

_DERIV_LABEL = {0: "q", 1: "q̇", 2: "q̈", 3: "q⃛"}


def _label(name: str, order: int) -> str:
    """q, q̇, q̈ of a joint named ``name`` (θ1 → θ̇1)."""
    if name in ("q", ""):
        return _DERIV_LABEL[order]
    dots = {0: "", 1: "\u0307", 2: "\u0308", 3: "\u20db"}[order]
    return name[0] + dots + name[1:]


def trajectory_value(trajs: Sequence[Any], names: Sequence[str], t, samples) -> dict[str, Any]:
    """The JSON value: per joint its segments (ascending local and global coefficients), extremes
    and jumps, and the samples at times ``t`` (rows q, q̇, q̈)."""
    joints = []
    for name, tr in zip(names, trajs):
        segs = [{"t0": s.t0, "t1": s.t1, "degree": s.degree, "coeffs": list(map(float, s.coeffs)),
                 "coeffs_global": list(map(float, s.global_coeffs()))}
                | ({"exact": [str(c) for c in s.exact]} if s.exact is not None else {})
                for s in tr.segments]
        joints.append({
            "name": name, "segments": segs,
            "extremes": {"dq": [[a, b] for a, b in tr.extremes(1)], "ddq": [[a, b] for a, b in tr.extremes(2)]},
            "jumps": {o: [[a, b, c] for a, b, c in tr.jumps(k)] for k, o in ((0, "q"), (1, "dq"), (2, "ddq"))},
        })
    return {"joints": joints, "samples": {"t": list(map(float, t)),
                                          **{name: {"q": list(map(float, s[0])), "dq": list(map(float, s[1])),
                                                    "ddq": list(map(float, s[2]))}
                                             for name, s in zip(names, samples)}}}


def _render(r: Result) -> list[Any]:
    """People's view of a ``trajectory`` result (see :func:`emit_trajectories`)."""
    from robocalc.cli.output import text_of

    out: list[Any] = []
    if r.title:
        out.append((text_of(r.title), "bold"))
    trajs, names, time = r.meta["_trajs"], r.meta["_names"], r.meta["_time"]
    for name, tr in zip(names, trajs):
        many = len(tr.segments) > 1
        for k, seg in enumerate(tr.segments, 1):
            local = time == "local" and seg.t0 != 0
            var = "τ" if local else "t"
            if many or local:
                head = i18n.t("traj.segment", k=k, t0=fmt(seg.t0), t1=fmt(seg.t1))
                if local:
                    head += ", " + i18n.t("traj.local", t0=fmt(seg.t0))
                out.append((head, ""))
            if local:
                co, ex = list(seg.coeffs), seg.exact
            else:
                co = list(seg.global_coeffs())
                ex = None
                if seg.exact is not None and seg.t0 == 0:
                    ex = seg.exact
                elif seg.exact is not None:
                    from fractions import Fraction

                    from robocalc.core.trajectory import shift_coeffs

                    ex = shift_coeffs(list(seg.exact), Fraction(repr(float(seg.t0))))
            from robocalc.core.trajectory import derivative_coeffs

            for order in (0, 1, 2):
                d = derivative_coeffs(co, order)
                dx = derivative_coeffs(list(ex), order) if ex is not None else None
                out.append((f"  {_label(name, order)}({var}) = {polynomial_text(d, var, dx)}", ""))
        for order, what in ((1, _label(name, 1)), (2, _label(name, 2))):
            ext = tr.extremes(order)
            if ext and abs(ext[0][1]) > 0:      # an identically zero q̈ has no maximum to report
                times = ", ".join(fmt(t) for t, _ in ext)
                out.append((i18n.t("traj.max", what=what, value=fmt(abs(ext[0][1])), times=times), ""))
        if many:
            for order in (1, 2):
                js = tr.jumps(order)
                if js:
                    for t, a, b in js:
                        out.append((i18n.t("traj.jump", what=_label(name, order), t=fmt(t), left=fmt(a),
                                           right=fmt(b)), "yellow"))
                else:
                    out.append((i18n.t("traj.continuous", what=_label(name, order)), ""))
    rows = r.meta["_rows"]
    if rows:
        cols = ["t"] + [_label(n, o) for n in names for o in (0, 1, 2)]
        out.extend(table_renderables(i18n.t("traj.samples"), cols, rows, simple=True))
    return out


RENDERERS["trajectory"] = _render


def emit_trajectories(trajs: Sequence[Any], title: Any, *, names: Sequence[str] | None = None,
                      samples: int = 11, at: Optional[str] = None, time: str = "local",
                      plot: Optional[str] = None, notes: list[Any] | None = None,
                      steps: list[Result] | None = None, meta: dict | None = None,
                      limits: dict | None = None) -> None:
    """Print one or more joint trajectories (one per joint) the one way: the polynomials (local or
    global time), max |q̇| and |q̈| with their times, jumps at via points, the table of samples
    (``--samples N`` equally spaced, or ``--at``), and the plot with ``--plot FILE``."""
    import numpy as np

    check_time(time)
    names = list(names or (["q"] if len(trajs) == 1 else [f"q{i + 1}" for i in range(len(trajs))]))
    t0 = min(tr.t0 for tr in trajs)
    t1 = max(tr.t1 for tr in trajs)
    t = np.asarray(numbers(at), float) if at else np.linspace(t0, t1, check_samples(samples))
    samp = [np.vstack([tr.evaluate(t, k) for k in range(3)]) for tr in trajs]
    rows = [[float(ti)] + [float(s[o][j]) for s in samp for o in range(3)] for j, ti in enumerate(t)]
    notes = list(notes or [])
    if plot:
        from robocalc import plotting

        written = plotting.plot_joint_trajectories(plot, trajs, names=names, limits=limits or {},
                                                   title=title)
        if written:
            notes.append(i18n.t("traj.plot_written", path=written))
    value = trajectory_value(trajs, names, t, samp)
    m = {"time": time, **(meta or {}), "_trajs": list(trajs), "_names": names, "_time": time, "_rows": rows}
    emit(Result("trajectory", value, title=title, notes=notes, meta=m, steps=steps or []))
