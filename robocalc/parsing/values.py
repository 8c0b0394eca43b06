"""Numbers, angles, vectors and matrices from text, files, stdin and robocalc's own JSON."""

from __future__ import annotations

import math
import os
import re
import sys
from typing import Any, Iterable

import numpy as np

from robocalc.core.notes import Note, note
from robocalc.errors import InputError, LimitError
from robocalc.parsing.evaluate import (check_exact, evaluate, exact_number, has_unit, rad_dim,
                                       to_sympy)
from robocalc.parsing.expr import parse_node, parse_rows
from robocalc.parsing.lexer import perr
from robocalc.parsing.limits import LIMITS
from robocalc.parsing.nodes import ListVal, Node

_DEG = math.pi / 180.0
_VECTOR_KINDS = {"vector", "point", "quaternion", "angles", "scalar", "angle", None}


# ---------------------------------------------------------------- raw text

def read_input(text: str) -> str:
    """``-`` reads stdin, ``@path`` reads a file (both at most LIMITS.max_input); else ``text``.

    ``-#N`` and ``@path#N`` pick the N-th branch (from 1) of a robocalc ``solutions`` JSON, so
    that ``robocalc euler M --json | robocalc convert euler quat -#2`` pipes one branch on.
    """
    limit = LIMITS.max_input
    pick = _PICK.fullmatch(text) if isinstance(text, str) else None
    if pick and not (text.startswith("@") and os.path.exists(os.path.expanduser(text[1:]))):
        return _pick_solution(read_input(pick.group(1)), int(pick.group(2)), text)
    if text == "-":
        if sys.stdin is None:
            raise InputError(note("read.no_stdin"))
        try:
            data = sys.stdin.read(limit + 1)
        except UnicodeDecodeError:
            raise InputError(note("read.stdin_not_utf8")) from None
        if len(data) > limit:
            raise LimitError(note("limit.stdin", n=limit))
        return data
    if isinstance(text, str) and text.startswith("@"):
        path = text[1:]
        try:
            raw = read_regular(os.path.expanduser(path), limit + 1)
        except IsADirectoryError:
            raise InputError(note("read.not_regular", path=path)) from None
        except OSError as e:
            raise InputError(note("read.cannot_read", path=path, reason=str(e.strerror or e))) from None
        if len(raw) > limit:
            raise LimitError(note("limit.file", path=path, n=limit))
        try:
            return raw.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise InputError(note("read.not_utf8", path=path)) from None
    return _text(text, limit)


def read_regular(path: str, limit: int) -> bytes:
    """At most ``limit`` bytes of the regular file ``path``; anything else (a FIFO, which would
    block forever, a device, a directory) raises IsADirectoryError, without waiting: the file is
    opened non-blocking and checked on the open descriptor (issue 9 item 10)."""
    import stat

    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise IsADirectoryError(21, "not a regular file")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        with os.fdopen(fd, "rb", closefd=True) as fh:
            fd = -1
            return fh.read(limit)
    finally:
        if fd >= 0:
            os.close(fd)


_PICK = re.compile(r"(-|@.+)#(\d{1,6})")


def _pick_solution(data: str, n: int, spelled: str) -> str:
    import json

    try:
        obj = json.loads(data)
    except (json.JSONDecodeError, RecursionError):
        obj = None
    if not isinstance(obj, dict) or obj.get("kind") != "solutions" or not isinstance(obj.get("value"), list):
        raise InputError(note("pick.not_solutions", spelled=spelled))
    branches = obj["value"]
    if not 1 <= n <= len(branches):
        raise InputError(note("pick.range_1", spelled=spelled, n=len(branches)) if len(branches) == 1
                         else note("pick.range", spelled=spelled, n=len(branches)))
    return json.dumps(branches[n - 1], ensure_ascii=False)


def _text(text: Any, limit: int) -> str:
    if not isinstance(text, str):
        raise InputError(note("value.not_text", type=type(text).__name__))
    if len(text) > limit:
        raise LimitError(note("limit.input", n=limit))
    return text


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


# ---------------------------------------------------------------- robocalc JSON

