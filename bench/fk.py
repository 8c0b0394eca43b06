"""Forward kinematics: 10,000 Puma 560 configurations, robocalc's vectorised ``Robot.fk``
against a plain numpy product of the same A_i (2.189), and the symbolic ⁰T6 of the Stanford arm
(2.204) with the book-style simplification.

Anchors (anchors-libs.md §3, same machine): plain vectorised numpy 8.3 ms for 10,000 Puma
FKs, RTB's C++ batch 7.5 ms; sympy ``trigsimp`` of a symbolic Puma ⁰T6 3.07 s.
Goal: symbolic Stanford ⁰T6, simplified, under 2 s.
"""

from __future__ import annotations

import math
import sys
import time
import timeit
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

N = 10_000
SYMBOLIC_GOAL_S = 2.0


def _best(fn, runs: int = 7) -> float:
    """Best of ``runs`` single calls (timeit's own repeat)."""
    return min(timeit.repeat(fn, number=1, repeat=runs))


def _plain_numpy_fk(table: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Reference: fill the standard D-H A_i for all configurations, then batched ``@``."""
    T = None
    for i in range(table.shape[0]):
        th = table[i, 0] + Q[:, i]
        d, a, al = table[i, 1:]
        ct, st = np.cos(th), np.sin(th)
        ca, sa = math.cos(al), math.sin(al)
        A = np.zeros((Q.shape[0], 4, 4))
        A[:, 0, 0], A[:, 0, 1], A[:, 0, 2], A[:, 0, 3] = ct, -st * ca, st * sa, a * ct
        A[:, 1, 0], A[:, 1, 1], A[:, 1, 2], A[:, 1, 3] = st, ct * ca, -ct * sa, a * st
        A[:, 2, 1], A[:, 2, 2], A[:, 2, 3] = sa, ca, d
        A[:, 3, 3] = 1.0
        T = A if T is None else T @ A
    return T


def bench(n: int = N) -> dict[str, float]:
    from robocalc.robots import load_robot

    puma = load_robot("puma560")
    rng = np.random.default_rng(0)
    Q = rng.uniform(-math.pi, math.pi, size=(n, puma.n))
    table = puma.numeric_table()

    ours = puma.fk(Q)
    ref = _plain_numpy_fk(table, Q)
    err = float(np.max(np.abs(ours - ref)))
    t_ours = _best(lambda: puma.fk(Q))
    t_ref = _best(lambda: _plain_numpy_fk(table, Q))
    t_loop = _best(lambda: [puma.fk(q) for q in Q[:1000]], runs=3) * (n / 1000)

    print(f"forward kinematics, Puma 560 (standard D-H), {n:,} configurations (best of 7)")
    print(f"  robocalc Robot.fk(Q), vectorised      {t_ours * 1e3:8.2f} ms")
    print(f"  floor: plain numpy A_i + batched @    {t_ref * 1e3:8.2f} ms   (max |difference| {err:.1e})")
    print(f"  Robot.fk(q) in a Python loop          {t_loop * 1e3:8.1f} ms   (extrapolated from 1,000)")
    print(f"  ratio robocalc / plain numpy          {t_ours / t_ref:8.2f}")

    # symbolic: a fresh import of sympy is part of what the user waits for, so time it apart
    t0 = time.perf_counter()
    import sympy  # noqa: F401

    t_import = time.perf_counter() - t0
    from robocalc.core import symbolic

    stanford = load_robot("stanford")

    def sym():
        T = symbolic.symbolic_fk(stanford)
        return symbolic.book_matrix(T, stanford)

    t_first = _best(sym, runs=1)
    t_sym = _best(sym, runs=5)
    rows = sym()
    print("symbolic ⁰T6 of the Stanford arm, simplified, in the book's notation")
    print(f"  import sympy                          {t_import * 1e3:8.1f} ms")
    print(f"  build + simplify + print (first run)  {t_first * 1e3:8.1f} ms")
    print(f"  build + simplify + print (best of 5)  {t_sym * 1e3:8.1f} ms   "
          f"(goal < {SYMBOLIC_GOAL_S:.0f} s: {'met' if t_first < SYMBOLIC_GOAL_S else 'NOT met'})")
    print(f"  n_x = {rows[0][0]}")
    return {"fk_ms": t_ours * 1e3, "numpy_ms": t_ref * 1e3, "loop_ms": t_loop * 1e3,
            "symbolic_ms": t_first * 1e3}


if __name__ == "__main__":
    bench()
