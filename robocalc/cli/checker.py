"""``robocalc check | grade | key``: the exercise checker on the command line.

Exit codes: 0 every graded part correct; 1 some part not correct (partial, incorrect, invalid,
missing, undecided); 2 bad usage or an unreadable answer file (``check``).
"""

from __future__ import annotations

import os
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
    "ck.empty": {"en": "{file} is empty: no answers to exercises of the bank",
                 "mk": "{file} е празна: нема одговори на задачи од збирката"},
    "ck.graded": {"en": "graded {n} file(s): {ok} all correct, {bad} invalid -> {out}",
                  "mk": "оценети {n} датотеки: {ok} целосно точни, {bad} неважечки -> {out}"},
    "ck.no_files": {"en": "no answer files (*.toml, *.json) found", "mk": "не се најдени датотеки со одговори (*.toml, *.json)"},
    "ck.not_all": {"en": "{bad} of {n} {what} not correct", "mk": "{bad} од {n} {what} не се точни"},
    "ck.parts": {"en": "parts", "mk": "делови"},
    "ck.files": {"en": "files", "mk": "датотеки"},
    "ck.st_no_key": {"en": "the key cannot be computed", "mk": "клучот не може да се пресмета"},
    "ck.st_alt_error": {"en": "a typical mistake cannot be computed", "mk": "типичната грешка не може да се пресмета"},
    "ck.st_alt_accepted": {"en": "the typical mistake {name!r} would be graded correct",
                           "mk": "типичната грешка {name!r} би била оценета како точна"},
    "ck.st_key_wrong": {"en": "the key is not graded correct", "mk": "клучот не е оценет како точен"},
    "ck.st_problems": {"en": "{n} problem(s) in the bank", "mk": "{n} проблем(и) во збирката"},
    "ck.st_ok": {"en": "{n} exercises: every key graded correct, no typical mistake accepted",
                 "mk": "{n} задачи: секој клуч е точен, ниедна типична грешка не е прифатена"},
    "ck.key_written": {"en": "key of {n} exercises written to {out}", "mk": "клучот за {n} задачи е запишан во {out}"},
})

def _not_all_correct(summary: str) -> None:
    """Exit 1 (not every answer correct) with the summary on stderr: a result, not an error."""
    sys.stderr.write(f"robocalc: {summary}\n")
    raise typer.Exit(errors.EXIT_NOT_ALL_CORRECT)


def _finish(ok: bool, n_bad: int, n: int, what: str, file: str = "", empty: bool = False) -> None:
    if not ok and n == 0:
        if empty:
            _not_all_correct(t("ck.empty", file=file))
        _not_all_correct(t("ck.nothing", file=file))      # not "0 of 0 parts not correct"
    if not ok:
        _not_all_correct(t("ck.not_all", bad=n_bad, n=n, what=t(what)))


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
    from robocalc.checker.gradebook import _printable_all, _score, printable
    from robocalc.checker.grading import grade_submission
    from robocalc.checker.verdict import status_label
    from robocalc.cli.output import Result, emit, warn

    if file != "-" and os.path.isdir(os.path.expanduser(file)):
        # a folder of answer files is graded by 'grade', not 'check' (which reads one file)
        from robocalc.core.notes import note

        raise errors.InputError(note("calc.check_dir", path=file))
    bank = _bank()
    sub = read_answer_file(file, bank)          # InputError -> exit 2
    res = grade_submission(sub, bank, exercise=exercise, answered_only=not all_parts)
    for w in res.warnings:                      # the file's, and "not graded automatically"
        warn(printable(w))
    # names and texts from the file (ESC, U+202E, a name not UTF-8) are shown escaped (issue 9 item 12)
    shown = printable(file)
    rows = _printable_all([p.to_dict() for p in res.parts], keep="\n\t")
    meta = _printable_all({"student": res.student_id, "name": res.student_name, "file": file,
                           "status": res.status, "score": round(res.score, 6), "max": round(res.max_score, 6),
                           "warnings": res.warnings,
                           "columns": ["exercise", "part", "status", "score", "message", "hint"]}, keep="\n\t")
    ok = bool(res.parts) and res.all_correct
    n_bad = sum(1 for p in res.parts if not p.verdict.ok)
    if options.current.json:
        emit(Result("table", rows, title=t("ck.title", file=shown), meta=meta))
        _finish(ok, n_bad, len(res.parts), "ck.parts", shown, sub.empty)
        return
    if not res.parts:
        _finish(ok, n_bad, len(res.parts), "ck.parts", shown, sub.empty)
    title = t("ck.title", file=shown) + (f" — {printable(res.student_id)}" if res.student_id != "-" else "")
    total = t("ck.total", score=_score(res.score), max=_score(res.max_score), pct=_pct(res.score, res.max_score))
    from robocalc.cli.text_table import print_table

    # to a file or a pipe, the table as rich prints it without importing rich (start-up, issue 9 item 3)
    plain = [[p.exercise, p.part, status_label(p.verdict.status), _score(p.verdict.score * p.points),
              printable(p.verdict.message) + (f"\n→ {printable(p.verdict.hint)}" if p.verdict.hint else "")]
             for p in res.parts]
    if not print_table(title, [(t("ck.exercise"), "left", "ellipsis", False), (t("ck.part"), "left", "ellipsis", False),
                               (t("ck.verdict"), "left", "ellipsis", False), (t("ck.score"), "right", "ellipsis", True),
                               (t("ck.why"), "left", "fold", False)], plain, [total]):
        _rich_check_table(title, res, total)
    _finish(ok, n_bad, len(res.parts), "ck.parts")


