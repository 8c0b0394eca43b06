"""Plots (issue 12 item "a plot command's start-up is printed separately"): the start-up of a
command that draws (matplotlib imported for ``--plot FILE``; the braille renderer for ``--plot -``)
beside the same numeric command, as time to the first byte of output and total wall time of a fresh
process; and the workspace sampling throughput (tips of Puma 560 configurations per second)."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def _first_byte_and_total(argv: list[str], runs: int) -> tuple[float, float]:
    """Best-of-``runs`` (time to the first byte on stdout, total wall time) of a fresh process."""
    first, total = [], []
    for _ in range(runs):
        t0 = time.perf_counter()
        p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=dict(os.environ))
        p.stdout.read(1)
        t1 = time.perf_counter()
        p.stdout.read()
        p.wait()
        t2 = time.perf_counter()
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(argv[2:])} exited {p.returncode}")
        first.append(t1 - t0)
        total.append(t2 - t0)
    return min(first), min(total)


def bench(runs: int = 7) -> None:
    py = [sys.executable, "-m", "robocalc"]
    with tempfile.TemporaryDirectory() as tmp:
        png = str(Path(tmp) / "p.png")
        lines = [
            ("traj linear 15 45 --tf 10 (numeric)", ["traj", "linear", "15", "45", "--tf", "10"]),
            ("traj linear ... --plot -  (terminal)", ["traj", "linear", "15", "45", "--tf", "10", "--plot", "-"]),
            ("traj linear ... --plot p.png", ["traj", "linear", "15", "45", "--tf", "10", "--plot", png]),
            ("workspace puma560 (numeric, 10k)", ["workspace", "puma560"]),
            ("workspace puma560 --plot p.png", ["workspace", "puma560", "--plot", png]),
        ]
        print(f"plot commands' start-up (best of {runs}: first byte / total, fresh process)")
        base = None
        for label, argv in lines:
            try:
                fb, tot = _first_byte_and_total(py + argv, runs)
            except Exception as e:          # e.g. the plot extra missing
                print(f"  {label:<40} skipped: {e}")
                continue
            base = base or tot
            print(f"  {label:<40} {fb * 1e3:7.1f} ms / {tot * 1e3:7.1f} ms  (×{tot / base:.2f} of the first)")
    from robocalc.core import workspace as W
    from robocalc.robots import load_robot

    r = load_robot("puma560")
    ranges = W.joint_ranges(r)
    for n in (100_000, 1_000_000):
        q = W.sample_configurations(ranges, n, seed=1)
        t0 = time.perf_counter()
        W.tips(r, q)
        dt = time.perf_counter() - t0
        print(f"  workspace tips, Puma 560, {n:>9,} configurations: {dt * 1e3:7.1f} ms "
              f"({n / dt / 1e6:.2f} M/s)")
    t0 = time.perf_counter()
    ws = W.workspace(r, samples=200_000, seed=1)
    ws.figures()
    dt = time.perf_counter() - t0
    print(f"  workspace(puma560, 200,000 samples) with its figures: {dt * 1e3:.1f} ms")


if __name__ == "__main__":
    bench()
