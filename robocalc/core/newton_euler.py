"""Numeric inverse and forward dynamics of a standard D-H arm: recursive Newton–Euler (§4.1).

τ = M(q)q̈ + V(q, q̇) + G(q) (4.67) for many states at once: ``q``, ``dq``, ``ddq`` of shape (n,) or
(S, n) (the batch first, as :func:`robocalc.core.jacobian.jacobian`); inside, every vector is
(3, S), written out by components (numpy's stacked small products cost more than the arithmetic).
The recursion is Luh–Walker–Paul's in the link frames of Paul's D-H (frame i at the distal end
of link i, as the book's §4.4): outward ω_i, ω̇_i, v̇_i, inward f_i, n_i, with v̇_0 = −g (gravity
in base coordinates, turned into frame 0 by the robot's base). Every operation is elementwise
over the batch. It agrees with the Uicker–Paul D-terms of :mod:`robocalc.core.dynamics`
(route B) to rounding; the actuators add G²·J_m·q̈_i (4.115), the book's diagonal model.
M(q) comes from n unit accelerations (no velocity, no gravity), the forward dynamics
q̈ = M⁻¹(τ − V − G) by a linear solve (M is symmetric positive definite, §4.5.1).
"""

from __future__ import annotations

import numpy as np

from robocalc.core.dynamics import Inertial, inertial


def _states(robot, *arrays):
    out = [robot._q(np.asarray(a, float)) for a in arrays]
    single = out[0].ndim == 1
    out = [a[None] if a.ndim == 1 else a for a in out]
    S = max(a.shape[0] for a in out)
    return [np.broadcast_to(a, (S, robot.n)) for a in out], single


def _cross(a, b):
    ax, ay, az = a
    bx, by, bz = b
    return np.array([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx])


def rne(robot, q, dq, ddq, *, gravity: bool = True, motors: bool = True, data: Inertial | None = None):
    """τ for states (n,) or (S, n) -> (n,) or (S, n); ``gravity=False`` leaves G out, ``motors``
    the actuator term. Standard D-H only (:mod:`robocalc.core.dynamics` says so otherwise)."""
    data = data or inertial(robot)
    (q, dq, ddq), single = _states(robot, q, dq, ddq)
    S, n = q.shape
    tab = robot.numeric_table()
    g = data.g if gravity else np.zeros(3)
    if robot.base is not None:
        g = robot.base[:3, :3].T @ g
    w = np.zeros((3, S))
    wd = np.zeros((3, S))
    vd = np.broadcast_to(-g[:, None], (3, S)).astype(float)
    rot, pstar, F, N = [], [], [], []
    for i, jt in enumerate(robot.types):
        th, d, a, al = tab[i]
        if jt == "R":
            th = th + q[:, i]
        else:
            d = d + q[:, i]
        ct, st = np.cos(th) * np.ones(S), np.sin(th) * np.ones(S)
        ca, sa = np.cos(al), np.sin(al)
        d = d * np.ones(S)

        def RT(v, ct=ct, st=st, ca=ca, sa=sa):
            """Rᵀ·v: frame i-1 to frame i."""
            return np.array([ct * v[0] + st * v[1],
                             -st * ca * v[0] + ct * ca * v[1] + sa * v[2],
                             st * sa * v[0] - ct * sa * v[1] + ca * v[2]])

        p = np.array([a * np.ones(S), d * sa, d * ca])
        if jt == "R":
            wz = w.copy()
            wz[2] += dq[:, i]
            wdz = wd.copy()
            wdz[2] += ddq[:, i]
            # ω_{i-1} × z0 q̇_i
            wdz[0] += w[1] * dq[:, i]
            wdz[1] -= w[0] * dq[:, i]
            w_new, wd_new = RT(wz), RT(wdz)
            vd_new = _cross(wd_new, p) + _cross(w_new, _cross(w_new, p)) + RT(vd)
        else:
            w_new, wd_new = RT(w), RT(wd)
            vz = vd.copy()
            vz[2] += ddq[:, i]
            zi = RT(np.array([np.zeros(S), np.zeros(S), dq[:, i]]))
            vd_new = (RT(vz) + _cross(wd_new, p) + 2 * _cross(w_new, zi)
                      + _cross(w_new, _cross(w_new, p)))
        w, wd, vd = w_new, wd_new, vd_new
        s = data.com[i][:, None]
        vc = _cross(wd, s) + _cross(w, _cross(w, s)) + vd
        Ic = data.Ic[i]
        F.append(data.m[i] * vc)
        N.append(Ic @ wd + _cross(w, Ic @ w))
        rot.append((ct, st, ca, sa))
        pstar.append(p)
    tau = np.zeros((S, n))
    f = np.zeros((3, S))
    nn = np.zeros((3, S))
    for i in reversed(range(n)):
        p = pstar[i]
        s = data.com[i][:, None]
        if i + 1 < n:
            ct, st, ca, sa = rot[i + 1]

            def R(v, ct=ct, st=st, ca=ca, sa=sa):
                """R·v: frame i+1 to frame i."""
                return np.array([ct * v[0] - st * ca * v[1] + st * sa * v[2],
                                 st * v[0] + ct * ca * v[1] - ct * sa * v[2],
                                 sa * v[1] + ca * v[2]])

            fn = R(f)
            nn = R(nn) + _cross(p, fn)
            f = fn
        # n_i = R n_{i+1} + p*_i × (R f_{i+1}) + (p*_i + s_i) × F_i + N_i, f_i = R f_{i+1} + F_i
        nn = nn + _cross(p + s, F[i]) + N[i]
        f = f + F[i]
        ct, st, ca, sa = rot[i]
        # the joint axis z_{i-1} in frame i: Rᵀ·[0, 0, 1] = [0, sα, cα]
        tau[:, i] = (nn[1] * sa + nn[2] * ca) if robot.types[i] == "R" else (f[1] * sa + f[2] * ca)
    if motors:
        tau = tau + data.motor * ddq
    return tau[0] if single else tau


