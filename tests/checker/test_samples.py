"""The sample student files get exactly the verdicts their comments predict.

Each sample says ``# expect: <exercise>.<part> = <status> (why)`` for every graded part and
``# expect-exit: <code>``; this test runs ``robocalc check`` on it as a user would.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

SAMPLES = Path(__file__).resolve().parents[2] / "answers" / "samples"
FILES = sorted(SAMPLES.glob("*.toml")) + sorted(SAMPLES.glob("*.json"))
EXPECT = re.compile(r"^#\s*expect:\s*(\S+)\.([^.\s]+)\s*=\s*(\w+)")
EXIT = re.compile(r"^#\s*expect-exit:\s*(\d+)")


def expectations(path: Path):
    verdicts, code = {}, None
    for line in path.read_text(encoding="utf-8").splitlines():
        m = EXPECT.match(line)
        if m:
            verdicts[(m.group(1), m.group(2))] = m.group(3)
        m = EXIT.match(line)
        if m:
            code = int(m.group(1))
    return verdicts, code


def test_there_are_samples():
    assert len(FILES) >= 5


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_sample_verdicts_match_comments(cli, path):
    want, code = expectations(path)
    assert want or code is not None, f"{path.name} has no '# expect:' comments"
    r = cli(f"check {path} --json")
    if code is not None:
        assert r.code == code, r.err
    if want:
        got = {(x["exercise"], x["part"]): x["status"] for x in r.json["value"]}
        assert got == want, {k: (got.get(k), want.get(k)) for k in set(got) | set(want) if got.get(k) != want.get(k)}
