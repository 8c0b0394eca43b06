"""Chapter 5, one polynomial per joint (issue 12 item 7): sampling a quintic at 10⁶ points through
``Trajectory.evaluate`` against plain ``numpy.polyval`` (goal: within 2×), and the start-up of
``robocalc traj cubic`` (a numeric command: no sympy) against ``import numpy, typer, rich``."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

GOAL_SAMPLING = 2.0
GOAL_STARTUP = 1.3
LINES = [
    ("rpy I (the reference numeric command)", ["rpy", "[1 0 0; 0 1 0; 0 0 1]"]),
    ("traj cubic 0 90 --tf 3", ["traj", "cubic", "0", "90", "--tf", "3"]),
    ("traj cubic 0 90 --max-acc 100", ["traj", "cubic", "0", "90", "--max-acc", "100"]),
]


def _best(f, runs: int = 7) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)



def sampling_ratio(n: int = 1_000_000, runs: int = 7) -> tuple[float, float, float]:
    """(robocalc s, numpy s, ratio) for q(t) of example 5.5's quintic at n times."""
    from robocalc.core import joint_polynomials as J

    tr = J.quintic(0, 75, 3, a0=10, af=-10)
    t = np.linspace(0, 3, n)
    desc = tr.segments[0].coeffs[::-1].copy()
    ours = _best(lambda: tr.evaluate(t), runs)
    ref = _best(lambda: np.polyval(desc, t), runs)
    assert np.allclose(tr.evaluate(t[:1000]), np.polyval(desc, t[:1000]))
    return ours, ref, ours / ref


def bench(runs: int = 15, n: int = 1_000_000) -> None:
    ours, ref, ratio = sampling_ratio(n)
    print(f"trajectory: a quintic sampled at {n} points (best of 7)")
    print(f"  Trajectory.evaluate {ours * 1e3:7.1f} ms   numpy.polyval {ref * 1e3:7.1f} ms   ratio {ratio:.2f} "
          f"(goal <= {GOAL_SAMPLING}: {'met' if ratio <= GOAL_SAMPLING else 'NOT met'})")
    from startup_lines import report

    report("traj", LINES, runs, GOAL_STARTUP)


if __name__ == "__main__":
    bench()