def _not_finite(name: str):
    """JSON's Infinity / NaN (Python's json reads them): refused where they are read, as the
    safe parser refuses inf (issue 9 item 9)."""
    raise InputError(note("json.not_finite", name=name))


def _json_obj(text: str) -> dict | None:
    s = text.strip()
    if not s.startswith("{"):
        return None
    import json   # only for JSON input

    try:
        obj = json.loads(s, parse_constant=_not_finite)
    except RecursionError:
        raise LimitError(note("limit.json_depth")) from None
    except json.JSONDecodeError as e:
        raise perr(note("json.invalid", reason=e.msg), e.lineno, e.colno) from None
    if not isinstance(obj, dict) or "value" not in obj:
        raise InputError(note("json.no_value"))
    kind = obj.get("kind")
    if kind == "solutions" and isinstance(obj["value"], list) and len(obj["value"]) == 1 \
            and isinstance(obj["value"][0], dict) and "value" in obj["value"][0]:
        obj = obj["value"][0]            # a single solution (e.g. at gimbal lock) is the value
        kind = obj.get("kind")
    if kind == "solutions":
        raise InputError(note("json.solutions", n=len(obj["value"])) if isinstance(obj["value"], list)
                         else note("json.several_solutions"))
    if kind in ("record", "table", "text"):
        raise InputError(note("json.not_single", kind=kind))
    unit = obj.get("unit")
    if unit not in (None, "deg", "rad"):
        raise InputError(note("json.unit", unit=unit))
    return obj


def _jnum(x: Any) -> float:
    if x is None:
        raise InputError(note("json.null"))
    if not _is_number(x):
        raise InputError(note("json.not_a_number", got=str(x)[:40]))
    return float(x)


def _jexact(obj: dict, value: Any, path: tuple[int, ...]):
    """Exact entry: the "exact" text when robocalc printed one, else the decimal value."""
    ex = obj.get("exact")
    for k in path:
        ex = ex[k] if isinstance(ex, list) and k < len(ex) else None
    if isinstance(ex, str):
        return parse_scalar(ex, exact=True)
    return exact_number(repr(_jnum(value)))


def _jgrid(value: Any) -> list[list[float]]:
    if _is_number(value) or value is None:
        return [[_jnum(value)]]
    if not isinstance(value, list) or not value:
        raise InputError(note("json.not_a_list"))
    if all(not isinstance(v, list) for v in value):
        if len(value) > LIMITS.max_entries:
            raise LimitError(note("limit.entries", n=LIMITS.max_entries))
        return [[_jnum(v) for v in value]]
    rows = []
    for r in value:
        if not isinstance(r, list) or any(isinstance(v, list) for v in r):
            raise InputError(note("json.not_a_matrix"))
        rows.append([_jnum(v) for v in r])
    _check_ragged(rows)
    _check_size(rows)
    return rows


# ---------------------------------------------------------------- shapes

def _check_ragged(grid: list[list]) -> None:
    for k, r in enumerate(grid[1:], 2):
        if len(r) != len(grid[0]):
            raise InputError(note("shape.row_1", row=k, want=len(grid[0])) if len(r) == 1
                             else note("shape.row", row=k, n=len(r), want=len(grid[0])))


_DECIMAL_COMMA = re.compile(r"(?<![\w.,])(\d+),(\d+)(?![\w.,])")


def _decimal_comma_hint(err: InputError, text: str) -> InputError:
    """A ragged matrix written with decimal commas ([0,5 0 0; ...]): the decimal-point hint of
    the scalars, not only "row 2 has 3 entries"."""
    n = err.note
    if n is None or n.code not in ("shape.row", "shape.row_1"):
        return err
    # only rows whose entries are apart by spaces: '[1,0,0; 0,1; 0,0,1]' is a ragged comma matrix
    rows = [r.strip(" \t[]") for r in re.split(r"[;\n]", text)]
    found = [_DECIMAL_COMMA.search(r) for r in rows if re.search(r"\S\s+\S", r)]
    m = next((f for f in found if f), None)
    if m is None:
        return err
    return InputError(note("parse.hinted", what=n,
                           hint=note("parse.hint_decimal_point", whole=m.group(1), fraction=m.group(2))))


