"""Answer files (TOML or JSON; ``-`` = stdin), read defensively: bounded size and nesting, no
non-finite numbers, only the documented shape; the raw text of each answer is kept as written.

Shape (docs/exercise-format.md)::

    [student]
    id = "201234"
    name = "Ana Petrovska"
    [answers."ex-2.4"]
    a = "[0.527 -0.574 0.628 10; ...]"

Values are strings in calculator syntax, numbers, booleans, arrays of those (a solution set,
a matrix as nested arrays) or an inline table (``{ axis = "...", angle = "..." }``). Nothing is
evaluated here; the answer kinds parse the values through :mod:`robocalc.parsing` only.
"""

from __future__ import annotations

import contextlib
import difflib
import json
import math
import re
import sys
import tomllib
from pathlib import Path
from typing import Any, Iterator

from robocalc import i18n
from robocalc.errors import InputError, LimitError

MAX_BYTES = 256 * 1024
MAX_DEPTH = 8              # brackets/braces; a matrix of rows inside a solution set needs 3
MAX_LEAVES = 20_000
MAX_KEY_DEPTH = 16         # segments of one dotted key or [table.header]: answers."ex-2.4".a is 3
MAX_KEYS = 2 * MAX_LEAVES  # keys and headers, counted before parsing
MAX_EXERCISES = 500
MAX_PARTS = 100
ANSWER_SECONDS = 2.0
MAX_NUMBER_DIGITS = 100    # an integer answer of more digits is refused (the parser's literal bound)


class Submission:
    """One answer file as read (a plain class, not a dataclass: start-up, issue 9 item 3)."""

    __slots__ = ("path", "student", "answers", "warnings", "error", "empty")

    def __init__(self, path: str, student: dict[str, str] | None = None,
                 answers: dict[str, dict[str, Any]] | None = None, warnings: list[str] | None = None,
                 error: str | None = None, empty: bool = False):
        self.path = path
        self.student = {} if student is None else student
        self.answers = {} if answers is None else answers
        self.warnings = [] if warnings is None else warnings
        self.error = error          # the whole file is unreadable (status invalid)
        self.empty = empty          # the file holds nothing but white space

    @property
    def student_id(self) -> str:
        sid = self.student.get("id") or ""
        if not sid and self.path not in ("", "-"):
            sid = Path(self.path).stem
        return str(sid or "-")

    @property
    def student_name(self) -> str:
        return str(self.student.get("name", ""))


class BadValue:
    """An answer value that is not an answer (a TOML date, NaN): that part is ``invalid`` with
    ``reason``; the other answers of the file are still graded."""

    __slots__ = ("reason",)

    def __init__(self, reason: str):
        self.reason = reason

    def __eq__(self, other):
        return isinstance(other, BadValue) and other.reason == self.reason

    def __hash__(self):
        return hash(self.reason)

    def __repr__(self) -> str:
        return f"BadValue({self.reason!r})"

    def __str__(self) -> str:
        return self.reason


def raw_text(raw: Any) -> str:
    """The answer as the student wrote it (arrays and tables as compact JSON)."""
    if isinstance(raw, str):
        return raw
    if isinstance(raw, BadValue):
        return ""
    try:
        return json.dumps(raw, ensure_ascii=False)
    except (TypeError, ValueError):
        return str(raw)


# ---------------------------------------------------------------- reading

def read_bytes(path: str, stdin=None) -> bytes:
    """At most :data:`MAX_BYTES` of ``path`` (``-`` = stdin); larger input is refused, unread."""
    if path == "-":
        src = stdin if stdin is not None else sys.stdin
        buf = getattr(src, "buffer", None)
        data = (buf.read(MAX_BYTES + 1) if buf is not None else src.read(MAX_BYTES + 1))
        if isinstance(data, str):
            data = data.encode("utf-8", "surrogatepass")
    else:
        import errno
        import os

        from robocalc.parsing.values import read_regular

        try:
            size = os.stat(path).st_size
            data = read_regular(path, MAX_BYTES + 1)
        except IsADirectoryError:
            # a FIFO would block, a device never ends: reported, not read (issue 9 item 10)
            raise InputError(i18n.t("ans.not_regular", path=path)) from None
        except FileNotFoundError:
            key = "ans.broken_link" if os.path.islink(path) else "ans.not_file"
            raise InputError(i18n.t(key, path=path)) from None
        except OSError as e:
            if e.errno == errno.ELOOP:
                raise InputError(i18n.t("ans.link_loop", path=path)) from None
            raise InputError(i18n.t("ans.unreadable", path=path, msg=e.strerror or str(e))) from None
        if size > MAX_BYTES:
            raise LimitError(i18n.t("ans.too_big", size=size, max=MAX_BYTES))
    if len(data) > MAX_BYTES:
        raise LimitError(i18n.t("ans.too_big", size=f"> {MAX_BYTES}", max=MAX_BYTES))
    return data


