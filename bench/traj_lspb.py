"""LSPB (§5.5.5, issue 12): ``robocalc traj lspb`` stays a numeric command (no sympy; start-up against
``robocalc rpy``), and a trajectory through via points (Craig §7.3) evaluates a million samples fast."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def _best(argv, runs):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t0)
    return min(times)


def bench(runs: int = 7, n: int = 1_000_000) -> None:
    import numpy as np

    from robocalc.core.lspb import lspb_via

    py = sys.executable
    ref = _best([py, "-m", "robocalc", "rpy", "[1 0 0; 0 1 0; 0 0 1]"], runs)
    one = _best([py, "-m", "robocalc", "traj", "lspb", "10", "60", "--tf", "6", "--omega", "10"], runs)
    print(f"traj lspb start-up (best of {runs})")
    print(f"  robocalc rpy I                         {ref * 1e3:7.1f} ms")
    print(f"  robocalc traj lspb 10 60 --tf 6 --omega 10  {one * 1e3:7.1f} ms  (ratio {one / ref:.2f})")
    tr = lspb_via([10, 35, 25, 60, 0], [2, 2, 2, 3], 80)
    t = np.linspace(tr.t0, tr.t1, n)
    t0 = time.perf_counter()
    for k in range(3):
        tr.evaluate(t, k)
    dt = time.perf_counter() - t0
    print(f"  q, q̇, q̈ of a {len(tr.segments)}-segment via LSPB at {n:,} times: {dt * 1e3:.1f} ms")