def _grid(rows: list[list]) -> list[list[Node]]:
    """A 2-D grid of expression nodes from parsed rows (MATLAB rows or nested JSON lists)."""
    if not rows:
        raise InputError(note("parse.empty_list"))
    items = [x for r in rows for x in r]
    lists = [x for x in items if isinstance(x, ListVal)]
    if not lists:
        grid = rows
    elif len(lists) == len(items):
        grid = []
        for lv in lists:
            if not lv.rows:
                raise perr(note("parse.empty_list"), lv.line, lv.col)
            if len(lv.rows) != 1:
                raise perr(note("parse.nested_list_row"), lv.line, lv.col)
            inner = lv.rows[0]
            for x in inner:
                if isinstance(x, ListVal):
                    raise perr(note("parse.lists_too_deep"), x.line, x.col)
            grid.append(inner)
    else:
        raise perr(note("parse.mixed_list"), lists[0].line, lists[0].col)
    _check_ragged(grid)
    if len(grid) > 1:
        _check_size(grid)
    return grid


def _check_size(grid: list[list]) -> None:
    if len(grid) > LIMITS.max_dim or len(grid[0]) > LIMITS.max_dim:
        raise LimitError(note("limit.matrix", n=LIMITS.max_dim))


def _as_vector(grid: list[list]) -> list:
    if len(grid) == 1:
        return list(grid[0])
    if all(len(r) == 1 for r in grid):
        return [r[0] for r in grid]
    raise InputError(note("shape.not_a_vector", rows=len(grid), cols=len(grid[0])))


def _check_n(count: int, n: int | Iterable[int] | None) -> None:
    if n is None:
        return
    allowed = [n] if isinstance(n, int) else sorted(n)
    if count not in allowed:
        raise InputError(note("shape.entries", want=_either(allowed), got=count))


def _shapes(shape) -> list[tuple] | None:
    if shape is None:
        return None
    shape = tuple(shape)
    if len(shape) == 2 and all(s is None or isinstance(s, int) for s in shape):
        return [shape]
    return [tuple(s) for s in shape]


def _fmt_shape(s: tuple) -> str:
    return "×".join("N" if d is None else str(d) for d in s)


def _either(items: list) -> Note | str:
    """``a``, or "a or b or c" as a Note."""
    head, *rest = [str(x) for x in items]
    return note("parse.either", a=head, b=_either(rest)) if rest else head


def _check_shape(m: int, n: int, shape) -> None:
    allowed = _shapes(shape)
    if allowed is None:
        return
    for a in allowed:
        if (a[0] is None or a[0] == m) and (a[1] is None or a[1] == n):
            return
    raise InputError(note("shape.matrix", want=_either([_fmt_shape(a) for a in allowed]), rows=m, cols=n))


# ---------------------------------------------------------------- scalars and angles

def parse_scalar(text: str, *, exact: bool = False):
    """A number: ``sqrt(3)/2``, ``pi/6``, ``−0.5``, ``1e-3``; sympy value with ``exact``."""
    if _is_number(text):
        return exact_number(repr(float(text))) if exact else float(text)
    s = _text(text, LIMITS.max_expr)
    obj = _json_obj(s)
    if obj is not None:
        v = obj["value"]
        if exact:
            return _jexact(obj, v, ())
        return _jnum(v)
    node = parse_node(s)
    value = evaluate(node)
    return _exact(node) if exact else float(value)


def _exact(node: Node):
    return check_exact(to_sympy(node), node.line, node.col)


def _angle(node: Node, rad: bool, exact: bool):
    value = float(evaluate(node))
    degrees = not (rad or has_unit(node) or rad_dim(node) != 0)
    if exact:
        e = _exact(node)
        if degrees:
            import sympy

            e = e * sympy.pi / 180
        return e
    return value * _DEG if degrees else value


