"""Batch grading: many answer files -> a gradebook (CSV, JSON Lines, Markdown reports).

Deterministic: files are graded in sorted path order (in parallel across processes, results
kept in that order), no timestamps are written, and every file is replaced atomically, so a
rerun gives byte-identical output. An unreadable or hostile file becomes an ``invalid`` row.
"""

from __future__ import annotations

import io
import json
import os
import re
from pathlib import Path
from typing import Any, Callable, Iterable

from robocalc import i18n
from robocalc.checker.answers import write_together
from robocalc.checker.verdict import status_label

ANSWER_SUFFIXES = (".toml", ".json")


def collect(paths: Iterable[str]) -> list[str]:
    """Answer files named or found (recursively) in the directories named, sorted, unique."""
    from robocalc.errors import InputError

    out: set[str] = set()
    for p in paths:
        pp = Path(p)
        if pp.is_dir():
            # every answer-file name that is not a folder: a symlink loop, a link to a device or
            # to nothing becomes an invalid row with its reason, not a file silently left out
            out.update(str(f) for f in pp.rglob("*")
                       if f.suffix.lower() in ANSWER_SUFFIXES and not _is_dir(f))
        elif pp.exists() or p == "-":
            out.add(str(pp) if p != "-" else "-")
        else:
            raise InputError(i18n.t("gb.no_such", path=p))
    return sorted(out)


def _is_dir(path: Path) -> bool:
    try:
        return path.is_dir()
    except OSError:
        return False


# ---------------------------------------------------------------- grading (one process each)

_worker_bank = None


def _die_with_parent(parent: int) -> None:
    """End this worker when ``grade`` ends, however it ends (SIGTERM, SIGKILL): an orphaned
    worker held the caller's pipes open and a CI step hung (issue 9 item 8). Linux: the kernel
    sends SIGKILL when the parent dies (PR_SET_PDEATHSIG); elsewhere a thread watches the parent."""
    import signal
    import sys
    import threading
    import time

    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            if libc.prctl(1, int(signal.SIGKILL), 0, 0, 0) == 0:    # PR_SET_PDEATHSIG = 1
                if os.getppid() != parent:      # the parent died before prctl took effect
                    os._exit(1)
                return
        except (OSError, AttributeError):
            pass

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="robocalc-parent-watch").start()


def _init(root: str | None, lang: str | None, parent: int | None = None) -> None:
    global _worker_bank
    from robocalc.checker.bank import load_bank

    if parent is not None:
        _die_with_parent(parent)
    i18n.set_lang(lang)
    _worker_bank = load_bank(root)


def grade_path(path: str, bank=None) -> dict[str, Any]:
    """Grade one file into a plain dict (never raises for a bad file)."""
    from robocalc.checker.answers import load_submission
    from robocalc.checker.grading import grade_submission

    bank = bank if bank is not None else _worker_bank
    sub = load_submission(path, bank)
    try:
        res = grade_submission(sub, bank)
    except Exception as e:  # a file that trips the engine is reported, the batch goes on
        from robocalc.checker.grading import SubmissionResult
        res = SubmissionResult(path, sub.student_id, sub.student_name, error=f"{type(e).__name__}: {e}")
    return res.to_dict()


def _grade_in_worker(path: str) -> dict[str, Any]:
    return grade_path(path)


