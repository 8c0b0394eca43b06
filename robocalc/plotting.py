"""Plots (``--plot FILE``): matplotlib from the optional ``plot`` extra, imported only here.

Every function takes plain arrays or core results, writes FILE (.png or .svg, by its suffix) and
returns the path written; ``"-"`` draws in the terminal instead. Without matplotlib a one-line
error says how to install it (exit 2).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from robocalc.errors import InputError

INSTALL_HINT = "plotting needs matplotlib: pip install 'robocalc[plot]'"
SUFFIXES = {".png", ".svg"}


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise InputError(INSTALL_HINT) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _target(path: str) -> Path:
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise InputError(f"--plot writes .png or .svg, not {p.suffix or 'a file without a suffix'!r}")
    return p


def plot_joint_trajectories(path: str, trajs: Sequence[Any], names: Sequence[str], limits: dict | None = None,
                            title: Any = "", n: int = 400) -> str:
    """q, q̇, q̈ of each joint against t, three stacked axes; segment boundaries dashed."""
    target = _target(path)
    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    for name, tr in zip(names, trajs):
        t = np.linspace(tr.t0, tr.t1, n)
        for order, ax in enumerate(axes):
            ax.plot(t, tr.evaluate(t, order), label=name)
        for knot in tr.knots[1:-1]:
            for ax in axes:
                ax.axvline(knot, color="0.6", linestyle="--", linewidth=0.8)
    for ax, lab in zip(axes, ("q", "q̇", "q̈")):
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t")
    if len(trajs) > 1:
        axes[0].legend()
    fig.tight_layout()
    fig.savefig(target)
    plt.close(fig)
    return str(target)


def plot_cartesian_path(path: str, planned: Any, reached: Any, title: Any = "") -> str:
    """The tip's Cartesian path (FK of the joint values, markers) against the planned line or arc
    (dashed), in the plane for (N, 2) points, in 3-D for (N, 3) (§5.6, example 5.7)."""
    target = _target(path)
    plt = _pyplot()
    P = np.asarray(planned, dtype=float)
    Q = np.asarray(reached, dtype=float)
    if P.shape[1] == 2:
        fig, ax = plt.subplots(figsize=(6, 5))
        ax.plot(P[:, 0], P[:, 1], "--", color="0.5", label="planned")
        ax.plot(Q[:, 0], Q[:, 1], "o-", markersize=3, label="FK(q)")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_aspect("equal", adjustable="datalim")
    else:
        fig = plt.figure(figsize=(6, 5))
        ax = fig.add_subplot(projection="3d")
        ax.plot(P[:, 0], P[:, 1], P[:, 2], "--", color="0.5", label="planned")
        ax.plot(Q[:, 0], Q[:, 1], Q[:, 2], "o-", markersize=3, label="FK(q)")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
    ax.grid(True, alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(str(title), fontsize=9)
    fig.tight_layout()
    fig.savefig(target)
    plt.close(fig)
    return str(target)
