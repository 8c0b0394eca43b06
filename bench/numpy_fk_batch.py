"""The floor for ``robocalc fk puma560 --batch FILE``: a plain numpy script doing the same work.

Read the CSV (a header line, then q1 … q6 in degrees) with ``np.loadtxt``, build the standard
D-H A_i (2.189) of the Puma 560 for all rows at once, multiply them (2.195), and write the same
CSV as robocalc (``q1 … q6, nx … pz``, every number as Python's shortest repr) with
``csv.writer``. No validation, no expressions, no error messages: what a user would write for a
one-off. The D-H table is robocalc's ``puma560`` (robocalc/data/robots/puma560.toml), typed in.

    python bench/numpy_fk_batch.py FILE > OUT
"""

import csv
import math
import sys

import numpy as np

# θ offset, d, a, α (degrees) of the Puma 560, as robocalc/data/robots/puma560.toml
TABLE = [(0.0, 0.67183, 0.0, 90.0), (0.0, 0.0, 0.4318, 0.0), (0.0, 0.15005, 0.0203, -90.0),
         (0.0, 0.4318, 0.0, 90.0), (0.0, 0.0, 0.0, -90.0), (0.0, 0.0, 0.0, 0.0)]


def _cs(x: float) -> tuple[float, float]:
    c, s = math.cos(x), math.sin(x)
    return (0.0 if abs(c) < 1e-15 else c), (0.0 if abs(s) < 1e-15 else s)   # cos 90° = 0, not 6e-17


def fk(Q: np.ndarray) -> np.ndarray:
    """0T6 = A1·…·A6 for every row of Q (radians), shape (N, 4, 4)."""
    T = None
    for i, (off, d, a, al) in enumerate(TABLE):
        th = off + Q[:, i]
        ct, st = np.cos(th), np.sin(th)
        ca, sa = _cs(math.radians(al))
        A = np.zeros((len(Q), 4, 4))
        A[:, 0, 0], A[:, 0, 1], A[:, 0, 2], A[:, 0, 3] = ct, -st * ca, st * sa, a * ct
        A[:, 1, 0], A[:, 1, 1], A[:, 1, 2], A[:, 1, 3] = st, ct * ca, -ct * sa, a * st
        A[:, 2, 1], A[:, 2, 2], A[:, 2, 3] = sa, ca, d
        A[:, 3, 3] = 1.0
        T = A if T is None else T @ A
    return T


def main(path: str) -> None:
    Qdeg = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    T = fk(Qdeg * (math.pi / 180))
    out = np.concatenate([Qdeg, T[:, :3, :].transpose(0, 2, 1).reshape(len(Qdeg), 12)], axis=1) + 0.0
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow([f"q{i}" for i in range(1, 7)] + [c + ax for c in "noap" for ax in "xyz"])
    w.writerows(out.tolist())


if __name__ == "__main__":
    main(sys.argv[1])