def _rich_check_table(title: str, res, total: str) -> None:
    from rich import box
    from rich.table import Table
    from rich.text import Text

    from robocalc.checker.gradebook import _score, printable
    from robocalc.checker.verdict import status_label
    from robocalc.cli.output import console

    con = console()
    # Text, not str: rich would read "[/]" in a student id as markup (MarkupError, exit 70)
    tbl = Table(title=Text(title), box=box.SIMPLE_HEAD, show_lines=False)
    for c, kw in ((t("ck.exercise"), {}), (t("ck.part"), {}), (t("ck.verdict"), {}),
                  (t("ck.score"), {"justify": "right"}), (t("ck.why"), {"overflow": "fold"})):
        tbl.add_column(c, **kw)
    for p in res.parts:
        v = p.verdict
        why = Text(printable(v.message))
        if v.hint:
            why.append(f"\n→ {printable(v.hint)}", style="italic")
        tbl.add_row(Text(p.exercise), Text(p.part), Text(status_label(v.status), style=_STYLE.get(v.status, "")),
                    _score(v.score * p.points), why)
    con.print(tbl)
    con.print(total)


def cmd_grade(
    paths: List[str] = typer.Argument(..., help="Answer files and/or directories (searched recursively)."),
    out: Optional[str] = typer.Option(None, "--out", "-o", help="Gradebook CSV (default: print to stdout)."),
    jsonl: Optional[str] = typer.Option(None, "--jsonl", help="Also write one JSON object per student."),
    reports: Optional[str] = typer.Option(None, "--reports", help="Also write a Markdown report per student here."),
    summary: Optional[str] = typer.Option(None, "--summary", help="Also write item analysis: per part, statuses and mistakes."),
    jobs: Optional[int] = typer.Option(None, "--jobs", "-j", min=1, max=256, help="Processes (default: all cores)."),
    exercises: Optional[str] = typer.Option(
        None, "--exercises", "-e",
        help="The assignment: exercise ids (2.4,example-2.17,...) or 'all' "
             "(default: every exercise answered in at least one file)."),
    excel: bool = typer.Option(False, "--excel", help="Write the CSV files with a UTF-8 BOM, so that Excel shows Cyrillic names."),
) -> None:
    """Grade many answer files into a gradebook (a row per student, a column per exercise.part).

    robocalc grade answers/samples --out gradebook.csv --jsonl gradebook.jsonl
    """
    from robocalc.checker.gradebook import (assignment, collect, grade_files, newest_per_student,
                                            printable, restrict, write_outputs)
    from robocalc.cli.output import warn

    files = collect(paths)
    if not files:
        raise errors.InputError(t("ck.no_files"))
    # the whole bank is graded: every exercise is read (and a broken one stops the run) up front,
    # before any worker starts, as when the bank was read whole
    bank = _bank().load_all()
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
    results, dups = newest_per_student(results)     # one row per student: the newest file
    for d in dups:
        warn(t("gb.duplicate", student=printable(d["student"]), n=1 + len(d["superseded"]),
               kept=printable(d["kept"]), files=", ".join(map(printable, d["superseded"]))))
    if exercises is None:
        chosen = assignment(results)
    elif exercises.strip().lower() == "all":
        chosen = [e for e in bank if bank[e].auto_gradable]
    else:
        chosen = [bank.resolve(e.strip()) for e in exercises.split(",") if e.strip()]
    results = restrict(results, chosen)
    cols = [f"{e}.{p.id}" for e in chosen if bank[e].auto_gradable for p in bank[e].parts]
    text = write_outputs(results, cols, out=out, jsonl=jsonl, reports=reports, summary=summary, excel=excel)
    if text is not None:
        sys.stdout.write(text)
    else:
        ok = sum(1 for r in results if r["status"] == "correct")
        bad = sum(1 for r in results if r["status"] == "invalid")
        if options.current.json:
            import json
            sys.stdout.write(json.dumps({"kind": "record", "title": "grade", "value": {
                "files": len(results), "all_correct": ok, "invalid": bad, "out": out,
                "duplicates": [{k: printable(v) if isinstance(v, str) else list(map(printable, v))
                                for k, v in d.items()} for d in dups]}, "notes": [t("gb.duplicates", n=len(dups))] if dups else [],
                "meta": {}}, ensure_ascii=False) + "\n")
        else:
            sys.stderr.write(t("ck.graded", n=len(results), ok=ok, bad=bad, out=printable(out)) + "\n")
            if dups:
                sys.stderr.write(t("gb.duplicates", n=len(dups)) + "\n")
    n_bad = sum(1 for r in results if r["status"] != "correct")
    _finish(n_bad == 0, n_bad, len(results), "ck.files")


