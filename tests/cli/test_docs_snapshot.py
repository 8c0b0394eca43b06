"""The output (text and JSON) of every documented example is what it was when recorded (tests/data/docs_json.json).

The snapshot guards refactors: a command's output may change only on purpose, and then the
snapshot is re-recorded with ``ROBOCALC_RECORD=1 make test`` and the diff reviewed.
Numbers are stored rounded and compared with a tolerance (another CPU differs in the last bits).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from reference import same_output
from test_docs import CASES, _run_pipeline

SNAPSHOT = Path(__file__).resolve().parents[1] / "data" / "docs_json.json"
RECORD = bool(os.environ.get("ROBOCALC_RECORD"))


def _as_json(line: str) -> str:
    """The example with --json on its last stage (commands that only write files keep their text)."""
    *head, last = line.split(" | ")
    if "--json" not in last and " --out " not in last and " -o " not in last:
        last += " --json"
    return " | ".join([*head, last])


def _round(x):
    if isinstance(x, float):
        return float(f"{x:.9g}")
    if isinstance(x, list):
        return [_round(v) for v in x]
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    return x


def _capture(cli, line: str, tmp) -> dict:
    """The example's text as a person sees it, and its JSON."""
    text = _run_pipeline(cli, line, tmp)
    r = _run_pipeline(cli, _as_json(line), tmp)
    out = r.out.replace(str(tmp), "<tmp>")
    try:
        value = _round(json.loads(out))
    except ValueError:
        value = out
    return {"code": r.code, "out": value, "text": text.out.replace(str(tmp), "<tmp>")}


def _differences(a, b, path="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        diffs = [f"{path}.{k}: missing" for k in set(a) ^ set(b)]
        for k in set(a) & set(b):
            diffs += _differences(a[k], b[k], f"{path}.{k}")
        return diffs
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} vs {len(b)} items"]
        return [d for i, (u, v) in enumerate(zip(a, b)) for d in _differences(u, v, f"{path}[{i}]")]
    if isinstance(a, str) and isinstance(b, str):
        # runs of white space are one: a table centred around a temporary path shifts with its length
        a, b = " ".join(a.split()), " ".join(b.split())
        return [] if same_output(a, b) else [f"{path}: {a[:200]!r} vs {b[:200]!r}"]
    if isinstance(a, float) or isinstance(b, float):
        ok = (isinstance(a, (int, float)) and isinstance(b, (int, float))
              and math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-6))
        return [] if ok else [f"{path}: {a!r} vs {b!r}"]
    return [] if a == b else [f"{path}: {a!r} vs {b!r}"]


@pytest.fixture(scope="module")
def snapshot():
    data = json.loads(SNAPSHOT.read_text(encoding="utf-8")) if SNAPSHOT.exists() else {}
    yield data
    if RECORD:
        SNAPSHOT.write_text(json.dumps(data, ensure_ascii=False, indent=1, sort_keys=True) + "\n",
                            encoding="utf-8")


@pytest.fixture(scope="module")
def shared_tmp():
    # a path of fixed length (pytest's numbered directories grow), so tables shown around it keep
    # their layout
    import shutil
    import tempfile

    d = Path(tempfile.mkdtemp(prefix="rcdocs"))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.mark.parametrize("doc,line", CASES, ids=[f"{d}:{c[9:40]}" for d, c in CASES])
def test_documented_json_is_unchanged(cli, snapshot, shared_tmp, doc, line):
    got = _capture(cli, line, shared_tmp)
    key = f"{doc}: {line}"
    if RECORD:
        snapshot[key] = got
        return
    assert key in snapshot, f"new example, record it: ROBOCALC_RECORD=1 pytest {__file__}"
    diffs = _differences(snapshot[key], got)
    assert not diffs, "; ".join(sorted(diffs)[:5])


def test_every_snapshot_entry_is_still_documented(snapshot):
    documented = {f"{d}: {c}" for d, c in CASES}
    stale = sorted(set(snapshot) - documented)
    assert RECORD or not stale, stale
