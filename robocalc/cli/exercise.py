"""``robocalc exercise list | show | template``: the exercise bank (exercises/*.toml).

Ids may be written ``ex-2.4``, ``example-2.17``, ``e2.17`` or just ``2.4`` (a bare number
means the end-of-chapter exercise when there is one, else the worked example).
"""

from __future__ import annotations

import sys
from typing import List, Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit
from robocalc.core.notes import note
from robocalc.errors import InputError

t = i18n.t

i18n.register({
    "exr.list.title": {"en": "Exercises and worked examples", "mk": "Задачи и решени примери"},
    "exr.col.id": {"en": "id", "mk": "ознака"},
    "exr.col.type": {"en": "type", "mk": "вид"},
    "exr.col.title": {"en": "title", "mk": "наслов"},
    "exr.col.parts": {"en": "parts", "mk": "делови"},
    "exr.col.auto": {"en": "auto", "mk": "авт."},
    "exr.type.exercise": {"en": "exercise", "mk": "задача"},
    "exr.type.example": {"en": "example", "mk": "пример"},
    "exr.statement": {"en": "Statement", "mk": "Задача"},
    "exr.given": {"en": "Given", "mk": "Дадено"},
    "exr.notes": {"en": "Notes", "mk": "Забелешки"},
    "exr.parts": {"en": "Parts", "mk": "Делови"},
    "exr.part": {"en": "({id}) {prompt}", "mk": "({id}) {prompt}"},
    "exr.kind": {"en": "answer kind", "mk": "вид на одговор"},
    "exr.format": {"en": "write", "mk": "запишете"},
    "exr.branches": {"en": "solutions", "mk": "решенија"},
    "exr.choices": {"en": "choices", "mk": "избори"},
    "exr.key": {"en": "key", "mk": "клуч"},
    "exr.hints": {"en": "hints", "mk": "совети"},
    "exr.ecf": {"en": "uses your answer to ({p})", "mk": "го користи вашиот одговор на ({p})"},
    "exr.not_gradable": {"en": "not auto-gradable: {reason}", "mk": "не се оценува автоматски: {reason}"},
    "exr.no_such": {"en": "no exercise {name} (try `robocalc exercise list`)",
                    "mk": "нема задача {name} (видете `robocalc exercise list`)"},
    "exr.none": {"en": "no exercise matches", "mk": "ниту една задача не одговара"},
    "exr.template.head": {"en": "Answer file for robocalc (fill in the values; `robocalc check` grades it).",
                          "mk": "Датотека со одговори за robocalc (пополнете ги вредностите; `robocalc check` ја оценува)."},
    "exr.template.angles": {"en": "Bare angles are degrees (or write 30deg, pi/6).",
                            "mk": "Аглите без единица се во степени (или 30deg, pi/6)."},
    "exr.template.no_parts": {"en": "not auto-gradable: {reason}", "mk": "не се оценува автоматски: {reason}"},
})

exercise_app = typer.Typer(
    name="exercise",
    help="The book's exercises and worked examples: list, show (with --key), answer templates.",
    no_args_is_help=True,
    add_completion=False,
)


# ---------------------------------------------------------------- helpers

def _bank():
    from robocalc.checker.bank import load_bank

    return load_bank()


def _lang() -> str:
    return i18n.get_lang()


def _txt(d: dict, lang: str | None = None) -> str:
    lang = lang or _lang()
    return (d.get(lang) or d.get("en") or "").strip()


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _type_name(kind: str) -> str:
    if options.current.json:             # JSON keeps stable values; people read the language
        return kind
    return t(f"exr.type.{kind}")


def _kind_name(kind: str) -> str:
    """The answer kind for people (JSON keeps the stable id)."""
    from robocalc.checker.kinds import title

    return title(kind)


def _label(key: str, stable: str) -> str:
    """A field name: the stable English name in JSON, the translated label for people."""
    return stable if options.current.json else t(key)


