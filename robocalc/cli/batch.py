"""``--batch`` input and output of ``fk`` and ``ik``: read a chunk, write its results, read on.

A batch is a file (``@`` optional) or ``-`` (stdin) holding CSV (an optional header line), JSON
lines, or one JSON document. CSV and JSON lines are read CHUNK_ROWS lines at a time and each
chunk's results are written before the next chunk is read, so memory stays flat however many rows
there are; a JSON document is parsed whole, so it is bounded in size (MAX_DOC_CHARS). A chunk of
plain numbers is converted by numpy at once (``np.loadtxt``, ``np.array``); a chunk holding
anything else (an expression such as ``pi/2``, a quoted cell, a comment line, a bad row) is read row
by row through the safe parser, which also names the row of an error. Both give the same values.

Bounds: rows (each command's maximum), time (BATCH_SECONDS) and the length of a line
(MAX_LINE_CHARS, which also bounds the values of a row); not the bytes of CSV or JSON lines.

A bad row stops the batch before anything of its chunk is written (exit 2, the row named): a batch
of up to CHUNK_ROWS lines is all or nothing; in a longer one the output of the complete chunks
before it has been written (whole lines), as has the output before a row or time bound (exit 6).
"""

from __future__ import annotations

import codecs
import csv
import json
import math
import os
import sys
import time
from itertools import chain
from typing import Iterator

import numpy as np

from robocalc import i18n
from robocalc.core.notes import note
from robocalc.errors import InputError, LimitError

t = i18n.t

#: lines read, checked and answered at a time (a bad row keeps its whole chunk from the output)
CHUNK_ROWS = 10_000
#: ... or fewer lines, once they hold this many characters (10,000 rows of numbers are far less)
CHUNK_CHARS = 16_000_000
#: characters read from the source at a time
BLOCK_CHARS = 1 << 20
#: a longer line is refused: a row of joint values or a pose is far shorter
MAX_LINE_CHARS = 65_536
#: a JSON document (not JSON lines) is parsed whole: at most this many characters
MAX_DOC_CHARS = 50_000_000
#: one batch stops (exit 6, after the chunks already written) once it has run this long
BATCH_SECONDS = 600.0

i18n.register({
    "batch.line_long": {"en": "batch line {k} is longer than {n} characters",
                        "mk": "ред {k} од --batch е подолг од {n} знаци"},
    "batch.doc_large": {"en": "a JSON batch document is read whole, at most {n} characters: give a larger "
                              "batch as CSV or JSON lines (one row a line)",
                        "mk": "JSON документ за --batch се чита цел, најмногу {n} знаци: поголем --batch "
                              "дадете го како CSV или JSON редови (по еден ред)"},
    "batch.time": {"en": "the batch stopped after {rows} rows: one batch runs at most {s} s (the lines "
                         "written are complete; give the rest as another batch)",
                   "mk": "--batch запре по {rows} редови: еден --batch трае најмногу {s} s (запишаните "
                         "редови се целосни; остатокот дадете го како нов --batch)"},
})


# ---------------------------------------------------------------- the source, in pieces


