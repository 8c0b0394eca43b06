"""Start-up of robocalc beside `python -c "import numpy, typer, rich"` (issue 9 item 3): a
calculator command (goal <= 1.3x), `check FILE` and `--help` (goal <= 1.5x each).

The four command lines run in turn, round after round, so that a load that comes and goes on a
shared machine meets each of them alike; the best wall and CPU time of each are compared with
the baseline's of the same rounds. Output to /dev/null, as a file: `check` prints its table
without rich there (robocalc/cli/text_table.py), as when its output goes to a file or a pipe.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RPY_MATRIX = "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"
SAMPLE = str(ROOT / "tests" / "data" / "check-chapter2.toml")

#: (label, robocalc arguments, goal as a ratio to the baseline)
CASES = [("robocalc rpy MATRIX", ["rpy", RPY_MATRIX], 1.3),
         ("robocalc check FILE (ch. 1–2)", ["check", SAMPLE], 1.5),
         ("robocalc --help", ["--help"], 1.5)]


def _run(argv: list[str], env: dict) -> tuple[float, float]:
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime


def measure(runs: int = 15, py: str = sys.executable) -> dict[str, tuple[float, float]]:
    """{label: (best wall, best CPU)} of the baseline and of each case, in interleaved rounds."""
    env = dict(os.environ)
    # measured as an installed robocalc starts, with its bytecode cached: without .pyc files
    # (PYTHONDONTWRITEBYTECODE in a fresh checkout) every run would compile robocalc's modules
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    lines = [("baseline", [py, "-c", "import numpy, typer, rich"])]
    lines += [(label, [py, "-m", "robocalc", *argv]) for label, argv, _ in CASES]
    for _, argv in lines:                       # warm the caches, write the .pyc files
        _run(argv, env)
    best = {label: (float("inf"), float("inf")) for label, _ in lines}
    for _ in range(runs):
        for label, argv in lines:
            wall, cpu = _run(argv, env)
            best[label] = (min(best[label][0], wall), min(best[label][1], cpu))
    return best


def bench(runs: int = 15) -> None:
    best = measure(runs)
    base_wall, base_cpu = best["baseline"]
    print(f"start-up (best of {runs} interleaved rounds; wall and CPU time, ratio to the baseline)")
    print(f"  {'python -c import numpy, typer, rich':<38} {base_wall * 1e3:7.1f} ms  cpu {base_cpu * 1e3:7.1f} ms")
    for label, _, goal in CASES:
        wall, cpu = best[label]
        r_wall, r_cpu = wall / base_wall, cpu / base_cpu
        verdict = "met" if max(r_wall, r_cpu) <= goal else "NOT met"
        print(f"  {label:<38} {wall * 1e3:7.1f} ms  cpu {cpu * 1e3:7.1f} ms  ratio {r_wall:.2f} (cpu {r_cpu:.2f})"
              f"  goal <= {goal:.2f}: {verdict}")


if __name__ == "__main__":
    bench(int(sys.argv[1]) if len(sys.argv) > 1 else 15)