def grade_files(paths: list[str], *, root: str | None = None, jobs: int | None = None,
                progress: Callable[[int], None] | None = None) -> list[dict[str, Any]]:
    """Grade ``paths`` (in this order) on ``jobs`` processes (default: all cores)."""
    from robocalc.checker.bank import load_bank

    jobs = max(1, jobs or os.cpu_count() or 1)
    lang = i18n.get_lang()
    # multiprocessing (with logging, socket, tempfile) only where processes are used: `check`
    # imports this module too, and starts faster without it (issue 9 item 3)
    from concurrent.futures import ProcessPoolExecutor
    from concurrent.futures.process import BrokenProcessPool

    out: list[dict[str, Any]] = []
    if jobs == 1 or len(paths) < 2 * jobs:
        bank = load_bank(root)
        for p in paths:
            out.append(grade_path(p, bank))
            if progress:
                progress(1)
        return out
    chunk = max(1, len(paths) // (jobs * 8))
    try:
        with ProcessPoolExecutor(max_workers=jobs, initializer=_init, initargs=(root, lang, os.getpid())) as ex:
            for r in ex.map(_grade_in_worker, paths, chunksize=chunk):
                out.append(r)
                if progress:
                    progress(1)
    except BrokenProcessPool:
        # a worker died (killed, out of memory): grade the rest one file per process, so the
        # file that kills its process becomes an invalid row and the batch goes on
        for p in paths[len(out):]:
            out.append(_grade_isolated(p, root, lang))
            if progress:
                progress(1)
    return out


def _grade_isolated(path: str, root: str | None, lang: str) -> dict[str, Any]:
    from concurrent.futures import ProcessPoolExecutor
    from concurrent.futures.process import BrokenProcessPool

    try:
        with ProcessPoolExecutor(max_workers=1, initializer=_init, initargs=(root, lang, os.getpid())) as ex:
            return ex.submit(_grade_in_worker, path).result()
    except BrokenProcessPool:
        from robocalc.checker.grading import SubmissionResult
        return SubmissionResult(path, Path(path).stem, error=i18n.t("gb.crashed")).to_dict()


# ---------------------------------------------------------------- one submission per student

def _mtime(path: str) -> float:
    try:
        return os.stat(path).st_mtime
    except OSError:
        return float("-inf")


def newest_per_student(results: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Policy (docs/commands/checker.md): when several files carry the same student id, the
    newest submission counts — the latest file modification time, ties by the file name (the
    last in sorted order) — and the others are superseded. Returns (kept rows in their order,
    ``[{"student", "kept", "superseded": [files]}]``). Rows without an id (``-``) are all kept."""
    groups: dict[str, list[int]] = {}
    for i, r in enumerate(results):
        if r["student"] not in ("", "-"):
            groups.setdefault(r["student"], []).append(i)
    dropped: set[int] = set()
    dups = []
    for sid, idx in groups.items():
        if len(idx) < 2:
            continue
        keep = max(idx, key=lambda i: (_mtime(results[i]["file"]), results[i]["file"]))
        others = [i for i in idx if i != keep]
        dropped.update(others)
        dups.append({"student": sid, "kept": results[keep]["file"],
                     "superseded": sorted(results[i]["file"] for i in others)})
    kept = [r for i, r in enumerate(results) if i not in dropped]
    for r in kept:
        d = next((d for d in dups if d["kept"] == r["file"] and d["student"] == r["student"]), None)
        if d is not None:
            r["superseded"] = d["superseded"]
    return kept, dups


# ---------------------------------------------------------------- the assignment

def assignment(results: list[dict[str, Any]]) -> list[str]:
    """Exercises answered in at least one file of the batch (in book order): the assignment.

    A gradebook over the whole bank would give every student 0 for the exercises nobody was set.
    """
    seen: dict[str, None] = {}
    for r in results:
        for p in r["parts"]:
            if p["status"] != "missing":
                seen.setdefault(p["exercise"], None)
    order = {}
    for r in results:
        for p in r["parts"]:
            order.setdefault(p["exercise"], len(order))
    return sorted(seen, key=order.__getitem__)


def restrict(results: list[dict[str, Any]], exercises: Iterable[str]) -> list[dict[str, Any]]:
    """Keep only the parts of ``exercises``; score, max and status recomputed from them."""
    keep = set(exercises)
    out = []
    for r in results:
        r = dict(r)
        r["parts"] = [p for p in r["parts"] if p["exercise"] in keep]
        r["score"] = round(sum(p["points"] * p["score"] for p in r["parts"]), 6)
        r["max"] = round(sum(p["points"] for p in r["parts"]), 6)
        if r.get("error"):
            r["status"] = "invalid"
        elif r["parts"] and all(p["status"] == "correct" for p in r["parts"]):
            r["status"] = "correct"
        else:
            r["status"] = "partial" if r["score"] > 0 else "incorrect"
        out.append(r)
    return out


# ---------------------------------------------------------------- outputs

def printable(text: Any, keep: str = "") -> str:
    """``text`` safe to show and to encode: a byte of a file name that is not UTF-8 (a lone
    surrogate from ``os.fsdecode``) as ``\\xff``, a control character (ESC clears a terminal
    on ``cat``) as ``\\x1b`` / ``\\n``, an invisible or bidirectional format character (U+202E
    reverses the text after it) as ``\\u202e``; the characters of ``keep`` stay (issue 9 items 5, 12)."""
    import unicodedata

    text = str(text)
    if text.isprintable() and text.isascii():
        return text
    out = []
    for ch in text:
        o = ord(ch)
        if ch in keep:
            out.append(ch)
        elif 0xDC80 <= o <= 0xDCFF:          # surrogateescape: the raw byte
            out.append(f"\\x{o - 0xDC00:02x}")
        elif 0xD800 <= o <= 0xDFFF:
            out.append(f"\\u{o:04x}")
        elif unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp"):
            out.append({"\n": "\\n", "\t": "\\t", "\r": "\\r"}.get(ch)
                       or (f"\\x{o:02x}" if o < 0x100 else f"\\u{o:04x}"))
        else:
            out.append(ch)
    return "".join(out)


def _printable_all(obj: Any, keep: str = "") -> Any:
    """Every text of a result (keys too) through :func:`printable`."""
    if isinstance(obj, str):
        return printable(obj, keep)
    if isinstance(obj, dict):
        return {printable(k, keep) if isinstance(k, str) else k: _printable_all(v, keep)
                for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_printable_all(v, keep) for v in obj]
    return obj


def _score(x: float) -> str:
    s = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("", "-0") else s


PERCENT_DIGITS = 1     # the gradebook's percent: one decimal (15.7895 -> 15.8), documented


def _percent(x: float) -> str:
    s = f"{round(x, PERCENT_DIGITS):.{PERCENT_DIGITS}f}".rstrip("0").rstrip(".")
    return "0" if s in ("", "-0") else s


def _cell(s: Any) -> str:
    """A text cell a spreadsheet will not run: a leading = + - @ (a formula, e.g. a student id
    ``=HYPERLINK(...)``) gets a ' in front (OWASP CSV injection); ``-`` alone stays."""
    s = str(s)
    if s[:1] in ("=", "+", "@", "\t", "\r") or (s[:1] == "-" and len(s) > 1):
        return "'" + s
    return s


def csv_text(results: list[dict[str, Any]], columns: list[str]) -> str:
    """One row per submission: student, name, file, status, a score per exercise.part, then a
    status per exercise.part (``<part>:status``: a 0 may be incorrect, invalid, missing or
    undecided), totals; the percent to :data:`PERCENT_DIGITS` decimals."""
    import csv          # here: `robocalc check` uses this module but writes no CSV (start-up, issue 9 item 3)

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "name", "file", "status", *columns, *[f"{c}:status" for c in columns],
                "total", "max", "percent", "error"])
    for r in results:
        scores = {f"{p['exercise']}.{p['part']}": p["score"] for p in r["parts"]}
        statuses = {f"{p['exercise']}.{p['part']}": p["status"] for p in r["parts"]}
        maxs = sum(p["points"] for p in r["parts"]) if r["parts"] else 0.0
        pct = 100.0 * r["score"] / maxs if maxs else 0.0
        missing = "invalid" if r.get("error") else "missing"
        w.writerow([_cell(r["student"]), _cell(r["name"]), _cell(r["file"]), r["status"],
                    *[_score(scores.get(c, 0.0)) for c in columns],
                    *[statuses.get(c, missing) for c in columns],
                    _score(r["score"]), _score(r["max"]), _percent(pct), _cell(r.get("error", ""))])
    return buf.getvalue()


