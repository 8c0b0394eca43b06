"""Chapter 4, route A: the full symbolic model (τ, M, V, G, Christoffel C) of planar arms from
their links (robocalc.core.energy + robocalc.core.lagrange), after the sympy import.

Goals (issue 11, "Speed"): planar 2R ≤ 1 s, planar 3R ≤ 5 s. Each measured in a fresh sympy
cache (sympy caches sub-results: a second run of the same model would be near free).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

GOALS = {2: 1.0, 3: 5.0}


def _model(n: int) -> float:
    from sympy.core.cache import clear_cache

    from robocalc import parsing
    from robocalc.core.energy import energies, read_links
    from robocalc.core.lagrange import lagrange
    from robocalc.parsing.shorthand import canonical

    links = "; ".join(f"R l=l{i} m=m{i} lc=lc{i} I=I{i}" for i in range(1, n + 1))
    clear_cache()
    t0 = time.perf_counter()
    K, P = energies(read_links(links, expr=lambda v: parsing.to_sympy(parsing.parse_expression(v, shorthand=True)),
                               angle=lambda v: parsing.parse_angle(v, exact=True), name=canonical))
    lagrange(K, P, [f"theta{i}" for i in range(1, n + 1)])
    return time.perf_counter() - t0


def bench() -> None:
    import sympy  # noqa: F401  (the import is not what is measured)

    print("[lagrange] full symbolic model τ, M, V, G, C of a planar arm (CoM lc_i, inertia I_i), sympy imported")
    for n, goal in GOALS.items():
        t = min(_model(n) for _ in range(3))
        verdict = "met" if t <= goal else "NOT met"
        print(f"  planar {n}R   {t:6.2f} s  (goal ≤ {goal:g} s: {verdict})")


if __name__ == "__main__":
    bench()
