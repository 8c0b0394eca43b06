"""The geometric Jacobian of a D-H arm (chapter 3, §3.7): D = J·D_q (3.25)–(3.26).

Rows [dx dy dz δx δy δz]: the velocity of the hand origin, then the angular velocity, both in
base axes (roboticstoolbox's ``jacob0``). Column i is, for a revolute joint,
[z_{i-1} × (p_n − p_{i-1}); z_{i-1}] (J_v,i = ∂p_n/∂q_i (3.77), J_ω,i = z_{i-1} (3.97)), for a
prismatic one [z_{i-1}; 0]. Standard D-H turns joint i about z_{i-1} through O_{i-1}; modified
(Craig) D-H about z_i through O_i. The robot's base and tool are included: the hand origin is
that of base·A_1⋯A_n·tool.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _links(robot, q) -> tuple[list, int, bool]:
    """The A_i of ``q`` (n,) or (N, n) as batches (N, 4, 4), N, and whether ``q`` was one configuration."""
    q = robot._q(q)
    single = q.ndim == 1
    if single:
        q = q[None]
    return robot.link_transforms(q), q.shape[0], single


def fk_jacobian(robot, q) -> tuple[np.ndarray, np.ndarray]:
    """(T, J) from one pass over the A_i: T = base·A_1⋯A_n·tool and the geometric Jacobian.

    ``q`` (radians for R joints, lengths for P) of shape (n,) gives T (4, 4), J (6, n);
    (N, n) gives (N, 4, 4), (N, 6, n).
    """
    mats, S, single = _links(robot, q)
    F = np.broadcast_to(robot.base if robot.base is not None else np.eye(4), (S, 4, 4))
    axes, origins = [], []
    std = robot.convention == "standard"
    for A in mats:
        if std:                              # joint i turns about z_(i-1) (2.189)
            axes.append(F[:, :3, 2])
            origins.append(F[:, :3, 3])
        F = F @ A
        if not std:                          # modified D-H: about z_i
            axes.append(F[:, :3, 2])
            origins.append(F[:, :3, 3])
    Te = F @ robot.tool if robot.tool is not None else F
    pe = Te[:, :3, 3]
    J = np.zeros((S, 6, robot.n))
    for i, j in enumerate(robot.joints):
        z = axes[i]
        if j.revolute:
            # z × r written out: np.cross costs more than the whole column on small batches
            r = pe - origins[i]
            J[:, 0, i] = z[:, 1] * r[:, 2] - z[:, 2] * r[:, 1]
            J[:, 1, i] = z[:, 2] * r[:, 0] - z[:, 0] * r[:, 2]
            J[:, 2, i] = z[:, 0] * r[:, 1] - z[:, 1] * r[:, 0]
            J[:, 3:, i] = z
        else:
            J[:, :3, i] = z
    if single:
        return Te[0], J[0]
    return Te, J


class BatchChain:
    """The pose and geometric Jacobian of one robot for S configurations, batch axis last.

    Made once per robot (the numeric IK calls it every step): each link's constant part is a
    4×4 matrix C_i, since A_i(q) = Rot(z,q)·C_i with C_i = A_i(0) (2.189: Rot(z,θ₀+q) =
    Rot(z,q)·Rot(z,θ₀)), Trans(0,0,q)·C_i for a prismatic joint (it commutes with Rot(z,θ₀));
    in modified D-H Rot(z,q) and Trans(0,0,q) commute with Trans(0,0,d) and come last,
    A_i = C_i·Rot(z,q). A frame is stored as its rows (x, y, z, o) by sample, (3, S, 4); its
    (x, y) and (z, o) column pairs read as complex numbers, so F·Rot(z,q), which takes
    x + iy to (x + iy)·e^{−iq}, is one complex product for the whole batch (z + io is
    multiplied by 1), and F·C_i is one (3S, 4)·(4, 4) product: two numpy calls a link.

    Batch independence: the complex product is elementwise, and BLAS's dgemm computes each
    row of a (M, 4)·(4, 4) product alike for any M ≥ 2 (numpy hands M = 1 to dgemv, which
    rounds differently; M = 3S ≥ 3 here), so a configuration's numbers do not depend on the
    batch it is in — to the bit with the OpenBLAS this was measured on; another CPU's kernels
    may differ in the last bit between a block's rows and its tail, which the tests allow.
    """

    def __init__(self, robot):
        from robocalc.core.dh import dh_matrix

        self.n = robot.n
        self.std = robot.convention == "standard"
        self.rev = [t == "R" for t in robot.types]
        self.C = [np.ascontiguousarray(dh_matrix(th, d, a, al, robot.convention))
                  for th, d, a, al in robot.numeric_table()]
        B = np.eye(4) if robot.base is None else np.asarray(robot.base, dtype=float)
        self.frame0 = B[:3, None, :].copy()                # (3, 1, 4): rows of the base frame
        self.tool = None if robot.tool is None else np.asarray(robot.tool, dtype=float)

    def frames(self, q: np.ndarray) -> np.ndarray:
        """Frames 0…n (n+1, 3, S, 4): ``F[i, k, s]`` is row k of [x y z o] of frame i (2.190)."""
        n, S = q.shape
        F = np.empty((n + 1, 3, S, 4))
        F[0] = self.frame0
        # e^{−iq} for each revolute joint beside a 1 for the (z, o) pair, (n, S, 2) complex
        E = np.empty((n, S, 2), dtype=complex)
        Er = E.view(float)
        np.cos(q, out=Er[..., 0])
        np.sin(q, out=Er[..., 1])
        np.negative(Er[..., 1], out=Er[..., 1])
        Er[..., 2], Er[..., 3] = 1.0, 0.0
        Fc = F.view(complex)
        G = np.empty((3, S, 4))
        Gc, G2 = G.view(complex), G.reshape(3 * S, 4)
        for i in range(n):
            if self.std:                       # F_i = F_(i−1)·Rot(z,q)·C_i
                self._joint(F[i], Fc[i], E[i], q[i], i, G, Gc)
                np.matmul(G2, self.C[i], out=F[i + 1].reshape(3 * S, 4))
            else:                              # F_i = F_(i−1)·C_i·Rot(z,q)
                np.matmul(F[i].reshape(3 * S, 4), self.C[i], out=G2)
                self._joint(G, Gc, E[i], q[i], i, F[i + 1], Fc[i + 1])
        return F

    def _joint(self, F, Fc, E, q, i, out, outc):
        """out = F·Rot(z,q) (revolute) or F·Trans(0,0,q) (prismatic: o + q·z)."""
        if self.rev[i]:
            np.multiply(Fc, E, out=outc)
        else:
            out[...] = F
            out[..., 3] += q * F[..., 2]

    def __call__(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """R (3, 3, S) by columns, origin p (3, S) and J (6, n, S) of configurations q (n, S)."""
        q = np.asarray(q, dtype=float)
        n, S = q.shape
        F = self.frames(q)
        Fe = F[n] if self.tool is None else (F[n].reshape(3 * S, 4) @ self.tool).reshape(3, S, 4)
        R, pe = Fe[..., :3].transpose(2, 0, 1), Fe[..., 3]
        # joint i turns about z_(i-1) through O_(i-1) (2.189); modified D-H: about z_i through O_i
        Fk = F[:n] if self.std else F[1:]
        Z = np.ascontiguousarray(Fk[..., 2])     # the products below run faster on it
        r = pe - Fk[..., 3]
        J = np.empty((6, n, S))
        # z × r for every joint at once, by components
        for c, (a, b) in enumerate(((1, 2), (2, 0), (0, 1))):
            np.multiply(Z[:, a], r[:, b], out=J[c])
            J[c] -= Z[:, b] * r[:, a]
        J[3:] = Z.transpose(1, 0, 2)
        for i, rev in enumerate(self.rev):
            if not rev:
                J[:3, i] = Z[i]
                J[3:, i] = 0.0
        return R, pe, J


def fk_jacobian_batch(robot, q) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`fk_jacobian` for many configurations, batch axis last (the numeric IK's layout).

    ``q`` (n, S) gives the hand's rotation R (3, 3, S) with ``R[c]`` its c-th column (n, o, a),
    its origin p (3, S) and J (6, n, S), from :class:`BatchChain` (a caller iterating on one
    robot makes that once and calls it).
    """
    return BatchChain(robot)(q)


