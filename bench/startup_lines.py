"""The start-up figures of a chapter's numeric commands: each command as a fresh process against
``python -c 'import numpy, typer, rich'`` (the issues' start-up ratio), best of ``runs``."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time


def time_command(argv: list[str], runs: int) -> tuple[float, float]:
    """(best, median) wall time of ``argv`` over ``runs`` runs."""
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=dict(os.environ))
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def report(title: str, lines: list[tuple[str, list[str]]], runs: int, goal: float) -> None:
    """Print each command's time and its ratio to the baseline, with the goal met or not."""
    py = sys.executable
    base, base_med = time_command([py, "-c", "import numpy, typer, rich"], runs)
    print(f"{title} start-up (best of {runs}; median in brackets)")
    print(f"  python -c 'import numpy, typer, rich'      {base * 1e3:7.1f} ms  [{base_med * 1e3:.1f}]")
    for label, argv in lines:
        t, med = time_command([py, "-m", "robocalc", *argv], runs)
        ratio = t / base
        print(f"  robocalc {label:<36} {t * 1e3:7.1f} ms  [{med * 1e3:.1f}]  ratio {ratio:.2f} "
              f"(goal <= {goal}: {'met' if ratio <= goal else 'NOT met'})")
