"""issue 9 item 3: `robocalc check` prints its table without rich (robocalc/cli/text_table.py)
exactly as rich prints it to a file: the two are compared on seeded random tables and widths."""

import io
import random
import subprocess
import sys
from pathlib import Path

import pytest

from robocalc.cli import text_table

ROOT = Path(__file__).resolve().parents[2]

#: the checker's columns: (header, justify, overflow, str cell: rich reads it as markup)
COLUMNS = [("exercise", "left", "ellipsis", False), ("part", "left", "ellipsis", False),
           ("verdict", "left", "ellipsis", False), ("score", "right", "ellipsis", True),
           ("explanation", "left", "fold", False)]

WORDS = ["ex-2.4", "example-2.10", "a", "b", "correct", "incorrect", "|Δ|", "=", "0", "≤", "0.02", "∠", "(R,",
         "R_key)", "7.3e-4°", "—", "→", "rotation:", "position:", "задача", "објаснување", "матрицата",
         "2", "of", "solutions", "matched", "(2", "given)", "x" * 23, "abcdefghijklmnopqrstuvwxyz0123456789" * 2,
         "[4, 6, 9]", "α1", "θ₂", "√3/2", "π/6", "«Вовед»", "", "  "]


def _text(rng: random.Random, n_max: int) -> str:
    words = [rng.choice(WORDS) for _ in range(rng.randint(0, n_max))]
    text = " ".join(words)
    if rng.random() < 0.2:
        text += "\n→ " + " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 8)))
    if rng.random() < 0.05:
        text = "  " + text + "  "
    return text


def _rich(title, columns, rows, after, width, monkeypatch) -> str:
    from rich import box
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    monkeypatch.setenv("COLUMNS", str(width))
    out = io.StringIO()
    monkeypatch.setattr(sys, "stdout", out)
    con = Console(file=sys.stdout, highlight=False, soft_wrap=False)    # as robocalc.cli.output.console()
    tbl = Table(title=Text(title), box=box.SIMPLE_HEAD, show_lines=False)
    for head, justify, overflow, _ in columns:
        tbl.add_column(head, **({"justify": justify} if justify != "left" else {}),
                       **({"overflow": overflow} if overflow != "ellipsis" else {}))
    for r in rows:
        tbl.add_row(*[c if markup else Text(c) for c, (_, _, _, markup) in zip(r, columns)])
    con.print(tbl)
    for line in after:
        con.print(line)
    return out.getvalue()


def _plain(title, columns, rows, after, width, monkeypatch):
    monkeypatch.setenv("COLUMNS", str(width))
    out = io.StringIO()
    monkeypatch.setattr(sys, "stdout", out)
    done = text_table.print_table(title, columns, rows, after)
    return done, out.getvalue()


@pytest.mark.parametrize("seed", range(12))
def test_plain_table_is_rich_table(seed, monkeypatch):
    rng = random.Random(seed)
    used = 0
    for _ in range(25):
        rows = [[rng.choice(["ex-1.2", "example-2.10", "ex-3.7a"]), rng.choice("abcd"),
                 rng.choice(["correct", "partial", "incorrect", "неважечки"]), rng.choice(["1", "0.5", "0", "12.25"]),
                 _text(rng, 25)] for _ in range(rng.randint(1, 12))]
        title = "Check of " + _text(rng, 12).replace("\n", " ")
        after = [f"total: {rng.randint(0, 30)} / 30 ({rng.randint(0, 100)} %)"]
        width = rng.choice([20, 24, 33, 40, 57, 64, 80, 81, 100, 123, 160])
        done, plain = _plain(title, COLUMNS, rows, after, width, monkeypatch)
        if done:
            used += 1
            assert plain == _rich(title, COLUMNS, rows, after, width, monkeypatch), (width, title, rows)
        else:
            assert plain == ""
    assert used >= 20        # the plain path is the one taken, not the fallback


@pytest.mark.parametrize("env,text", [({"FORCE_COLOR": "1"}, "x"), ({"TTY_COMPATIBLE": "1"}, "x"),
                                      ({}, "日本"), ({}, "e\u0301 e\u0301"), ({}, "a\tb"), ({}, "a\u00a0b")],
                         ids=["force-color", "tty-compatible", "wide", "combining", "tab", "nbsp"])
def test_plain_table_leaves_to_rich_what_it_does_not_cover(env, text, monkeypatch):
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    done, out = _plain("t", COLUMNS, [["ex-1.2", "a", "correct", "1", text]], [], 80, monkeypatch)
    assert not done and out == ""


def test_plain_table_leaves_markup_to_rich(monkeypatch):
    # a str cell that rich would read as markup or an emoji code is not printed by the plain path
    for score in ("[b]1[/b]", ":smile: :x:"):
        done, _ = _plain("t", COLUMNS, [["ex-1.2", "a", "correct", score, "why"]], [], 80, monkeypatch)
        assert not done


_CHECK = (
    "import sys, io, json\n"
    "import robocalc.cli.text_table as tt\n"
    "if sys.argv[1] == 'rich':\n"
    "    tt.print_table = lambda *a, **k: False\n"
    "from robocalc.cli import main\n"
    "out = io.StringIO(); sys.stdout, sys.stderr = out, io.StringIO()\n"
    "rc = main(sys.argv[2:])\n"
    "sys.stdout = sys.__stdout__\n"
    "print(json.dumps([rc, out.getvalue(), sorted(m for m in ('rich.console', 'rich.table') if m in sys.modules)]))\n"
)


def _check(path, how, *extra):
    import json

    out = subprocess.run([sys.executable, "-c", _CHECK, how, "check", str(path), *extra],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("name,lang", [("01-all-right", "en"), ("03-missing-branch-and-sign", "mk"),
                                       ("06-hostile", "en")])
def test_check_prints_without_rich_what_rich_printed(name, lang):
    path = ROOT / "answers" / "samples" / f"{name}.toml"
    rc, text, loaded = _check(path, "plain", "--lang", lang)
    assert loaded == []                 # neither rich's console nor its table imported
    rc2, text2, _ = _check(path, "rich", "--lang", lang)
    assert (rc, text) == (rc2, text2) and len(text) > 200


@pytest.mark.parametrize("width", [30, 41, 80, 120])
@pytest.mark.parametrize("seed", range(6))
def test_a_table_of_numbers_with_dotted_headers_is_what_rich_prints(seed, width, monkeypatch):
    """The sample table of a trajectory (issue 12): one-word cells, right-aligned, headers with
    combining dots (q̇, θ̈1) that rich counts as zero cells; too wide for the width, rich decides."""
    rng = random.Random(seed)
    heads = ["t", "q", "q̇", "q̈", "θ1", "θ̇1", "θ̈1", "x"][: rng.randint(2, 8)]
    columns = [(h, "right", "ellipsis", True) for h in heads]
    rows = [[f"{rng.uniform(-500, 500):.{rng.randint(0, 4)}f}" for _ in heads] for _ in range(rng.randint(1, 9))]
    title = rng.choice(["samples", "примероци", ""])
    monkeypatch.setenv("COLUMNS", str(width))
    lines = text_table.table_lines(title, columns, rows)
    if width >= 120:
        assert lines is not None      # eight columns of short numbers fit: no rich needed
    if lines is None:
        return                        # too narrow: rich prints it
    assert "".join(line + "\n" for line in lines) == _rich(title, columns, rows, [], width, monkeypatch)