# ---------------------------------------------------------------- other frames (§3.8), measures

FRAMES = ("base", "tool", "spatial")


def jacobian_tool(robot, q) -> np.ndarray:
    """Paul's last-frame Jacobian ᵀⁿJ (3.106)–(3.110), the (3.108) sign corrected (roboticstoolbox ``jacobe``).

    Column i from the n, o, a, p of the frame the joint moves in, carried to the hand
    (^{i-1}T_n, tool included; modified D-H: ^iT_n): revolute
    [−n_x p_y + n_y p_x, −o_x p_y + o_y p_x, −a_x p_y + a_y p_x, n_z, o_z, a_z] (the book prints
    −n_x p_y − n_y p_x), prismatic [n_z, o_z, a_z, 0, 0, 0] (3.109). Rows: velocity of the hand
    origin and ω, both in hand axes. (n,) -> (6, n), (N, n) -> (N, 6, n).
    """
    mats, S, single = _links(robot, q)
    F = np.broadcast_to(robot.tool if robot.tool is not None else np.eye(4), (S, 4, 4))
    std = robot.convention == "standard"
    J = np.zeros((S, 6, robot.n))
    for i in range(robot.n - 1, -1, -1):
        if std:                       # ^{i-1}T_n = A_i·…·A_n·tool
            F = mats[i] @ F
        n, o, a, p = F[:, :3, 0], F[:, :3, 1], F[:, :3, 2], F[:, :3, 3]
        if robot.joints[i].revolute:
            J[:, 0, i] = -n[:, 0] * p[:, 1] + n[:, 1] * p[:, 0]
            J[:, 1, i] = -o[:, 0] * p[:, 1] + o[:, 1] * p[:, 0]
            J[:, 2, i] = -a[:, 0] * p[:, 1] + a[:, 1] * p[:, 0]
            J[:, 3, i], J[:, 4, i], J[:, 5, i] = n[:, 2], o[:, 2], a[:, 2]
        else:
            J[:, 0, i], J[:, 1, i], J[:, 2, i] = n[:, 2], o[:, 2], a[:, 2]
        if not std:                   # modified D-H: the joint moves frame i, ^{i-1}T_n next
            F = mats[i] @ F
    return J[0] if single else J