class _Source:
    """The text of a --batch source, without its leading whitespace, in pieces that end at a line
    break (the last one may not). While ``keep`` is a list, the pieces are kept for :meth:`whole`."""

    def __init__(self, source: str):
        self.max_line = MAX_DOC_CHARS
        self.keep: list[str] | None = []
        self.kept = 0
        self.lines_done = 0
        if source == "-":
            self.path = None
            self._read = sys.stdin.read
            self._close = lambda: None
        else:
            path = os.path.expanduser(source[1:] if source.startswith("@") else source)
            self.path = path
            try:
                fh = open(path, "rb")
            except OSError as e:
                raise InputError(note("read.cannot_read", path=path, reason=str(e.strerror or e))) from None
            decoder = codecs.getincrementaldecoder("utf-8-sig")()

            def read(n: int) -> str:
                try:
                    raw = fh.read(n)
                    return decoder.decode(raw, final=not raw)
                except UnicodeDecodeError:
                    raise InputError(note("read.not_utf8", path=path)) from None
                except OSError as e:
                    raise InputError(note("read.cannot_read", path=path, reason=str(e.strerror or e))) from None

            self._read = read
            self._close = fh.close
        self._pieces = self._gen()

    def _gen(self) -> Iterator[str]:
        parts: list[str] = []           # the line being read, while no block ends it
        size = 0
        started = False
        try:
            while True:
                block = self._read(BLOCK_CHARS)
                if not block:
                    break
                if not started:
                    block = block.lstrip()
                    if not block:
                        continue
                    started = True
                    if block[0] not in "[{":
                        self.keep, self.max_line = None, MAX_LINE_CHARS     # CSV: never one document
                cut = max(block.rfind("\n"), block.rfind("\r"))
                if cut == len(block) - 1 and block[cut] == "\r":
                    # a "\r\n" may be split between two blocks: leave the "\r" to the next piece
                    cut = max(block.rfind("\n", 0, cut), block.rfind("\r", 0, cut))
                if cut < 0:
                    parts.append(block)
                    size += len(block)
                else:
                    parts.append(block[:cut + 1])
                    yield self._piece("".join(parts))
                    parts, size = [block[cut + 1:]], len(block) - cut - 1
                if size > self.max_line:
                    self._too_long(self.lines_done + 1)
            if size:
                yield self._piece("".join(parts))
        finally:
            self._close()

    def _piece(self, text: str) -> str:
        if self.keep is not None:
            self.keep.append(text)
            self.kept += len(text)
            if self.kept > MAX_DOC_CHARS:
                raise LimitError(t("batch.doc_large", n=MAX_DOC_CHARS))
        return text

    def _too_long(self, k: int):
        if self.keep is not None and self.max_line == MAX_DOC_CHARS:
            raise LimitError(t("batch.doc_large", n=MAX_DOC_CHARS))
        raise LimitError(t("batch.line_long", k=k, n=self.max_line))

    def line_lists(self) -> Iterator[list[str]]:
        """The lines of each piece (1 = the first line that is not blank)."""
        for piece in self._pieces:
            lines = piece.splitlines()
            self.check_lines(lines, self.lines_done + 1)
            self.lines_done += len(lines)
            yield lines

    def check_lines(self, lines: list[str], k0: int) -> None:
        if lines and max(map(len, lines)) > self.max_line:
            self._too_long(k0 + next(i for i, s in enumerate(lines) if len(s) > self.max_line))

    def whole(self) -> str:
        """The whole text (a JSON document), pieces already read included."""
        for _ in self._pieces:
            pass
        return "".join(self.keep or [])


class Batch:
    """An opened --batch source: ``form`` is "csv", "jsonl" or "json" (one document, ``doc``)."""

    def __init__(self, source: str):
        src = _Source(source)
        lists = src.line_lists()
        first = next(lists, None)
        if first is None:
            raise InputError(note("batch.empty"))
        self.form, self.doc, self.text = "csv", None, ""
        head = first[0]
        buffered = [first]
        if head[0] in "[{":
            try:
                json.loads(head)
                error = None
            except json.JSONDecodeError as e:
                error = e.msg
            more = False
            if error is None:
                # a first line that is JSON alone starts JSON lines, unless it is the only line
                more = any(s.strip() for s in first[1:])
                while not more:
                    nxt = next(lists, None)
                    if nxt is None:
                        break
                    buffered.append(nxt)
                    more = any(s.strip() for s in nxt)
            if more:
                self.form = "jsonl"
            else:
                self.form = "json"
                self.text = src.whole()
                try:
                    self.doc = json.loads(self.text)
                except json.JSONDecodeError:
                    # as JSON lines, whose first line is not JSON
                    raise InputError(note("batch.json_line", k=1, reason=error)) from None
                return
        src.keep, src.max_line = None, MAX_LINE_CHARS
        k = 1
        for lines in buffered:
            src.check_lines(lines, k)
            k += len(lines)
        self._lists = chain(buffered, lists)

    def chunks(self, size: int | None = None) -> Iterator[tuple[list[str], int]]:
        """(lines, k0): ``size`` lines at a time (fewer once they hold CHUNK_CHARS, which only very
        long lines do); k0 is the number of lines[0] (1 = the first)."""
        size = size or CHUNK_ROWS
        pending: list[str] = []
        chars = 0
        k = 1
        for lines in self._lists:
            pending.extend(lines)
            chars += sum(map(len, lines))
            while len(pending) >= size:
                yield pending[:size], k
                pending = pending[size:]
                k += size
                chars = sum(map(len, pending))
            if chars > CHUNK_CHARS:
                yield pending, k
                k += len(pending)
                pending, chars = [], 0
        if pending:
            yield pending, k


