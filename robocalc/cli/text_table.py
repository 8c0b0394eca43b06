"""A table printed as rich prints it to a file that is not a terminal, without importing rich's
console and table (a third of the start-up of ``robocalc check``, issue 9 item 3).

Only the case the checker uses is covered: a title, a header row, ``box.SIMPLE_HEAD``, padding
(0, 1), no styles shown (the output is not a terminal), text of one-cell characters. Anything
else returns False and the caller prints with rich. The layout is rich's own (rich.table
``_calculate_column_widths``, ``Text.wrap``, ``Lines.justify``), step for step; the tests
compare the two on many tables and widths (tests/cli/test_startup_table.py).
"""

from __future__ import annotations

import os
import sys

#: (header, justify "left" | "right", overflow "ellipsis" | "fold", cells given to rich as str:
#: markup, not Text)
Column = tuple


def _plain_console_width() -> int | None:
    """The width rich's Console would use for ``sys.stdout``, or None when rich would treat it as
    a terminal (styles, colours) or its rules are not the plain ones (Windows, Jupyter, not UTF-8)."""
    if sys.platform == "win32":
        return None
    import builtins

    if hasattr(builtins, "get_ipython"):
        return None
    out = sys.stdout
    if not (getattr(out, "encoding", "utf-8") or "utf-8").lower().startswith("utf"):
        return None
    env = os.environ
    tty = env.get("TTY_COMPATIBLE", "")
    if tty == "1":
        return None
    if tty != "0":
        force = env.get("FORCE_COLOR")
        if force is not None:
            if force != "":
                return None
        else:
            isatty = getattr(out, "isatty", None)
            try:
                if isatty is not None and isatty():
                    return None
            except ValueError:
                pass
    columns = env.get("COLUMNS")
    if columns is not None and columns.isdigit():
        return int(columns)
    width = None
    for fd in (0, 1, 2):
        try:
            width, _ = os.get_terminal_size(fd)
        except (AttributeError, ValueError, OSError):
            pass
        else:
            break
    return width or 80


def _simple(text: str) -> bool:
    """Every character one cell wide and not a space other than " " and "\\n" (so that cell
    lengths are lengths and rich's splits on whitespace are ours)."""
    import unicodedata

    from rich.cells import get_character_cell_size

    for c in set(text):
        if c == " " or c == "\n":
            continue
        o = ord(c)
        if not (0x21 <= o < 0x900 or 0x1D00 <= o < 0x2E00) or not c.isprintable() or c.isspace():
            return False
        if unicodedata.category(c)[0] == "M" or get_character_cell_size(c) != 1:
            return False
    return True


def _cell_len(text: str) -> int:
    """Cells of a text whose characters are one cell wide or combining marks (q̇: q + U+0307)."""
    import unicodedata

    return sum(0 if unicodedata.combining(c) else 1 for c in text)


def _token(text: str) -> bool:
    """One word of one-cell characters, each perhaps with combining marks after it (θ̇1, q̈)."""
    import unicodedata

    if not text or not _simple("".join(c for c in text if not unicodedata.combining(c))):
        return False
    return not any(c.isspace() for c in text) and not unicodedata.combining(text[0])


