"""What a command returns (:class:`Result`) and how it is shown: rich for people, JSON for scripts.

JSON shape (stable; every command)::

    {"kind": "...", "title": "...", "value": ..., "unit": "deg"?, "labels": [...]?,
     "notes": [...], "meta": {...}, "exact": ...?, "steps": [<result>, ...]?}

* ``kind`` names the value: ``matrix``, ``transform`` (4x4 homogeneous), ``rotation`` (3x3),
  ``vector``, ``point``, ``scalar``, ``angle``, ``angles``, ``quaternion``, ``axis_angle``,
  ``solutions`` (value = list of results, each with a ``title`` label), ``record`` (value =
  object of named results), ``table`` (value = list of row objects), ``text``.
* Angles (``angle``, ``angles``, the angle of ``axis_angle``) are in degrees, ``unit`` says so;
  with ``--rad`` they are radians.
* ``exact`` (with ``--exact``) holds the exact value as text (``sqrt(3)/2``) in the same shape.
* Numbers carry full double precision unless ``--precision`` is given.

Any command that reads a value of some kind accepts this JSON (its ``value``) as input.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from robocalc import i18n
from robocalc.cli import options
from robocalc.errors import LimitError

ANGLE_KINDS = {"angle", "angles"}


class Result:
    """What a command returns (a plain class, not a dataclass: start-up, issue 9 item 3)."""

    __slots__ = ("kind", "value", "title", "labels", "notes", "meta", "steps", "exact")

    def __init__(self, kind: str, value: Any, title: Any = "", labels: list[str] | None = None,
                 notes: list[Any] | None = None, meta: dict[str, Any] | None = None,
                 steps: list["Result"] | None = None, exact: Any = None):
        self.kind = kind
        self.value = value
        self.title = title                  # text, or a core Note (rendered when shown)
        self.labels = labels
        self.notes = [] if notes is None else notes      # text or core Notes
        self.meta = {} if meta is None else meta
        self.steps = [] if steps is None else steps
        self.exact = exact    # sympy object of the same shape, shown with --exact

    def __repr__(self) -> str:
        return f"Result({self.kind!r}, {self.value!r}, title={self.title!r})"

    def with_title(self, title: Any) -> "Result":
        """A copy with another title."""
        return Result(self.kind, self.value, title, self.labels, self.notes, self.meta, self.steps,
                      self.exact)

    def step(self, title: str, kind: str, value: Any, **kw: Any) -> "Result":
        """Append an intermediate result (shown with ``--steps``) and return it."""
        r = Result(kind, value, title=title, **kw)
        self.steps.append(r)
        return r


# ---------------------------------------------------------------- JSON

def _num(x: float, digits: int | None) -> float | None:
    x = float(x)
    if math.isnan(x) or math.isinf(x):
        return None
    if digits is not None:
        x = round(x, digits)
    return 0.0 if x == 0 else x


def _plain(value: Any, digits: int | None, angle_scale: float | None = None) -> Any:
    import numpy as np

    if isinstance(value, Result):
        return to_json_obj(value)
    if isinstance(value, dict):
        return {k: _plain(v, digits, angle_scale) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v, digits, angle_scale) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist(), digits, angle_scale)
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)) and angle_scale is None:
        return int(value)
    if isinstance(value, (float, int, np.floating, np.integer)):
        v = float(value) * (angle_scale or 1.0)
        return _num(v, digits)
    if isinstance(value, complex):
        return {"re": _num(value.real, digits), "im": _num(value.imag, digits)}
    if value is None or isinstance(value, str):
        return value
    return str(value)


def _angle_scale() -> float:
    return 1.0 if options.current.rad else 180.0 / math.pi


def _text(x: Any) -> Any:
    """A title or note as shown: a core Note in the current language, text as it is."""
    from robocalc.core.notes import Note

    if isinstance(x, Note):
        from robocalc.messages import render

        return render(x)
    return x


def to_json_obj(r: Result) -> dict[str, Any]:
    opts = options.current
    digits = opts.precision if opts.precision_given else None
    scale = _angle_scale() if r.kind in ANGLE_KINDS else None
    value = r.value
    if r.kind == "axis_angle":
        k, theta = value
        value = {"axis": _plain(k, digits), "angle": _plain(float(theta), digits, _angle_scale())}
    obj: dict[str, Any] = {"kind": r.kind, "title": _text(r.title), "value": _plain(value, digits, scale)}
    if r.kind in ANGLE_KINDS or r.kind == "axis_angle":
        obj["unit"] = "rad" if opts.rad else "deg"
    if r.labels:
        obj["labels"] = list(r.labels)
    obj["notes"] = [_text(n) for n in r.notes]
    # keys with a leading underscore are for the renderer (objects), not for scripts
    obj["meta"] = _plain({k: v for k, v in r.meta.items() if not k.startswith("_")}, digits)
    if opts.exact and r.exact is not None:
        obj["exact"] = _exact_text(r.exact)
    if opts.steps and r.steps:
        obj["steps"] = [to_json_obj(s) for s in r.steps]
    return obj


def _exact_text(value: Any) -> Any:
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        return _exact_text(value.tolist())
    if isinstance(value, (list, tuple)):
        return [_exact_text(v) for v in value]
    return str(value)


# ---------------------------------------------------------------- people

# ---------------------------------------------------------------- numbers: the one formatter family

def fmt(x: Any, precision: int | None = None) -> str:
    """A number as people read it: fixed precision, no ``-0``, trailing zeros kept short."""
    import numpy as np

    p = options.current.precision if precision is None else precision
    if isinstance(x, str):
        return x          # a name (l2, θ1) where a number may stand
    if isinstance(x, (complex, np.complexfloating)):
        return f"{fmt(x.real, p)}{'+' if x.imag >= 0 else '-'}{fmt(abs(x.imag), p)}j"
    if isinstance(x, (bool, np.bool_)):
        return str(bool(x))
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "∞" if v > 0 else "-∞"
    # scientific notation for the huge, and for the tiny that fixed digits would show as 0
    # (with --precision 0 a fraction is meant to round: 0.4 -> 0)
    if v != 0 and (abs(v) >= 10 ** 9 or (p > 0 and abs(v) < 10 ** (-p))):
        if abs(v) < 10 ** (-p) and abs(v) < 1e-12:
            return "0"
        return f"{v:.{p}g}" if abs(v) >= 10 ** 9 else f"{v:.{max(p - 1, 1)}e}"
    s = f"{v:.{p}f}"
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def fmt_angle(theta: float, rad: bool | None = None) -> str:
    """An angle (radians inside) as shown: ``30°``, or the radians with ``--rad``; ``rad=False``
    always degrees (a D-H table, which robot files write in degrees). A name passes through."""
    if isinstance(theta, str):
        return theta
    if options.current.rad if rad is None else rad:
        return fmt(theta)
    return fmt(math.degrees(theta)) + "°"


def angle_value(theta: float) -> float:
    """An angle (radians inside) as a number in the shown unit: degrees, or radians with --rad."""
    return theta if options.current.rad else math.degrees(theta)


def fmt_vec(v: Any) -> str:
    """The entries of a vector, comma-separated: ``1, 0.5, -2`` (put inside [...] by the caller)."""
    import numpy as np

    return ", ".join(fmt(x) for x in np.asarray(v, dtype=float).ravel())


def fmt_joint(v: float, revolute: bool) -> str:
    """A joint value: an angle for a revolute joint, a length for a prismatic one."""
    return fmt_angle(v) if revolute else fmt(v)


def fmt_sig(x: float, digits: int = 2, style: str = "g") -> str:
    """A diagnostic number (a residual, a tolerance, a norm) to ``digits`` significant digits:
    ``style`` g (``0.0031``) or e (``1e-15``), whatever --precision says."""
    return f"{float(x):.{digits}{style}}"


def _exact_entry(v: Any) -> str:
    """One-line exact text as the book writes it: √3/2, π/6, 2·√2 (sympy's str, prettified)."""
    import re

    s = str(v)
    s = re.sub(r"sqrt\((\d+)\)", r"√\1", s)
    s = s.replace("sqrt(", "√(").replace("**", "^").replace("*", "·")
    return re.sub(r"\bpi\b", "π", s)


def _matrix_rows(m: Any, exact: Any = None) -> list[list[str]]:
    import numpy as np

    if exact is not None and options.current.exact:
        return [[_exact_entry(e) for e in row] for row in exact.tolist()]
    arr = np.asarray(m, dtype=object)
    if arr.ndim == 1:
        arr = arr.reshape(-1, 1)
    return [[fmt(e) if not isinstance(e, str) else e for e in row] for row in arr.tolist()]


def matrix_lines(rows: list[list[str]]) -> list[str]:
    """A matrix drawn with brackets, columns right-aligned (as in the book's printed matrices)."""
    if not rows or not rows[0]:
        return ["[ ]"]
    cols = [_align_decimals([r[j] for r in rows]) for j in range(len(rows[0]))]
    body = ["│ " + "  ".join(col[i] for col in cols) + " │" for i in range(len(rows))]
    inner = len(body[0]) - 2
    return ["┌" + " " * inner + "┐", *body, "└" + " " * inner + "┘"]


def _align_decimals(column: list[str]) -> list[str]:
    """Pad a column of numbers so that the decimal points line up."""
    import re

    num = re.compile(r"^-?\d+(\.\d+)?$")
    if not all(num.match(e) for e in column):
        w = max(len(e) for e in column)
        return [e.rjust(w) for e in column]
    heads = [e.split(".")[0] for e in column]
    tails = [e.split(".")[1] if "." in e else "" for e in column]
    hw, tw = max(map(len, heads)), max(map(len, tails))
    return [h.rjust(hw) + (("." + t).ljust(tw + 1) if t else " " * (tw + 1 if tw else 0))
            for h, t in zip(heads, tails)]


# Renderables are plain (text, style) lines, except tables: rich is imported only for those.
_Line = tuple  # (text, style)

#: kind -> renderer (Result -> renderables) for a kind that its command module draws itself
#: (``trajectory``: robocalc/cli/trajectory.py); the JSON of such a result is still to_json_obj's
RENDERERS: dict[str, Any] = {}


def text_of(x: Any) -> Any:
    """A title or note as shown (a core Note rendered in the current language)."""
    return _text(x)


def table_renderables(title: str, columns: list[str], rows: list[list[Any]], simple: bool = False) -> list[Any]:
    """A table (numbers through fmt, right-aligned) as renderables: the one table of
    ``kind == "table"``; ``simple``: a rule under the header only (rich's SIMPLE_HEAD), which goes
    to a file or pipe without importing rich (text_table: the start-up of a numeric command)."""
    if not simple:
        return _renderables(Result("table", [dict(zip(columns, row)) for row in rows], title=title,
                                   meta={"columns": columns}))
    cells = [[v if isinstance(v, str) else fmt(v) for v in row] for row in rows]
    from robocalc.cli.text_table import table_lines

    lines = table_lines(title, [(c, "right", "ellipsis", True) for c in columns], cells)
    if lines is not None:
        return [(line, "") for line in lines]
    from rich import box
    from rich.table import Table

    tbl = Table(title=title or None, box=box.SIMPLE_HEAD)
    for c in columns:
        tbl.add_column(str(c), justify="right")
    for row in cells:
        tbl.add_row(*row)
    return [tbl]


def _renderables(r: Result, depth: int = 0) -> list[Any]:
    import numpy as np

    out: list[Any] = []
    title = _text(r.title)
    if r.kind in RENDERERS:
        out.extend(RENDERERS[r.kind](r))
    elif r.kind in ("matrix", "transform", "rotation"):
        if title:
            out.append((title, "bold"))
        out.extend((line, "") for line in matrix_lines(_matrix_rows(r.value, r.exact)))
    elif r.kind in ("vector", "point", "quaternion"):
        if options.current.exact and r.exact is not None:
            parts = [_exact_entry(e) for e in list(r.exact)]
        else:
            parts = [fmt(v) for v in np.asarray(r.value, dtype=float).ravel()]
        if r.labels:
            body = ", ".join(f"{lab} = {p}" for lab, p in zip(r.labels, parts))
        else:
            body = "[" + ", ".join(parts) + "]"
        out.append((f"{title}: {body}" if title else body, ""))
    elif r.kind in ANGLE_KINDS:
        vals = np.atleast_1d(np.asarray(r.value, dtype=float))
        labels = r.labels or [f"θ{i + 1}" for i in range(len(vals))]
        texts = [fmt_angle(v) for v in vals]
        if options.current.exact and r.exact is not None:
            # the exact angle (a radian expression: π/6, atan(2)) after the number, unless it is 0
            ex = list(r.exact) if isinstance(r.exact, (list, tuple)) else [r.exact]
            texts = [f"{tx} ({_exact_entry(e)})" if str(e) != "0" else tx for tx, e in zip(texts, ex)]
        body = ", ".join(f"{lab} = {tx}" for lab, tx in zip(labels, texts))
        single = len(vals) == 1 and r.labels and r.labels[0] == title
        out.append((f"{title}: {body}" if title and not single else body, ""))
    elif r.kind == "axis_angle":
        k, theta = r.value
        if options.current.exact and r.exact is not None:
            import re

            kx, tx = [_exact_entry(e) for e in r.exact[0]], _exact_entry(r.exact[1])
            plain = re.fullmatch(r"-?\d+(/\d+)?", tx)
            tt = (tx + ("" if options.current.rad else "°")) if plain else f"{fmt_angle(theta)} ({tx})"
            body = "k = [" + ", ".join(kx) + f"], θ = {tt}"
        else:
            body = "k = [" + ", ".join(fmt(v) for v in np.asarray(k, float)) + f"], θ = {fmt_angle(theta)}"
        out.append((f"{title}: {body}" if title else body, ""))
    elif r.kind == "scalar":
        body = _exact_entry(r.exact) if (options.current.exact and r.exact is not None) else fmt(r.value)
        out.append((f"{title}: {body}" if title else body, ""))
    elif r.kind == "solutions":
        head = title or i18n.t("solutions")
        n = len(r.value)
        count = i18n.t("n_solutions_1") if n == 1 else i18n.t("n_solutions", n=n)
        out.append((f"{head} — {count}", "bold"))
        for i, sol in enumerate(r.value, 1):
            label = _text(sol.title) or f"{i18n.t('solution')} {i}"
            sub = sol.with_title(f"[{i}] {label}")
            out.extend(_renderables(sub, depth + 1))
    elif r.kind == "record":
        inline = [_inline(name, sub) for name, sub in r.value.items()]
        if all(inline) and sum(map(len, inline)) <= 100 \
                and not any(isinstance(v, str) for v in r.value.values()):
            # a handful of numbers (a branch of coordinates, say) reads best on one line
            body = ", ".join(inline)
            out.append((f"{title}: {body}" if title else body, ""))
            for note in r.notes:
                out.append((f"  {i18n.t('note')}: {_text(note)}", "yellow"))
            return out
        if title:
            out.append((title, "bold"))
        for (name, sub), line in zip(r.value.items(), inline):
            if line:
                out.append((line, ""))
            elif isinstance(sub, Result):
                if not sub.title:
                    sub = sub.with_title(name)
                out.extend(_renderables(sub, depth + 1))
            else:
                out.append((f"{name}: {sub if isinstance(sub, str) else fmt(sub)}", ""))
    elif r.kind == "table":
        from rich.table import Table

        rows = r.value
        tbl = Table(title=title or None)
        cols = list(r.meta.get("columns") or (rows[0].keys() if rows else []))
        headers = r.meta.get("headers") or {}   # display names (translated); the keys stay stable
        for c in cols:
            tbl.add_column(str(headers.get(c, c)))
        for row in rows:
            tbl.add_row(*[v if isinstance(v, str) else fmt(v) for v in (row.get(c, "") for c in cols)])
        out.append(tbl)
    else:
        out.append((f"{title}: {r.value}" if title else str(r.value), ""))
    for note in r.notes:
        out.append((f"  {i18n.t('note')}: {_text(note)}", "yellow"))
    return out


def _inline(name: str, sub: Any) -> str | None:
    """``name = value`` for a single number or angle, else None (it needs lines of its own)."""
    import numpy as np

    if not isinstance(sub, Result):
        # text is a label's content ("name: text"); a bare number is a value
        return f"{name}: {sub}" if isinstance(sub, str) else f"{name} = {fmt(sub)}"
    if sub.steps or sub.notes or np.ndim(sub.value) > (1 if sub.kind in ANGLE_KINDS else 0):
        return None
    if sub.kind in ANGLE_KINDS and np.size(sub.value) == 1:
        if options.current.exact and sub.exact is not None:
            return None   # the angle renderer shows the exact form after the number
        return f"{sub.labels[0] if sub.labels else (_text(sub.title) or name)} = {fmt_angle(float(np.ravel(sub.value)[0]))}"
    if sub.kind == "scalar":
        val = _exact_entry(sub.exact) if (options.current.exact and sub.exact is not None) else fmt(sub.value)
        return f"{_text(sub.title) or name} = {val}"
    return None


def _rule(label: str) -> _Line:
    return (f"── {label} " + "─" * max(0, 60 - len(label)), "dim")


def render(r: Result) -> list[Any]:
    """What to print for ``r``: its steps first (with ``--steps``), then the result."""
    out: list[Any] = []
    if options.current.steps and r.steps:
        out.append(_rule(i18n.t("steps")))
        for s in r.steps:
            out.extend(_renderables(s))
        out.append(_rule(i18n.t("result")))
    out.extend(_renderables(r))
    return out


_ANSI = {"bold": "1", "yellow": "33", "dim": "2", "": ""}


def _colour() -> bool:
    import os

    if os.environ.get("NO_COLOR"):
        return False
    if os.environ.get("FORCE_COLOR"):
        return True
    return hasattr(sys.stdout, "isatty") and sys.stdout.isatty()


def _numbers(x: Any):
    """Every number in a result's value and steps (arrays, lists, records, solutions, axis-angle pairs)."""
    import numpy as np

    if isinstance(x, Result):
        yield from _numbers(x.value)
        for st in x.steps:
            yield from _numbers(st)
    elif isinstance(x, dict):
        for v in x.values():
            yield from _numbers(v)
    elif isinstance(x, (list, tuple)):
        for v in x:
            yield from _numbers(v)
    elif isinstance(x, (np.ndarray, float, int, np.floating, np.integer)) and not isinstance(x, (bool, np.bool_)):
        a = np.asarray(x)
        if a.dtype.kind in "fiuc":
            yield from a.ravel()


def check_finite(r: Result) -> None:
    """A result that overflowed (∞ or nan from an input such as 1e308) is an error (exit 6),
    not numbers printed as ∞ or nan."""
    import numpy as np

    if not all(np.isfinite(v) for v in _numbers(r)):
        from robocalc.core.notes import note

        raise LimitError(note("limit.overflow"))


def emit(r: Result) -> None:
    """Print ``r`` to stdout: JSON with ``--json``, text (rich only for tables) otherwise.

    The one way a command prints its result; an overflowed result is refused (exit 6) first."""
    check_finite(r)
    if options.current.json:
        import json         # here, not at the top: a command without --json does not load it (issue 9 item 3)

        sys.stdout.write(json.dumps(to_json_obj(r), ensure_ascii=False) + "\n")
        return
    items = render(r)
    if all(isinstance(it, tuple) for it in items):
        colour = _colour()
        for text, style in items:
            code = _ANSI.get(style, "") if colour else ""
            sys.stdout.write(f"\x1b[{code}m{text}\x1b[0m\n" if code else text + "\n")
        return
    from rich.text import Text

    con = console()
    for it in items:
        if isinstance(it, tuple):
            con.print(Text(it[0], style=it[1] or ""))
        else:
            con.print(it)


_console = None


def console():
    global _console
    from rich.console import Console

    if _console is None or _console.file is not sys.stdout:
        _console = Console(file=sys.stdout, highlight=False, soft_wrap=False)
    return _console


# notes that only wrap another one (its position, a hint, the --help pointer): the JSON error's
# "code" is the note they wrap, which says what went wrong
_WRAPPERS = {"parse.at_column", "parse.at_line_column", "parse.hinted", "cli.see_help"}


def error_code(message) -> str | None:
    """The catalogue code of an error (a Note), past the notes that only wrap it; None for text."""
    from robocalc.core.notes import Note

    while isinstance(message, Note) and message.code in _WRAPPERS and isinstance(message.fields.get("what"), Note):
        message = message.fields["what"]
    return message.code if isinstance(message, Note) else None


def error_json(message, exit_code: int, column: int | None = None, line: int | None = None) -> dict[str, Any]:
    """The JSON error object: ``{"error": text, "code": note code or null, "exit": n,
    "column"?: c, "line"?: l}`` (text in the current language)."""
    from robocalc.messages import render

    obj: dict[str, Any] = {"error": render(message), "code": error_code(message), "exit": int(exit_code)}
    if column is not None:
        obj["column"] = int(column)
        if line is not None and line != 1:
            obj["line"] = int(line)
    return obj


def error_line(message, exit_code: int = 2, *, column: int | None = None, line: int | None = None,
               as_json: bool | None = None) -> None:
    """One line on stderr: ``robocalc: error: ...``; a Note is rendered in the current language.

    With ``--json`` (``as_json``, default the parsed option) the line is one JSON object
    (:func:`error_json`), so that a script reads the error as it reads a result."""
    from robocalc.messages import render

    if options.current.json if as_json is None else as_json:
        import json

        sys.stderr.write(json.dumps(error_json(message, exit_code, column, line), ensure_ascii=False) + "\n")
        return
    sys.stderr.write(f"robocalc: {i18n.t('error')}: {render(message)}\n")


def warn(message) -> None:
    from robocalc.messages import render

    sys.stderr.write(f"robocalc: {i18n.t('warning')}: {render(message)}\n")
