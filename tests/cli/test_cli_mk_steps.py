"""``--steps`` of the IK solvers and the errors of cli/robot.py and cli/ik.py in English and Macedonian
(issue 7 item 2, the remaining gaps): the core writes no sentence into a trace, the CLI renders.

tests/data/steps_mk_outputs.json holds, for each command line below, the exit code, stdout and stderr
main printed before the change in English ("en") and Macedonian ("mk_main"), and ("mk") today's
Macedonian where text main left in English is now translated (null: unchanged). English is
byte-identical; every Macedonian word main printed is still printed.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import numpy as np
import pytest

from robocalc import messages
from robocalc.core.notes import Note

from test_cli_mk_ik import check_recorded, write_files

DATA = Path(__file__).resolve().parents[1] / "data" / "steps_mk_outputs.json"
CORE = Path(__file__).resolve().parents[2] / "robocalc" / "core"

# {fk:ROBOT:q1,...[:N]} is the pose FK gives (angles in degrees), rounded to N decimals if given;
# {tmp} the directory holding FILES
LINES = [
    "ik stanford {fk:stanford:30,60,0.8,40,50,20} --steps",
    "ik stanford {fk:stanford:30,60,0.8,40,50,20} --steps --json",
    "ik spherical --xyz 0.3,0.4,0.5 --steps",
    "ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --steps",
    "ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --steps --json",
    "ik puma560 {fk:puma560:10,20,30,40,50,60} --steps",
    "ik puma560 {fk:puma560:10,20,30,40,50,60} --steps --json",
    "ik planar-2r --xy 1,1 --steps",
    "ik planar-2r --xy 1,1 --steps --json",
    "ik planar-2r --xy 0,0 --steps",
    "ik planar-2r --xy 1,1 --phi 90 --steps",
    "ik planar-3r --xy 1,0.5 --phi 30 --steps",
    "ik scara --xyz 0.3,0.2,0.3 --steps",
    "ik spatial-3r --xyz 0.5,0.5,1.5 --steps",
    "ik planar-rp --xy -3,4 --steps",
    "ik cylindrical --xyz 1,1,2 --steps",
    "ik cylindrical --xyz 1,1,2 --steps --json",
    "fk planar-2r 1,2,3",
    "fk planar-2r 1",
    "fk spherical 1,2",
    "fk --dh 'q 0 l 0' 30",
    "fk --dh 'q 0 l1 0; q 0 l2 0' 30,40",
    "fk planar-2r",
    "fk --dh 'q 0 1 0' 30 40",
    "fk planar-2r --symbolic 1,2",
    "fk planar-2r 1,2 --batch {tmp}/q.csv",
    "fk planar-2r --batch {tmp}/empty.csv",
    "fk planar-2r --batch {tmp}/header.csv",
    "fk planar-2r --batch {tmp}/bad.jsonl",
    "fk planar-2r --batch {tmp}/bad.json",
    "fk planar-2r --batch {tmp}/short.csv",
    "fk planar-2r --batch {tmp}/true.json",
    "fk planar-2r --batch {tmp}/nan.csv",
    "fk planar-2r --batch {tmp}/word.csv",
    "fk planar-2r --batch {tmp}/q.csv --format foo",
    "fk planar-2r --batch {tmp}/q.csv",
    "fk puma560 10,20,30,40,50,60 --steps",
    "fk planar-2r 30,40 --steps --json",
    "ik planar-2r '[1 2; 3 4]'",
    "ik --dh 'q 0 1 0; q 0 1 0' 1,1 '[1 0 0 1; 0 1 0 1; 0 0 1 0; 0 0 0 1]'",
    "ik planar-2r --xy 1,1 --batch {tmp}/poses.jsonl",
    "ik planar-2r --batch {tmp}/empty.csv",
    "ik planar-2r --batch {tmp}/bad.jsonl",
    "ik planar-2r --batch {tmp}/badpose.json",
    "ik planar-2r --batch {tmp}/shape.json",
    "ik planar-2r --batch {tmp}/q.csv",
    "ik planar-2r --batch {tmp}/posehead.csv",
    "ik planar-2r --batch {tmp}/posebad.csv",
    "ik planar-2r --batch {tmp}/poses.jsonl",
]

_HEAD = "nx,ny,nz,ox,oy,oz,ax,ay,az,px,py,pz\n"
FILES = {
    "q.csv": "q1,q2\n30,40\n10,20\n",
    "empty.csv": "\n",
    "header.csv": "q1,q2\n",
    "bad.jsonl": '[30, 40]\n{not json\n',
    "bad.json": '{"x": 1}',
    "short.csv": "30,40,50\n",
    "true.json": "[[30, true]]",
    "nan.csv": "30,nan\n",
    "word.csv": "30,40\n30,fourty\n",
    "poses.jsonl": '{"T": [[1,0,0,1],[0,1,0,1],[0,0,1,0],[0,0,0,1]]}\n'
                   '{"T": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n',
    "badpose.json": '[{"T": "x"}]',
    "shape.json": '[[[1, 0], [0, 1]]]',
    "posehead.csv": _HEAD,
    "posebad.csv": _HEAD + "1,0,0,0,1,0,0,0,1,1,1\n",
}

RECORDED = {r["line"]: r for r in json.loads(DATA.read_text(encoding="utf-8"))}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return write_files(tmp_path_factory.mktemp("steps"), FILES)


def test_every_line_was_recorded():
    assert list(RECORDED) == LINES


@pytest.mark.parametrize("line", LINES, ids=[ln[:50] for ln in LINES])
def test_outputs_in_both_languages(cli, files, line):
    check_recorded(cli, files, line, RECORDED[line])


@pytest.mark.parametrize("line,gone,now", [
    ("ik stanford {fk:stanford:30,60,0.8,40,50,20} --steps", "0R3 (shoulder right)", "0R3 (рамо десно)"),
    ("ik stanford {fk:stanford:30,60,0.8,40,50,20} --steps", "(2.219), shoulder right", "(2.219), рамо десно"),
    ("ik stanford {fk:stanford:30,60,0.8,40,50,20} --steps --json", "(wrist centre, (2.213))",
     "(центарот на дланката, (2.213))"),
    ("ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --steps", "|C3| > 1 is unreachable",
     "|C3| > 1 е надвор од дофатот"),
    ("ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --steps", "front + 180° = -90°", "напред + 180° = -90°"),
    ("ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --steps --json", '"front, +acos"', '"напред, +acos"'),
    ("ik puma560 {fk:puma560:10,20,30,40,50,60} --steps", "θ1 (right, left arm): right = 10°",
     "θ1 (десна, лева рака): десна = 10°"),
    ("ik puma560 {fk:puma560:10,20,30,40,50,60} --steps --json", "θ2 (right arm: two elbows)",
     "θ2 (десна рака: два лакта)"),
    ("ik planar-3r --xy 1,0.5 --phi 30 --steps", "wrist point (x", "точката на дланката (x"),
    ("ik cylindrical --xyz 1,1,2 --steps --json", "d2 (height) from z", "d2 (висина) од z"),
    ("fk planar-2r 1,2,3", "has 2 joints", "има 2 зглобови"),
    ("fk planar-2r 1", "got 1 value", "дадена е 1 вредност"),
    ("fk --dh 'q 0 l 0' 30", "dh: no value for l; give --param l=...", "dh: нема вредност за l; дадете --param l=..."),
    ("fk planar-2r --batch {tmp}/word.csv", "unknown name 'fourty' at column 1", "непознато име 'fourty' во колона 1"),
    ("fk planar-2r --batch {tmp}/q.csv --format foo", "--format must be csv or jsonl",
     "--format мора да биде csv или jsonl"),
    ("ik planar-2r --batch {tmp}/poses.jsonl", "1 of 2 poses have no solution", "1 од 2 положби немаат решение"),
])
def test_what_main_left_in_english_is_macedonian_now(line, gone, now):
    rec = RECORDED[line]

    def flat(out):
        return re.sub(r"\s+", " ", " ".join(out[1:]))

    assert gone in flat(rec["en"]) and gone in flat(rec["mk_main"]), line
    assert gone not in flat(rec["mk"]) and now in flat(rec["mk"]), line


# ---------------------------------------------------------------- the core writes no English into a trace

#: English words a step title, a label or a message would use; formulas (atan2, acos, p_x, θ1) use
#: none ("a" is left out: it is the approach vector a of the book's formulas)
ENGLISH = set("""
an the is are be of for each from with to and or not no in on at by as it its this that than
right left front back up down top bottom shoulder elbow wrist centre center point arm arms hand tool height
length angle angles joint joints two one both either unreachable reachable reach target solution solutions
branch branches free arbitrary shown singular folded stretched heading numeric flipped reversed slide
expected got value values needed given give must cannot only when where which turn turns axis base
""".split())


def english_words(text: str) -> list[str]:
    return [w for w in re.findall(r"\b[A-Za-z]+\b", text) if w.lower() in ENGLISH]


def _docstrings(tree) -> set[int]:
    out = set()
    for n in ast.walk(tree):
        if isinstance(n, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and n.body \
                and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant):
            out.add(id(n.body[0].value))
    return out


def trace_problems(source: str, name: str = "<src>") -> list[str]:
    """Each ``trace.append((title, kind, value[, labels]))``: the title and every label is a
    ``note(...)`` call or a string with no English word (a formula); no f-string, no name."""
    out = []

    def check(node, what):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("note", "Note"):
            return
        if isinstance(node, ast.IfExp):
            check(node.body, what), check(node.orelse, what)
            return
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            if english_words(node.value):
                out.append(f"{name}:{node.lineno}: {what} {node.value!r} has English words")
            return
        if isinstance(node, ast.Name) and what == "labels":     # a list built above (checked there)
            return
        out.append(f"{name}:{node.lineno}: {what} is neither a note nor a formula: {ast.unparse(node)}")

    for n in ast.walk(ast.parse(source)):
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute) and n.func.attr == "append" \
                and getattr(n.func.value, "id", None) == "trace":
            item = n.args[0]
            assert isinstance(item, ast.Tuple), f"{name}:{n.lineno}: a trace entry is a tuple"
            check(item.elts[0], "title")
            if len(item.elts) > 3:
                labels = item.elts[3]
                if isinstance(labels, (ast.List, ast.Tuple)):
                    for e in labels.elts:
                        check(e, "label")
                else:
                    check(labels, "labels")
    return out


def sentence_problems(source: str, name: str = "<src>") -> list[str]:
    """Every string literal of a core module that is not a docstring, a note code, an internal key
    (one identifier-like token) or a programmer's error (TypeError/ValueError): no English word."""
    tree = ast.parse(source)
    skip = _docstrings(tree)
    for n in ast.walk(tree):
        if isinstance(n, ast.Call) and getattr(n.func, "id", getattr(n.func, "attr", None)) in ("note", "Note") \
                and n.args:
            skip.add(id(n.args[0]))
        if isinstance(n, ast.Raise) and isinstance(n.exc, ast.Call) and \
                getattr(n.exc.func, "id", None) in ("TypeError", "ValueError", "AssertionError"):
            skip |= {id(c) for c in ast.walk(n.exc)}
    out = []
    for n in ast.walk(tree):
        if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in skip \
                and not re.fullmatch(r"[A-Za-z_][\w.]*", n.value) and english_words(n.value):
            out.append(f"{name}:{n.lineno}: {n.value!r}")
    return out