class Clock:
    """The time bound of one batch: :meth:`check` before each chunk (or pose) after the first."""

    def __init__(self):
        self.start = time.monotonic()

    def check(self, done: int) -> None:
        if time.monotonic() - self.start > BATCH_SECONDS:
            raise LimitError(t("batch.time", rows=done, s=round(BATCH_SECONDS)))


def _nonblank(lines: list[str]) -> list[str]:
    return [s for s in lines if s and not s.isspace()]


def _loadtxt(lines: list[str], usecols=None) -> np.ndarray | None:
    """Plain numbers, comma separated, as float() reads them (numpy's reader accepts a subset);
    None where numpy does not read them all."""
    if not lines:
        return None
    try:
        return np.loadtxt(lines, delimiter=",", ndmin=2, comments=None, dtype=float, usecols=usecols)
    except (ValueError, TypeError, IndexError):
        return None


def _json_lines(lines: list[str], k0: int) -> list:
    """The values of the JSON lines of a chunk (blank lines skipped); a line that is not JSON is
    named."""
    try:
        return list(map(json.loads, _nonblank(lines)))
    except json.JSONDecodeError:
        pass
    out = []
    for j, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as e:
            raise InputError(note("batch.json_line", k=k0 + j, reason=e.msg)) from None
    return out


# ---------------------------------------------------------------- fk: configurations


def _parsing():
    from robocalc import parsing

    return parsing


def number(x, revolute: bool, rad: bool, where) -> float:
    """One batch entry in radians (R) or lengths (P): a plain number fast, anything else through
    the safe parser."""
    if isinstance(x, bool):
        raise InputError(note("fk.batch_not_number", where=where, value=x))
    try:
        if isinstance(x, (int, float)):
            v = float(x)
        else:
            s = str(x).strip()
            try:
                v = float(s)
            except ValueError:
                p = _parsing()
                try:
                    return float(p.parse_angle(s, rad=rad)) if revolute else float(p.parse_scalar(s))
                except InputError as e:
                    raise InputError(note("fk.batch_entry", where=where, error=e.note or str(e))) from None
    except OverflowError:       # an integer beyond floating point
        v = math.inf
    if not math.isfinite(v):
        raise InputError(note("fk.batch_not_finite", where=where))
    return v * (math.pi / 180 if revolute and not rad else 1.0)


def _is_header(rec: list[str]) -> bool:
    return any(c and c[0].isalpha() and c.lower() not in ("pi", "nan", "inf") and not c.lower().startswith("pi")
               for c in rec)