_SPECIAL = re.compile(r"[\"'#\n.=\[\]{},]")
_STRINGS = {'"': re.compile(r'"(?:[^"\\\n]|\\.)*"?'), "'": re.compile(r"'[^'\n]*'?"),
            '"""': re.compile(r'"""(?:[^"\\]|\\.|"(?!""))*"""', re.S), "'''": re.compile(r"'''.*?'''", re.S)}


def _structure(text: str) -> tuple[int, int, int]:
    """(bracket nesting, most segments of one dotted key, number of keys) outside strings and
    comments: a cheap linear pre-check before any parser (tomllib is quadratic in the depth of
    a dotted key: ``a.a.a....= 1`` of 30,000 levels took 48 s and 3.5 GB, issue 9 item 6)."""
    depth = best = 0
    stack: list[str] = []          # "[" an array, "{" an inline table
    key_mode, header = True, False   # at the start of a line: a key or a [table] header
    segs = most = keys = 0
    i, n = 0, len(text)
    while True:
        m = _SPECIAL.search(text, i)
        if m is None:
            break
        i = m.start()
        ch = text[i]
        if ch in "\"'":
            m = _STRINGS[text[i:i + 3] if text.startswith(ch * 3, i) else ch].match(text, i)
            i = m.end() if m else n     # an unclosed string: the parser will say so
            continue
        if ch == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        if ch == "\n":
            if not stack:
                key_mode, header, segs = True, False, 0
        elif key_mode and ch == ".":
            segs += 1
            most = max(most, segs + 1)
        elif key_mode and ch == "=" and not header:
            key_mode, segs, keys = False, 0, keys + 1
        elif key_mode and header and ch == "]":
            key_mode, segs, keys = False, 0, keys + 1
        elif ch == "[" and key_mode and not stack and (not header or text[i - 1] == "[") and not segs:
            header = True            # [table] or [[array of tables]]
        elif ch in "[{":
            stack.append(ch)
            depth += 1
            best = max(best, depth)
            key_mode = ch == "{"
        elif ch in "]}":
            if stack:
                stack.pop()
            depth = max(0, depth - 1)
        elif ch == "," and stack and stack[-1] == "{":
            key_mode, segs = True, 0
        i += 1
    return best, most, keys


def _constant(name: str) -> float:
    """JSON's NaN / Infinity: read, then refused per answer by :func:`_check_value`."""
    return float(name)


def parse_text(data: bytes, fmt: str) -> dict:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(i18n.t("ans.utf8", pos=e.start)) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    nesting, key_depth, keys = _structure(text)
    if fmt == "json":               # no dotted keys, and ':' is not '='
        key_depth = keys = 0
    if nesting > MAX_DEPTH:
        raise LimitError(i18n.t("ans.too_deep", max=MAX_DEPTH))
    if key_depth > MAX_KEY_DEPTH:
        raise LimitError(i18n.t("ans.key_too_deep", max=MAX_KEY_DEPTH))
    if keys > MAX_KEYS:
        raise LimitError(i18n.t("ans.too_many"))
    try:
        if fmt == "json":
            obj = json.loads(text, parse_constant=_constant)
        else:
            obj = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as e:
        raise InputError(i18n.t("ans.syntax", fmt=fmt.upper(), msg=str(e))) from None
    except RecursionError:
        raise LimitError(i18n.t("ans.too_deep", max=MAX_DEPTH)) from None
    except ValueError:
        # Python refuses to read an integer of more than 4300 digits (int_max_str_digits)
        raise LimitError(i18n.t("ans.number_too_long", n=MAX_NUMBER_DIGITS)) from None
    if not isinstance(obj, dict):
        raise InputError(i18n.t("ans.shape"))
    return obj


def _sniff(path: str, data: bytes) -> str:
    low = path.lower()
    if low.endswith(".json"):
        return "json"
    if low.endswith(".toml"):
        return "toml"
    return "json" if data.lstrip()[:1] in (b"{",) else "toml"