def summary_text(results: list[dict[str, Any]], columns: list[str]) -> str:
    """Item analysis: per exercise.part the mean score, the count of each status and of each
    recognised mistake (answer note ``code``), most frequent first."""
    import csv

    from robocalc.checker.verdict import STATUSES

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["part", "answered", "mean_score", *STATUSES, "mistakes", "mistake_names"])
    stats: dict[str, dict[str, Any]] = {c: {"n": 0, "sum": 0.0, "st": {}, "codes": {}} for c in columns}
    for r in results:
        for p in r["parts"]:
            c = stats.setdefault(f"{p['exercise']}.{p['part']}", {"n": 0, "sum": 0.0, "st": {}, "codes": {}})
            c["st"][p["status"]] = c["st"].get(p["status"], 0) + 1
            if p["status"] != "missing":
                c["n"] += 1
                c["sum"] += p["score"]
            code = p.get("code")
            if code and p["status"] != "correct" and code not in ("missing", "invalid"):
                c["codes"][code] = c["codes"].get(code, 0) + 1
    for col, c in stats.items():
        codes = "; ".join(f"{k}: {v}" for k, v in sorted(c["codes"].items(), key=lambda kv: (-kv[1], kv[0])))
        names = "; ".join(f"{mistake_name(k)}: {v}"
                          for k, v in sorted(c["codes"].items(), key=lambda kv: (-kv[1], kv[0])))
        w.writerow([col, c["n"], _score(c["sum"] / c["n"]) if c["n"] else "",
                    *[c["st"].get(s, 0) for s in STATUSES], codes, _cell(names)])
    return buf.getvalue()