class Configurations:
    """The joint values of a fk batch, chunk by chunk, in radians (R) and lengths (P)."""

    def __init__(self, batch: Batch, n: int, revolute: list[bool], rad: bool, max_rows: int, robot: str):
        self.batch, self.n, self.revolute, self.rad = batch, n, revolute, rad
        self.max_rows, self.robot = max_rows, robot
        self.factor = np.array([math.pi / 180 if (r and not rad) else 1.0 for r in revolute])
        self.rows = 0          # rows read so far

    def __iter__(self) -> Iterator[np.ndarray]:
        b = self.batch
        if b.form == "json":
            data = b.doc
            rows = data.get("q", data.get("value")) if isinstance(data, dict) else data
            if isinstance(rows, list) and rows and not isinstance(rows[0], list):
                rows = [rows]
            self._check_form(rows)
            if len(rows) > self.max_rows:
                raise LimitError(note("fk.batch_max", n=self.max_rows))
            fast = "true" not in b.text and "false" not in b.text     # bools are refused row by row
            for i in range(0, len(rows), CHUNK_ROWS):
                yield self._from_lists(rows[i:i + CHUNK_ROWS], fast)
            return
        for lines, k0 in b.chunks():
            if b.form == "jsonl":
                items = _json_lines(lines, k0)
                rows = [it.get("q") if isinstance(it, dict) else it for it in items]
                self._check_form(rows)
                blob = "\n".join(lines)
                Q = self._from_lists(rows, "true" not in blob and "false" not in blob)
            else:
                if k0 == 1:
                    rec = [c.strip() for c in next(csv.reader(lines[:1]), [])]
                    if rec and any(rec) and not rec[0].startswith("#") and _is_header(rec):
                        lines = lines[1:]       # q1,q2,... or θ1,θ2,...
                Q = self._from_csv(lines)
            yield Q

    def _count(self, m: int) -> int:
        row0 = self.rows
        self.rows += m
        if self.rows > self.max_rows:
            raise LimitError(note("fk.batch_max", n=self.max_rows))
        return row0

    @staticmethod
    def _check_form(rows) -> None:
        if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
            raise InputError(note("fk.batch_json_form"))

    def _from_csv(self, lines: list[str]) -> np.ndarray:
        blob = "\n".join(lines)
        if '"' not in blob and "#" not in blob:
            # numpy skips empty lines; a line of spaces it refuses, and the rows below skip it
            X = _loadtxt(lines)
            if X is not None and X.shape == (len(lines) - lines.count(""), self.n) and np.isfinite(X).all():
                self._count(len(X))
                return X * self.factor
        rows = []
        for rec in csv.reader(lines):
            rec = [c.strip() for c in rec]
            if not rec or all(not c for c in rec) or rec[0].startswith("#"):
                continue
            rows.append(rec)
        return self._slow(rows)

    def _from_lists(self, rows: list, fast: bool) -> np.ndarray:
        if fast and rows:
            try:
                X = np.array(rows, dtype=float)
            except (TypeError, ValueError, OverflowError):
                X = None
            if X is not None and X.shape == (len(rows), self.n) and np.isfinite(X).all():
                self._count(len(X))
                return X * self.factor
        return self._slow(rows)

    def _slow(self, rows: list) -> np.ndarray:
        row0 = self._count(len(rows))
        Q = np.empty((len(rows), self.n))
        rev, rad = self.revolute, self.rad
        for j, rec in enumerate(rows):
            k = row0 + j + 1
            if len(rec) != self.n:
                raise InputError(note("fk.batch_row_size", k=k, robot=self.robot, n=self.n, got=len(rec)))
            for i, x in enumerate(rec):
                Q[j, i] = number(x, rev[i], rad, note("fk.batch_where", k=k, i=i + 1))
        return Q


# ---------------------------------------------------------------- ik: poses

POSE_COLUMNS = [f"{c}{ax}" for c in "noap" for ax in "xyz"]


class Poses:
    """The poses of an ik batch, chunk by chunk: lists of (4, 4) or (3, 4) arrays."""

    def __init__(self, batch: Batch, max_poses: int):
        self.batch, self.max_poses = batch, max_poses
        self.poses = 0

    def _count(self, m: int) -> None:
        self.poses += m
        if self.poses > self.max_poses:
            raise LimitError(note("ik.cli.batch_max", n=self.max_poses))

    def __iter__(self) -> Iterator[list[np.ndarray]]:
        b = self.batch
        if b.form == "json":
            data = b.doc
            items = data if isinstance(data, list) and data and isinstance(data[0], (list, dict)) \
                and not (isinstance(data[0], list) and data[0] and not isinstance(data[0][0], list)) else [data]
            for i in range(0, len(items), CHUNK_ROWS):
                yield self._from_items(items[i:i + CHUNK_ROWS])
            return
        if b.form == "jsonl":
            for lines, k0 in b.chunks():
                yield self._from_items(_json_lines(lines, k0))
            return
        idx = None
        records = 0             # CSV records that are not blank, the header included
        for lines, k0 in b.chunks():
            if idx is None:
                head = [c.strip().lower() for c in next(csv.reader(lines[:1]))]
                if not all(c in head for c in POSE_COLUMNS):
                    raise InputError(note("ik.cli.batch_csv_header"))
                idx = [head.index(c) for c in POSE_COLUMNS]
                lines = lines[1:]
                records = 1
            data = _nonblank(lines)
            V = _loadtxt(data, usecols=idx) if '"' not in "\n".join(data) else None
            if V is None or V.shape != (len(data), 12):
                rows = [r for r in csv.reader(lines) if r and any(c.strip() for c in r)]
                V = np.empty((len(rows), 12))
                for j, r in enumerate(rows):
                    try:
                        V[j] = [float(r[i]) for i in idx]
                    except (IndexError, ValueError):
                        raise InputError(note("ik.cli.batch_csv_line", k=records + j + 1)) from None
            records += len(V)
            self._count(len(V))
            M = np.zeros((len(V), 4, 4))
            M[:, :3, :] = V.reshape(-1, 4, 3).transpose(0, 2, 1)
            M[:, 3, 3] = 1.0
            yield list(M)

    def _from_items(self, items: list) -> list[np.ndarray]:
        k0 = self.poses
        out = []
        for j, it in enumerate(items):
            k = k0 + j + 1
            T = it.get("T", it.get("value")) if isinstance(it, dict) else it
            try:
                M = np.asarray(T, dtype=float)
            except (TypeError, ValueError):
                raise InputError(note("ik.cli.batch_pose_numbers", k=k)) from None
            if M.shape not in ((4, 4), (3, 4)):
                raise InputError(note("ik.cli.batch_pose_shape", k=k, shape=M.shape))
            out.append(M)
        self._count(len(out))
        return out