def change_frame(J, R) -> np.ndarray:
    """ᴮJ = [[ᴮR_A, 0], [0, ᴮR_A]]·ᴬJ (3.111): both 3-row blocks turned, the reference point kept."""
    J, R = np.asarray(J, float), np.asarray(R, float)
    out = np.empty(np.broadcast_shapes(J.shape[:-2], R.shape[:-2]) + J.shape[-2:])
    out[..., :3, :] = R @ J[..., :3, :]
    out[..., 3:, :] = R @ J[..., 3:, :]
    return out


def spatial_from_base(J0, p) -> np.ndarray:
    """[[I, [p]×], [0, I]]·J0: translation rows d = v + p × ω = v − ω × p, the velocity of the point at
    the base origin, which is what Δ·T (3.54) needs (§3.9; modern_robotics JacobianSpace, blocks swapped)."""
    J0, p = np.asarray(J0, float), np.asarray(p, float)
    out = np.array(J0, dtype=float, copy=True)
    w = J0[..., 3:, :]
    px, py, pz = (p[..., k, None] for k in range(3))
    out[..., 0, :] += py * w[..., 2, :] - pz * w[..., 1, :]
    out[..., 1, :] += pz * w[..., 0, :] - px * w[..., 2, :]
    out[..., 2, :] += px * w[..., 1, :] - py * w[..., 0, :]
    return out


def jacobian_in(robot, q, frame: str = "base") -> tuple[np.ndarray, np.ndarray]:
    """(T, J) with J in ``frame``: "base" (§3.7, jacob0), "tool" (Paul's ᵀⁿJ, §3.8, jacobe) or
    "spatial" ([[I,[p]×],[0,I]]·J0, consistent with dT = Δ·T of §3.9)."""
    if frame not in FRAMES:
        from robocalc.core.notes import note
        from robocalc.errors import InputError

        raise InputError(note("jacobian.unknown_frame", frame=frame, choices=", ".join(FRAMES)))
    T, J0 = fk_jacobian(robot, q)
    if frame == "base":
        return T, J0
    if frame == "tool":
        return T, jacobian_tool(robot, q)
    return T, spatial_from_base(J0, T[..., :3, 3])


#: condition number above which a configuration is reported as near a singularity
NEAR_SINGULAR_COND = 1e3
#: singular values below this are zero whatever the largest one (entries of rounding noise)
RANK_FLOOR = 1e-12