def _check_value(v: Any, where: str, depth: int, count: list[int]) -> None:
    count[0] += 1
    if count[0] > MAX_LEAVES:
        raise LimitError(i18n.t("ans.too_many"))
    if isinstance(v, float) and not math.isfinite(v):
        raise InputError(i18n.t("ans.not_finite", what=where))
    if isinstance(v, int) and not isinstance(v, bool) and abs(v) >= 10 ** MAX_NUMBER_DIGITS:
        # as the parser bounds a number literal: no float holds it (OverflowError later)
        raise InputError(i18n.t("ans.number_too_long", n=MAX_NUMBER_DIGITS))
    if isinstance(v, (str, int, float, bool)):
        return
    if depth > 4:
        raise LimitError(i18n.t("ans.too_deep", max=MAX_DEPTH))
    if isinstance(v, list):
        for x in v:
            _check_value(x, where, depth + 1, count)
        return
    if isinstance(v, dict):
        for k, x in v.items():
            _check_value(x, f"{where}.{k}", depth + 1, count)
        return
    # TOML dates and times are not answers
    raise InputError(i18n.t("ans.bad_value", where=where, got=type(v).__name__))


def build_submission(obj: dict, path: str, bank=None) -> Submission:
    """Check the shape of a parsed answer file and map exercise ids onto the bank's."""
    sub = Submission(path=path)
    unknown_top = sorted(set(obj) - {"student", "answers", "meta"})
    for k in unknown_top:
        sub.warnings.append(i18n.t("ans.unknown_top", name=k))
    st = obj.get("student", {})
    if not isinstance(st, dict):
        raise InputError(i18n.t("ans.student"))
    sub.student = {str(k): _printable(str(v))[:200] for k, v in st.items() if isinstance(v, (str, int))}
    answers = obj.get("answers", {})
    if not isinstance(answers, dict):
        raise InputError(i18n.t("ans.shape"))
    if len(answers) > MAX_EXERCISES:
        raise LimitError(i18n.t("ans.too_many"))
    count = [0]
    for eid, parts in answers.items():
        eid = str(eid)
        if not isinstance(parts, dict):
            raise InputError(i18n.t("ans.exercise_table", eid=eid))
        if len(parts) > MAX_PARTS:
            raise LimitError(i18n.t("ans.too_many"))
        parts = dict(parts)
        for pid, v in parts.items():
            try:
                _check_value(v, f"{eid}.{pid}", 0, count)
            except LimitError:
                raise
            except InputError as e:       # one unusable value: that part is invalid, not the file
                parts[pid] = BadValue(str(e))
        target = eid
        if bank is not None and eid not in bank:
            target = _resolve(bank, eid)
            if target is None:
                sub.warnings.append(_unknown(i18n.t("ans.unknown_ex", eid=eid), eid, list(bank)))
                continue
        if bank is not None:
            valid = bank[target].part_ids
            for pid in list(parts):
                if pid not in valid:
                    alias = part_alias(str(pid))
                    if alias in valid and alias not in parts:
                        parts[alias] = parts.pop(pid)       # "а" (Cyrillic), "(b)", "C" -> a, b, c
                        continue
                    sub.warnings.append(_unknown(i18n.t("ans.unknown_part", eid=target, pid=pid),
                                                 str(pid), valid))
        merged = sub.answers.setdefault(target, {})
        merged.update({str(k): v for k, v in parts.items()})
    return sub


#: (а), (б), (в), (г), (д), (ѓ) number parts in Macedonian (a–f); с and е look like c and e
_CYRILLIC_PARTS = str.maketrans("абвгдѓсе", "abcdefce")


def part_alias(pid: str) -> str:
    """A part name as students write it: ``(b)``, ``b)``, ``B``, Cyrillic ``б`` -> ``b``."""
    return pid.strip().strip("().").strip().lower().translate(_CYRILLIC_PARTS)


def _printable(text: str) -> str:
    """Control characters dropped (an id "\x1b[2J" must not clear the instructor's terminal)."""
    import unicodedata
    return "".join(ch for ch in text if unicodedata.category(ch) != "Cc")


def _resolve(bank, eid: str) -> str | None:
    try:
        return bank.resolve(eid)
    except (InputError, AttributeError):
        return None


