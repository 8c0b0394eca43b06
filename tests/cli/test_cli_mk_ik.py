"""Inverse kinematics, robots and D-H tables in English and Macedonian, rendered from codes
(issue 7 item 2): no regex translation in cli/ik.py.

tests/data/ik_mk_outputs.json holds, for each command line below, the exit code, stdout and stderr
main printed before the change in English ("en") and Macedonian ("mk_main"), and ("mk") today's
fuller Macedonian where text main left in English is now translated (null: unchanged). English is
byte-identical; every Macedonian word main printed is still printed.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import numpy as np
import pytest

from reference import same_output

from robocalc import messages
from robocalc.core.notes import note

DATA = Path(__file__).resolve().parents[1] / "data" / "ik_mk_outputs.json"
PKG = Path(__file__).resolve().parents[2] / "robocalc"

# {fk:ROBOT:q1,q2,...[:N]} is the pose FK gives (angles in degrees), rounded to N decimals if given;
# {tmp} the directory holding FILES
LINES = [
    "ik planar-2r --xy 1,1",
    "ik planar-2r --xy 2,0",
    "ik planar-2r --xy 0,0",
    "ik planar-2r --xy 3,0",
    "ik planar-2r --param l2=0.5 --xy 0.2,0",
    "ik planar-2r --xy 1,1 --phi 90",
    "ik planar-2r --xy 0.6978,0.8172 --phi 107",
    "ik planar-2r --xy 1,1 --phi 0",
    "ik planar-2r {fk:planar-2r:30,40}",
    "ik planar-2r '[0.7071 -0.7071 0 1; 0.7071 0.7071 0 1; 0 0 1 0; 0 0 0 1]'",
    "ik planar-2r '[1 0 0 1; 0 1 0 1; 0 0 1 0.5; 0 0 0 1]'",
    "ik planar-2r --xyz 1,1,0.5",
    "ik planar-2r --xy 1,1 --json",
    "ik planar-2r --xy 0,0 --json",
    "ik planar-3r --xy 1,0.5 --phi 30",
    "ik planar-3r --xy 1,0.5",
    "ik planar-3r --xy 3,0 --phi 0",
    "ik planar-3r --xy 1,0.5 --method analytic",
    "ik scara --xyz 0.3,0.2,0.3",
    "ik scara {fk:scara:30,40,0.1,20}",
    "ik planar-rp --xy -3,4",
    "ik planar-rp --xy 0,0",
    "ik cylindrical --xyz 1,1,2",
    "ik cylindrical --xyz 0,0,2",
    "ik spatial-3r --xyz 0.5,0.5,1.5",
    "ik spatial-3r --xyz 0,0,2",
    "ik spatial-3r --xyz 0,0,2.4",
    "ik spatial-3r --xyz 5,0,0",
    "ik spatial-3r {fk:spatial-3r:30,20,50:3}",
    "ik spherical --xyz 0.3,0.4,0.5",
    "ik spherical --xyz 0,0,0.5",
    "ik spherical --xyz 0,0,0",
    "ik stanford {fk:stanford:30,60,0.8,40,0,20}",
    "ik stanford {fk:stanford:30,60,0.8,40,50,20}",
    "ik stanford {fk:stanford:30,60,0.8,40,180,20}",
    "ik stanford {fk:stanford:30,60,0.8,40,50,20:3}",
    "ik stanford '[1 0 0 0.1; 0 1 0 0; 0 0 1 0; 0 0 0 1]'",
    "ik stanford --param d2=0 '[1 0 0 0; 0 1 0 0; 0 0 1 1; 0 0 0 1]'",
    "ik stanford --param d2=0 '[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]'",
    "ik stanford '[1 0 0 0.2; 0 1 0 0.3; 0 0 1 0; 0 0 0 1]'",
    "ik stanford --xyz 1,1,1",
    "ik stanford {fk:stanford:30,60,0.8,40,50,20} --phi 3",
    "ik puma560 {fk:puma560:10,20,30,40,50,60}",
    "ik puma560 {fk:puma560:10,20,30,40,0,60}",
    "ik puma560 '[1 0 0 3; 0 1 0 0; 0 0 1 0.5; 0 0 0 1]'",
    "ik puma560 '[1 0 0 0; 0 1 0 0; 0 0 1 0.5; 0 0 0 1]'",
    "ik puma560 {fk:puma560:10,20,30,40,50,60} --json",
    "ik simple-6r {fk:simple-6r:10,20,30,40,50,60}",
    "ik simple-6r {fk:simple-6r:0,20,30,40,0,60}",
    "ik simple-6r '[1 0 0 0; 0 1 0 0; 0 0 1 1; 0 0 0 1]'",
    "ik simple-6r '[1 0 0 5; 0 1 0 0; 0 0 1 0; 0 0 0 1]'",
    "ik simple-6r {fk:simple-6r:10,20,30,40,50,60} --method numeric",
    "ik rrr {fk:rrr:30,45,60}",
    "ik rrr --xyz 100,0,0",
    "ik rrr --xyz 1,1,1 --method analytic",
    "ik --dh 'q 0 1 0; q 0 1 0; q 0 1 0' --xy 1.5,0.5",
    "ik --dh 'q 0 1 0; q 0 0 0' --xy 1,0",
    "ik planar-2r --xy 1,1 --method foo",
    "ik planar-2r {fk:planar-2r:30,40} --phi 10",
    "ik planar-2r --xy 1,nan",
    "ik puma560 --xyz 1,1,1",
    "ik stanford {fk:stanford:30,60,0.8,40,50,20} --batch -",
    "fk planar2 1,2",
    "fk planar-2r 1,2,3",
    "fk planar-2r --param l9=1 1,2",
    "robots planar2",
    "fk --dh 'q 0 1' 30",
    "fk --dh 'q q 1 0' 30",
    "fk --dh '' 30",
    "fk --dh 'q 0 1 0' --convention foo 30",
    "fk --dh '0 q 0 l' 1",
    "fk --dh 'l q 0 0' 1",
    "ik planar-2r --convention modified --dh 'q 0 1 0; q 0 1 0' 1,1",
    "dh 0 0 1 0 --convention foo",
    "fk puma560 10,20,30,40,50,60 --steps",
    "fk --dh 'q 0 l1 0; q 0 l2 0' 30,40",
    "robots puma560",
    "ik {tmp}/typo.toml --xy 1,1",
    "ik planar-2r --xy 1,1 --method numeric",
    "ik planar-2r --batch {tmp}/poses.jsonl",
    "ik puma560 --batch {tmp}/poses6.jsonl",
    "ik planar-2r --xy 1,1 --steps",
    "ik planar-3r --xy 1,0.5 --phi 30 --steps",
    "fk {tmp}/badkey.toml 1",
    "fk {tmp}/badtype.toml 1",
    "fk {tmp}/badlimits.toml 1",
    "fk {tmp}/badtheta.toml 1",
    "fk {tmp}/nojoints.toml 1",
    "fk {tmp}/badtoml.toml 1",
    "fk {tmp}/badmotion.toml 1",
    "fk {tmp}/samename.toml 1,2",
    "fk {tmp}/badnum.toml 1",
    "robots {tmp}/typo.toml",
    "ik {tmp}/missing.toml --xy 1,1",
]

_ROBOT = 'name = "{name}"\nconvention = "standard"\n{extra}\njoints = [\n{joints}\n]\n'
FILES = {
    "typo.toml": _ROBOT.format(name="typo", extra='ik = "planar_2rr"',
                               joints='  { type = "R", d = 0, a = 1, alpha = 0 },\n'
                                      '  { type = "R", d = 0, a = 1, alpha = 0 },'),
    "badkey.toml": _ROBOT.format(name="badkey", extra="", joints='  { type = "R", a = 1, lenght = 2 },'),
    "badtype.toml": _ROBOT.format(name="badtype", extra="", joints='  { type = "X", a = 1 },'),
    "badlimits.toml": _ROBOT.format(name="badlimits", extra="", joints='  { type = "R", a = 1, limits = [90, -90] },'),
    "badtheta.toml": _ROBOT.format(name="badtheta", extra="", joints='  { type = "R", theta = 30, a = 1 },'),
    "nojoints.toml": 'name = "nojoints"\njoints = []\n',
    "badtoml.toml": 'name = "x\njoints = [\n',
    "badmotion.toml": _ROBOT.format(name="badmotion", extra='tool = [["spin", 90]]', joints='  { type = "R", a = 1 },'),
    "samename.toml": _ROBOT.format(name="samename", extra="",
                                   joints='  { type = "R", a = 1, name = "q" },\n  { type = "R", a = 1, name = "q" },'),
    "badnum.toml": _ROBOT.format(name="badnum", extra="", joints='  { type = "R", a = true },'),
    "poses.jsonl": '{"T": [[1,0,0,1],[0,1,0,1],[0,0,1,0],[0,0,0,1]]}\n'
                   '{"T": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}\n',
    "poses6.jsonl": '{"T": [[1,0,0,0],[0,1,0,0],[0,0,1,0.5],[0,0,0,1]]}\n',
}

RECORDED = {r["line"]: r for r in json.loads(DATA.read_text(encoding="utf-8"))}


def _expand(line: str, tmp: Path) -> str:
    from robocalc.robots import load_robot

    def pose(m):
        r = load_robot(m.group(1))
        q = [float(v) for v in m.group(2).split(",")]
        T = r.fk(np.array([np.radians(v) if j.revolute else v for v, j in zip(q, r.joints)]))
        return "'" + json.dumps((np.round(T, int(m.group(3))) if m.group(3) else T).tolist()) + "'"

    return re.sub(r"\{fk:([^:}]+):([^:}]+)(?::(\d+))?\}", pose, line).replace("{tmp}", str(tmp))


def _same(text: str) -> str:
    """Text with rounding-level numbers (residuals: 2e-16, -3.250e-11) and table padding evened
    out: another CPU differs in the last bits."""
    text = re.sub(r"-?\d(?:\.\d+)?e[-+]\d+", "ε", text)
    return re.sub(r"[ ─━]+", " ", text)


def _words(text: str) -> list[str]:
    return re.findall(r"[\u0400-\u04ff]+", text)


def write_files(d: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (d / name).write_text(text, encoding="utf-8")
    return d


def check_recorded(cli, files: Path, line: str, rec: dict) -> None:
    """``line`` prints what was recorded: English as main printed it, Macedonian as recorded now,
    and every Macedonian word main printed is still there (shared by the other mk tests)."""
    for lang, want in (("en", rec["en"]), ("mk", rec["mk"] or rec["mk_main"])):
        r = cli(f"{_expand(line, files)} --lang {lang}")
        got = [r.code, r.out.replace(str(files), "{tmp}"), r.err.replace(str(files), "{tmp}")]
        assert got[0] == want[0], lang
        assert same_output(_same(got[1]), _same(want[1])) and same_output(_same(got[2]), _same(want[2])), lang
    now = " ".join((rec["mk"] or rec["mk_main"])[1:])
    missing = [w for w in _words(" ".join(rec["mk_main"][1:])) if w not in _words(now)]
    assert not missing, missing          # nothing main said in Macedonian went back to English


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return write_files(tmp_path_factory.mktemp("ik"), FILES)


def test_every_line_was_recorded():
    assert list(RECORDED) == LINES


@pytest.mark.parametrize("line", LINES, ids=[ln[:50] for ln in LINES])
def test_outputs_in_both_languages(cli, files, line):
    check_recorded(cli, files, line, RECORDED[line])


def test_what_main_left_in_english_is_macedonian_now():
    """The brief's named regressions: the folded label, and the out-of-reach errors of the
    stanford, paul6r (simple-6r) and puma solvers that the regex tables missed."""
    changed = {ln: r for ln, r in RECORDED.items() if r["mk"] is not None}
    for line, gone, now in [
        ("ik planar-2r --xy 0,0", "folded (θ2 = 180°)", "лакт свиткан (θ2 = 180°)"),
        ("ik stanford '[1 0 0 0.1; 0 1 0 0; 0 0 1 0; 0 0 0 1]'", "target is out of reach", "целта е надвор од дофатот"),
        ("ik simple-6r '[1 0 0 5; 0 1 0 0; 0 0 1 0; 0 0 0 1]'", "target is out of reach", "целта е надвор од дофатот"),
        ("ik puma560 '[1 0 0 0; 0 1 0 0; 0 0 1 0.5; 0 0 0 1]'", "target is out of reach", "целта е надвор од дофатот"),
        ("ik scara --xyz 0.3,0.2,0.3", "turns the tool", "ја врти алатката"),
        ("ik planar-3r --xy 1,0.5", "redundant for a point", "редундантна за точка"),
        ("fk planar2 1,2", "unknown robot", "непознат робот"),
        ("fk {tmp}/badkey.toml 1", "unknown key", "непознати клучеви"),
    ]:
        def flat(rec):
            return re.sub(r"\s+", " ", " ".join(rec[1:]))

        mk = flat(changed[line]["mk"])
        assert gone in flat(changed[line]["mk_main"]) and gone not in mk and now in mk, line
        assert gone in flat(RECORDED[line]["en"]), line


def test_folded_branch_label_in_macedonian(cli):
    r = cli("ik planar-2r --xy 0,0 --lang mk")
    assert r.code == 0 and "лакт свиткан (θ2 = 180°)" in r.out and "folded" not in r.out
    assert "folded (θ2 = 180°)" in cli("ik planar-2r --xy 0,0").out


@pytest.mark.parametrize("n,en,mk", [
    (note("ik.reach_slide", dist=5.0),
     "target is out of reach: no slide extension puts the tip at distance 5 from the axis",
     "целта е надвор од дофатот: ниедно издолжување на лизгачот не го доведува врвот на оддалеченост 5 од оската"),
    (note("ik.reach_radial"), "target is out of reach of the radial slide",
     "целта е надвор од дофатот на радијалниот лизгач"),
    (note("ik.reach_beyond", what="wrist_centre", dist=3.0, excess=1.0, reach=2.0),
     "the wrist centre is out of reach: it is 3 from the shoulder, 1 beyond the reach 2",
     "центарот на дланката е надвор од дофатот: оддалеченоста од рамото е 3, за 1 поголема од дофатот 2"),
    (note("ik.all_outside_limits", n=4), "all 4 branch(es) reaching the target lie outside the joint limits",
     "сите 4 гранки што ја достигнуваат целта се надвор од границите на зглобовите"),
    (note("ik.note.failed_fk", n=2, tol=1e-9), "2 candidate(s) failed the FK check (residual > 1e-09) and were left out",
     "2 кандидати не ја поминаа FK проверката (грешка > 1e-09) и се изоставени"),
    (note("ik.note.closed_form_rounded", reason=note("ik.reach_radial")),
     "the closed form finds no exact solution for the rounded target (target is out of reach of the radial slide); "
     "the closest fit was found numerically",
     "аналитичкото решение нема точно решение за заокружената цел (целта е надвор од дофатот на радијалниот "
     "лизгач); најблиското приближување е најдено нумерички"),
    (note("ik.note.singular_continuum", shown=8, total=12),
     "near a singular configuration the closest fits of the rounded target form a continuum; 8 of the 12 the "
     "starts converged to are shown",
     "близу до сингуларна конфигурација најблиските приближувања на заокружената цел образуваат континуум; "
     "прикажани се 8 од 12 до кои конвергираа почетните конфигурации"),
    (note("ik.family.axis_through_point", joints="θ1, θ2"),
     "θ1, θ2 turn about an axis through the target point: arbitrary (shown with θ1, θ2 = 0)",
     "θ1, θ2 ротираат околу оска низ целната точка: произволни вредности (прикажано со θ1, θ2 = 0)"),
    (note("ik.label.triple", a=note("ik.arm.left"), b=note("ik.elbow.up"), c=note("ik.wrist.singular")),
     "left arm, elbow up, wrist singular", "лева рака, лакт горе, сингуларна дланка"),
    (note("robot.not_transform", what="tool"), "tool must be a 4x4 transform", "алатот мора да биде трансформација 4x4"),
])
def test_notes_no_command_line_reaches_here(n, en, mk):
    assert messages.render(n, "en") == en and messages.render(n, "mk") == mk


def test_the_core_raises_notes_the_cli_renders():
    from robocalc.core.ik import solve_ik
    from robocalc.errors import NoSolutionError
    from robocalc.robots import load_robot

    with pytest.raises(NoSolutionError) as e:
        solve_ik(load_robot("planar-2r"), np.array([3.0, 0.0]))
    assert e.value.note.code == "ik.reach_beyond" and e.value.note.fields["what"] == "target"
    sols = solve_ik(load_robot("puma560"), load_robot("puma560").fk(np.radians([10, 20, 30, 40, 50, 60])))
    assert all(s.label.code == "ik.label.triple" for s in sols)


def test_no_regex_translation_in_cli_ik():
    """cli/ik.py renders the core's notes through robocalc.messages: no (English pattern,
    Macedonian template) tables, no regular expressions, no Macedonian text of the core's."""
    path = PKG / "cli" / "ik.py"
    src = path.read_text(encoding="utf-8")
    tree = ast.parse(src)
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} | \
        {t.id for n in ast.walk(tree) if isinstance(n, ast.Assign) for t in n.targets if isinstance(t, ast.Name)}
    assert not names & {"_MK", "_MK_SENTENCES", "_WHAT_MK", "re"}
    assert not [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name in ("_note", "_label")]
    imported = {a.name for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom)) for a in n.names}
    assert "re" not in imported
    cyrillic = re.compile(r"[\u0400-\u04ff]")
    tables = [n.lineno for n in ast.walk(tree) if isinstance(n, ast.Tuple) and len(n.elts) == 2
              and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in n.elts)
              and cyrillic.search(n.elts[1].value) and not cyrillic.search(n.elts[0].value)]
    assert not tables, tables
    # the only Macedonian left in cli/ik.py is its own titles and column names (i18n.register)
    register_end = src.index("\n})\n", src.index("i18n.register("))
    assert not cyrillic.search(src[register_end:])


def test_no_macedonian_and_no_sentences_in_the_ik_core():
    cyrillic = re.compile(r"[\u0400-\u04ff]")
    for path in [*sorted((PKG / "core" / "ik").glob("*.py")), PKG / "core" / "robot.py", PKG / "core" / "dh.py",
                 PKG / "robots.py"]:
        text = path.read_text(encoding="utf-8")
        assert not cyrillic.search(text), path
        for n in ast.walk(ast.parse(text)):
            if isinstance(n, ast.Raise) and n.exc is not None and isinstance(n.exc, ast.Call):
                arg = n.exc.args[0] if n.exc.args else None
                assert not isinstance(arg, (ast.JoinedStr, ast.Constant)), f"{path.name}:{n.lineno}"