def _unwrapped(title: str, columns: list[Column], rows: list[list[str]], after, width: int) -> list[str] | None:
    """The table when no cell wraps (every header and cell one word, the natural widths fit):
    the layout without rich's measurement, cells counted by :func:`_cell_len`, so that the
    combining dots of q̇ and q̈ (which rich counts as zero cells) are allowed; None otherwise."""
    headers = [c[0] for c in columns]
    if after or not _simple(title) or not all(_token(x) for x in (*headers, *(c for r in rows for c in r))):
        return None
    marked = [*headers, *(r[i] for r in rows for i, c in enumerate(columns) if c[3])]
    if any("[" in x or x.count(":") > 1 for x in marked):
        return None
    n = len(columns)
    widths = [max(_cell_len(x) for x in [headers[i], *(r[i] for r in rows)]) + 2 for i in range(n)]
    table_width = sum(widths) + 2 + n - 1
    if table_width > width:
        return None

    def cell(text: str, w: int, justify: str) -> str:
        gap = " " * (w - 2 - _cell_len(text))
        return " " + (gap + text if justify == "right" else text + gap) + " "

    lines = wrap(title, table_width, "center", "fold") if title else []
    lines.append(" " * table_width)
    lines.append(" " + " ".join(cell(h, w, c[1]) for h, w, c in zip(headers, widths, columns)) + " ")
    lines.append(" " + "─".join("─" * w for w in widths) + " ")
    for r in rows:
        lines.append(" " + " ".join(cell(x, w, c[1]) for x, w, c in zip(r, widths, columns)) + " ")
    lines.append(" " * table_width)
    return lines


def _ratio_reduce(total: int, ratios: list[int], maximums: list[int], values: list[int]) -> list[int]:
    """rich._ratio.ratio_reduce (that module imports fractions for its other functions)."""
    ratios = [ratio if _max else 0 for ratio, _max in zip(ratios, maximums)]
    total_ratio = sum(ratios)
    if not total_ratio:
        return values[:]
    total_remaining = total
    result = []
    for ratio, maximum, value in zip(ratios, maximums, values):
        if ratio and total_ratio > 0:
            distributed = min(maximum, round(ratio * total_remaining / total_ratio))
            result.append(value - distributed)
            total_remaining -= distributed
            total_ratio -= ratio
        else:
            result.append(value)
    return result


def _collapse_widths(widths: list[int], max_width: int) -> list[int]:
    """rich.table.Table._collapse_widths with every column wrapable."""
    total_width = sum(widths)
    excess_width = total_width - max_width
    while total_width and excess_width > 0:
        max_column = max(widths)
        second_max_column = max(w if w != max_column else 0 for w in widths)
        column_difference = max_column - second_max_column
        ratios = [1 if w == max_column else 0 for w in widths]
        if not any(ratios) or not column_difference:
            break
        max_reduce = [min(excess_width, column_difference)] * len(widths)
        widths = _ratio_reduce(excess_width, ratios, max_reduce, widths)
        total_width = sum(widths)
        excess_width = total_width - max_width
    return widths


def _measure(text: str, max_width: int) -> tuple[int, int]:
    """Measurement.get of Padding(Text(text), (0, 1)) at ``max_width``."""
    if max_width < 1:
        return 0, 0
    if max_width - 2 < 1:
        lo, hi = max_width, max_width
    else:
        lines = text.splitlines()
        hi = max(map(len, lines)) if lines else 0
        words = text.split()
        lo = max(map(len, words)) if words else hi
        lo = min(max(0, lo), hi)                                 # normalize
        lo, hi = min(lo, max_width), min(max(lo, hi), max_width)  # with_maximum
        if hi < 1:
            lo, hi = 0, 0
        lo, hi = min(lo + 2, max_width), min(hi + 2, max_width)
    lo = min(max(0, lo), hi)
    lo, hi = min(lo, max_width), min(max(lo, hi), max_width)
    if hi < 1:
        return 0, 0
    return min(lo, hi), hi


def _measure_column(cells: list[str], max_width: int) -> tuple[int, int]:
    if max_width < 1:
        return 0, 0
    ms = [_measure(c, max_width) for c in cells]
    return min(max(m[0] for m in ms), max_width), min(max(m[1] for m in ms), max_width)


def _truncate(line: str, width: int, overflow: str, pad: bool = False) -> str:
    n = len(line)
    if n > width:
        line = (line[:width - 1] + "…") if overflow == "ellipsis" else line[:width]
    if pad and n < width:
        line += " " * (width - n)
    return line


