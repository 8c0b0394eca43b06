"""Position kinematics in Cartesian, cylindrical, spherical and anthropomorphic coordinates (§2.7.1).

Forward: parameters -> 4x4 (the book's T_pr, T_cyl, T_sph) and its position p.
Inverse: p -> ``list[Solution]`` with every branch (lengths as given, angles in radians).
"""

from __future__ import annotations

import numpy as np

from robocalc.core.notes import note
from robocalc.core.solutions import Solution, wrap_angle
from robocalc.core.transforms import homogeneous, rot, rot3, trans
from robocalc.errors import InputError, NoSolutionError

SYSTEMS = ("cartesian", "cylindrical", "spherical", "anthropomorphic")

#: parameter names per system, in the book's argument order; True = angle
PARAMS: dict[str, tuple[tuple[str, bool], ...]] = {
    "cartesian": (("px", False), ("py", False), ("pz", False)),
    "cylindrical": (("r", False), ("alpha", True), ("l", False)),
    "spherical": (("r", False), ("beta", True), ("gamma", True)),
    "anthropomorphic": (("theta1", True), ("theta2", True), ("theta3", True)),
}

_EPS = 1e-12


def _point(p) -> np.ndarray:
    p = np.asarray(p, dtype=float).ravel()
    if p.shape == (4,):
        p = p[:3] / p[3] if p[3] not in (0.0,) else p[:3]
    if p.shape != (3,):
        raise InputError(note("coords.point_size", n=p.size))
    return p


# ---------------------------------------------------------------- Cartesian (2.97)

def cartesian(px: float, py: float, pz: float) -> np.ndarray:
    """T_pr = Trans(p_x, p_y, p_z) (2.97), Example 2.14."""
    return trans(px, py, pz)


def cartesian_inverse(p) -> list[Solution]:
    """(p_x, p_y, p_z) from p: a single solution (2.98)."""
    return [Solution(_point(p).copy(), label=note("coords.cartesian"))]


# ---------------------------------------------------------------- cylindrical (2.99)–(2.102)

def cylindrical(r: float, alpha: float, l: float) -> np.ndarray:
    """T_cyl(r, α, l) = Trans(0,0,l)·R(z,α)·Trans(r,0,0) (2.99)."""
    return trans(0, 0, l) @ rot("z", alpha) @ trans(r, 0, 0)


def cylindrical_unrotated(r: float, alpha: float, l: float) -> np.ndarray:
    """T_cyl·R(a, −α): same origin, orientation back to the reference (2.100)."""
    return cylindrical(r, alpha, l) @ rot("a", -alpha)


def cylindrical_inverse(p, allow_negative_r: bool = False) -> list[Solution]:
    """(r, α, l) from p, Example 2.15: l = p_z, α = atan2(p_y, p_x), r = √(p_x² + p_y²) ≥ 0.

    tg α = p_y/p_x also gives α + 180°, which needs r < 0; it is returned only on request
    and otherwise recorded in ``meta["rejected"]``.
    """
    px, py, pz = _point(p)
    r = float(np.hypot(px, py))
    if r <= _EPS:
        return [Solution(np.array([0.0, 0.0, pz]), label=note("coords.r_zero"),
                         family=note("coords.cylindrical_on_axis"), free=(1,))]
    alpha = float(np.arctan2(py, px))
    alt = np.array([-r, wrap_angle(alpha + np.pi, positive=True), pz])
    sols = [Solution(np.array([r, alpha, pz]), label=note("coords.r_positive"), meta={"rejected": alt,
            "atan2": (float(py), float(px))})]
    if allow_negative_r:
        sols.append(Solution(alt, label=note("coords.r_negative"), meta={"atan2": (float(py), float(px))}))
    return sols


# ---------------------------------------------------------------- spherical (2.103)–(2.106)

def spherical(r: float, beta: float, gamma: float) -> np.ndarray:
    """T_sph(r, β, γ) = R(z,γ)·R(y,β)·Trans(0,0,r) (2.103)."""
    return rot("z", gamma) @ rot("y", beta) @ trans(0, 0, r)


def spherical_unrotated(r: float, beta: float, gamma: float) -> np.ndarray:
    """T_sph·R(o, −β)·R(a, −γ), in that order: orientation restored (2.104)."""
    return spherical(r, beta, gamma) @ rot("o", -beta) @ rot("a", -gamma)


def spherical_inverse(p) -> list[Solution]:
    """(r, β, γ) from p, Example 2.16: two branches (r, β, γ) and (r, −β, γ + 180°), r ≥ 0."""
    px, py, pz = _point(p)
    rho = float(np.hypot(px, py))
    r = float(np.hypot(rho, pz))
    if r <= _EPS:
        return [Solution(np.array([0.0, 0.0, 0.0]), label=note("coords.r_zero"),
                         family=note("coords.origin"), free=(1, 2))]
    if rho <= _EPS:
        beta = 0.0 if pz > 0 else np.pi
        return [Solution(np.array([r, beta, 0.0]), label=note("coords.on_z_axis"),
                         family=note("coords.on_z_axis_free", free="γ"), free=(2,))]
    gamma = float(np.arctan2(py, px))
    beta = float(np.arctan2(rho, pz))
    meta = {"atan2_gamma": (float(py), float(px)), "atan2_beta": (rho, float(pz))}
    return [Solution(np.array([r, beta, gamma]), label=note("coords.beta_positive"), meta=meta),
            Solution(np.array([r, -beta, wrap_angle(gamma + np.pi, positive=True)]),
                     label=note("coords.beta_negative"),
                     meta={"atan2_gamma": (-float(py), -float(px)), "atan2_beta": (-rho, float(pz))})]