def _json_angle_scale(obj: dict, rad: bool) -> float:
    unit = obj.get("unit")
    if unit == "deg" or (unit is None and not rad):
        return _DEG
    return 1.0


def parse_angle(text: str, *, rad: bool = False, exact: bool = False):
    """An angle in radians: ``30deg`` ``30 deg`` ``30°`` ``180^0`` ``0.5rad`` ``pi/6``.

    A bare number is degrees unless ``rad``; an expression with pi (or asin ...) and no
    unit is radians; a unit at the end applies to the whole entry (``1/2 rad``).
    """
    if _is_number(text):
        return parse_angle(repr(float(text)), rad=rad, exact=exact)
    s = _text(text, LIMITS.max_expr)
    obj = _json_obj(s)
    if obj is not None:
        scale = _json_angle_scale(obj, rad)
        if exact:
            if isinstance(obj.get("exact"), str):
                # Same rule as typed text: "pi/6" is radians, a bare "30" takes the unit.
                return parse_angle(obj["exact"], rad=scale == 1.0, exact=True)
            return _angle(parse_node(repr(_jnum(obj["value"]))), scale == 1.0, True)
        return _jnum(obj["value"]) * scale
    return _angle(parse_node(s, angle=True), rad, exact)


def parse_angles(text: str, *, rad: bool = False, n: int | Iterable[int] | None = None) -> np.ndarray:
    """Several angles in radians: ``10,20,30``, ``[10 20 30]``, ``[pi/2, 30°, 0.1rad]``."""
    if not isinstance(text, str) and isinstance(text, (list, tuple, np.ndarray)):
        out = np.array([parse_angle(x if isinstance(x, str) else float(x), rad=rad)
                        for x in np.ravel(np.asarray(text, dtype=object))], dtype=float)
        _check_n(len(out), n)
        return out
    s = _text(text, LIMITS.max_input)
    obj = _json_obj(s)
    if obj is not None:
        out = np.array(_as_vector(_jgrid(obj["value"])), dtype=float) * _json_angle_scale(obj, rad)
    else:
        nodes = _as_vector(_grid(parse_rows(s, angle=True)))
        out = np.array([_angle(x, rad, False) for x in nodes], dtype=float)
    _check_n(len(out), n)
    return out


# ---------------------------------------------------------------- vectors and matrices

def _python_grid(value: Any) -> list[list]:
    if isinstance(value, (list, tuple)) and value and all(isinstance(r, (list, tuple)) for r in value):
        rows = [list(r) for r in value]
    elif isinstance(value, (list, tuple)):
        rows = [list(value)]
    elif isinstance(value, np.ndarray) and value.ndim in (1, 2):
        rows = value.reshape(1, -1).tolist() if value.ndim == 1 else value.tolist()
    else:
        raise InputError(note("value.not_text_or_list", type=type(value).__name__))
    if not rows or not rows[0]:
        raise InputError(note("parse.empty_list"))
    for r in rows:
        for x in r:
            if not (isinstance(x, str) or _is_number(x)):
                raise InputError(note("value.not_number_or_text", type=type(x).__name__))
    _check_ragged(rows)
    return rows


def _from_python(value: Any) -> list[list]:
    """Numbers / strings / nested lists (TOML arrays) -> a grid of floats."""
    return [[parse_scalar(x) for x in row] for row in _python_grid(value)]


def parse_vector(text: str, *, n: int | Iterable[int] | None = None) -> np.ndarray:
    """A vector: ``1,2,3`` ``[1, 2, 3]`` ``[1 2 3]`` ``[1 -2]`` (two entries), a column matrix."""
    if not isinstance(text, str):
        grid = _from_python(text)
        out = np.array(_as_vector(grid), dtype=float)
    else:
        s = _text(text, LIMITS.max_input)
        obj = _json_obj(s)
        if obj is not None:
            if obj.get("kind") == "axis_angle":
                raise InputError(note("json.axis_angle_not_vector"))
            out = np.array(_as_vector(_jgrid(obj["value"])), dtype=float)
        else:
            nodes = _as_vector(_grid(parse_rows(s)))
            out = np.array([evaluate(x) for x in nodes], dtype=float)
    _check_n(len(out), n)
    return out


