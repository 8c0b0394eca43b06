"""Every `robocalc ...` command shown in the README and the docs runs as written."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ["README.md", "docs/errata.md", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs/commands").glob("*.md"))]

# commands whose documented purpose is a non-zero exit (a result, not a failure)
EXPECTED = {
    "check": (0, 1),   # a sample with wrong answers exits 1
    "grade": (0, 1),
}


def _commands(doc: str) -> list[str]:
    text = (ROOT / doc).read_text(encoding="utf-8")
    found = re.findall(r"`(robocalc [^`]*)`", text)
    for block in re.findall(r"^```[a-z]*\n(.*?)^```", text, re.M | re.S):
        found += re.findall(r"^(?:\$ )?((?:printf [^|]*\| )?robocalc .*)$", block, re.M)
    out = []
    for c in found:
        c = c.strip()
        if len(c.split()) < 3 and c != "robocalc robots":
            continue  # a name in prose (`robocalc check`), not an example
        if "..." in c or "…" in c or re.search(r"\b[A-Z]{2,}\b(?![\w'])", c.split("--")[0].replace("L2", "")):
            continue  # a synopsis (robocalc fk ROBOT q1,...), not an example
        if c not in out:
            out.append(c)
    return out   # in document order: a later example may read what an earlier one wrote


CASES = [(doc, c) for doc in DOCS for c in _commands(doc)]


def _run_pipeline(cli, line: str, tmp_path):
    """Run `printf ... | robocalc A | robocalc B && robocalc C` in-process."""
    code = 0
    for seg in line.split(" && "):
        stdin = ""
        stages = [s.strip() for s in seg.split(" | ")]
        if stages[0].startswith("printf "):
            fmt = shlex.split(stages.pop(0))[1]
            stdin = fmt.encode().decode("unicode_escape")
        for stage in stages:
            assert stage.startswith("robocalc "), stage
            r = cli(stage[len("robocalc "):].replace("/tmp/", f"{tmp_path}/"), stdin=stdin)
            stdin = r.out
            code = r.code
            if code not in EXPECTED.get(stage.split()[1], (0,)):
                return r
    return r


@pytest.fixture(scope="module")
def shared_tmp(tmp_path_factory):
    return tmp_path_factory.mktemp("docs")


@pytest.mark.parametrize("doc,line", CASES, ids=[f"{d}:{c[9:40]}" for d, c in CASES])
def test_documented_command_runs(cli, shared_tmp, doc, line):
    r = _run_pipeline(cli, line, shared_tmp)
    name = line.split(" && ")[-1].split(" | ")[-1].split()[1]
    allowed = EXPECTED.get(name, (0,))
    if doc == "docs/errata.md":
        # an erratum may show the book's data failing: a left-handed frame (exit 3), a
        # non-rotation (3), lengths that cannot reach the printed point (4)
        allowed = (*allowed, 3, 4)
    assert r.code in allowed, (line, r.err)
    assert "Traceback" not in r.err


def test_readme_lists_every_command():
    from robocalc.cli import COMMAND_INDEX

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = [c for c in COMMAND_INDEX if f"`{c}" not in text]
    assert not missing, missing