def inverse_dynamics(robot, q, dq, ddq, **kw):
    """τ = M(q)q̈ + V(q, q̇) + G(q) (4.67) by Newton–Euler; see :func:`rne`."""
    return rne(robot, q, dq, ddq, **kw)


def mass_matrix(robot, q, *, motors: bool = True, data: Inertial | None = None):
    """M(q) (4.91) from n unit accelerations: (n,) -> (n, n), (S, n) -> (S, n, n)."""
    data = data or inertial(robot)
    (q,), single = _states(robot, q)
    S, n = q.shape
    qq = np.repeat(q, n, axis=0)
    ddq = np.tile(np.eye(n), (S, 1))
    cols = rne(robot, qq, np.zeros_like(qq), ddq, gravity=False, motors=motors, data=data)
    M = cols.reshape(S, n, n).transpose(0, 2, 1)
    M = 0.5 * (M + M.transpose(0, 2, 1))
    return M[0] if single else M


def gravity_torque(robot, q, *, data: Inertial | None = None):
    """G(q) (4.66)."""
    z = np.zeros_like(np.asarray(q, float))
    return rne(robot, q, z, z, motors=False, data=data)


def velocity_torque(robot, q, dq, *, data: Inertial | None = None):
    """V(q, q̇) = C(q, q̇)q̇ (4.64)/(4.65): Coriolis and centrifugal terms."""
    z = np.zeros_like(np.asarray(q, float) + np.asarray(dq, float))
    return rne(robot, q, dq, z, gravity=False, motors=False, data=data)


def forward_dynamics(robot, q, dq, tau, *, data: Inertial | None = None):
    """q̈ = M(q)⁻¹(τ − V − G) (§4.1, (4.1)); states (n,) or (S, n).

    One Newton–Euler pass over n + 2 rows per state, all with gravity: (q, q̇, 0) gives V + G,
    (q, 0, 0) gives G and (q, 0, e_j) gives column j of M plus G."""
    data = data or inertial(robot)
    (q, dq, tau), single = _states(robot, q, dq, tau)
    S, n = q.shape
    rows = n + 2
    qq = np.repeat(q, rows, axis=0)
    vv = np.zeros((S, rows, n))
    vv[:, 0] = dq
    aa = np.zeros((S, rows, n))
    aa[:, 2:] = np.eye(n)
    out = rne(robot, qq, vv.reshape(-1, n), aa.reshape(-1, n), data=data).reshape(S, rows, n)
    G = out[:, 1]
    b = out[:, 0]
    M = (out[:, 2:] - G[:, None, :]).transpose(0, 2, 1)
    M = 0.5 * (M + M.transpose(0, 2, 1))
    ddq = np.linalg.solve(M, (tau - b)[..., None])[..., 0]
    return ddq[0] if single else ddq


def potential_energy(robot, q, *, data: Inertial | None = None):
    """P = −Σ m_i gᵀ(⁰T_i r̄_i) (4.110); q (n,) or (S, n)."""
    data = data or inertial(robot)
    (q,), single = _states(robot, q)
    mats = robot.link_transforms(q)
    T = np.broadcast_to(robot.base if robot.base is not None else np.eye(4), (q.shape[0], 4, 4))
    P = np.zeros(q.shape[0])
    for i, A in enumerate(mats):
        T = T @ A
        c = T[:, :3, :3] @ data.com[i] + T[:, :3, 3]
        P -= data.m[i] * (c @ data.g)
    return P[0] if single else P


def kinetic_energy(robot, q, dq, *, data: Inertial | None = None):
    """K = ½ q̇ᵀ M(q) q̇ (4.89), actuators included (½ G²J_m q̇_i², (4.114) corrected)."""
    M = mass_matrix(robot, q, data=data)
    dq = np.asarray(dq, float)
    return 0.5 * np.einsum("...i,...ij,...j->...", dq, M, dq)
