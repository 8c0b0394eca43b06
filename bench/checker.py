"""Checker throughput: 200 generated submissions × the whole bank, graded on all cores.

Goal (issue 4): < 10 s on 2 cores. Each submission answers every auto-gradable part; about a
third of the answers are wrong (another part's key of the same kind), so the feedback rules —
the slow path — run too.
"""

from __future__ import annotations

import os
import random
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

N_SUBMISSIONS = 200


def make_submissions(folder: Path, n: int = N_SUBMISSIONS, seed: int = 4) -> int:
    from robocalc.checker.answers import dump_answer_file
    from robocalc.checker.bank import load_bank
    from robocalc.checker.kinds import key_to_raw

    bank = load_bank()
    key: dict[str, dict] = {}
    by_kind: dict[str, list] = {}
    for eid in bank:
        ex = bank[eid]
        if not ex.auto_gradable:
            continue
        try:
            values = bank.key(eid)
        except Exception:  # a broken bank entry is graded "undecided"; leave it out here
            continue
        key[eid] = {}
        for p in ex.parts:
            raw = key_to_raw(p.kind, values[p.id], p)
            key[eid][p.id] = raw
            by_kind.setdefault((p.kind, p.options.get("element")), []).append(raw)
    rng = random.Random(seed)
    parts = 0
    for i in range(n):
        answers = {}
        for eid, ps in key.items():
            answers[eid] = {}
            for pid, raw in ps.items():
                p = bank[eid].part(pid)
                pool = by_kind[(p.kind, p.options.get("element"))]
                answers[eid][pid] = rng.choice(pool) if rng.random() < 0.33 else raw
                parts += 1
        (folder / f"s{i:03d}.toml").write_text(dump_answer_file(answers, {"id": f"s{i:03d}"}), encoding="utf-8")
    return parts


def bench(n: int = N_SUBMISSIONS, jobs: int | None = None) -> float:
    from robocalc.checker.gradebook import collect, grade_files

    jobs = jobs or os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        parts = make_submissions(folder, n)
        files = collect([str(folder)])
        t0 = time.perf_counter()
        results = grade_files(files, jobs=jobs)
        dt = time.perf_counter() - t0
    graded = sum(len(r["parts"]) for r in results)
    print(f"checker: {len(results)} submissions × {parts // max(n, 1)} parts on {jobs} process(es): "
          f"{dt:.2f} s, {len(results) / dt:.1f} submissions/s, {graded / dt:.0f} parts/s "
          f"(goal < 10 s on 2 cores: {'met' if dt < 10 else 'NOT met'})")
    return dt


if __name__ == "__main__":
    bench()