def parse_matrix(text: str, *, shape=None) -> np.ndarray:
    """A matrix: ``[[1,0],[0,1]]``, ``[1 0; 0 1]``, rows on lines, robocalc --json output.

    ``shape``: None, ``(m, n)`` (None = any), or a collection of allowed shapes,
    e.g. ``[(3, 3), (4, 4)]``.
    """
    if not isinstance(text, str):
        grid = _from_python(text)
    else:
        s = _text(text, LIMITS.max_input)
        obj = _json_obj(s)
        if obj is not None:
            grid = _jgrid(obj["value"])
        else:
            try:
                rows = _grid(parse_rows(s))
            except InputError as e:
                raise _decimal_comma_hint(e, s) from None
            grid = [[evaluate(x) for x in row] for row in rows]
    _check_size(grid)
    m = np.array(grid, dtype=float)
    _check_shape(m.shape[0], m.shape[1], shape)
    return m


def parse_matrix_exact(text: str, *, shape=None):
    """Like :func:`parse_matrix` but a ``sympy.Matrix`` built from the AST (0.5 -> 1/2)."""
    import sympy

    if not isinstance(text, str):
        rows = [[x if isinstance(x, str) else repr(float(x)) for x in r]
                for r in _python_grid(text)]
        rows = [[parse_scalar(x, exact=True) for x in r] for r in rows]
        _check_size(rows)
        _check_shape(len(rows), len(rows[0]), shape)
        return sympy.Matrix(rows)
    s = _text(text, LIMITS.max_input)
    obj = _json_obj(s)
    if obj is not None:
        jg = _jgrid(obj["value"])
        nested = isinstance(obj["value"], list) and any(isinstance(v, list) for v in obj["value"])
        rows = [[_jexact(obj, v, (i, j) if nested else (j,)) for j, v in enumerate(r)]
                for i, r in enumerate(jg)]
    else:
        grid = _grid(parse_rows(s))
        for row in grid:
            for x in row:
                evaluate(x)   # domain and overflow checks before sympy sees anything
        rows = [[_exact(x) for x in row] for row in grid]
    _check_size(rows)
    _check_shape(len(rows), len(rows[0]), shape)
    return sympy.Matrix(rows)


def parse_axis_angle(text: str, *, rad: bool = False) -> tuple[np.ndarray, float]:
    """Axis and angle (radians): ``[0,0,1], 90deg`` or robocalc's axis_angle JSON."""
    s = _text(text, LIMITS.max_input)
    obj = _json_obj(s)
    if obj is not None:
        v = obj["value"]
        if not isinstance(v, dict) or "axis" not in v or "angle" not in v:
            raise InputError(note("json.not_axis_angle"))
        axis = np.array(_as_vector(_jgrid(v["axis"])), dtype=float)
        angle = _jnum(v["angle"]) * _json_angle_scale(obj, rad)
    else:
        rows = parse_rows(s, angle=True)
        items = [x for r in rows for x in r]
        if len(items) != 2 or not isinstance(items[0], ListVal) or isinstance(items[1], ListVal):
            raise InputError(note("value.not_axis_angle"))
        axis = np.array([evaluate(x) for x in _as_vector(_grid(items[0].rows))], dtype=float)
        angle = _angle(items[1], rad, False)
    _check_n(len(axis), 3)
    return axis, float(angle)


def split_top_level(text: str, seps: str = ",", *, strict: bool = True) -> list[str]:
    """``text`` split at ``seps`` outside brackets and parentheses, pieces stripped, empty ones
    dropped (a splitter, no evaluation). ``strict``: unbalanced brackets are an InputError;
    otherwise the parser that reads the pieces reports them."""
    out, depth, cur = [], 0, []
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth < 0 and strict:
                raise InputError(note("read.unbalanced_paren", text=text))
        if depth == 0 and ch in seps:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    if depth != 0 and strict:
        raise InputError(note("read.unbalanced", text=text))
    out.append("".join(cur))
    return [x.strip() for x in out if x.strip()]