def how_to_write(part) -> str:
    """One line telling a student how to write an answer to ``part`` (from its kind's record)."""
    from robocalc.checker.kinds import how_to_write as kind_how_to_write

    return kind_how_to_write(part)


def _given_text(v) -> str:
    if isinstance(v, dict) and "op" in v:
        return f"{v['op']}(…)"
    if isinstance(v, dict):
        return ", ".join(f"{k} = {_given_text(x)}" for k, x in v.items())
    if isinstance(v, list):
        return "[" + ", ".join(_given_text(x) for x in v) + "]"
    return str(v)


def _key_raw(ex, part, key):
    from robocalc.checker.kinds import key_to_raw

    return key_to_raw(part.kind, key[part.id], part)


# ---------------------------------------------------------------- list

def cmd_list(
    chapter: Optional[int] = typer.Option(None, "--chapter", "-c", help="Only this chapter (1 or 2)."),
    type_: Optional[str] = typer.Option(None, "--type", "-t",
                                        help="exercise (end-of-chapter, ex-N) or example (worked example)."),
) -> None:
    """List the bank: id, type, title, number of parts, auto-gradable.

    robocalc exercise list --chapter 2 --type example
    """
    if type_ is not None:
        ty = type_.strip().lower()
        ty = {"ex": "exercise", "exercises": "exercise", "examples": "example"}.get(ty, ty)
        if ty not in ("exercise", "example"):
            raise InputError(note("exercise.type", type=type_))
    else:
        ty = None
    bank = _bank()
    rows = []
    for ex in bank.filter(chapter=chapter, type=ty):
        rows.append({
            _label("exr.col.id", "id"): ex.id,
            _label("exr.col.type", "type"): _type_name(ex.type),
            _label("exr.col.title", "title"): _txt(ex.title),
            _label("exr.col.parts", "parts"): len(ex.parts),
            _label("exr.col.auto", "auto"): ("✓" if ex.auto_gradable else "—") if not options.current.json
            else ex.auto_gradable,
        })
    cols = [_label(f"exr.col.{c}", c) for c in ("id", "type", "title", "parts", "auto")]
    r = Result("table", rows, title=t("exr.list.title"), meta={"columns": cols, "count": len(rows)})
    if not rows:
        r.notes.append(t("exr.none"))
    emit(r)


# ---------------------------------------------------------------- show

MAX_ID_SHOWN = 60


def _resolve(bank, ident: str) -> str:
    """The exercise meant by ``ident``; an unknown one is named in the user's language, at most
    :data:`MAX_ID_SHOWN` characters of it (a 20 kB argument is not echoed back, issue 9 item 9)."""
    try:
        return bank.resolve(ident)
    except (InputError, RecursionError):
        shown = ident if len(ident) <= MAX_ID_SHOWN else ident[:MAX_ID_SHOWN] + "…"
        raise InputError(t("exr.no_such", name=repr(shown))) from None


