"""``robocalc workspace ROBOT``: the reach of an arm over its joint ranges (§1.12, exercises 1.7,
1.8, 1.10).

The joints are sampled over the robot file's limits (a revolute joint without limits turns fully,
a prismatic one gets the stated default, ``--range NAME=LO:HI`` overrides), seeded random
(``--samples N --seed S``) or on a grid (``--grid``), and the tips come from one vectorised FK. The
figures: distance of the tip from the base origin and from the first joint's axis, the height along
that axis, the x/y/z extents, and for a planar arm of revolute joints without limits the exact
annulus. ``--plot FILE`` draws the tips (x–y, x–z and 3-D; '-' in the terminal).
"""

from __future__ import annotations

import math
from typing import List, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import RENDERERS, Result, emit, fmt, table_renderables, text_of
from robocalc.cli.read import read_robot
from robocalc.errors import InputError

t = i18n.t

CTX = {"ignore_unknown_options": True}

i18n.register({
    "ws.title": {"en": "workspace of {robot}: {n} {how} configurations (§1.12)",
                 "mk": "работен простор на {robot}: {n} {how} конфигурации (§1.12)"},
    "ws.random": {"en": "seeded random (seed {seed})", "mk": "случајни (seed {seed})"},
    "ws.grid": {"en": "grid", "mk": "мрежни"},
    "ws.col.what": {"en": "quantity", "mk": "величина"},
    "ws.col.min": {"en": "min", "mk": "min"},
    "ws.col.max": {"en": "max", "mk": "max"},
    "ws.origin": {"en": "distance from the base origin", "mk": "растојание од почетокот на базата"},
    "ws.axis": {"en": "distance from the axis of {joint}", "mk": "растојание од оската на {joint}"},
    "ws.height": {"en": "height along the axis of {joint}", "mk": "висина по оската на {joint}"},
    "ws.reach": {"en": "reach", "mk": "досег"},
    "ws.annulus_row": {"en": "distance from the axis of {joint}, exact (annulus)",
                       "mk": "растојание од оската на {joint}, точно (прстен)"},
    "ws.sampled": {"en": "sampled figures: a sampled min is at least, a sampled max at most the true one "
                         "(more --samples, or --grid, tighten them)",
                   "mk": "бројките се од примероците: min од примероците е барем колку вистинскиот, "
                         "max најмногу колку вистинскиот (повеќе --samples или --grid ги стеснуваат)"},
    "ws.ranges": {"en": "joint ranges sampled", "mk": "опсези на зглобовите"},
    "ws.col.joint": {"en": "joint", "mk": "зглоб"},
    "ws.col.lo": {"en": "from", "mk": "од"},
    "ws.col.hi": {"en": "to", "mk": "до"},
    "ws.col.source": {"en": "from where", "mk": "извор"},
    "ws.col.moves": {"en": "moves the tip", "mk": "го поместува врвот"},
    "ws.src.limits": {"en": "robot file limits", "mk": "граници од датотеката"},
    "ws.src.full_turn": {"en": "full turn (no limits)", "mk": "цел круг (без граници)"},
    "ws.src.default": {"en": "default (no limits)", "mk": "стандарден (без граници)"},
    "ws.src.given": {"en": "--range", "mk": "--range"},
    "ws.yes": {"en": "yes", "mk": "да"},
    "ws.no": {"en": "no", "mk": "не"},
    "ws.give_robot": {"en": "give a robot (see 'robocalc robots') or --dh 'θ d a α; ...'",
                      "mk": "задајте робот (видете 'robocalc robots') или --dh 'θ d a α; ...'"},
    "ws.no_value": {"en": "{robot} has no value for {names}: give it with --param {first}=...",
                    "mk": "{robot} нема вредност за {names}: задајте ја со --param {first}=..."},
    "ws.range_form": {"en": "--range takes NAME=LO:HI (e.g. θ2=-90:90 or q3=0:0.5), not {got!r}",
                      "mk": "--range прима ИМЕ=ОД:ДО (на пр. θ2=-90:90 или q3=0:0.5), а не {got!r}"},
    "ws.plot_written": {"en": "plot written to {path}", "mk": "графиконот е запишан во {path}"},
})

#: keys of the reach figures in their order (JSON ``value.reach``)
FIGURES = ("origin", "axis", "height", "x", "y", "z")


def _ranges(items: list[str] | None, robot) -> dict[str, tuple[float, float]]:
    """``--range θ2=-90:90`` (repeatable, or comma-separated); ``q<i>`` names the i-th joint.
    Degrees for a revolute joint unless --rad; lengths for a prismatic one."""
    from robocalc.cli.read import angle, scalar

    out: dict[str, tuple[float, float]] = {}
    for item in items or []:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part or ":" not in part.split("=", 1)[1]:
                raise InputError(t("ws.range_form", got=part))
            name, text = (s.strip() for s in part.split("=", 1))
            lo_t, hi_t = text.split(":", 1)
            if name.startswith("q") and name[1:].isdigit() and 1 <= int(name[1:]) <= robot.n:
                name = robot.joint_names[int(name[1:]) - 1]
            j = next((j for j in robot.joints if j.name == name), None)
            read = angle if (j is None or j.revolute) else scalar
            out[name] = (float(read(lo_t)), float(read(hi_t)))
    return out