# ---------------------------------------------------------------- anthropomorphic (3R)

def anthropomorphic(theta1: float, theta2: float, theta3: float,
                    a2: float = 1.0, a3: float = 1.0, d1: float = 0.0) -> np.ndarray:
    """3R elbow arm (§2.7.1.4; the book defers it to D-H): A1·A2·A3 with standard D-H rows
    (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)."""
    A1 = rot("z", theta1) @ trans(0, 0, d1) @ rot("x", np.pi / 2)
    A2 = rot("z", theta2) @ trans(a2, 0, 0)
    A3 = rot("z", theta3) @ trans(a3, 0, 0)
    return A1 @ A2 @ A3


def anthropomorphic_inverse(p, a2: float = 1.0, a3: float = 1.0, d1: float = 0.0,
                            tol: float = 1e-9) -> list[Solution]:
    """(θ1, θ2, θ3) of the 3R arm from p: up to 4 branches (shoulder front/back × elbow up/down).

    cos θ3 = (ρ² + z² − a2² − a3²)/(2 a2 a3), θ2 = atan2(z, ρ) − atan2(a3 S3, a2 + a3 C3),
    with ρ = ±√(p_x² + p_y²) and θ1 = atan2(p_y, p_x) or that + 180°.
    """
    px, py, pz = _point(p)
    if a2 <= 0 or a3 <= 0:
        raise InputError(note("coords.link_lengths"))
    z = pz - d1
    rho = float(np.hypot(px, py))
    with np.errstate(over="ignore", invalid="ignore"):
        c3 = (rho * rho + z * z - a2 * a2 - a3 * a3) / (2 * a2 * a3)
    if not np.isfinite(c3):
        from robocalc.errors import LimitError

        raise LimitError(note("coords.overflow"))
    if c3 > 1 + tol or c3 < -1 - tol:
        dist = float(np.hypot(rho, z))
        raise NoSolutionError(note("coords.out_of_reach", dist=dist, low=abs(a2 - a3), high=a2 + a3))
    c3 = float(np.clip(c3, -1.0, 1.0))
    s3 = float(np.sqrt(1.0 - c3 * c3))
    if np.hypot(rho, z) <= _EPS:
        # the wrist at the shoulder (a2 = a3, elbow folded): θ1 and θ2 are both arbitrary
        return [Solution(np.array([0.0, 0.0, np.pi]), label=note("coords.at_shoulder"),
                         family=note("coords.at_shoulder_family"), free=(0, 1))]
    straight = 1.0 - abs(c3) <= tol   # elbow stretched (θ3 = 0) or folded (180°): one elbow, not two
    on_axis = rho <= _EPS
    t1 = 0.0 if on_axis else float(np.arctan2(py, px))
    sols: list[Solution] = []
    shoulders = [(t1, rho, "front")]
    if not on_axis:   # on the axis, 'back' is 'front' with θ1 + 180°, inside the family
        shoulders.append((wrap_angle(t1 + np.pi), -rho, "back"))
    words = {"front": note("coords.front"), "back": note("coords.back"), "up": note("coords.elbow_up"),
             "down": note("coords.elbow_down"), "stretched": note("coords.elbow_stretched"),
             "folded": note("coords.elbow_folded")}
    for th1, rr, sh in shoulders:
        for sgn in ((1.0,) if straight else (1.0, -1.0)):
            # θ3 < 0 lifts the elbow above the shoulder–wrist line in front; mirrored behind
            el = "up" if (sgn < 0) == (sh == "front") else "down"
            if straight:
                el = "stretched" if c3 > 0 else "folded"
            th3 = float(np.arctan2(0.0, c3)) if straight else float(np.arctan2(sgn * s3, c3))
            th2 = float(np.arctan2(z, rr) - np.arctan2(a3 * np.sin(th3), a2 + a3 * np.cos(th3)))
            vals = np.array([th1, wrap_angle(th2), th3])
            if any(np.allclose(vals, s.values, atol=1e-9) for s in sols):
                continue
            fam = note("coords.on_z_axis_free", free="θ1") if on_axis else None
            sols.append(Solution(vals, label=note("coords.arm_branch", shoulder=words[sh], elbow=words[el]),
                                 family=fam, free=(0,) if on_axis else ()))
    return sols


# ---------------------------------------------------------------- dispatch

def forward(system: str, params, **kw) -> np.ndarray:
    """The position matrix of ``system`` for ``params`` (in PARAMS order)."""
    f = {"cartesian": cartesian, "cylindrical": cylindrical, "spherical": spherical,
         "anthropomorphic": anthropomorphic}[system]
    return f(*[float(x) for x in params], **kw)


def inverse(system: str, p, **kw) -> list[Solution]:
    """Every branch of ``system``'s parameters that reaches p."""
    f = {"cartesian": cartesian_inverse, "cylindrical": cylindrical_inverse,
         "spherical": spherical_inverse, "anthropomorphic": anthropomorphic_inverse}[system]
    return f(p, **kw)


def orientation_part(system: str, params, **kw) -> np.ndarray:
    """The 3x3 rotation a position matrix carries: I, R(z,α), R(z,γ)R(y,β), or the 3R arm's."""
    return forward(system, params, **kw)[:3, :3]


__all__ = [
    "SYSTEMS", "PARAMS", "cartesian", "cartesian_inverse", "cylindrical", "cylindrical_unrotated",
    "cylindrical_inverse", "spherical", "spherical_unrotated", "spherical_inverse",
    "anthropomorphic", "anthropomorphic_inverse", "forward", "inverse", "orientation_part",
    "homogeneous", "rot3",
]
