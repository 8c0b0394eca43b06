"""Batch grading into a gradebook: CSV, JSON Lines, reports; deterministic and atomic."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from robocalc.checker.answers import dump_answer_file
from robocalc.checker.gradebook import collect, csv_text, report_names

BANK = Path(__file__).parents[1] / "data" / "checker" / "bank"
T_KEY = "[0 -1 0 5; -1 0 0 0; 0 0 -1 -5; 0 0 0 1]"
D_KEY = ["[-26.568, 52.236, 99.230]", "[153.432, -52.236, -80.770]"]


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(BANK))
    d = tmp_path / "subs"
    d.mkdir()
    files = {
        "ana.toml": ({"id": "201234", "name": "Ana Petrovska"},
                     {"ex-9.1": {"a": T_KEY, "b": "[0, 3, 0]", "c": "30", "d": D_KEY},
                      "ex-9.2": {"a": "2", "b": "yes"},
                      "ex-9.4": {"a": ["[30, 62.3777, -50]", "[30, 20, 50]"]}}),
        "boris.toml": ({"id": "201235", "name": "Борис"},
                       {"ex-9.1": {"a": "[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]", "b": "[-3, 5, -5]", "c": "0.5236",
                                   "d": D_KEY[:1]}}),
        "cvete.toml": ({"id": "201236"}, {"ex-9.2": {"a": "3", "b": "не"}}),
    }
    for name, (st, ans) in files.items():
        (d / name).write_text(dump_answer_file(ans, st), encoding="utf-8")
    (d / "broken.toml").write_text("[answers\n", encoding="utf-8")
    sub = d / "late"
    sub.mkdir()
    (sub / "dana.json").write_text(json.dumps({"student": {"id": "201237"}, "answers": {"ex-9.2": {"a": 2}}}))
    (d / "notes.txt").write_text("not an answer file")
    return d


def test_collect_finds_toml_and_json_recursively_sorted(folder):
    files = collect([str(folder)])
    assert [Path(f).name for f in files] == ["ana.toml", "boris.toml", "broken.toml", "cvete.toml", "dana.json"]


def test_gradebook_csv_rows_columns_totals(cli, folder, tmp_path):
    out = tmp_path / "gb.csv"
    r = cli(f"grade {folder} --out {out} --jobs 1")
    assert r.code == 1 and "graded 5 file(s)" in r.err
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert [row["student"] for row in rows] == ["201234", "201235", "broken", "201236", "201237"]
    cols = list(rows[0])
    assert cols[:4] == ["student", "name", "file", "status"]
    assert cols[4:11] == ["ex-9.1.a", "ex-9.1.b", "ex-9.1.c", "ex-9.1.d", "ex-9.2.a", "ex-9.2.b", "ex-9.4.a"]
    assert "ex-9.3.a" not in cols                       # not auto-gradable
    ana, boris, broken, cvete, dana = rows
    assert ana["status"] == "correct" and ana["total"] == "7" and ana["percent"] == "100"
    # boris: identity for a; b consistent with his a (ECF); c in radians; one branch of d
    assert boris["ex-9.1.a"] == "0" and boris["ex-9.1.b"] == "1" and boris["ex-9.1.c"] == "0"
    assert boris["ex-9.1.d"] == "0.5" and boris["name"] == "Борис"
    assert broken["status"] == "invalid" and "TOML" in broken["error"] and broken["total"] == "0"
    assert cvete["ex-9.2.a"] == "1" and cvete["ex-9.2.b"] == "0"
    assert dana["ex-9.2.a"] == "1" and dana["ex-9.2.b"] == "0"


def test_rerun_is_byte_identical_and_parallel_equals_serial(cli, folder, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for d, jobs in ((a, 1), (b, 2)):
        r = cli(f"grade {folder} --out {d}/gb.csv --jsonl {d}/gb.jsonl --reports {d}/reports --jobs {jobs}")
        assert r.code == 1
    for name in ("gb.csv", "gb.jsonl"):
        assert (a / name).read_bytes() == (b / name).read_bytes()
    ra = sorted(p.name for p in (a / "reports").iterdir())
    assert ra == sorted(p.name for p in (b / "reports").iterdir())
    for n in ra:
        assert (a / "reports" / n).read_bytes() == (b / "reports" / n).read_bytes()
    again = cli(f"grade {folder} --out {a}/gb.csv --jobs 2")
    assert again.code == 1 and (a / "gb.csv").read_bytes() == (b / "gb.csv").read_bytes()
    assert not [p for p in a.iterdir() if p.name.endswith(".tmp")]      # atomic: no temp files left


def test_jsonl_and_report_contents(cli, folder, tmp_path):
    r = cli(f"grade {folder} --out {tmp_path}/gb.csv --jsonl {tmp_path}/gb.jsonl --reports {tmp_path}/rep")
    assert r.code == 1   # the folder holds wrong answers
    lines = (tmp_path / "gb.jsonl").read_text(encoding="utf-8").splitlines()
    assert len(lines) == 5
    boris = json.loads(lines[1])
    c = next(p for p in boris["parts"] if p["exercise"] == "ex-9.1" and p["part"] == "c")
    assert c["status"] == "incorrect" and c["answer"] == "0.5236" and "radians" in c["hint"]
    b = next(p for p in boris["parts"] if p["part"] == "b" and p["exercise"] == "ex-9.1")
    assert b["code"] == "ecf"
    rep = (tmp_path / "rep" / "boris.md").read_text(encoding="utf-8")
    assert rep.startswith("# Feedback: 201235 (Борис)") and "## ex-9.1" in rep and "looks like radians" in rep


def test_csv_to_stdout_and_usage_errors(cli, folder, tmp_path):
    r = cli(f"grade {folder}/ana.toml")
    assert r.code == 0 and r.out.startswith("student,name,file,status,")
    r = cli(f"grade {tmp_path}/nowhere")
    assert r.code == 2
    empty = tmp_path / "empty"
    empty.mkdir()
    assert cli(f"grade {empty}").code == 2


def test_report_names_are_unique():
    rs = [{"file": "a/x.toml", "student": "1"}, {"file": "b/x.toml", "student": "2"}, {"file": "-", "student": "s 3"}]
    assert report_names(rs) == ["x.md", "x-2.md", "s_3.md"]


def test_csv_per_question_scores_never_missing():
    text = csv_text([{"student": "s", "name": "", "file": "f", "status": "invalid", "score": 0, "max": 0,
                      "parts": [], "error": "bad"}], ["ex-1.1.a", "ex-1.1.b"])
    row = text.splitlines()[1].split(",")
    assert row[4:6] == ["0", "0"]


def test_a_file_that_kills_its_worker_becomes_an_invalid_row(folder, monkeypatch):
    import multiprocessing
    import os

    from robocalc.checker import gradebook

    if multiprocessing.get_start_method() != "fork":
        pytest.skip("the patched worker reaches the pool only with fork")
    real = gradebook._grade_in_worker

    def fragile(path):
        if path.endswith("boris.toml"):
            os._exit(3)
        return real(path)

    # pickled by reference: make the patched function findable under the real name
    fragile.__module__, fragile.__qualname__ = gradebook.__name__, "_grade_in_worker"
    monkeypatch.setattr(gradebook, "_grade_in_worker", fragile)
    files = collect([str(folder)]) * 2
    res = gradebook.grade_files(sorted(files), root=str(BANK), jobs=2)
    assert len(res) == len(files)
    statuses = {(Path(r["file"]).name, r["status"]) for r in res}
    assert ("boris.toml", "invalid") in statuses and ("ana.toml", "correct") in statuses


def test_item_analysis_summary(cli, folder, tmp_path):
    r = cli(f"grade {folder} --out {tmp_path}/gb.csv --summary {tmp_path}/sum.csv")
    assert r.code == 1
    rows = {row["part"]: row for row in csv.DictReader((tmp_path / "sum.csv").open(encoding="utf-8"))}
    c = rows["ex-9.1.c"]
    assert c["answered"] == "2" and c["correct"] == "1" and c["incorrect"] == "1" and c["missing"] == "2"
    assert "unit.radians: 1" in c["mistakes"]


def test_key_self_test_finds_an_accepted_mistake(cli, tmp_path, monkeypatch):
    import shutil

    bank = tmp_path / "bank"
    shutil.copytree(BANK, bank)
    (bank / "ex-9.5.toml").write_text('''id = "ex-9.5"
number = "9.5"
type = "exercise"
chapter = 9
title = { en = "Test: a mistake within the tolerance" }
statement = { en = "Test." }
[[parts]]
id = "a"
kind = "scalar"
prompt = { en = "x" }
key = { value = 2.0 }
[parts.alternatives."rounded to one decimal"]
value = 2.004
''', encoding="utf-8")
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(bank))
    r = cli("key --self-test")
    assert r.code == 1 and "ex-9.5.a" in r.out and "rounded to one decimal" in r.out
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(BANK))
    r = cli("key --self-test")
    assert r.code == 0, r.out


def test_default_assignment_is_what_the_batch_answered(cli, tmp_path):
    """The gradebook's columns are the exercises answered in some file, not the whole bank."""
    import csv

    out = tmp_path / "gb.csv"
    r = cli(f"grade answers/samples --out {out} --jobs 1")
    assert r.code == 1
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    parts = [c for c in rows[0] if "." in c and c not in ("student", "name", "file")]
    exercises = {c.rsplit(".", 1)[0] for c in parts}
    assert "example-2.17" in exercises and "ex-2.7" not in exercises
    right = next(row for row in rows if row["file"].endswith("01-all-right.toml"))
    # 01 answers every exercise the other samples answer (chapters 1–3): every column scores
    mine = [c for c in parts if ":" not in c]
    assert mine and all(right[c] == "1" for c in mine), [c for c in mine if right[c] != "1"]
    assert any(c.startswith(("ex-3.", "example-3.")) for c in mine)
    assert right["status"] == "correct"
    # --exercises narrows it, and 'all' is the whole bank
    r = cli(f"grade answers/samples/01-all-right.toml --out {out} --exercises 2.4,example-2.17 --jobs 1")
    assert r.code == 0
    header = out.read_text(encoding="utf-8").splitlines()[0]
    assert header.split(",")[4:8] == ["ex-2.4.a", "ex-2.4.b", "example-2.17.a", "example-2.17.b"]
    assert header.split(",")[8:-4] == [f"{c}:status" for c in header.split(",")[4:8]]   # issue 8 item 16
    r = cli(f"grade answers/samples/01-all-right.toml --out {out} --exercises all --jobs 1")
    assert r.code == 1 and "ex-2.7.b" in out.read_text(encoding="utf-8").splitlines()[0]