def _unknown(msg: str, got: str, valid: list[str]) -> str:
    close = difflib.get_close_matches(got, valid, n=1, cutoff=0.5)
    if close:
        return msg + " " + i18n.t("ans.did_you_mean", name=close[0])
    return msg


def read_answer_file(path: str, bank=None, stdin=None) -> Submission:
    """Read and check one answer file; raises :class:`InputError` if it cannot be used."""
    data = read_bytes(path, stdin)
    if not data.lstrip(b"\xef\xbb\xbf").strip():
        return Submission(path=path, empty=True)
    obj = parse_text(data, _sniff(path, data))
    return build_submission(obj, path, bank)


def load_submission(path: str, bank=None) -> Submission:
    """Like :func:`read_answer_file` but never raises: an unusable file gets ``error`` set."""
    try:
        sub = read_answer_file(path, bank)
        if sub.empty:          # in a batch, an empty file is a row that says so (issue 9 item 10)
            sub.error = i18n.t("ans.empty")
        return sub
    except InputError as e:
        return Submission(path=path, error=str(e))
    except (RecursionError, MemoryError):
        return Submission(path=path, error=i18n.t("ans.too_deep", max=MAX_DEPTH))
    except Exception as e:  # a hostile file must never stop a batch
        return Submission(path=path, error=f"{type(e).__name__}: {e}")


# ---------------------------------------------------------------- time bound

@contextlib.contextmanager
def deadline(seconds: float = ANSWER_SECONDS) -> Iterator[None]:
    """Raise :class:`LimitError` if the block uses more than ``seconds`` of CPU time (main
    thread, POSIX): :func:`robocalc.errors.time_limit`, with the checker's message.

    CPU time, not wall-clock: a verdict must not depend on how loaded the machine is (a class
    graded with ``--jobs`` beside other work gets the verdicts it gets alone).
    """
    from robocalc.errors import time_limit

    with time_limit(seconds, lambda: LimitError(i18n.t("ans.time", s=seconds)), cpu=True):
        yield


i18n.register({
    "ans.not_file": {"en": "{path}: no such file", "mk": "{path}: нема таква датотека"},
    "ans.not_regular": {"en": "{path}: not a regular file (a device, a FIFO or a socket): not read",
                        "mk": "{path}: не е обична датотека (уред, FIFO или сокет): не е прочитана"},
    "ans.broken_link": {"en": "{path}: a symbolic link to nothing", "mk": "{path}: симболичка врска кон ништо"},
    "ans.link_loop": {"en": "{path}: a loop of symbolic links", "mk": "{path}: јамка од симболички врски"},
    "ans.empty": {"en": "the answer file is empty", "mk": "датотеката со одговори е празна"},
    "ans.unreadable": {"en": "{path}: cannot read ({msg})", "mk": "{path}: не може да се прочита ({msg})"},
    "ans.too_big": {"en": "answer file too large ({size} bytes, at most {max})",
                    "mk": "датотеката со одговори е преголема ({size} бајти, најмногу {max})"},
    "ans.utf8": {"en": "not UTF-8 text (bad byte at offset {pos})",
                 "mk": "не е UTF-8 текст (погрешен бајт на позиција {pos})"},
    "ans.too_deep": {"en": "nested too deeply (more than {max} levels)",
                     "mk": "премногу вгнездено (повеќе од {max} нивоа)"},
    "ans.key_too_deep": {"en": "a dotted key of more than {max} parts", "mk": "клуч со точки од повеќе од {max} делови"},
    "ans.too_many": {"en": "too many answers or values in one file", "mk": "премногу одговори или вредности во датотеката"},
    "ans.syntax": {"en": "not valid {fmt}: {msg}", "mk": "не е валиден {fmt}: {msg}"},
    "ans.shape": {"en": "an answer file is a table with [student] and [answers.\"<exercise>\"]",
                  "mk": "датотеката со одговори е табела со [student] и [answers.\"<задача>\"]"},
    "ans.student": {"en": "[student] must be a table (id, name)", "mk": "[student] мора да биде табела (id, name)"},
    "ans.exercise_table": {"en": "answers.{eid} must be a table of parts (a = \"...\")",
                           "mk": "answers.{eid} мора да биде табела на делови (a = \"...\")"},
    "ans.not_finite": {"en": "{what}: NaN or infinity is not an answer", "mk": "{what}: NaN или бесконечност не е одговор"},
    "ans.bad_value": {"en": "{where}: a {got} is not an answer value", "mk": "{where}: {got} не е вредност на одговор"},
    "ans.unknown_top": {"en": "unknown table {name!r} ignored", "mk": "непозната табела {name!r} е игнорирана"},
    "ans.unknown_ex": {"en": "no exercise {eid!r}: answers ignored.", "mk": "нема задача {eid!r}: одговорите се игнорирани."},
    "ans.unknown_part": {"en": "{eid} has no part {pid!r}: answer ignored.",
                         "mk": "{eid} нема дел {pid!r}: одговорот е игнориран."},
    "ans.did_you_mean": {"en": "Did you mean {name!r}?", "mk": "Дали мислевте на {name!r}?"},
    "ans.not_regular_out": {"en": "{path}: cannot write: not a regular file (a device, a symbolic link or a folder), not replaced",
                            "mk": "{path}: не може да се запише: не е обична датотека (уред, симболичка врска или папка), не е заменета"},
    "ans.unwritable": {"en": "{path}: cannot write ({msg})", "mk": "{path}: не може да се запише ({msg})"},
    "ans.number_too_long": {"en": "a number of more than {n} digits is not an answer",
                            "mk": "број со повеќе од {n} цифри не е одговор"},
    "ans.time": {"en": "time limit of {s} s exceeded", "mk": "надминато временско ограничување од {s} s"},
})