def mistake_name(code: str) -> str:
    """A mistake's answer-note code as a teacher reads it, in the current language
    (``R.transposed`` -> "transposed matrix"); a typical mistake of the bank (``alt.<slug>``)
    by its name; an unknown code as it is."""
    if code.startswith("alt."):
        return i18n.t("gb.m.alt", name=code[4:].replace("_", " "))
    key = f"gb.m.{code}"
    text = i18n.t(key)
    return code if text == key else text


def jsonl_text(results: list[dict[str, Any]]) -> str:
    return "".join(json.dumps(r, ensure_ascii=False, sort_keys=True) + "\n" for r in results)


_MD_SPECIAL = re.compile(r"([\\`*\[\]<>])")    # HTML, links and images, emphasis, code spans


def md(text: Any) -> str:
    """Text from a file (a name, a message quoting an answer) as literal Markdown: control and
    bidirectional characters escaped (:func:`printable`), then every character Markdown or HTML
    would act on backslash-escaped, so ``<script>`` or ``[x](http://...)`` is shown, not run
    (issue 9 item 12)."""
    return _MD_SPECIAL.sub(r"\\\1", printable(text))


def md_code(text: Any) -> str:
    """Text as a Markdown code span (shown verbatim, HTML inert): fenced by one backtick more
    than the longest run inside it."""
    text = printable(text)
    fence = "`" * (1 + max((len(m) for m in re.findall(r"`+", text)), default=0))
    pad = " " if "`" in text else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def report_markdown(r: dict[str, Any]) -> str:
    """A student's feedback report: one section per exercise, a line per part."""
    lines = [f"# {i18n.t('gb.report')}: {md(r['student'])}" + (f" ({md(r['name'])})" if r["name"] else ""), ""]
    lines.append(f"- {i18n.t('gb.file')}: {md_code(r['file'])}")
    lines.append(f"- {i18n.t('gb.total')}: {_score(r['score'])} / {_score(r['max'])}")
    if r.get("error"):
        lines.append(f"- {status_label('invalid')}: {md(r['error'])}")
    for w in r.get("warnings", []):
        lines.append(f"- {i18n.t('warning')}: {md(w)}")
    if r.get("superseded"):
        lines.append(f"- {i18n.t('gb.superseded', files=', '.join(map(md, r['superseded'])))}")
    current = None
    for p in r["parts"]:
        if p["exercise"] != current:
            current = p["exercise"]
            lines += ["", f"## {md(current)}", ""]
        line = f"- **{md(p['part'])}** — {status_label(p['status'])} ({_score(p['score'])}): {md(p['message'])}"
        if p.get("hint"):
            line += f" — *{md(p['hint'])}*"
        lines.append(line)
    return "\n".join(lines) + "\n"