# ---------------------------------------------------------------- regressions from grading instructor batches

def _write(d, name, text):
    (d / name).parent.mkdir(parents=True, exist_ok=True)
    (d / name).write_text(text, encoding="utf-8")



def test_grade_reports_never_overwrite_each_other(cli, tmp_path):
    """s00-2.toml, s00.toml and sub/s00.toml: the second s00 report was named s00-2.md, the name
    of s00-2.toml's report, so one student's feedback was lost."""
    d = tmp_path / "subs"
    for name, sid in [("s00-2.toml", "a"), ("s00.toml", "b"), ("sub/s00.toml", "c"), ("S00.json", "d")]:
        ans = '{"student": {"id": "%s"}, "answers": {"ex-2.4": {"a": "[4, 6, 9]"}}}' % sid
        _write(d, name, ans if name.endswith(".json") else dump_answer_file(
            {"ex-2.4": {"a": "[4, 6, 9]"}}, {"id": sid}))
    rep = tmp_path / "rep"
    r = cli(f"grade {d} --out {tmp_path / 'g.csv'} --reports {rep} --jobs 1")
    assert r.code == 1
    reports = sorted(p.name for p in rep.iterdir())
    assert len(reports) == 4 and len({n.lower() for n in reports}) == 4
    ids = sorted(p.read_text(encoding="utf-8").splitlines()[0].split(": ")[1] for p in rep.iterdir())
    assert ids == ["a", "b", "c", "d"]



