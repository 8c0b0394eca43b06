"""Hostile names, faults and odd inputs, as a user meets them (issue 9)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "answers" / "samples" / "01-all-right.toml"


def _answer(sid: str, name: str = "Ana") -> bytes:
    text = SAMPLE.read_text(encoding="utf-8")
    return text.replace('id = "201001"', f'id = "{sid}"').replace('name = "Ana Petrovska"', f'name = "{name}"').encode()


# ---- item 5: a file name that is not UTF-8 does not lose the gradebook

def test_a_file_name_that_is_not_utf8_is_written_escaped(cli, tmp_path):
    d = tmp_path / "class"
    d.mkdir()
    (d / "good.toml").write_bytes(_answer("1"))
    with open(os.path.join(os.fsencode(d), b"bad\xff.toml"), "wb") as f:
        f.write(_answer("2"))
    out, jl, rep = tmp_path / "g.csv", tmp_path / "g.jsonl", tmp_path / "rep"
    r = cli(f"grade {d} --out {out} --jsonl {jl} --reports {rep}")
    assert r.code == 0, r.err
    rows = out.read_text(encoding="utf-8").splitlines()
    assert len(rows) == 3
    assert any("bad\\xff.toml" in row for row in rows)
    files = [json.loads(line)["file"] for line in jl.read_text(encoding="utf-8").splitlines()]
    assert sorted(Path(f).name for f in files) == ["bad\\xff.toml", "good.toml"]
    assert len(list(rep.iterdir())) == 2