def _safe_name(s: str) -> str:
    s = re.sub(r"[^A-Za-z0-9._-]+", "_", s).strip("._") or "student"
    return s[:80]


def report_names(results: list[dict[str, Any]]) -> list[str]:
    """File names of the reports: the answer file's stem, made unique in order (``ana.md``,
    ``ana-2.md`` ..., never the name of another file's report, e.g. that of ``ana-2.toml``)."""
    taken: set[str] = set()
    names = []
    for r in results:
        base = _safe_name(Path(r["file"]).stem if r["file"] != "-" else r["student"])
        name, n = f"{base}.md", 1
        while name.lower() in taken:
            n += 1
            name = f"{base}-{n}.md"
        taken.add(name.lower())
        names.append(name)
    return names


def write_outputs(results: list[dict[str, Any]], columns: list[str], *, out: str | None,
                  jsonl: str | None = None, reports: str | None = None,
                  summary: str | None = None, excel: bool = False) -> str | None:
    """Write the gradebook files (atomically); returns the CSV text if ``out`` is None.
    ``excel``: the CSV files start with a UTF-8 BOM, by which Excel knows them as UTF-8 (else
    it shows Cyrillic names as mojibake)."""
    bom = "\ufeff" if excel else ""
    # names and texts from the files (a name not UTF-8, ESC, U+202E) are written escaped: one
    # bad name must not lose the gradebook, nor act on the terminal of whoever reads it
    lined = _printable_all(results, keep="\n\t")
    results = _printable_all(results)
    text = bom + csv_text(results, columns)
    files: list[tuple[Any, str]] = []
    if out:
        files.append((out, text))
    if summary:
        files.append((summary, bom + summary_text(results, columns)))
    if jsonl:
        files.append((jsonl, jsonl_text(lined)))     # JSON escapes line ends itself
    if reports:
        files += [(Path(reports) / name, report_markdown(r)) for r, name in zip(results, report_names(results))]
    write_together(files)      # every output renamed together, last of all
    return None if out else text