def cmd_show(
    ident: str = typer.Argument(..., metavar="ID", help="ex-2.4, example-2.17, e2.17 or 2.4"),
    key: bool = typer.Option(False, "--key", help="Also show the key (computed by robocalc's core) and the notes."),
) -> None:
    """Show an exercise: statement, given data, parts (with --key: the key and the notes on the data).

    robocalc exercise show example-2.17 --key --lang mk
    """
    bank = _bank()
    ex = bank[_resolve(bank, ident)]
    keys = bank.key(ex.id) if key else None
    value: dict = {_label("exr.statement", "statement"): _one_line(_txt(ex.statement))}
    if ex.given:
        value[_label("exr.given", "given")] = Result("record", {k: _given_text(v) for k, v in ex.given.items()},
                                                     title=t("exr.given"))
    parts = {}
    for p in ex.parts:
        body: dict = {_label("exr.kind", "kind"): p.kind if options.current.json else _kind_name(p.kind),
                      _label("exr.format", "write"): how_to_write(p)}
        if p.labels:
            body[_label("exr.branches", "solutions")] = "; ".join(p.branch_names(_lang()))
        if p.ecf:
            body["ecf"] = t("exr.ecf", p=p.ecf)
        if keys is not None:
            raw = _key_raw(ex, p, keys)
            body[_label("exr.key", "key")] = raw if isinstance(raw, str) else _given_text(raw)
        title = t("exr.part", id=p.id, prompt=_txt(p.prompt))
        parts[p.id] = Result("record", body, title=title,
                             meta={"id": p.id, "kind": p.kind, "prompt": _txt(p.prompt),
                                   "labels": p.labels, "ecf": p.ecf,
                                   **({"key": _key_raw(ex, p, keys)} if keys is not None else {})})
    if parts:
        value[_label("exr.parts", "parts")] = Result("record", parts, title=t("exr.parts"))
    notes = []
    if key and _txt(ex.notes):          # notes discuss the answers: shown with the key only
        notes.append(_one_line(_txt(ex.notes)))
    if not ex.auto_gradable:
        notes.append(t("exr.not_gradable", reason=_txt(ex.reasons)))
    head = f"{ex.id} — {_txt(ex.title)} ({_type_name(ex.type)} {ex.number}, §{ex.section})"
    emit(Result("record", value, title=head, notes=notes,
                meta={"id": ex.id, "number": ex.number, "type": ex.type, "chapter": ex.chapter,
                      "section": ex.section, "source": ex.source, "auto_gradable": ex.auto_gradable,
                      "given": ex.given, "lang": _lang()}))


# ---------------------------------------------------------------- template

def _q(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _key_name(k: str) -> str:
    import re

    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _q(k)


def template_text(exercises, lang: str | None = None) -> str:
    """A blank answer file (TOML) for ``exercises``, one commented line per part."""
    lines = [f"# {t('exr.template.head')}", f"# {t('exr.template.angles')}", "",
             "[student]", 'id = ""', 'name = ""', ""]
    for ex in exercises:
        lines.append(f"# {ex.id}: {_txt(ex.title, lang)}")
        if not ex.auto_gradable or not ex.parts:
            lines.append(f"# {t('exr.template.no_parts', reason=_txt(ex.reasons))}")
            lines.append("")
            continue
        lines.append(f"[answers.{_q(ex.id)}]")
        for p in ex.parts:
            lines.append(f"# ({p.id}) {_one_line(_txt(p.prompt, lang))} — {how_to_write(p)}")
            if p.kind == "solution_set" and p.labels:
                lines.append("#     " + "; ".join(p.branch_names(lang or _lang())))
            blank = "[]" if p.kind in ("solution_set", "symbolic_matrix") else '""'
            lines.append(f"{_key_name(p.id)} = {blank}")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def cmd_template(
    idents: List[str] = typer.Argument(..., metavar="ID...", help="ex-2.4, example-2.17, 2.4 ..."),
    out: Optional[str] = typer.Option(None, "--out", "-o", help="Write the file here (default: stdout)."),
) -> None:
    """Print a blank answer file (TOML) for the given exercises.

    robocalc exercise template 2.4 example-2.17 --out answers.toml
    """
    bank = _bank()
    seen: list[str] = []
    for ident in idents:
        eid = _resolve(bank, ident)
        if eid not in seen:
            seen.append(eid)
    text = template_text([bank[e] for e in seen])
    if out:
        from pathlib import Path

        try:
            Path(out).write_text(text, encoding="utf-8")
        except OSError as e:
            raise InputError(note("exercise.cannot_write", path=out, reason=e.strerror)) from None
        sys.stderr.write(f"{out}: {len(seen)} exercise(s)\n")
    elif options.current.json:
        emit(Result("text", text, title="template", meta={"ids": seen}))
    else:
        sys.stdout.write(text)


def register(app: typer.Typer) -> None:
    exercise_app.command("list")(cmd_list)
    exercise_app.command("show")(cmd_show)
    exercise_app.command("template")(cmd_template)
    app.add_typer(exercise_app, name="exercise")
