"""``robocalc check | grade | key``: the exercise checker on the command line.

Exit codes: 0 every graded part correct; 1 some part not correct (partial, incorrect, invalid,
missing, undecided); 2 bad usage or an unreadable answer file (``check``).
"""

from __future__ import annotations

import sys
from typing import List, Optional

import typer

from robocalc import errors, i18n
from robocalc.cli import options

t = i18n.t

i18n.register({
    "ck.exercise": {"en": "exercise", "mk": "задача"},
    "ck.part": {"en": "part", "mk": "дел"},
    "ck.verdict": {"en": "verdict", "mk": "оценка"},
    "ck.score": {"en": "score", "mk": "поени"},
    "ck.why": {"en": "explanation", "mk": "објаснување"},
    "ck.hint": {"en": "hint", "mk": "совет"},
    "ck.title": {"en": "Check of {file}", "mk": "Проверка на {file}"},
    "ck.total": {"en": "total: {score} / {max} ({pct} %)", "mk": "вкупно: {score} / {max} ({pct} %)"},
    "ck.nothing": {"en": "no answers to exercises of the bank in {file}",
                   "mk": "нема одговори на задачи од збирката во {file}"},
    "ck.graded": {"en": "graded {n} file(s): {ok} all correct, {bad} invalid -> {out}",
                  "mk": "оценети {n} датотеки: {ok} целосно точни, {bad} неважечки -> {out}"},
    "ck.no_files": {"en": "no answer files (*.toml, *.json) found", "mk": "не се најдени датотеки со одговори (*.toml, *.json)"},
    "ck.not_all": {"en": "{bad} of {n} {what} not correct", "mk": "{bad} од {n} {what} не се точни"},
    "ck.parts": {"en": "parts", "mk": "делови"},
    "ck.files": {"en": "files", "mk": "датотеки"},
    "ck.key_written": {"en": "key of {n} exercises written to {out}", "mk": "клучот за {n} задачи е запишан во {out}"},
})

class NotAllCorrect(errors.RobocalcError):
    """Exit 1 after a check/grade whose answers are not all correct.

    (``typer.Exit(1)`` is swallowed by ``main`` — click returns it in non-standalone mode —
    so the code travels as a RobocalcError; its message is the one summary line on stderr.)
    """

    exit_code = errors.EXIT_NOT_ALL_CORRECT


def _finish(ok: bool, n_bad: int, n: int, what: str) -> None:
    if not ok:
        raise NotAllCorrect(t("ck.not_all", bad=n_bad, n=n, what=t(what)))


_STYLE = {"correct": "green", "partial": "yellow", "incorrect": "red", "invalid": "magenta",
          "missing": "dim", "undecided": "cyan"}


def _bank():
    from robocalc.checker.bank import load_bank
    return load_bank()


def _pct(score: float, mx: float) -> str:
    from robocalc.checker.gradebook import _score
    return _score(100.0 * score / mx if mx else 0.0)


def cmd_check(
    file: str = typer.Argument(..., help="Answer file (TOML or JSON); - reads stdin."),
    exercise: Optional[str] = typer.Option(None, "--exercise", "-e", help="Grade only this exercise (e.g. ex-2.4)."),
    all_parts: bool = typer.Option(False, "--all", help="Grade every exercise of the bank (unanswered = missing)."),
) -> None:
    """Check a student's answers: a verdict, score and explanation per part.

    robocalc check answers/samples/01-all-right.toml
    """
    from robocalc.checker.answers import read_answer_file
    from robocalc.checker.gradebook import _score
    from robocalc.checker.grading import grade_submission
    from robocalc.checker.verdict import status_label
    from robocalc.cli.output import Result, emit, warn

    bank = _bank()
    sub = read_answer_file(file, bank)          # InputError -> exit 2
    for w in sub.warnings:
        warn(w)
    res = grade_submission(sub, bank, exercise=exercise, answered_only=not all_parts)
    rows = [p.to_dict() for p in res.parts]
    meta = {"student": res.student_id, "name": res.student_name, "file": file, "status": res.status,
            "score": round(res.score, 6), "max": round(res.max_score, 6), "warnings": res.warnings,
            "columns": ["exercise", "part", "status", "score", "message", "hint"]}
    ok = bool(res.parts) and res.all_correct
    n_bad = sum(1 for p in res.parts if not p.verdict.ok)
    if options.current.json:
        emit(Result("table", rows, title=t("ck.title", file=file), meta=meta))
        _finish(ok, n_bad, len(res.parts), "ck.parts")
        return
    from rich import box
    from rich.table import Table
    from rich.text import Text

    from robocalc.cli.output import console

    con = console()
    if not res.parts:
        con.print(t("ck.nothing", file=file))
        _finish(ok, n_bad, len(res.parts), "ck.parts")
    tbl = Table(title=t("ck.title", file=file) + (f" — {res.student_id}" if res.student_id != "-" else ""),
                box=box.SIMPLE_HEAD, show_lines=False)
    for c, kw in ((t("ck.exercise"), {}), (t("ck.part"), {}), (t("ck.verdict"), {}),
                  (t("ck.score"), {"justify": "right"}), (t("ck.why"), {"overflow": "fold"})):
        tbl.add_column(c, **kw)
    for p in res.parts:
        v = p.verdict
        why = Text(v.message)
        if v.hint:
            why.append(f"\n→ {v.hint}", style="italic")
        tbl.add_row(p.exercise, p.part, Text(status_label(v.status), style=_STYLE.get(v.status, "")),
                    _score(v.score * p.points), why)
    con.print(tbl)
    con.print(t("ck.total", score=_score(res.score), max=_score(res.max_score), pct=_pct(res.score, res.max_score)))
    _finish(ok, n_bad, len(res.parts), "ck.parts")


