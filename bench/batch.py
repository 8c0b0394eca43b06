"""End-to-end ``--batch``: the command a user runs, as a process, against a plain script that does
the same read → compute → write with byte-identical output (issue 9 item 1).

* ``robocalc fk puma560 --batch FILE`` (10⁵ configurations, 4 decimals) against
  bench/numpy_fk_batch.py: ``np.loadtxt``, the numpy D-H product, ``csv.writer``.
  Goal: ≤ 1.2× end to end (start-up, reading and writing included).
* peak memory of the command at 10⁴ and 10⁵ rows (flat: the rows are read and written in chunks);
  ``BENCH_MILLION=1`` adds 10⁶ rows (a 52 MB file; about 20 s more).
* ``robocalc ik puma560 --batch FILE`` (the poses fk wrote) against bench/plain_ik_batch.py:
  the same solver called pose by pose from a plain script; the difference is the command's cost.

robocalc and its floor run best of RUNS, alternating, because other processes share the cores.
"""

from __future__ import annotations

import filecmp
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

N_FK = 100_000
N_SMALL = 10_000
N_IK = 1_000
RUNS = 3
GOAL = 1.2


def _configs(n: int, seed: int = 0) -> np.ndarray:
    """Puma 560 configurations inside its joint limits, degrees to 4 decimals."""
    lim = np.array([160, 110, 135, 266, 100, 266])
    return np.round(np.random.default_rng(seed).uniform(-1, 1, (n, 6)) * lim, 4)


def write_configs(path: Path, n: int) -> None:
    with path.open("w") as fh:
        fh.write("q1,q2,q3,q4,q5,q6\n")
        np.savetxt(fh, _configs(n), fmt="%.4f", delimiter=",")


def run(argv: list[str], out: Path) -> float:
    """Wall time (s) of one process writing its stdout to ``out``."""
    with out.open("wb") as fh:
        t0 = time.perf_counter()
        r = subprocess.run(argv, stdout=fh, stderr=subprocess.PIPE, env=_env())
        dt = time.perf_counter() - t0
    if r.returncode:
        raise RuntimeError(f"{' '.join(argv[:4])} ... exit {r.returncode}: {r.stderr.decode()[:300]}")
    return dt


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}


# A child's ru_maxrss counts the pages of the process it was forked from (this one holds numpy,
# robocalc, sympy): a small interpreter forks the measured process and reports its peak instead.
_PEAK = """import os, sys
fd = os.open(sys.argv[1], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
pid = os.fork()
if pid == 0:
    os.dup2(fd, 1)
    os.execv(sys.argv[2], sys.argv[2:])
_, status, usage = os.wait4(pid, 0)
print(usage.ru_maxrss)
sys.exit(os.waitstatus_to_exitcode(status))
"""


def peak_rss(argv: list[str], out: Path) -> float:
    """Peak resident memory (MB) of one process writing its stdout to ``out``."""
    r = subprocess.run([sys.executable, "-S", "-c", _PEAK, str(out), *argv], capture_output=True, text=True,
                       env=_env())
    if r.returncode:
        raise RuntimeError(f"{' '.join(argv[:4])} ... exit {r.returncode}: {r.stderr[:300]}")
    return int(r.stdout.split()[-1]) / 1024


def race(a: list[str], b: list[str], tmp: Path, runs: int = RUNS) -> tuple[float, float]:
    """Best-of-``runs`` times of ``a`` and ``b``, alternating; their outputs must be byte-identical."""
    ta, tb = [], []
    for _ in range(runs):
        ta.append(run(a, tmp / "a.out"))
        tb.append(run(b, tmp / "b.out"))
    if not filecmp.cmp(tmp / "a.out", tmp / "b.out", shallow=False):
        raise AssertionError(f"outputs differ: {' '.join(a[:5])} vs {' '.join(b[:3])}")
    return min(ta), min(tb)


def bench() -> dict[str, float]:
    py = sys.executable
    rc = [py, "-m", "robocalc"]
    out: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        big, small = tmp / "q.csv", tmp / "q-small.csv"
        write_configs(big, N_FK)
        write_configs(small, N_SMALL)
        fk_big = rc + ["fk", "puma560", "--batch", str(big)]
        numpy_big = [py, str(HERE / "numpy_fk_batch.py"), str(big)]
        t_rc, t_np = race(fk_big, numpy_big, tmp)
        m_rc, m_np = peak_rss(fk_big, tmp / "m.out"), peak_rss(numpy_big, tmp / "m.out")
        m_small = peak_rss(rc + ["fk", "puma560", "--batch", str(small)], tmp / "m.out")
        ratio = t_rc / t_np
        print(f"[batch] fk --batch end to end, Puma 560, {N_FK:,} configurations at 4 decimals "
              f"(processes, best of {RUNS}, byte-identical output)")
        print(f"  robocalc fk puma560 --batch FILE        {t_rc:7.2f} s   peak RSS {m_rc:6.1f} MB")
        print(f"  plain numpy script                      {t_np:7.2f} s   peak RSS {m_np:6.1f} MB   "
              "(bench/numpy_fk_batch.py: np.loadtxt, numpy D-H, csv.writer; no checks, no expressions)")
        print(f"  ratio {ratio:.2f}  (goal <= {GOAL}: {'met' if ratio <= GOAL else 'NOT met'})")
        print(f"  memory: peak RSS {m_small:.1f} MB at {N_SMALL:,} rows, {m_rc:.1f} MB at "
              f"{N_FK:,} (chunks of 10,000 rows: flat in the rows)")
        out.update({"fk_batch_s": t_rc, "numpy_script_s": t_np, "fk_batch_ratio": ratio,
                    "rss_small_mb": m_small, "rss_big_mb": m_rc})
        if os.environ.get("BENCH_MILLION"):
            million = tmp / "q-million.csv"
            write_configs(million, 1_000_000)
            m = peak_rss(rc + ["fk", "puma560", "--batch", str(million)], tmp / "m.out")
            print(f"  memory: peak RSS {m:.1f} MB at 1,000,000 rows ({million.stat().st_size / 1e6:.0f} MB of CSV)")
            out["rss_million_mb"] = m

        poses = tmp / "poses.csv"
        with big.open() as fh:
            (tmp / "q-ik.csv").write_text("".join(next(fh) for _ in range(N_IK + 1)))
        run(rc + ["fk", "puma560", "--batch", str(tmp / "q-ik.csv")], poses)
        t_ik, t_plain = race(rc + ["ik", "puma560", "--batch", str(poses)],
                                   [py, str(HERE / "plain_ik_batch.py"), str(poses)], tmp)
        ratio_ik = t_ik / t_plain
        print(f"  ik --batch end to end, Puma 560, {N_IK:,} poses (all 8 branches each)")
        print(f"  robocalc ik puma560 --batch FILE        {t_ik:7.2f} s   = {t_ik / N_IK * 1e3:.2f} ms/pose")
        print(f"  the same solver from a plain script     {t_plain:7.2f} s   "
              "(bench/plain_ik_batch.py: np.loadtxt, solve_ik_report per pose, json.dumps)")
        print(f"  ratio {ratio_ik:.2f}  (the command's own cost: start-up, reading, writing)")
        out.update({"ik_batch_s": t_ik, "ik_plain_s": t_plain, "ik_batch_ratio": ratio_ik})
    return out


if __name__ == "__main__":
    bench()
