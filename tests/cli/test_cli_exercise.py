"""`robocalc exercise list | show | template` through the command line, as a user types it."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path


ROOT = Path(__file__).resolve().parents[2]


def test_list_all_and_filters(cli):
    r = cli("exercise list --json")
    assert r.code == 0, r.err
    rows = r.json["value"]
    assert r.json["kind"] == "table" and len(rows) == 110
    assert rows[0]["id"] == "ex-1.1" and rows[-1]["id"] == "example-5.7"
    assert len(cli("exercise list --chapter 1 --json").json["value"]) == 10
    assert len(cli("exercise list --type example --json").json["value"]) == 66
    r = cli("exercise list --chapter 2 --type exercise --json")
    assert [row["id"] for row in r.json["value"]] == [f"ex-2.{i}" for i in range(1, 8)]
    manual = [row["id"] for row in cli("exercise list -c 1 --json").json["value"] if not row["auto"]]
    assert manual == ["ex-1.7", "ex-1.8", "ex-1.10"]


def test_list_text_and_macedonian(cli):
    r = cli("exercise list --chapter 2 --type exercise")
    assert r.code == 0 and "ex-2.4" in r.out and "RPY angles" in r.out
    r = cli("exercise list --chapter 2 --type exercise --lang mk")
    assert r.code == 0 and "задача" in r.out and "RPY агли" in r.out


def test_json_keeps_stable_names_in_any_language(cli):
    en = cli("exercise list --chapter 2 --json").json["value"]
    mk = cli("exercise list --chapter 2 --json --lang mk").json["value"]
    assert set(mk[0]) == set(en[0]) == {"id", "type", "title", "parts", "auto"}
    assert mk[0]["type"] == "exercise" and mk[0]["title"] != en[0]["title"]
    obj = cli("exercise show ex-2.4 --key --json --lang mk").json
    assert set(obj["value"]) == {"statement", "given", "parts"}
    assert obj["value"]["parts"]["value"]["b"]["value"]["kind"] == "solution_set"
    assert "Задача 2.4" in obj["value"]["statement"]


def test_list_rejects_a_bad_type(cli):
    r = cli("exercise list --type homework")
    assert r.code == 2 and "exercise or example" in r.err


def test_show_with_key(cli):
    r = cli("exercise show example-2.17 --key --json")
    assert r.code == 0, r.err
    obj = r.json
    assert obj["kind"] == "record" and obj["meta"]["id"] == "example-2.17"
    parts = obj["value"]["parts"]["value"]
    b = parts["b"]["meta"]
    assert b["kind"] == "solution_set" and b["labels"] == ["θ ∈ (0°, 180°)", "θ ∈ (−180°, 0°)"]
    first, second = (re.findall(r"-?\d+\.?\d*", x) for x in b["key"])
    assert [round(float(v)) for v in first] == [30, 45, 60]
    assert [round(float(v)) for v in second] == [-150, -45, -120]      # not the book's 225°
    assert "225°" in obj["notes"][0]


def test_show_without_key_reveals_nothing(cli):
    r = cli("exercise show example-2.17 --json")
    assert r.code == 0
    assert all("key" not in p["meta"] for p in r.json["value"]["parts"]["value"].values())
    text = cli("exercise show example-2.17").out
    assert "Statement" in text and "key:" not in text and "−45°" not in text     # notes come with --key


def test_show_accepts_the_spellings(cli):
    assert cli("exercise show 2.4 --json").json["meta"]["id"] == "ex-2.4"
    assert cli("exercise show 2.17 --json").json["meta"]["id"] == "example-2.17"
    assert cli("exercise show 'example 2.4' --json").json["meta"]["id"] == "example-2.4"
    r = cli("exercise show 2.99")
    assert r.code == 2 and "no exercise" in r.err


def test_show_in_macedonian(cli):
    r = cli("exercise show ex-2.6 --lang mk --key")
    assert r.code == 0, r.err
    assert "Задача 2.6 од книгата" in r.out and "клуч" in r.out and "Делови" in r.out
    assert "l1 = l2 = 1" in r.out


def test_show_a_drawing_exercise(cli):
    r = cli("exercise show ex-1.7 --json")
    assert r.code == 0
    assert r.json["meta"]["auto_gradable"] is False
    assert any("not auto-gradable" in n for n in r.json["notes"])


def test_template_is_a_valid_blank_answer_file(cli):
    r = cli("exercise template 2.4 example-2.28 ex-1.7 2.4")
    assert r.code == 0, r.err
    data = tomllib.loads(r.out)
    assert list(data["answers"]) == ["ex-2.4", "example-2.28"]      # duplicates once; ex-1.7 has none
    assert data["answers"]["ex-2.4"] == {"a": "", "b": []}
    assert set(data["answers"]["example-2.28"]) == {"a", "b"}
    assert "not auto-gradable" in r.out and "joint values [R, R, P, R, R, R]" in r.out
    mk = cli("exercise template 2.4 --lang mk").out
    assert "транслациите" in mk and tomllib.loads(mk)["answers"]["ex-2.4"] == {"a": "", "b": []}


def test_template_to_file_then_filled_with_the_key_grades_correct(cli, tmp_path):
    out = tmp_path / "mine.toml"
    r = cli(f"exercise template ex-2.4 example-2.15 --out {out}")
    assert r.code == 0 and out.exists()
    text = out.read_text(encoding="utf-8")
    key = cli("exercise show ex-2.4 --key --json").json["value"]["parts"]["value"]
    text = text.replace('a = ""', f'a = "{key["a"]["meta"]["key"]}"', 1)
    text = text.replace("b = []", "b = [" + ", ".join(f'"{x}"' for x in key["b"]["meta"]["key"]) + "]", 1)
    out.write_text(text, encoding="utf-8")
    r = cli(f"check {out} --exercise ex-2.4 --json")
    assert r.code == 0, r.out + r.err
    assert {row["status"] for row in r.json["value"]} == {"correct"}


def test_template_needs_a_known_id(cli):
    r = cli("exercise template ex-9.1")
    assert r.code == 2 and "no exercise" in r.err


def test_book_answers_are_not_all_correct(cli):
    """Grading the book's printed answers fails exactly where the book is wrong (exit 1)."""
    r = cli(f"check {ROOT / 'answers' / 'book.toml'} --json")
    assert r.code == 1
    wrong = {(row["exercise"], row["part"]) for row in r.json["value"]
             if row["status"] not in ("correct", "missing")}
    assert ("example-2.17", "b") in wrong and ("example-2.15", "a") in wrong
    assert ("example-2.4", "a") not in wrong and ("example-2.16", "b") not in wrong