def test_gradebook_csv_cells_cannot_be_spreadsheet_formulas(cli, tmp_path):
    d = tmp_path / "subs"
    _write(d, "evil.toml", dump_answer_file({"ex-2.4": {"a": "[4, 6, 9]"}},
                                            {"id": '=HYPERLINK("http://x")', "name": "+cmd|' /C calc'!A0"}))
    r = cli(f"grade {d} --jobs 1")
    assert r.code == 1
    row = r.out.splitlines()[1]
    assert row.startswith("\"'=HYPERLINK(") and ",'+cmd|" in row



def test_an_output_that_cannot_be_written_is_exit_2_not_an_internal_error(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."2.4"]\na = "[4, 6, 9]"\n', encoding="utf-8")
    (tmp_path / "dir").mkdir()
    for line in (f"grade {f} --out {tmp_path / 'dir'}", f"grade {f} --out {tmp_path / 'g.csv'} --reports {f}",
                 f"key --out {tmp_path / 'dir'}"):
        r = cli(line)
        assert r.code == 2 and "cannot write" in r.err and "internal error" not in r.err, (line, r.err)
    assert not [p for p in tmp_path.rglob(".*.tmp")]



# ---- issue 8 item 15: two files of one student: the newest counts, the others are listed

def test_two_files_of_one_student_the_newest_counts(cli, folder, tmp_path):
    import os

    sub = folder / "ana" / "ana-resubmitted.toml"
    sub.parent.mkdir()
    sub.write_text(dump_answer_file({"ex-9.2": {"a": "3"}}, {"id": "201234", "name": "Ana Petrovska"}),
                   encoding="utf-8")
    first = folder / "ana.toml"
    os.utime(first, (1_000_000, 1_000_000))
    os.utime(sub, (2_000_000, 2_000_000))                # the resubmission is newer
    out = tmp_path / "gb.csv"
    r = cli(f"grade {folder} --out {out} --jsonl {tmp_path}/gb.jsonl --reports {tmp_path}/rep --jobs 1")
    assert r.code == 1
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    ana = [row for row in rows if row["student"] == "201234"]
    assert len(ana) == 1 and ana[0]["file"] == str(sub) and ana[0]["ex-9.1.a"] == "0"
    assert f"student 201234: 2 files; the newest counts ({sub}), not counted: {first}" in r.err
    assert "1 student(s) with more than one file" in r.err
    line = next(json.loads(x) for x in (tmp_path / "gb.jsonl").read_text(encoding="utf-8").splitlines()
                if json.loads(x)["student"] == "201234")
    assert line["superseded"] == [str(first)]
    assert str(first) in (tmp_path / "rep" / "ana-resubmitted.md").read_text(encoding="utf-8")
    # the same modification time: the later file name counts
    os.utime(first, (2_000_000, 2_000_000))
    r = cli(f"grade {folder} --out {out} --jobs 1 --json")
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    kept = max(str(first), str(sub))
    assert [row["file"] for row in rows if row["student"] == "201234"] == [kept]
    rec = json.loads(r.out)
    assert rec["value"]["duplicates"] == [{"student": "201234", "kept": kept,
                                            "superseded": [min(str(first), str(sub))]}]