i18n.register({
    "gb.no_such": {"en": "{path}: no such file or directory", "mk": "{path}: нема таква датотека или папка"},
    "gb.crashed": {"en": "grading this file stopped its process (resource limit?)",
                   "mk": "оценувањето на оваа датотека го запре процесот (ограничување на ресурси?)"},
    "gb.report": {"en": "Feedback", "mk": "Повратна информација"},
    "gb.file": {"en": "file", "mk": "датотека"},
    "gb.total": {"en": "total", "mk": "вкупно"},
    # readable names of the answer-note codes (summary.csv's mistake_names)
    "gb.m.K.opposite": {"en": 'the opposite axis (−k)', "mk": 'спротивна оска (−k)'},
    "gb.m.K.zero": {"en": 'a zero axis', "mk": 'нулта оска'},
    "gb.m.M.inverse": {"en": 'the inverse matrix', "mk": 'инверзна матрица'},
    "gb.m.M.transposed": {"en": 'the transposed matrix', "mk": 'транспонирана матрица'},
    "gb.m.Q.conjugate": {"en": 'the conjugate quaternion', "mk": 'конјугиран кватернион'},
    "gb.m.Q.scalar_last": {"en": 'the scalar written last', "mk": 'скаларот напишан последен'},
    "gb.m.Q.zero": {"en": 'a zero quaternion', "mk": 'нулти кватернион'},
    "gb.m.R.left_handed": {"en": 'a left-handed frame (det = −1)', "mk": 'лева координатна рамка (det = −1)'},
    "gb.m.R.not_orthonormal": {"en": 'not a rotation (not orthonormal)', "mk": 'не е ротација (не е ортонормирана)'},
    "gb.m.R.transposed": {"en": 'the transposed rotation', "mk": 'транспонирана ротација'},
    "gb.m.T.3x4": {"en": 'a 3×4 matrix (no last row)', "mk": 'матрица 3×4 (без последна редица)'},
    "gb.m.T.inverse": {"en": 'the inverse transform', "mk": 'инверзна трансформација'},
    "gb.m.T.last_row": {"en": 'a wrong last row', "mk": 'погрешна последна редица'},
    "gb.m.T.rot_transposed": {"en": 'the rotation part transposed', "mk": 'транспониран ротациски дел'},
    "gb.m.angle.atan": {"en": 'atan instead of atan2', "mk": 'atan наместо atan2'},
    "gb.m.angles.convention": {"en": 'another angle convention', "mk": 'друга конвенција на агли'},
    "gb.m.angles.order": {"en": 'the angles in another order', "mk": 'аглите по друг редослед'},
    "gb.m.decimal_point": {"en": 'a decimal comma or misplaced point', "mk": 'децимална запирка или поместена точка'},
    "gb.m.poly.order": {"en": 'the coefficients in reverse order', "mk": 'коефициентите по обратен редослед'},
    "gb.m.sign.all": {"en": 'every sign wrong', "mk": 'сите знаци погрешни'},
    "gb.m.sign.angle": {"en": "the angle's sign wrong", "mk": 'погрешен знак на аголот'},
    "gb.m.sign.entry": {"en": 'a sign wrong', "mk": 'погрешен знак'},
    "gb.m.sign.value": {"en": 'the sign wrong', "mk": 'погрешен знак на вредноста'},
    "gb.m.unit.degrees": {"en": 'degrees where radians are asked', "mk": 'степени наместо радијани'},
    "gb.m.unit.radians": {"en": 'radians where degrees are asked', "mk": 'радијани наместо степени'},
    "gb.m.set.missing_branch": {"en": 'a solution branch missing', "mk": 'недостасува гранка на решението'},
    "gb.m.shape": {"en": 'the wrong shape', "mk": 'погрешна форма'},
    "gb.m.choice": {"en": 'another choice', "mk": 'друг избор'},
    "gb.m.error": {"en": 'the answer cannot be evaluated', "mk": 'одговорот не може да се пресмета'},
    "gb.m.key": {"en": 'the key cannot be computed', "mk": 'клучот не може да се пресмета'},
    "gb.m.limit": {"en": 'beyond a size or time bound', "mk": 'над ограничување на големина или време'},
    "gb.m.sym.domain": {"en": 'undefined at some points', "mk": 'недефиниран во некои точки'},
    "gb.m.sym.points": {"en": 'another expression', "mk": 'друг израз'},
    "gb.m.ecf": {"en": 'carried forward from a wrong earlier part', "mk": 'пренесено од погрешен претходен дел'},
    "gb.m.alt": {"en": "typical mistake: {name}", "mk": "типична грешка: {name}"},
    "gb.superseded": {"en": "this is the newest of the files of this student; not counted: {files}",
                      "mk": "ова е најновата од датотеките на овој студент; не се бројат: {files}"},
    "gb.duplicate": {"en": "student {student}: {n} files; the newest counts ({kept}), not counted: {files}",
                     "mk": "студент {student}: {n} датотеки; се брои најновата ({kept}), не се бројат: {files}"},
    "gb.duplicates": {"en": "{n} student(s) with more than one file: only the newest of each is counted",
                      "mk": "{n} студент(и) со повеќе од една датотека: се брои само најновата"},
})