def _render(r: Result) -> list:
    """People's view: the title, the reach table, the notes (after the table)."""
    out: list = [(text_of(r.title), "bold")]
    v = r.value
    cols = [t("ws.col.what"), t("ws.col.min"), t("ws.col.max")]
    rows = [[r.meta["_labels"][k], *v["reach"][k]] for k in FIGURES]
    if v["annulus"] is not None:
        rows.insert(2, [t("ws.annulus_row", joint=r.meta["_first"]), *v["annulus"]])
    out.extend(table_renderables(t("ws.reach"), cols, rows))
    return out


RENDERERS["workspace"] = _render


def _range_rows(ws) -> list[dict]:
    return [{"joint": r.name, "type": "R" if r.revolute else "P",
             "lo": math.degrees(r.lo) if (r.revolute and not options.current.rad) else r.lo,
             "hi": math.degrees(r.hi) if (r.revolute and not options.current.rad) else r.hi,
             "source": r.source, "moves_tip": r.moves_tip} for r in ws.ranges]


def cmd_workspace(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (see 'robocalc robots') or a robot .toml file."),
    samples: int = typer.Option(10_000, "--samples", metavar="N",
                                help="Configurations to sample (random), or about N on the grid."),
    seed: int = typer.Option(0, "--seed", help="Seed of the random sampling (the same seed, the same figures)."),
    grid: bool = typer.Option(False, "--grid", help="Equally spaced values on each joint that moves the tip "
                                                    "(ends included) instead of random ones."),
    range_: Optional[List[str]] = typer.Option(None, "--range", metavar="NAME=LO:HI",
                                               help="Sample a joint over this range instead (θ2=-90:90, q3=0:0.5; "
                                                    "degrees for R unless --rad); repeatable."),
    plot: Optional[str] = typer.Option(None, "--plot", metavar="FILE",
                                       help="Scatter of the tip positions into FILE.png or FILE.svg ('-': in the "
                                            "terminal); needs the plot extra: pip install 'robocalc\\[plot]'."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' as fk takes it."),
    param: Optional[List[str]] = typer.Option(None, "--param", help="Value of a symbolic length, e.g. --param l2=0.5 (repeatable)."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
) -> None:
    """The workspace of an arm (§1.12): reach figures from its joints sampled over their limits; --plot draws it."""
    from robocalc.core import workspace as W

    if robot is None and dh is None:
        raise InputError(t("ws.give_robot"))
    r = read_robot(robot, dh, convention, param)
    missing = r.missing_params()
    if missing:
        raise InputError(t("ws.no_value", robot=r.name, names=", ".join(missing), first=missing[0]))
    if samples < 1:
        from robocalc.core.notes import note

        raise InputError(note("workspace.samples", n=W.MAX_SAMPLES, got=samples))
    if plot is not None and plot != "-":
        from robocalc import plotting

        plotting._target(plot)          # a wrong suffix is reported before any sampling
    ws = W.workspace(r, samples=samples, method="grid" if grid else "random", seed=seed,
                     given=_ranges(range_, r))
    fig = ws.figures()
    first = r.joint_names[0]
    labels = {"origin": t("ws.origin"), "axis": t("ws.axis", joint=first), "height": t("ws.height", joint=first),
              "x": "x", "y": "y", "z": "z"}
    how = t("ws.grid") if grid else t("ws.random", seed=seed)
    title = t("ws.title", robot=r.name, n=ws.n, how=how)
    notes: list = list(ws.notes) + [t("ws.sampled")]
    if plot:
        from robocalc import plotting

        written = plotting.plot_workspace(plot, ws.points, title=title, planar=ws.planar, annulus=ws.annulus,
                                          centre=ws.axis_point[:2])
        if written:
            notes.append(t("ws.plot_written", path=written))
    value = {"robot": r.name, "samples": ws.n, "method": ws.method, "seed": None if grid else seed,
             "reach": {k: list(fig[k]) for k in FIGURES}, "planar": ws.planar,
             "annulus": list(ws.annulus) if ws.annulus is not None else None, "ranges": _range_rows(ws)}
    res = Result("workspace", value, title=title, notes=notes, meta={"_labels": labels, "_first": first})
    unit = "rad" if options.current.rad else "°"
    rows = [[x["joint"], (fmt(x["lo"]) + ("" if x["type"] == "P" or unit == "rad" else unit)),
             (fmt(x["hi"]) + ("" if x["type"] == "P" or unit == "rad" else unit)),
             t("ws.src." + x["source"]), t("ws.yes") if x["moves_tip"] else t("ws.no")] for x in value["ranges"]]
    res.step(t("ws.ranges"), "table",
             [dict(zip(("joint", "lo", "hi", "source", "moves"), row)) for row in rows],
             meta={"columns": ["joint", "lo", "hi", "source", "moves"],
                   "headers": {"joint": t("ws.col.joint"), "lo": t("ws.col.lo"), "hi": t("ws.col.hi"),
                               "source": t("ws.col.source"), "moves": t("ws.col.moves")}})
    emit(res)


def register(app: typer.Typer) -> None:
    app.command("workspace", context_settings=CTX)(cmd_workspace)