def test_the_checks_fail_on_an_english_title():
    bad = 'trace.append(("0R3 (shoulder right)", "rotation", R))\n'
    assert trace_problems(bad) and sentence_problems(bad)
    assert trace_problems('trace.append((note("x"), "angles", t, ["right", "left"]))\n')
    assert trace_problems('trace.append((f"θ{i} (right arm)", "angles", t))\n')
    assert not trace_problems('trace.append(("θ1 = atan2(y, x) (2.207)", "angle", t, ["+acos", "−acos"]))\n')
    assert not trace_problems('trace.append((note("ik.step.r03", branch=b), "rotation", R))\n')


@pytest.mark.parametrize("path", sorted(CORE.rglob("*.py")), ids=lambda p: p.relative_to(CORE).as_posix())
def test_the_core_writes_no_english_into_traces_or_messages(path):
    src = path.read_text(encoding="utf-8")
    rel = path.relative_to(CORE).as_posix()
    assert not trace_problems(src, rel)
    assert not sentence_problems(src, rel)


SOLVED = [("stanford", [30, 60, 0.8, 40, 50, 20]), ("spherical", [30, 60, 0.8]),
          ("simple-6r", [10, 20, 30, 40, 50, 60]),
          ("puma560", [10, 20, 30, 40, 50, 60]), ("planar-2r", [30, 40]), ("planar-3r", [30, 40, 50]),
          ("scara", [30, 40, 0.1, 20]), ("spatial-3r", [30, 20, 50]), ("planar-rp", [30, 2]),
          ("cylindrical", [30, 1, 2])]


@pytest.mark.parametrize("name,q", SOLVED, ids=[n for n, _ in SOLVED])
def test_every_trace_entry_is_a_note_or_a_formula(name, q):
    """What the solvers really put into a trace: a Note renders in both languages (the Macedonian
    with the book's terms), a string is a formula with no English word."""
    from robocalc.core.ik import solve_ik_report
    from robocalc.robots import load_robot

    r = load_robot(name)
    T = r.fk(np.array([np.radians(v) if j.revolute else v for v, j in zip(q, r.joints)]))
    rep = solve_ik_report(r, T, steps=True)
    assert rep.trace
    for item in rep.trace:
        for x in [item[0], *(item[3] if len(item) > 3 and item[3] is not None else [])]:
            if isinstance(x, Note):
                assert not messages.problems([x.code])
                en, mk = messages.render(x, "en"), messages.render(x, "mk")
                if english_words(en):
                    assert re.search(r"[\u0400-\u04ff]", mk) and not english_words(mk), (en, mk)
            else:
                assert isinstance(x, str) and not english_words(x), x
