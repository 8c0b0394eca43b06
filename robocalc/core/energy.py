"""K and P of a serial arm from a description of its links (§4.2, (4.70)–(4.74), (4.110)).

Planar arms: :func:`energies` from a short text (below). Spatial arms: :func:`robot_energies`
from a robot file's [[links]] (mass, CoM r̄_i in frame i, inertia), through the frames ⁰T_i and
not the D-terms of route B, so the two routes stay independent.

Each link: a revolute joint (angle q relative to the previous link, plus an offset) or a
prismatic one (slide q along the current direction: a moving base is a first P joint along x),
then a body: a point mass at the link's end, a uniform rod (CoM at l/2, centroidal inertia
ml²/12, so ml²/3 about the joint) or a CoM offset l_c with a centroidal inertia I. A motor at the
joint adds its mass there (carried by the previous link) and its rotor inertia J_m: the book's
model ½J_m q̇_i² (4.92), or the exact rotor speed (the absolute angular velocity of link i).
K = Σ ½m v_c² + ½I ω² (4.71), P = Σ m g h (4.110), gravity −y (up = +y) unless told.
Velocities are sums c·e(ψ) of unit vectors, so v² is Σ c_a c_b cos(ψ_a − ψ_b): K comes out in
the book's form (C2, not S1S12 + C1C12). sympy is imported inside the functions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from robocalc.core.notes import note

BODIES = ("point", "rod", "com", "none")
GRAVITY = ("-y", "+y", "-x", "+x", "none")
ROTORS = ("book", "exact")


@dataclass
class Link:
    """One joint and the body it moves; expressions are sympy objects (or numbers)."""

    joint: str                  # "R" | "P"
    q: str                      # the coordinate's name (the parser's canonical name)
    length: Any = 0             # to the next joint
    mass: Any = 0
    body: str = "point"         # point (mass at the end), rod (uniform), com (lc, I), none
    lc: Any = None              # CoM distance from the joint (body "com")
    inertia: Any = 0            # centroidal moment of inertia (body "com")
    offset: Any = 0             # R: added to the joint angle; P: the slide's direction to the link
    motor_mass: Any = 0         # a motor at this joint, carried by the previous link
    rotor: Any = 0              # its rotor inertia J_m about the joint axis


def energies(links: list[Link], *, gravity: str = "-y", rotor: str = "book", g=None):
    """(K, P) of the planar chain (4.71)–(4.74), (4.110)."""
    import sympy

    from robocalc.core.lagrange import coordinate_symbols
    from robocalc.errors import InputError

    if gravity not in GRAVITY:
        raise InputError(note("energy.gravity", given=gravity, known=", ".join(GRAVITY)))
    if rotor not in ROTORS:
        raise InputError(note("energy.rotor", given=rotor, known=", ".join(ROTORS)))
    g = sympy.Symbol("g") if g is None else g
    names = [ln.q for ln in links]
    q, dq, _ = coordinate_symbols(names)

    def S(x):
        if isinstance(x, str):
            raise TypeError("an expression, not text")
        if isinstance(x, bool) or x is None:
            return sympy.Integer(0)
        if isinstance(x, int):
            return sympy.Integer(x)
        if isinstance(x, float):
            return sympy.nsimplify(x, rational=True) if float(x).is_integer() else sympy.Float(x)
        return x

    def vel(terms):
        """d/dt Σ c e(ψ) = Σ ċ e(ψ) + c ψ̇ e(ψ + π/2)."""
        out = []
        for c, psi in terms:
            cd = sum((sympy.diff(c, x) * v for x, v in zip(q, dq)), sympy.Integer(0))
            pd = sum((sympy.diff(psi, x) * v for x, v in zip(q, dq)), sympy.Integer(0))
            if cd != 0:
                out.append((cd, psi))
            if pd != 0 and c != 0:
                out.append((c * pd, psi + sympy.pi / 2))
        return out

    def sq(vterms):
        return sympy.Add(*[a * b * sympy.cos(pa - pb) for a, pa in vterms for b, pb in vterms])

    def height(terms):
        axis = {"-y": sympy.sin, "+y": lambda x: -sympy.sin(x), "-x": sympy.cos, "+x": lambda x: -sympy.cos(x)}
        if gravity == "none":
            return sympy.Integer(0)
        f = axis[gravity]
        return sympy.Add(*[c * f(psi) for c, psi in terms])

    K = sympy.Integer(0)
    P = sympy.Integer(0)
    joint_terms: list = []         # position of the current joint: Σ c e(ψ)
    phi = sympy.Integer(0)         # direction of the current link
    omega_abs = sympy.Integer(0)   # absolute angular velocity (revolute rates so far)
    for i, ln in enumerate(links):
        if ln.joint not in ("R", "P"):
            raise InputError(note("energy.joint", given=ln.joint))
        if ln.body not in BODIES:
            raise InputError(note("energy.body", given=ln.body, known=", ".join(BODIES)))
        mm, Jm = S(ln.motor_mass), S(ln.rotor)
        # the motor sits at the joint, before the joint moves the link
        if mm != 0:
            K += mm * sq(vel(joint_terms)) / 2
            P += mm * g * height(joint_terms)
        if ln.joint == "R":
            phi = phi + q[i] + S(ln.offset)
            omega_abs = omega_abs + dq[i]
            if Jm != 0:
                K += Jm * (dq[i] if rotor == "book" else omega_abs) ** 2 / 2
        else:
            joint_terms = joint_terms + [(q[i], phi + S(ln.offset))]
            if Jm != 0:
                K += Jm * dq[i] ** 2 / 2
        m, l = S(ln.mass), S(ln.length)
        if ln.body == "point":
            lc, Ic = l, sympy.Integer(0)
        elif ln.body == "rod":
            lc, Ic = l / 2, m * l ** 2 / 12
        elif ln.body == "com":
            lc, Ic = S(ln.lc if ln.lc is not None else 0), S(ln.inertia)
        else:
            lc, Ic = sympy.Integer(0), sympy.Integer(0)
        if m != 0:
            com = joint_terms + ([(lc, phi)] if lc != 0 else [])
            K += m * sq(vel(com)) / 2
            P += m * g * height(com)
        if Ic != 0:
            K += Ic * omega_abs ** 2 / 2
        if l != 0:
            joint_terms = joint_terms + [(l, phi)]
    return sympy.expand(K), sympy.expand(P)


_LINK_KEYS = {"q": "q", "l": "length", "m": "mass", "lc": "lc", "i": "inertia", "offset": "offset",
              "mm": "motor_mass", "jm": "rotor", "body": "body"}


def read_links(text: str, qnames: list[str] | None = None, *, expr, angle, name) -> list[Link]:
    """A description of the links, ``R l=l1 m=m1 rod; P m=m0; R l=l2 m=m2 lc=lc2 I=I2 offset=-90
    mm=m_m2 Jm=J_m2`` (one link per ';' or line). The caller passes robocalc's own parser as
    ``expr`` (text -> sympy expression), ``angle`` (text -> radians, exact) and ``name`` (a
    coordinate's canonical name, or None): the core reads no text itself. Coordinates: ``q=`` or
    ``qnames``, else θi for R and d_i for P."""
    from robocalc.errors import InputError

    canonical = name
    items = [p.strip() for p in text.replace("\n", ";").split(";") if p.strip()]
    if qnames is not None and len(qnames) != len(items):
        raise InputError(note("energy.q_count", n=len(items), k=len(qnames)))
    out = []
    for i, item in enumerate(items, 1):
        words = item.split()
        joint = words[0].upper()
        if joint not in ("R", "P"):
            raise InputError(note("energy.link_joint", i=i, word=words[0]))
        kw = {"joint": joint, "q": qnames[i - 1] if qnames else f"theta{i}" if joint == "R" else f"d{i}"}
        body = None
        for w in words[1:]:
            key = _LINK_KEYS.get(w.split("=", 1)[0].strip().lower()) if "=" in w else None
            if key is None:
                if "=" not in w and w.lower() in BODIES:
                    body = w.lower()
                    continue
                raise InputError(note("energy.link_word", i=i, word=w, keys=", ".join(_LINK_KEYS),
                                      bodies=", ".join(BODIES)))
            v = w.split("=", 1)[1]
            if key == "q":
                c = canonical(v.strip())
                if not isinstance(c, str) or not c.isidentifier():
                    raise InputError(note("energy.link_word", i=i, word=w, keys=", ".join(_LINK_KEYS),
                                          bodies=", ".join(BODIES)))
                if qnames is None:
                    kw["q"] = c
            elif key == "body":
                body = v.strip().lower()
            elif key == "offset":
                kw["offset"] = angle(v)
            else:
                kw[key] = expr(v)
        kw["body"] = body or ("com" if ("lc" in kw or "inertia" in kw) else "point")
        out.append(Link(**kw))
    return out


def _plain(e, rename: dict):
    """The robot's real symbols as the parser's plain ones (route A's coordinates and names)."""
    import sympy

    return e.xreplace({s: rename.get(s.name, sympy.Symbol(s.name)) for s in e.free_symbols})


def coordinate_names(robot) -> list[str]:
    """The coordinates of route A for a robot's joints: θ1 -> theta1, d3 -> d3 (the parser's names)."""
    import re

    out = []
    for i, j in enumerate(robot.joints, 1):
        m = re.fullmatch(r"θ(\d*)", j.name)
        out.append(f"theta{m.group(1) or i}" if m else j.name)
    return out


def robot_energies(robot, names: list[str] | None = None, *, params: dict | None = None,
                   motors: bool = True):
    """(K, P, M) of a robot file's arm, planar or spatial, from its [[links]] (§4.2–4.4):

        K = ½ Σ_i (m_i v_ciᵀ v_ci + ω_iᵀ I_ci ω_i) + ½ Σ_i G_i² J_mi q̇_i²     (4.70), (4.74), (4.92)
        P = −Σ_i m_i gᵀ ⁰T_i r̄_i                                            (4.110)

    with the CoM velocity v_ci = ∂(⁰T_i r̄_i)/∂q · q̇ and ω_i (in frame i) = Σ_{j ≤ i, R} R_iᵀ z_{j-1} q̇_j:
    K = ½ q̇ᵀ M q̇ with M built entry by entry (kept short before K is formed). Coordinates
    ``names`` (default :func:`coordinate_names`); ``params``: values of some of the file's names, the
    others stay symbols. Paul's standard D-H frames, the base included (gravity is in base axes)."""
    import sympy

    from robocalc.core.dynamics import _need_links, _sym_entry
    from robocalc.core.lagrange import coordinate_symbols, simplify
    from robocalc.core.robot import DEFAULT_GRAVITY
    from robocalc.core.symbolic import _A, _exact_transform, _rows, joint_symbols
    from robocalc.errors import InputError

    _need_links(robot)
    params = params or {}
    names = list(names) if names is not None else coordinate_names(robot)
    if len(names) != robot.n:
        raise InputError(note("energy.q_count", n=robot.n, k=len(names)))
    n = robot.n
    q, dq, _ = coordinate_symbols(names)
    rename = {s.name: x for s, x in zip(joint_symbols(robot), q)}
    T = _exact_transform(robot.base) if robot.base is not None else sympy.eye(4)
    T = _plain(T, rename)
    zs = []                                  # z_{i-1} in base axes
    M = sympy.zeros(n, n)
    P = sympy.Integer(0)
    g = sympy.Matrix([_plain(_sym_entry(v, params), rename)
                      for v in (robot.gravity or DEFAULT_GRAVITY)])
    for i, (row, link) in enumerate(zip(_rows(robot, params), robot.links)):
        zs.append(T[:3, 2])
        T = (T * _plain(_A(*row, "standard"), rename)).applyfunc(simplify)
        m = _plain(_sym_entry(link.mass, params), rename)
        c = sympy.Matrix([_plain(_sym_entry(v, params), rename) for v in link.com])
        I6 = [_plain(_sym_entry(v, params), rename) for v in link.inertia]
        Ic = _centroidal(m, c, I6, link.about)
        R = T[:3, :3]
        pc = (R * c + T[:3, 3]).applyfunc(simplify)
        Jv = pc.jacobian(q).applyfunc(simplify)
        Jw = sympy.zeros(3, n)
        for j in range(i + 1):
            if robot.joints[j].revolute:
                Jw[:, j] = (R.T * zs[j]).applyfunc(simplify)
        M += m * Jv.T * Jv + Jw.T * Ic * Jw
        P -= m * (g.T * pc)[0, 0]
    if motors:
        for i, link in enumerate(robot.links):
            M[i, i] += _plain(_sym_entry(link.gear_ratio, params) ** 2
                                 * _sym_entry(link.motor_inertia, params), rename)
    M = M.applyfunc(simplify)
    qd = sympy.Matrix(dq)
    K = sympy.expand((qd.T * M * qd)[0, 0] / 2)
    return K, simplify(P), M


def _centroidal(m, c, I6, about: str):
    """The tensor about the CoM in frame-i axes: as given (``centroid``), or from the book's (4.87)
    moments about the frame axes, Jxx = ∫(y² + z²)dm and products ∫xy dm (``frame``): I_O has
    −∫xy dm off the diagonal, then the parallel-axis theorem back to the CoM."""
    import sympy

    xx, yy, zz, xy, yz, xz = I6
    if about == "frame":
        IO = sympy.Matrix([[xx, -xy, -xz], [-xy, yy, -yz], [-xz, -yz, zz]])
        return IO - m * ((c.T * c)[0, 0] * sympy.eye(3) - c * c.T)
    return sympy.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


__all__ = ["Link", "energies", "read_links", "robot_energies", "coordinate_names", "BODIES", "GRAVITY", "ROTORS"]
