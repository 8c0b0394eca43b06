"""Checker throughput: 200 generated submissions × the whole bank, graded on all cores.

Goal (issue 4): < 10 s on 2 cores, for ``robocalc grade DIR`` run as a process (issue 9 item 4:
the time a user waits, start-up and writing included; the key is not computed before the clock).
Each submission answers every auto-gradable part; about a third of the answers are wrong (another
part's key of the same kind), so the feedback rules — the slow path — run too.
"""

from __future__ import annotations

import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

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
    """``robocalc grade DIR --out FILE`` as a process, as a user runs it: start-up, the key, the
    workers, grading and writing the gradebook are all in the time (issue 9 item 4)."""
    jobs = jobs or os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "class"
        folder.mkdir()
        parts = make_submissions(folder, n)
        out = Path(tmp) / "gradebook.csv"
        env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
        argv = [sys.executable, "-m", "robocalc", "grade", str(folder), "--out", str(out), "--jobs", str(jobs)]
        t0 = time.perf_counter()
        r = subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        dt = time.perf_counter() - t0
        if r.returncode not in (0, 1):          # 1: some answers are not correct, as intended
            raise RuntimeError(f"robocalc grade exit {r.returncode}: {r.stderr.strip()[:300]}")
        rows = max(len(out.read_text(encoding="utf-8").splitlines()) - 1, 0)
    print(f"checker: robocalc grade DIR --out FILE --jobs {jobs} as a process, {rows} submissions x "
          f"{parts // max(n, 1)} parts: {dt:.2f} s, {rows / dt:.1f} submissions/s "
          f"(goal < 10 s on 2 cores: {'met' if dt < 10 else 'NOT met'})")
    print("  includes start-up, the key (computed by robocalc as it grades), the workers and writing "
          "the gradebook; the answer files are written before the clock starts")
    return dt


if __name__ == "__main__":
    bench()
