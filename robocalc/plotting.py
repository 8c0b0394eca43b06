"""Plots (``--plot FILE``): matplotlib from the optional ``plot`` extra, imported only here.

Every function takes plain arrays or core results, writes FILE (.png or .svg, by its suffix) and
returns the path written; ``"-"`` draws in the terminal instead (braille dots,
:mod:`robocalc.cli.textplot`, no dependency) and returns None. Without matplotlib a one-line
error says how to install it (exit 2).

What is drawn is data first: a ``*_figure`` function builds a :class:`Figure` (panels of series,
knots, markers, shaded limits) from the computed values, and :func:`draw` (matplotlib) and the
terminal renderer draw exactly that — so a test compares the plotted samples with the computed
ones (``draw(fig)`` returns the matplotlib figure, its Axes hold the same arrays).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from robocalc.errors import InputError

INSTALL_HINT = "plotting needs matplotlib: pip install 'robocalc[plot]'"
SUFFIXES = {".png", ".svg"}


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise InputError(INSTALL_HINT) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _target(path: str) -> Path:
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise InputError(f"--plot writes .png or .svg, not {p.suffix or 'a file without a suffix'!r}")
    return p


# ---------------------------------------------------------------- what is drawn (data)

@dataclass
class Series:
    """One curve (``line``) or cloud (``scatter``); ``z`` for a 3-D panel; ``guide``: dashed."""

    label: str
    x: np.ndarray
    y: np.ndarray
    kind: str = "line"
    z: np.ndarray | None = None
    guide: bool = False


@dataclass
class Panel:
    """One Axes: its series, dashed verticals (knots), markers (via values), shaded bands (limits)."""

    xlabel: str
    ylabel: str
    series: list[Series] = field(default_factory=list)
    vlines: list[float] = field(default_factory=list)
    markers: list[tuple[float, float]] = field(default_factory=list)
    bands: list[tuple[float, float]] = field(default_factory=list)
    equal: bool = False
    projection: str = "2d"
    title: str = ""
    zlabel: str = ""


@dataclass
class Figure:
    """Panels one under the other (``rows`` × ``cols``), a title, the size in inches at ``dpi``."""

    title: str
    panels: list[Panel]
    rows: int
    cols: int = 1
    size: tuple[float, float] = (7.0, 7.0)
    dpi: int = 100
    sharex: bool = False


def _text(x: Any) -> str:
    """A title (text or a core Note) in the current language."""
    from robocalc.core.notes import Note

    if isinstance(x, Note):
        from robocalc.messages import render

        return render(x)
    return "" if x is None else str(x)


_DERIV = ("q", "q̇", "q̈")
_LIMIT_KEYS = (None, "dq", "ddq")


def _joint_label(name: str, order: int) -> str:
    if name in ("q", ""):
        return _DERIV[order]
    return name[0] + ("", "\u0307", "\u0308")[order] + name[1:]


def segment_samples(tr: Any, order: int, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """t and q⁽ᵒʳᵈᵉʳ⁾ of a trajectory, each segment sampled on its own closed interval with its
    own polynomial (so a jump at a via point is a vertical step, not smeared): ~``n`` points."""
    total = max(float(tr.t1 - tr.t0), 1e-300)
    ts, vs = [], []
    for seg in tr.segments:
        k = max(8, int(round(n * float(seg.t1 - seg.t0) / total)))
        t = np.linspace(float(seg.t0), float(seg.t1), k)
        ts.append(t)
        vs.append(np.asarray(seg.value(t, order), dtype=float))
    return np.concatenate(ts), np.concatenate(vs)


def joint_trajectory_figure(trajs: Sequence[Any], names: Sequence[str], limits: dict | None = None,
                            title: Any = "", n: int = 400) -> Figure:
    """q, q̇, q̈ of each joint against t (three stacked panels); the knots as dashed verticals,
    markers at the via values of q, ``limits`` {"dq": v_max, "ddq": a_max} shaded as ±bands
    (``"q": (lo, hi)`` too)."""
    limits = dict(limits or {})
    panels = []
    knots = sorted({float(k) for tr in trajs for k in tr.knots})
    for order in range(3):
        label = _DERIV[order] if len(trajs) != 1 else _joint_label(names[0], order)
        p = Panel("t", label, vlines=knots[1:-1])
        for name, tr in zip(names, trajs):
            t, v = segment_samples(tr, order, n)
            p.series.append(Series(name, t, v))
            if order == 0:
                p.markers.extend((float(k), float(tr.segments[min(i, len(tr.segments) - 1)].value(k)))
                                 for i, k in enumerate(tr.knots))
        key = _LIMIT_KEYS[order]
        lim = limits.get(key) if key else limits.get("q")
        if lim is not None:
            lo, hi = (lim if isinstance(lim, (tuple, list)) else (-abs(float(lim)), abs(float(lim))))
            p.bands.append((float(lo), float(hi)))
        panels.append(p)
    return Figure(_text(title), panels, rows=3, size=(7.0, 7.0), sharex=True)


def workspace_figure(points: np.ndarray, title: Any = "", planar: bool = False,
                     annulus: tuple[float, float] | None = None, centre: Sequence[float] = (0, 0),
                     max_points: int = 20_000, seed: int = 0) -> Figure:
    """The tip positions (3, S): x–y for a planar arm (with the exact annulus dashed), else x–y,
    x–z and a 3-D view; at most ``max_points`` of them (a seeded subset, the same every run)."""
    pts = np.asarray(points, dtype=float)
    if pts.shape[1] > max_points:
        keep = np.sort(np.random.default_rng(seed).choice(pts.shape[1], max_points, replace=False))
        pts = pts[:, keep]
    x, y, z = pts
    xy = Panel("x", "y", [Series("tip", x, y, "scatter")], equal=True, title="x–y")
    if planar:
        if annulus is not None:
            a = np.linspace(0, 2 * np.pi, 361)
            for r in annulus:
                if r > 0:
                    xy.series.append(Series(f"r = {r:.4g}", centre[0] + r * np.cos(a), centre[1] + r * np.sin(a),
                                            guide=True))
        return Figure(_text(title), [xy], rows=1, size=(6.0, 6.0))
    xz = Panel("x", "z", [Series("tip", x, z, "scatter")], equal=True, title="x–z")
    p3 = Panel("x", "y", [Series("tip", x, y, "scatter", z=z)], projection="3d", title="3-D", zlabel="z")
    return Figure(_text(title), [xy, xz, p3], rows=1, cols=3, size=(13.0, 4.6))


# ---------------------------------------------------------------- drawing

def draw(fig: Figure):
    """The matplotlib figure of ``fig`` (the Axes in ``.axes``, panel order; not saved)."""
    plt = _pyplot()
    mfig = plt.figure(figsize=fig.size, dpi=fig.dpi)
    first = None
    for i, p in enumerate(fig.panels, 1):
        kw: dict[str, Any] = {}
        if p.projection == "3d":
            kw["projection"] = "3d"
        elif fig.sharex and first is not None:
            kw["sharex"] = first
        ax = mfig.add_subplot(fig.rows, fig.cols, i, **kw)
        first = first or (ax if p.projection == "2d" else None)
        for s in p.series:
            if p.projection == "3d":
                ax.scatter(s.x, s.y, s.z, s=3, linewidths=0, alpha=0.7, label=s.label)
            elif s.kind == "scatter":
                ax.scatter(s.x, s.y, s=2, linewidths=0, label=s.label, rasterized=True)
            elif s.guide:
                ax.plot(s.x, s.y, "k--", linewidth=0.9, label=s.label)
            else:
                ax.plot(s.x, s.y, label=s.label)
        for x in p.vlines:
            ax.axvline(x, color="0.55", linestyle="--", linewidth=0.8)
        if p.markers:
            mx, my = zip(*p.markers)
            ax.plot(mx, my, "o", color="0.2", markersize=4, linestyle="none", label="_knots")
        for lo, hi in p.bands:
            ax.axhspan(lo, hi, color="tab:green", alpha=0.08)
            for v in (lo, hi):
                ax.axhline(v, color="tab:red", linestyle=":", linewidth=0.9)
        if not (fig.sharex and i < len(fig.panels)):
            ax.set_xlabel(p.xlabel)
        ax.set_ylabel(p.ylabel)
        if p.projection == "3d":
            ax.set_zlabel(p.zlabel)
        else:
            ax.grid(True, alpha=0.3)
            if p.equal:
                ax.set_aspect("equal", adjustable="datalim")
        if p.title:
            ax.set_title(p.title, fontsize=10)
        named = [s for s in p.series if not s.label.startswith("_")]
        if len(named) > 1 and i == 1:
            ax.legend(fontsize=8, loc="best")
    if fig.title:
        mfig.suptitle(fig.title, fontsize=10)
    mfig.tight_layout()
    return mfig


def _colour() -> bool:
    import os

    if os.environ.get("NO_COLOR"):
        return False
    if os.environ.get("FORCE_COLOR"):
        return True
    return hasattr(sys.stdout, "isatty") and sys.stdout.isatty()


def terminal_lines(fig: Figure, width: int = 60, height: int = 10, colour: bool = False) -> list[str]:
    """The figure drawn in braille characters (the 2-D panels)."""
    from robocalc.cli.textplot import render_figure

    return render_figure(fig, width=width, height=height, colour=colour)


def show(fig: Figure, path: str) -> str | None:
    """Write ``fig`` to ``path`` (.png/.svg) and return it, or draw it in the terminal for ``"-"``
    (on stdout; on stderr with --json, which keeps stdout for the JSON) and return None."""
    if path == "-":
        from robocalc.cli import options

        stream = sys.stderr if options.current.json else sys.stdout
        stream.write("\n".join(terminal_lines(fig, colour=_colour() and stream is sys.stdout)) + "\n")
        return None
    target = _target(path)
    plt = _pyplot()
    mfig = draw(fig)
    if target.parent and not target.parent.exists():
        raise InputError(f"--plot: no folder {str(target.parent)!r}")
    mfig.savefig(target)
    plt.close(mfig)
    return str(target)


def plot_joint_trajectories(path: str, trajs: Sequence[Any], names: Sequence[str], limits: dict | None = None,
                            title: Any = "", n: int = 400) -> str | None:
    """q, q̇, q̈ of each joint against t, three stacked axes (:func:`joint_trajectory_figure`)."""
    if path != "-":
        _target(path)
        _pyplot()
    return show(joint_trajectory_figure(trajs, names, limits, title, n), path)


def plot_workspace(path: str, points: np.ndarray, title: Any = "", planar: bool = False,
                   annulus: tuple[float, float] | None = None, centre: Sequence[float] = (0, 0)) -> str | None:
    """Scatter of the tip positions (:func:`workspace_figure`)."""
    if path != "-":
        _target(path)
        _pyplot()
    return show(workspace_figure(points, title, planar, annulus, centre), path)
def plot_cartesian_path(path: str, planned: Any, reached: Any, title: Any = "",
                        others: dict[str, Any] | None = None) -> str:
    """The tip's Cartesian path (FK of the joint values, markers) against the planned line or arc
    (dashed), in the plane for (N, 2) points, in 3-D for (N, 3) (§5.6, example 5.7)."""
    target = _target(path)
    plt = _pyplot()
    P = np.asarray(planned, dtype=float)
    Q = np.asarray(reached, dtype=float)
    if P.shape[1] == 2:
        fig, ax = plt.subplots(figsize=(6, 5))
        ax.plot(P[:, 0], P[:, 1], "--", color="0.5", label="planned")
        ax.plot(Q[:, 0], Q[:, 1], "o-", markersize=3, label="FK(q)")
        for label, pts in (others or {}).items():     # e.g. the joint-space cubic of table 5.2
            R = np.asarray(pts, dtype=float)
            ax.plot(R[:, 0], R[:, 1], "s-", markersize=3, label=str(label))
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_aspect("equal", adjustable="datalim")
    else:
        fig = plt.figure(figsize=(6, 5))
        ax = fig.add_subplot(projection="3d")
        ax.plot(P[:, 0], P[:, 1], P[:, 2], "--", color="0.5", label="planned")
        ax.plot(Q[:, 0], Q[:, 1], Q[:, 2], "o-", markersize=3, label="FK(q)")
        for label, pts in (others or {}).items():
            R = np.asarray(pts, dtype=float)
            ax.plot(R[:, 0], R[:, 1], R[:, 2], "s-", markersize=3, label=str(label))
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
    ax.grid(True, alpha=0.3)
    ax.legend()
    if title:
        import textwrap

        ax.set_title("\n".join(textwrap.wrap(str(title), 70)), fontsize=9)
    fig.tight_layout()
    fig.savefig(target)
    plt.close(fig)
    return str(target)
