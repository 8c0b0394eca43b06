"""A short fixed-step simulation of an arm: q̈ = M(q)⁻¹(τ − V − G) (§4.1) integrated by RK4.

The free arm (τ = 0) keeps its energy E = K + P (4.89)/(4.110); under a constant τ the work done
is τᵀ(q − q₀), so E − τᵀ(q − q₀) stays constant. The drift of that quantity is the integrator's
error, reported so a student sees how small the step must be.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robocalc.core.dynamics import inertial
from robocalc.core.newton_euler import forward_dynamics, kinetic_energy, potential_energy
from robocalc.core.notes import note
from robocalc.errors import InputError, LimitError

MAX_STEPS = 200_000


@dataclass
class Simulation:
    """Samples t (K,), q (K, n), dq (K, n), energy E (K,), the conserved H = E − τᵀ(q − q₀) (K,) and
    its drift max|H − H₀| (absolute and relative to max(|K|, |P − P₀|, 1e-12 scale))."""

    t: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    energy: np.ndarray
    conserved: np.ndarray
    drift: float
    relative_drift: float


def simulate(robot, q0, dq0, tau=None, *, dt: float = 0.01, steps: int = 100) -> Simulation:
    """RK4 with a fixed step ``dt`` (s) for ``steps`` steps from (q0, q̇0) under constant τ (default 0)."""
    if not (np.isfinite(dt) and dt > 0):
        raise InputError(note("simulate.dt"))
    if steps < 1 or steps > MAX_STEPS:
        raise LimitError(note("simulate.steps", n=MAX_STEPS))
    data = inertial(robot)
    n = robot.n
    q = np.asarray(q0, float).copy()
    dq = np.asarray(dq0, float).copy()
    tau = np.zeros(n) if tau is None else np.asarray(tau, float)

    def f(q, dq):
        return dq, forward_dynamics(robot, q, dq, tau, data=data)

    Q, DQ = [q.copy()], [dq.copy()]
    for k in range(1, steps + 1):
        k1q, k1v = f(q, dq)
        k2q, k2v = f(q + 0.5 * dt * k1q, dq + 0.5 * dt * k1v)
        k3q, k3v = f(q + 0.5 * dt * k2q, dq + 0.5 * dt * k2v)
        k4q, k4v = f(q + dt * k3q, dq + dt * k3v)
        q = q + dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        dq = dq + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(dq))):
            raise LimitError(note("simulate.diverged", k=k))
        Q.append(q.copy())
        DQ.append(dq.copy())
    Q, DQ = np.array(Q), np.array(DQ)
    K = kinetic_energy(robot, Q, DQ, data=data)
    P = potential_energy(robot, Q, data=data)
    E = K + P
    H = E - (Q - Q[0]) @ tau
    drift = float(np.max(np.abs(H - H[0])))
    scale = max(float(np.max(np.abs(K))), float(np.max(np.abs(P - P[0]))), 1e-12)
    return Simulation(np.arange(steps + 1) * dt, Q, DQ, E, H, drift, drift / scale)