@dataclass
class JacobianMeasures:
    """How far J is from a singularity (§3.11): det (square J), rank, singular values, condition,
    manipulability w = √det(JJᵀ) (Yoshikawa; √det(JᵀJ) for a tall J), and notes (codes)."""

    shape: tuple[int, int]
    det: float | None
    rank: int
    singular_values: np.ndarray
    condition: float            # σ_max/σ_min, inf at a singularity
    manipulability: float
    manipulability_form: str    # "JJᵀ" or "JᵀJ"
    notes: list = field(default_factory=list)

    @property
    def singular(self) -> bool:
        return self.rank < min(self.shape)


def jacobian_measures(J, *, near_cond: float = NEAR_SINGULAR_COND) -> JacobianMeasures:
    """det, rank, σ, κ, w of a numeric J (one core function for ``jacobian`` and ``singularities``).

    Rank uses numpy's tolerance σ_max·max(m, n)·ε (at least RANK_FLOOR); a rank drop is note ``jacobian.singular``,
    κ > ``near_cond`` is ``jacobian.near_singular``. Lengths and angles share J's units, so κ depends
    on the length unit.
    """
    from robocalc.core.notes import note

    J = np.asarray(J, float)
    m, n = J.shape
    sv = np.linalg.svd(J, compute_uv=False) if J.size else np.zeros(0)
    k = min(m, n)
    # numpy's relative tolerance, with a floor: a J of rounding noise only (cos 90°) has rank 0
    tol = max((sv[0] if sv.size else 0.0) * max(m, n) * np.finfo(float).eps, RANK_FLOOR)
    rank = int(np.sum(sv > tol))
    det = float(np.linalg.det(J)) if m == n else None
    if det is not None and rank < k:
        det = 0.0                     # not 1e-17: the matrix is singular to working precision
    cond = float(sv[0] / sv[-1]) if sv.size and sv[-1] > tol else float("inf")
    w = float(np.prod(sv[:k])) if rank == k else 0.0
    notes = []
    if rank < k:
        notes.append(note("jacobian.singular", rank=rank, full=k))
    elif cond > near_cond:
        notes.append(note("jacobian.near_singular", cond=cond, limit=near_cond))
    return JacobianMeasures((m, n), det, rank, sv, cond, w, "JJᵀ" if m <= n else "JᵀJ", notes)


#: row names of D (3.25), in order, and the spellings each accepts
ROW_NAMES = ("dx", "dy", "dz", "δx", "δy", "δz")
_ROW_ALIASES = {
    "dx": 0, "dy": 1, "dz": 2, "vx": 0, "vy": 1, "vz": 2, "x": 0, "y": 1, "z": 2,
    "δx": 3, "δy": 4, "δz": 5, "rx": 3, "ry": 4, "rz": 5, "deltax": 3, "deltay": 4, "deltaz": 5,
    "ωx": 3, "ωy": 4, "ωz": 5, "wx": 3, "wy": 4, "wz": 5,
}


def row_indices(names) -> list[int]:
    """Rows picked by name (dx dy dz δx δy δz; also vx…, rx…, deltax…, ωx/wx…), as (3.134) deletes rows."""
    from robocalc.core.notes import note
    from robocalc.errors import InputError

    out = []
    for raw in names:
        key = str(raw).strip().lower().replace("_", "").replace(" ", "")
        if key not in _ROW_ALIASES:
            raise InputError(note("jacobian.unknown_row", row=raw, choices=" ".join(ROW_NAMES)))
        i = _ROW_ALIASES[key]
        if i in out:
            raise InputError(note("jacobian.repeated_row", row=raw))
        out.append(i)
    if not out:
        raise InputError(note("jacobian.unknown_row", row="", choices=" ".join(ROW_NAMES)))
    return out


def jacobian(robot, q) -> np.ndarray:
    """The 6×n geometric Jacobian in the base frame, rows [dx dy dz δx δy δz] (§3.7, (3.77), (3.97)).

    ``q``: joint values (radians for R, lengths for P), (n,) -> (6, n) or (N, n) -> (N, 6, n).
    """
    return fk_jacobian(robot, q)[1]


__all__ = ["jacobian", "fk_jacobian", "fk_jacobian_batch", "BatchChain", "jacobian_tool", "change_frame", "spatial_from_base",
           "jacobian_in",
           "JacobianMeasures", "jacobian_measures", "row_indices", "ROW_NAMES", "FRAMES"]
