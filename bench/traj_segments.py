"""Chapter 5 multi-segment trajectories (issue 12): a long spline through via points, the 4-3-4
system, and the two-segment minimum-degree search (81 exact systems) of example 5.5."""

from __future__ import annotations

import time


def _best(f, runs=3):
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        out.append(time.perf_counter() - t0)
    return min(out)


def bench() -> None:
    from robocalc.core import piecewise as P
    from robocalc.core import via_points as V

    ts = list(range(201))
    qs = [((7 * i) % 13) - 6 for i in ts]
    print("[traj_segments] multi-segment trajectories (issue 12)")
    print(f"  spline through 201 points, exact      {_best(lambda: V.via_cubics(ts, qs, rule='spline', exact=True)) * 1e3:8.1f} ms")
    print(f"  4-3-4 with known vias (14×14, exact)  "
          f"{_best(lambda: P.solve(P.scheme_via('4-3-4', [1, 2, 1], [0, 0, 0], [3, 7], [10, 0, 0]))) * 1e3:8.1f} ms")
    print(f"  min-degree search, example 5.5        "
          f"{_best(lambda: P.min_degree_splits(P.example_5_5_conditions(0, 1), [1, 1])) * 1e3:8.1f} ms")