def wrap(text: str, width: int, justify: str, overflow: str) -> list[str]:
    """Text(text).wrap(console, width, justify=..., overflow=...) as plain lines."""
    from rich._wrap import divide_line

    out: list[str] = []
    for line in text.split("\n"):
        offsets = divide_line(line, width, fold=overflow == "fold")
        bounds = [0, *offsets, len(line)]
        pieces = [line[a:b] for a, b in zip(bounds, bounds[1:])] if offsets else [line]
        new = []
        for p in pieces:
            if len(p) > width:                                    # rstrip_end
                stripped = p.rstrip()
                p = p[:len(p) - min(len(p) - len(stripped), len(p) - width)]
            if justify == "left":
                p = _truncate(p, width, overflow, pad=True)
            elif justify == "right":
                p = _truncate(p.rstrip(), width, overflow)
                p = " " * (width - len(p)) + p
            elif justify == "center":
                p = _truncate(p.rstrip(), width, overflow)
                p = " " * ((width - len(p)) // 2) + p
                p += " " * (width - len(p))
            new.append(_truncate(p, width, overflow))
        out.extend(new)
    return out


def print_table(title: str, columns: list[Column], rows: list[list[str]], after: list[str] = ()) -> bool:
    """Print the table (and then the lines ``after``, each as ``Console.print(str)``) as rich
    would to a file that is not a terminal; False (nothing printed) where that is not sure."""
    lines = table_lines(title, columns, rows, after)
    if lines is None:
        return False
    sys.stdout.write("".join(line + "\n" for line in lines))
    return True


def table_lines(title: str, columns: list[Column], rows: list[list[str]], after: list[str] = ()) -> list[str] | None:
    """The lines :func:`print_table` prints (each cut to the console's width), or None where rich
    would print otherwise (a terminal, markup, wide characters)."""
    width = _plain_console_width()
    if width is None or width < 20:
        return None
    quick = _unwrapped(title, columns, rows, after, width)
    if quick is not None:
        return quick
    headers = [c[0] for c in columns]
    if not all(_simple(s) for s in (title, *headers, *after, *(c for r in rows for c in r))):
        return None
    # text rich reads as markup (the headers, str cells, the lines after): none that markup or an
    # emoji code (:name:) would change
    marked = [*headers, *after, *(r[i] for r in rows for i, c in enumerate(columns) if c[3])]
    if any("[" in s or s.count(":") > 1 for s in marked):
        return None
    n = len(columns)
    cells = [[headers[i], *(r[i] for r in rows)] for i in range(n)]
    max_width = width - (2 + n - 1)
    widths = [_measure_column(c, max_width)[1] or 1 for c in cells]
    if sum(widths) > max_width:
        widths = _collapse_widths(widths, max_width)
        if sum(widths) > max_width:
            widths = _ratio_reduce(sum(widths) - max_width, [1] * n, widths, widths)
        widths = [_measure_column(c, w)[1] or 0 for c, w in zip(cells, widths)]
    if min(widths) < 3:
        return None
    table_width = sum(widths) + 2 + n - 1
    lines = wrap(title, table_width, "center", "fold")
    lines.append(" " * table_width)                               # the top edge (spaces)
    for index, row in enumerate(zip(*cells)):
        rendered = [wrap(text, w - 2, col[1], col[2]) for text, w, col in zip(row, widths, columns)]
        height = max(map(len, rendered))
        for i, (r, w) in enumerate(zip(rendered, widths)):
            blank = [" " * (w - 2)] * (height - len(r))
            rendered[i] = (blank + r) if index == 0 else (r + blank)   # header: bottom; cells: top
        for k in range(height):
            lines.append(" " + " ".join(f" {r[k]} " for r in rendered) + " ")
        if index == 0:
            lines.append(" " + "─".join("─" * w for w in widths) + " ")
    lines.append(" " * table_width)                               # the bottom edge
    for text in after:
        lines.extend(wrap(text, width, "default", "fold"))
    return [line[:width] for line in lines]
