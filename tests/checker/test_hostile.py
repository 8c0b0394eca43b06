"""Hostile answer files: each is `invalid` with a reason, nothing runs, a batch goes on."""

from __future__ import annotations

from pathlib import Path

import pytest

from robocalc.checker.gradebook import grade_path

HOSTILE = Path(__file__).parents[1] / "data" / "hostile"
FILES = sorted(p for p in HOSTILE.iterdir() if p.suffix in (".toml", ".json"))
MARKER = Path("/tmp/robocalc-pwned")


@pytest.fixture(scope="module")
def bank():
    from robocalc.checker.bank import load_bank
    return load_bank()


def _invalid_everywhere(r):
    if r["status"] == "invalid":
        return bool(r.get("error"))
    answered = [p for p in r["parts"] if p["status"] != "missing"]
    return answered and all(p["status"] == "invalid" and p["message"] for p in answered)


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_each_hostile_file_is_invalid_with_a_reason(path, bank):
    r = grade_path(str(path), bank)
    assert _invalid_everywhere(r), r
    assert not MARKER.exists()


def test_fifty_megabytes_is_refused_unread(tmp_path, bank, cli):
    big = tmp_path / "big.toml"
    with open(big, "wb") as f:
        f.truncate(50 * 1024 * 1024)
    r = grade_path(str(big), bank)
    assert r["status"] == "invalid" and "too large" in r["error"]
    res = cli(f"check {big}")
    assert res.code == 6 and "too large" in res.err and res.err.count("\n") == 1


def test_check_of_hostile_files_never_shows_a_traceback(cli):
    for p in FILES:
        r = cli(f"check {p}")
        assert r.code in (1, 2, 6), (p, r)
        assert "Traceback" not in r.err and r.err.strip(), p
    assert not MARKER.exists()


def test_stdin_is_bounded(cli):
    r = cli("check -", stdin="x = \"" + "1" * (300 * 1024) + "\"\n")
    assert r.code == 6 and "too large" in r.err


def test_batch_goes_on_after_hostile_and_corrupt_files(cli, tmp_path):
    key = Path(__file__).resolve().parents[2] / "answers" / "key.toml"
    d = tmp_path / "batch"
    d.mkdir()
    for i in range(3):
        (d / f"good{i}.toml").write_bytes(key.read_bytes().replace(b'id = "key"', f'id = "good{i}"'.encode()))
    (d / "corrupt.toml").write_bytes(b"[answers.\n\x00\x01")
    for p in FILES[:6]:
        (d / p.name).write_bytes(p.read_bytes())
    out = tmp_path / "gb.csv"
    r = cli(f"grade {d} --out {out} --jobs 2")
    assert r.code == 1, r.err
    rows = out.read_text().splitlines()[1:]
    assert len(rows) == 3 + 1 + 6
    by_file = {Path(row.split(",")[2]).name: row.split(",")[3] for row in rows}
    assert all(by_file[f"good{i}.toml"] == "correct" for i in range(3))
    assert by_file["corrupt.toml"] == "invalid"
    assert not MARKER.exists()


# ---------------------------------------------------------------- one unusable value, control characters

def test_one_unusable_value_makes_its_part_invalid_not_the_whole_file(cli, tmp_path):
    """A TOML date or a JSON NaN in one answer made the whole submission invalid (score 0 for
    every answer the student got right); now only that part is invalid, with the reason."""
    f = tmp_path / "dates.toml"
    f.write_text('[answers."ex-2.4"]\na = 1979-05-27\nb = ["[35, 50, 0]", "[215, 130, 180]"]\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    parts = {p["part"]: p for p in r.json["value"]}
    assert r.code == 1 and parts["a"]["status"] == "invalid" and "date" in parts["a"]["message"]
    assert parts["b"]["status"] == "correct"
    g = tmp_path / "nan.json"
    g.write_text('{"answers": {"ex-2.4": {"a": [NaN, 6, 9], "b": ["[35, 50, 0]", "[215, 130, 180]"]}}}')
    r = cli(f"grade {g} --jobs 1")
    row = list(csv_rows(r.out))[0]
    assert row["status"] == "partial" and row["ex-2.4.a"] == "0" and row["ex-2.4.b"] == "1"
    r = cli(f"check {g}")
    assert r.code == 1 and "NaN" in r.out



def csv_rows(text):
    import csv
    import io
    return csv.DictReader(io.StringIO(text))



def test_control_characters_in_the_student_table_never_reach_the_terminal(cli, tmp_path):
    f = tmp_path / "esc.toml"
    f.write_text('[student]\nid = "\\u001b[2J\\u001b[31mRED"\nname = "A\\u0007na"\n[answers."2.4"]\na = "[4, 6, 9]"\n',
                 encoding="utf-8")
    r = cli(f"check {f}")
    assert r.code == 1 and "\x1b" not in r.out and "[31mRED" in r.out
    r = cli(f"grade {f} --jobs 1")
    assert "\x1b" not in r.out and "\x07" not in r.out and "Ana" in r.out



# ---- issue 9 item 6: a deeply dotted key is refused before tomllib sees it

def test_a_dotted_key_of_thirty_thousand_levels_is_refused_before_parsing(cli, tmp_path):
    sample = Path(__file__).resolve().parents[2] / "answers" / "samples" / "01-all-right.toml"
    f = tmp_path / "b.toml"
    f.write_text(".".join(["a"] * 30000) + " = 1\n" + sample.read_text(encoding="utf-8"), encoding="utf-8")
    r = cli(f"check {f}")            # was 48 s of CPU and 3.5 GB
    assert r.code == 6 and "dotted key" in r.err, r.err
    d = tmp_path / "class"
    d.mkdir()
    for i in range(5):
        (d / f"s{i}.toml").write_bytes(f.read_bytes())
    out = tmp_path / "g.csv"
    r = cli(f"grade {d} --out {out} --jobs 1")
    assert r.code == 1 and out.read_text().count(",invalid,") == 5


@pytest.mark.parametrize("text", [
    "x = { " + ".".join(["k"] * 17) + " = 1 }\n",
    "[" + ".".join(["t"] * 17) + "]\n",
    "[[" + ".".join(["t"] * 17) + "]]\n",
])
def test_deep_keys_inline_and_in_headers_are_refused(text):
    from robocalc.checker.answers import parse_text
    from robocalc.errors import LimitError

    with pytest.raises(LimitError):
        parse_text(text.encode(), "toml")


def test_dots_in_strings_numbers_and_comments_are_not_key_depth():
    from robocalc.checker.answers import parse_text

    dots = ".".join(["a"] * 40)
    text = (f'# {dots}\n[answers."ex-2.4"]\na = "{dots}"\nb = \'{dots}\'\nc = [1.5, 2.5, 3.5]\n'
            f'd = """\n{dots} = 1\n"""\ne = {{ x.y = 1, z = "{dots}" }}\n')
    obj = parse_text(text.encode(), "toml")
    assert obj["answers"]["ex-2.4"]["a"] == dots and obj["answers"]["ex-2.4"]["e"] == {"x": {"y": 1}, "z": dots}