# ---------------------------------------------------------------- writing (robocalc key)

_BARE = set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-")


def _toml_key(k: str) -> str:
    return k if k and set(k) <= _BARE else _toml_str(k)


def _toml_str(s: str) -> str:
    out = ['"']
    for ch in s:
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError("non-finite value in an answer file")
        return repr(v)
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_toml_key(str(k))} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def dump_answer_file(answers: dict[str, dict[str, Any]], student: dict[str, str] | None = None,
                     header: list[str] | None = None) -> str:
    """Deterministic TOML text of an answer file (the order of ``answers`` is kept)."""
    lines = [f"# {h}" if h else "#" for h in (header or [])]
    if lines:
        lines.append("")
    if student:
        lines.append("[student]")
        lines += [f"{_toml_key(k)} = {_toml_str(str(v))}" for k, v in student.items()]
        lines.append("")
    for eid, parts in answers.items():
        lines.append(f"[answers.{_toml_key(eid)}]")
        lines += [f"{_toml_key(pid)} = {_toml_value(v)}" for pid, v in parts.items()]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def _target_mode(path: Path) -> int:
    """The permissions the written file gets: those of the regular file it replaces, else the
    user's umask applied to 0666 (mkstemp's 0600 made a gradebook unreadable to the group).
    A target that is not a regular file (a device, a FIFO, a symbolic link, a folder) is refused:
    replacing it would turn /dev/full or a link into a plain file (issue 9 item 11)."""
    import os
    import stat

    try:
        st = os.lstat(path)
    except FileNotFoundError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask
    if not stat.S_ISREG(st.st_mode):
        raise InputError(i18n.t("ans.not_regular_out", path=str(path)))
    return stat.S_IMODE(st.st_mode)


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write ``path`` through a temporary file in the same directory and ``os.replace``."""
    write_together([(path, data)])


def write_together(outputs: list[tuple[str | Path, str | bytes]]) -> None:
    """Write every ``(path, data)`` to a temporary file beside its path first, then rename them
    all, last of all: a run killed while writing leaves the old outputs (or none), never a new
    CSV beside an old JSONL (issue 9 item 8). An output that cannot be written is exit 2."""
    import os
    import tempfile

    temps: list[tuple[str, Path]] = []

    def unwritable(path, e):
        return InputError(i18n.t("ans.unwritable", path=str(path), msg=e.strerror or str(e)))

    try:
        for path, data in outputs:
            path = Path(path)
            raw = data.encode("utf-8") if isinstance(data, str) else data
            try:
                mode = _target_mode(path)
                path.parent.mkdir(parents=True, exist_ok=True)
                fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
            except OSError as e:
                raise unwritable(path, e) from None
            temps.append((tmp, path))
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(raw)
                    os.fchmod(f.fileno(), mode)
            except OSError as e:
                raise unwritable(path, e) from None
        for tmp, path in temps:
            try:
                os.replace(tmp, path)
            except OSError as e:
                raise unwritable(path, e) from None
        temps = []
    finally:
        for tmp, _ in temps:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