# ---------------------------------------------------------------- output

#: 10**k, exact in floating point for k <= 22
_POW10 = np.array([10.0 ** k for k in range(23)])


def round12(v: np.ndarray) -> np.ndarray:
    """``float(f"{x:.12g}")`` of every entry, vectorised and exact (12 significant digits undo the
    degree-radian round trip: 30 -> 29.999999999999996 -> 30.0).

    x·10^k rounded to an integer M (10^11 <= |M| <= 10^12) and divided back is the correctly rounded
    value of the decimal M·10^-k, as float() of the text is, when 10^k is exact and x·10^k is not
    near a half; the other entries (near a half, far from 1, or not finite) are formatted one by one.
    """
    v = np.asarray(v, dtype=float)
    out = v.copy()
    a = np.abs(v)
    ok = (a >= 1e-11) & (a < 1e33)          # |k| <= 22; 0 stays as it is, -0.0 too
    if ok.any():
        with np.errstate(all="ignore"):
            e = np.floor(np.log10(np.where(ok, a, 1.0)))
            k = (11 - e).astype(np.int64)
            k = np.clip(k, -22, 22)
            up = k >= 0
            p = _POW10[np.abs(k)]
            y = np.where(up, v * p, v / p)
            m = np.rint(y)
            c = np.where(up, m / p, m * p)
            am = np.abs(m)
            ok &= (am >= 1e11) & (am <= 1e12) & (np.abs(np.abs(y - np.floor(y)) - 0.5) > 1e-3)
        out[ok] = c[ok]
    rest = ~ok & (a != 0)
    if rest.any():
        out[rest] = [float(f"{x:.12g}") for x in v[rest].tolist()]
    return out


def csv_text(flat: np.ndarray, digits: int | None) -> str:
    """Rows of comma-separated numbers: Python's shortest repr (``digits`` None), or ``%.{digits}f``
    as ``np.savetxt`` writes it; one %-format of the whole chunk (``%r`` of a float is its repr)."""
    if not len(flat):
        return ""
    row = ",".join(["%r" if digits is None else f"%.{digits}f"] * flat.shape[1]) + "\n"
    return (row * len(flat)) % tuple(flat.ravel().tolist())


def jsonl_text(Q: np.ndarray, T: np.ndarray) -> str:
    """``{"q": [...], "T": 4x4}`` lines, as json.dumps writes them."""
    m, n = Q.shape
    if m and np.isfinite(Q).all() and np.isfinite(T).all():
        # json.dumps writes a finite float as its repr, lists as [a, b]
        q = ", ".join(["%r"] * n)
        r = ", ".join(["%r"] * 4)
        line = f'{{"q": [{q}], "T": [[{r}], [{r}], [{r}], [{r}]]}}\n'
        return (line * m) % tuple(np.concatenate([Q, T.reshape(m, 16)], axis=1).ravel().tolist())
    return "".join(json.dumps({"q": q, "T": t}) + "\n" for q, t in zip(Q.tolist(), T.tolist()))