# ---- issue 8 item 16: percent to 0.1, a status per part, readable mistakes, --excel

def test_gradebook_percent_statuses_mistake_names_and_excel_bom(cli, folder, tmp_path):
    out, summ = tmp_path / "gb.csv", tmp_path / "sum.csv"
    r = cli(f"grade {folder} --out {out} --summary {summ} --jobs 1")
    assert r.code == 1
    rows = {row["student"]: row for row in csv.DictReader(out.open(encoding="utf-8"))}
    boris, broken, cvete = rows["201235"], rows["broken"], rows["201236"]
    # 1.5 of 7 = 21.428571...% -> one decimal
    assert boris["total"] == "1.5" and boris["percent"] == "21.4"
    assert boris["ex-9.1.a:status"] == "incorrect" and boris["ex-9.1.d:status"] == "partial"
    assert boris["ex-9.1.b:status"] == "correct" and boris["ex-9.2.a:status"] == "missing"
    assert cvete["ex-9.2.b:status"] == "incorrect" and broken["ex-9.1.a:status"] == "invalid"
    assert out.read_bytes()[:3] != b"\xef\xbb\xbf"
    summary = {row["part"]: row for row in csv.DictReader(summ.open(encoding="utf-8"))}
    assert "radians where degrees are asked: 1" in summary["ex-9.1.c"]["mistake_names"]
    r = cli(f"grade {folder} --out {out} --summary {summ} --jobs 1 --lang mk --excel")
    assert r.code == 1
    for f in (out, summ):
        assert f.read_bytes()[:3] == b"\xef\xbb\xbf"
    summary = {row["part"]: row for row in csv.DictReader(summ.open(encoding="utf-8-sig"))}
    assert "радијани наместо степени: 1" in summary["ex-9.1.c"]["mistake_names"]
    rows = list(csv.DictReader(out.open(encoding="utf-8-sig")))
    assert rows[1]["name"] == "Борис"


def test_every_answer_note_code_has_a_readable_name_in_en_and_mk():
    from robocalc import i18n
    from robocalc.checker.feedback import RULE_CODES
    from robocalc.checker.gradebook import mistake_name

    for lang in ("en", "mk"):
        i18n.set_lang(lang)
        try:
            for code in RULE_CODES:
                assert mistake_name(code) != code, (lang, code)
        finally:
            i18n.set_lang(None)