_KEY_ERRORS = (errors.RobocalcError, ValueError, TypeError, KeyError, ArithmeticError)


def _key_answers(bank, on_error) -> dict:
    """{exercise: {part: key written as an answer}} of every auto-gradable exercise;
    ``on_error(eid, exc)`` hears of an exercise whose key cannot be computed (it is left out)."""
    from robocalc.checker.kinds import key_to_raw

    answers = {}
    for eid in bank:
        ex = bank[eid]
        if not ex.auto_gradable:
            continue
        try:
            key = bank.key(eid)
            answers[eid] = {p.id: key_to_raw(p.kind, key[p.id], p) for p in ex.parts}
        except _KEY_ERRORS as e:
            on_error(eid, e)
    return answers


def key_text(bank) -> str:
    """The generated key in the answer-file format (deterministic)."""
    from robocalc.checker.answers import dump_answer_file
    from robocalc.cli.output import warn

    # a broken bank entry is left out (with a warning), not a broken key file
    answers = _key_answers(bank, lambda eid, e: warn(f"{eid}: {e}"))
    header = ["Generated by `robocalc key` from the exercise bank (robocalc/data/exercises) — do not edit by hand.",
              "Values in calculator syntax to 12 significant digits; bare angles are degrees unless a part says unit = \"rad\".",
              "`robocalc check answers/key.toml` grades every part correct."]
    return dump_answer_file(answers, {"id": "key", "name": "robocalc key"}, header)


def key_self_test(bank) -> list[str]:
    """Problems of the bank's keys: the key not graded correct, or a declared typical mistake
    (``alternatives``) that the tolerance would accept as correct (K1)."""
    from robocalc.checker import bank as bank_mod
    from robocalc.checker.answers import build_submission
    from robocalc.checker.grading import grade_submission
    from robocalc.checker.compare import grade_value
    from robocalc.checker.kinds import Ctx, key_to_raw

    problems: list[str] = []
    answers = _key_answers(bank, lambda eid, e: problems.append(f"{eid}: {t('ck.st_no_key')}: {e}"))
    for eid in answers:
        ex, key = bank[eid], bank.key(eid)
        for p in ex.parts:
            try:
                alts = bank_mod.compute_alternatives(ex, p) if p.options.get("alternatives") else {}
            except _KEY_ERRORS as e:
                problems.append(f"{eid}.{p.id}: {t('ck.st_alt_error')}: {e}")
                continue
            for name, val in alts.items():
                try:
                    raw = key_to_raw(p.kind, val, p)
                except (errors.RobocalcError, ValueError, TypeError):
                    continue
                v = grade_value(p.kind, raw, key[p.id], Ctx(p, raw, alts))
                if v.ok:
                    problems.append(f"{eid}.{p.id}: {t('ck.st_alt_accepted', name=name)} ({v.message})")
    sub = build_submission({"answers": answers}, "key", bank)
    res = grade_submission(sub, bank, answered_only=True)
    for r in res.parts:
        if not r.verdict.ok:
            problems.append(f"{r.column}: {t('ck.st_key_wrong')}: {r.verdict.status} — {r.verdict.message}")
    return problems


def cmd_key(
    out: Optional[str] = typer.Option(None, "--out", "-o", help="Write here (default: print to stdout)."),
    self_test: bool = typer.Option(False, "--self-test", help="Check the bank instead: every key graded correct, "
                                                              "no typical mistake accepted (exit 1 if not)."),
) -> None:
    """Write the key of every auto-gradable exercise in the answer-file format.

    robocalc key --out answers/key.toml
    """
    from robocalc.checker.answers import write_atomic

    bank = _bank()
    if self_test:
        problems = key_self_test(bank)
        for line in problems:
            sys.stdout.write(line + "\n")
        if problems:
            _not_all_correct(t("ck.st_problems", n=len(problems)))
        sys.stdout.write(t("ck.st_ok", n=len(bank)) + "\n")
        return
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
