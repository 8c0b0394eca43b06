"""``--plot -``: a plot drawn in the terminal with braille dots (no dependency).

A :class:`Canvas` is a grid of character cells, each holding 2 × 4 dots (Unicode braille,
U+2800–U+28FF), so a 60 × 12 cell panel has 120 × 48 dots. Lines are drawn dot to dot
(Bresenham), scatters dot by dot; every dot remembers its series, and with colour on a cell takes
the colour of the series that set most of its dots. :func:`render_figure` lays out the panels of a
:class:`robocalc.plotting.Figure` (the same data matplotlib draws) with their axis ranges, the
knots as dotted verticals and a legend.
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Sequence

#: bit of the dot (column dx, row dy) inside one braille cell
_BITS = {(0, 0): 0x01, (0, 1): 0x02, (0, 2): 0x04, (1, 0): 0x08, (1, 1): 0x10, (1, 2): 0x20,
         (0, 3): 0x40, (1, 3): 0x80}
BLANK = chr(0x2800)
#: ANSI colours of the series, in order
COLOURS = ["34", "31", "32", "35", "36", "33"]
#: series index of a guide (knots, limits): drawn dim, never wins a cell over a curve
GUIDE = -1


def braille(bits: int) -> str:
    """The braille character with these dot bits."""
    return chr(0x2800 + (bits & 0xFF))


def dots_of(ch: str) -> set[tuple[int, int]]:
    """The (dx, dy) dots of a braille character (the inverse of the cell encoding)."""
    code = ord(ch) - 0x2800
    if not 0 <= code <= 0xFF:
        return set()
    return {xy for xy, b in _BITS.items() if code & b}


def _finite_range(values: Iterable[float]) -> tuple[float, float]:
    vals = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not vals:
        return (-1.0, 1.0)
    lo, hi = min(vals), max(vals)
    if hi - lo <= 1e-12 * max(1.0, abs(lo), abs(hi)):
        pad = max(abs(lo) * 0.1, 1.0)
        return (lo - pad, hi + pad)
    return (lo, hi)


class Canvas:
    """A ``width`` × ``height`` cell grid over the data window ``xlim`` × ``ylim``."""

    def __init__(self, width: int, height: int, xlim: tuple[float, float], ylim: tuple[float, float]):
        self.width, self.height = int(width), int(height)
        self.W, self.H = 2 * self.width, 4 * self.height
        self.xlim, self.ylim = (float(xlim[0]), float(xlim[1])), (float(ylim[0]), float(ylim[1]))
        self.dots: dict[tuple[int, int], int] = {}

    # ------------------------------------------------ data -> dots
    def dot(self, x: float, y: float) -> tuple[int, int] | None:
        """The dot (column, row; row 0 at the top) of a data point, None outside the window."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return None
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        c = round((x - x0) / (x1 - x0) * (self.W - 1)) if x1 > x0 else 0
        r = round((y1 - y) / (y1 - y0) * (self.H - 1)) if y1 > y0 else self.H - 1
        if 0 <= c < self.W and 0 <= r < self.H:
            return (int(c), int(r))
        return None

    def _set(self, c: int, r: int, series: int) -> None:
        if series == GUIDE and (c, r) in self.dots:
            return
        self.dots[(c, r)] = series

    def points(self, xs: Sequence[float], ys: Sequence[float], series: int = 0) -> None:
        for x, y in zip(xs, ys):
            d = self.dot(float(x), float(y))
            if d:
                self._set(*d, series)

    def line(self, xs: Sequence[float], ys: Sequence[float], series: int = 0) -> None:
        """A polyline through the points (a NaN breaks it), each step drawn dot to dot."""
        prev = None
        for x, y in zip(xs, ys):
            d = self._clamped(float(x), float(y))
            if d is None:
                prev = None
                continue
            if prev is None:
                self._set(*d, series)
            else:
                for c, r in _bresenham(prev, d):
                    if 0 <= c < self.W and 0 <= r < self.H:
                        self._set(c, r, series)
            prev = d

    def _clamped(self, x: float, y: float) -> tuple[int, int] | None:
        """The dot of a point, clamped to the window (a line leaving it runs along the edge)."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return None
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        c = round((x - x0) / (x1 - x0) * (self.W - 1)) if x1 > x0 else 0
        r = round((y1 - y) / (y1 - y0) * (self.H - 1)) if y1 > y0 else self.H - 1
        return (min(max(int(c), 0), self.W - 1), min(max(int(r), 0), self.H - 1))

    def vline(self, x: float, every: int = 2) -> None:
        """A dotted vertical (a knot): every ``every``-th dot."""
        d = self.dot(float(x), self.ylim[0])
        if d:
            for r in range(0, self.H, every):
                self._set(d[0], r, GUIDE)

    def hline(self, y: float, every: int = 3) -> None:
        """A dotted horizontal (a limit)."""
        d = self.dot(self.xlim[0], float(y))
        if d:
            for c in range(0, self.W, every):
                self._set(c, d[1], GUIDE)

    # ------------------------------------------------ dots -> text
    def rows(self, colour: bool = False) -> list[str]:
        """The grid as lines of braille characters (ANSI-coloured by series when ``colour``)."""
        cells: dict[tuple[int, int], list[int]] = {}
        for (c, r), s in self.dots.items():
            cell = cells.setdefault((c // 2, r // 4), [0])
            cell[0] |= _BITS[(c % 2, r % 4)]
            cell.append(s)
        out = []
        for cy in range(self.height):
            line = []
            for cx in range(self.width):
                cell = cells.get((cx, cy))
                if cell is None:
                    line.append(BLANK)
                    continue
                ch = braille(cell[0])
                if colour:
                    owners = [s for s in cell[1:] if s != GUIDE]
                    code = "2" if not owners else COLOURS[max(set(owners), key=owners.count) % len(COLOURS)]
                    ch = f"\033[{code}m{ch}\033[0m"
                line.append(ch)
            out.append("".join(line))
        return out


def _bresenham(a: tuple[int, int], b: tuple[int, int]) -> list[tuple[int, int]]:
    (x0, y0), (x1, y1) = a, b
    dx, dy = abs(x1 - x0), -abs(y1 - y0)
    sx, sy = (1 if x0 < x1 else -1), (1 if y0 < y1 else -1)
    err = dx + dy
    out = []
    while True:
        out.append((x0, y0))
        if x0 == x1 and y0 == y1:
            return out
        e2 = 2 * err
        if e2 >= dy:
            err += dy
            x0 += sx
        if e2 <= dx:
            err += dx
            y0 += sy


def _num(x: float) -> str:
    from robocalc.cli.output import fmt_sig

    return fmt_sig(x, 4)


def render_panel(panel: Any, width: int = 60, height: int = 10, colour: bool = False,
                 xlim: tuple[float, float] | None = None) -> list[str]:
    """One panel (a :class:`robocalc.plotting.Panel`) as text lines: y range at the left, the
    x range under it."""
    xs = [v for s in panel.series for v in s.x]
    ys = [v for s in panel.series for v in s.y]
    for lo, hi in panel.bands:
        ys += [lo, hi]
    xr = xlim or _finite_range(xs)
    yr = _finite_range(ys)
    if panel.equal:
        # equal scales: a braille dot is about as wide as it is tall on a terminal (a cell is
        # 2 dots by 4 and about twice as tall as wide), so one data unit per dot both ways
        H = 4 * height - 1
        unit = (yr[1] - yr[0]) / H
        if (xr[1] - xr[0]) / unit < 2 * width - 1:
            # narrower than the room: shrink the panel rather than pad it with empty space
            width = max(8, int(math.ceil(((xr[1] - xr[0]) / unit + 1) / 2)))
        W = 2 * width - 1
        unit = max((xr[1] - xr[0]) / W, unit)
        cx, cy = (xr[0] + xr[1]) / 2, (yr[0] + yr[1]) / 2
        xr, yr = (cx - unit * W / 2, cx + unit * W / 2), (cy - unit * H / 2, cy + unit * H / 2)
    cv = Canvas(width, height, xr, yr)
    for x in panel.vlines:
        cv.vline(x)
    for lo, hi in panel.bands:
        cv.hline(lo)
        cv.hline(hi)
    for k, s in enumerate(panel.series):
        if s.kind == "scatter":
            cv.points(s.x, s.y, k)
        else:
            cv.line(s.x, s.y, k)
    for k, (x, y) in enumerate(panel.markers):
        cv.points([x], [y], 0)
    top, bottom = _num(yr[1]), _num(yr[0])
    lab = panel.ylabel
    w = max(len(top), len(bottom), len(lab))
    grid = cv.rows(colour)
    out = []
    for i, row in enumerate(grid):
        left = top if i == 0 else bottom if i == len(grid) - 1 else (lab if i == len(grid) // 2 else "")
        tick = "┤" if i in (0, len(grid) - 1) else "│"
        out.append(f"{left.rjust(w)} {tick}{row}")
    lo, hi = _num(xr[0]), _num(xr[1])
    out.append(" " * (w + 1) + "└" + "─" * width)
    out.append(" " * (w + 2) + lo + " " * max(1, width - len(lo) - len(hi) - len(panel.xlabel) - 1)
               + hi + " " + panel.xlabel)
    return out


def render_figure(fig: Any, width: int = 60, height: int = 10, colour: bool = False) -> list[str]:
    """Every 2-D panel of a :class:`robocalc.plotting.Figure`, one under the other, with the title
    and a legend (the series of the first panel)."""
    out = []
    if fig.title:
        out.append(str(fig.title))
    panels = [p for p in fig.panels if p.projection == "2d"]
    shared = fig.sharex and panels
    xlim = None
    if shared:
        xlim = _finite_range([v for p in panels for s in p.series for v in s.x])
    for p in panels:
        if p.title:
            out.append(p.title)
        out.extend(render_panel(p, width, height, colour, xlim))
    if panels and len(panels[0].series) > 1:
        parts = []
        for k, s in enumerate(panels[0].series):
            mark = f"\033[{COLOURS[k % len(COLOURS)]}m━━\033[0m" if colour else "━━"
            parts.append(f"{mark} {s.label}")
        out.append("   ".join(parts))
    return out