def cmd_grade(
    paths: List[str] = typer.Argument(..., help="Answer files and/or directories (searched recursively)."),
    out: Optional[str] = typer.Option(None, "--out", "-o", help="Gradebook CSV (default: print to stdout)."),
    jsonl: Optional[str] = typer.Option(None, "--jsonl", help="Also write one JSON object per student."),
    reports: Optional[str] = typer.Option(None, "--reports", help="Also write a Markdown report per student here."),
    jobs: Optional[int] = typer.Option(None, "--jobs", "-j", min=1, max=256, help="Processes (default: all cores)."),
) -> None:
    """Grade many answer files into a gradebook (a row per student, a column per exercise.part).

    robocalc grade answers/samples --out gradebook.csv --jsonl gradebook.jsonl
    """
    from robocalc.checker.gradebook import collect, grade_files, write_outputs
    from robocalc.checker.grading import columns

    files = collect(paths)
    if not files:
        raise errors.InputError(t("ck.no_files"))
    bank = _bank()
    cols = columns(bank)
    bar = None
    if sys.stderr.isatty() and not options.current.json:
        from rich.progress import Progress

        bar = Progress(transient=True)
        task = bar.add_task("grading", total=len(files))
        bar.start()
    try:
        results = grade_files(files, root=str(bank.root) if bank.root else None, jobs=jobs,
                              progress=(lambda n: bar.advance(task, n)) if bar else None)
    finally:
        if bar:
            bar.stop()
    text = write_outputs(results, cols, out=out, jsonl=jsonl, reports=reports)
    if text is not None:
        sys.stdout.write(text)
    else:
        ok = sum(1 for r in results if r["status"] == "correct")
        bad = sum(1 for r in results if r["status"] == "invalid")
        if options.current.json:
            import json
            sys.stdout.write(json.dumps({"kind": "record", "title": "grade", "value": {
                "files": len(results), "all_correct": ok, "invalid": bad, "out": out}, "notes": [],
                "meta": {}}, ensure_ascii=False) + "\n")
        else:
            sys.stderr.write(t("ck.graded", n=len(results), ok=ok, bad=bad, out=out) + "\n")
    n_bad = sum(1 for r in results if r["status"] != "correct")
    _finish(n_bad == 0, n_bad, len(results), "ck.files")


def key_text(bank) -> str:
    """The generated key in the answer-file format (deterministic)."""
    from robocalc.checker.answers import dump_answer_file
    from robocalc.checker.kinds import key_to_raw

    answers = {}
    for eid in bank:
        ex = bank[eid]
        if not ex.auto_gradable:
            continue
        try:
            key = bank.key(eid)
            answers[eid] = {p.id: key_to_raw(p.kind, key[p.id], p) for p in ex.parts}
        except (errors.RobocalcError, ValueError, TypeError, KeyError, ArithmeticError) as e:
            from robocalc.cli.output import warn
            warn(f"{eid}: {e}")     # a broken bank entry is left out, not a broken key file
    header = ["Generated by `robocalc key` from exercises/*.toml — do not edit by hand.",
              "Values in calculator syntax at full precision; bare angles are degrees unless a part says unit = \"rad\".",
              "`robocalc check answers/key.toml` grades every part correct."]
    return dump_answer_file(answers, {"id": "key", "name": "robocalc key"}, header)


def cmd_key(
    out: Optional[str] = typer.Option(None, "--out", "-o", help="Write here (default: print to stdout)."),
) -> None:
    """Write the key of every auto-gradable exercise in the answer-file format.

    robocalc key --out answers/key.toml
    """
    from robocalc.checker.answers import write_atomic

    bank = _bank()
    text = key_text(bank)
    if out:
        write_atomic(out, text)
        sys.stderr.write(t("ck.key_written", n=text.count("[answers."), out=out) + "\n")
    else:
        sys.stdout.write(text)


def register(app: typer.Typer) -> None:
    app.command("check")(cmd_check)
    app.command("grade")(cmd_grade)
    app.command("key")(cmd_key)
