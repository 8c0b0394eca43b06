"""`make bench`: start-up time and the throughput goals of the issues, printed side by side.

Each part is a module of this folder with a ``bench()`` function; a part that cannot run
(e.g. an optional peer library missing) says why and the others go on.
"""

from __future__ import annotations

import importlib
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

RPY_MATRIX = "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"


def _time_command(argv: list[str], runs: int) -> float:
    """Best-of-``runs`` wall time of a fresh interpreter running ``argv`` (seconds)."""
    times = []
    env = dict(os.environ)
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=env)
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def startup(runs: int = 15) -> None:
    py = sys.executable
    # numpy, typer and rich were byte-compiled by pip at install; the editable robocalc was not,
    # and PYTHONDONTWRITEBYTECODE may be set: compile it too, so both sides start alike
    import compileall

    compileall.compile_dir(str(HERE.parent / "robocalc"), quiet=1)
    base_min, base_med = _time_command([py, "-c", "import numpy, typer, rich"], runs)
    cmd = [py, "-m", "robocalc", "rpy", RPY_MATRIX]
    cli_min, cli_med = _time_command(cmd, runs)
    ratio = cli_min / base_min
    print("start-up (best of %d runs; median in brackets)" % runs)
    print(f"  python -c 'import numpy, typer, rich'   {base_min * 1e3:7.1f} ms  [{base_med * 1e3:.1f}]")
    print(f"  robocalc rpy MATRIX                      {cli_min * 1e3:7.1f} ms  [{cli_med * 1e3:.1f}]")
    print(f"  ratio {ratio:.2f}  (goal <= 1.30: {'met' if ratio <= 1.3 else 'NOT met'})")
    probe = subprocess.run(
        [py, "-c", "import sys, runpy; sys.argv=['robocalc','rpy',%r]\n"
                   "from robocalc.cli import main; main(sys.argv[1:]); "
                   "print('sympy imported' if 'sympy' in sys.modules else 'sympy not imported', file=sys.stderr)"
         % RPY_MATRIX], capture_output=True, text=True)
    print("  " + (probe.stderr.strip().splitlines() or ["?"])[-1])


PARTS = ["rotations", "fk", "batch", "ik", "checker"]


def main() -> int:
    print("robocalc benchmarks\n")
    startup()
    for name in PARTS:
        print()
        try:
            mod = importlib.import_module(name)
        except ImportError as e:
            print(f"[{name}] skipped: {e}")
            continue
        try:
            mod.bench()
        except Exception as e:  # one failing part must not hide the others
            print(f"[{name}] failed: {type(e).__name__}: {e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
