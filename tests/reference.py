"""Independent reference matrices for the tests, written out from the book's definitions
(2.44)–(2.46) and (2.29) rather than taken from robocalc, so that the tests check the code."""

import math
import re
import tomllib

import numpy as np


def Rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _h(R):
    T = np.eye(4)
    T[:3, :3] = R
    return T


def rotx(t):
    """4x4 Rot(x, t)."""
    return _h(Rx(t))


def roty(t):
    return _h(Ry(t))


def rotz(t):
    return _h(Rz(t))


def trans(x, y, z):
    """4x4 Trans(x, y, z) (2.29)."""
    T = np.eye(4)
    T[:3, 3] = x, y, z
    return T


def robot_rows(path):
    """(type, θ, d, a, α) of each joint, read straight from a robot TOML file (radians, lengths;
    the joint variable's column holds its constant offset) — not through robocalc's loader."""
    import tomllib

    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    params = data.get("params", {})

    def val(v):
        if isinstance(v, str):
            return -params[v[1:]] if v.startswith("-") else params[v]
        return float(v)

    rows = []
    for row in data["joints"]:
        off = row.get("offset", 0)
        if row.get("type", "R") == "R":
            rows.append(("R", math.radians(off), val(row.get("d", 0)), val(row.get("a", 0)), math.radians(row["alpha"])))
        else:
            rows.append(("P", math.radians(row.get("theta", 0)), off, val(row.get("a", 0)), math.radians(row["alpha"])))
    return rows


# ---------------------------------------------------------------- key files compared by value

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _text_and_numbers(s: str) -> tuple[str, list[float]]:
    """A string split into its text (numbers replaced by '#') and its numbers."""
    return _NUMBER.sub("#", s), [float(m) for m in _NUMBER.findall(s)]


def key_differences(a_text: str, b_text: str, *, rel: float = 1e-9, abs_: float = 1e-9) -> list[str]:
    """Where two answer files (TOML) differ, numbers compared with a tolerance (the last bits of
    numpy's trigonometry differ between CPUs), everything else exactly. Empty when they agree."""
    a, b = tomllib.loads(a_text), tomllib.loads(b_text)
    out: list[str] = []

    def walk(x, y, path):
        if isinstance(x, dict) and isinstance(y, dict):
            for k in sorted(set(x) | set(y)):
                if k not in x or k not in y:
                    out.append(f"{path}.{k}: only in {'second' if k not in x else 'first'}")
                else:
                    walk(x[k], y[k], f"{path}.{k}")
        elif isinstance(x, list) and isinstance(y, list):
            if len(x) != len(y):
                out.append(f"{path}: {len(x)} vs {len(y)} items")
            for i, (u, v) in enumerate(zip(x, y)):
                walk(u, v, f"{path}[{i}]")
        elif isinstance(x, str) and isinstance(y, str):
            (tx, nx), (ty, ny) = _text_and_numbers(x), _text_and_numbers(y)
            if tx != ty or len(nx) != len(ny) or not all(
                    math.isclose(u, v, rel_tol=rel, abs_tol=abs_) for u, v in zip(nx, ny)):
                out.append(f"{path}: {x!r} vs {y!r}")
        elif isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
            if not math.isclose(x, y, rel_tol=rel, abs_tol=abs_):
                out.append(f"{path}: {x!r} vs {y!r}")
        elif x != y:
            out.append(f"{path}: {x!r} vs {y!r}")

    walk(a, b, "")
    return out


# ---------------------------------------------------------------- D-H product

def dh_A(th, d, a, al):
    """A_i of (2.189), written out independently of robocalc.core.dh."""
    ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(al), math.sin(al)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


def dh_fk(rows):
    """A_1·A_2·…·A_n of rows (θ, d, a, α) in radians and lengths."""
    T = np.eye(4)
    for r in rows:
        T = T @ dh_A(*r)
    return T


def random_q(robot, rng):
    """Random joint values: revolute in (−π, π), prismatic in (0.05, 1.2)."""
    q = rng.uniform(-math.pi, math.pi, robot.n)
    for i, j in enumerate(robot.joints):
        if not j.revolute:
            q[i] = rng.uniform(0.05, 1.2)
    return q


# ---------------------------------------------------------------- printed output compared by value

_PRINTED = re.compile(r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+−]?\d+)?")


def _printed_close(u: str, v: str) -> bool:
    """Two printed numbers agree as another CPU may print them: within one unit of the last digit
    shown, and any two rounding-level numbers (|x| < 1e-9, residuals like 2e-16) agree."""
    x, y = (float(w.replace("−", "-")) for w in (u, v))
    if abs(x) < 1e-9 and abs(y) < 1e-9:
        return True
    digits = min(len(w.split(".")[1].split("e")[0].split("E")[0]) if "." in w else 0 for w in (u, v))
    if "e" in (u + v).lower():
        return math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-12)
    if digits == 0:
        return x == y
    return math.isclose(x, y, rel_tol=1e-9, abs_tol=1.01 * 10.0 ** -digits)


def same_output(a: str, b: str) -> bool:
    """Two outputs are the same but for the last bits of their numbers: the text between the
    numbers equal to the letter, the numbers by :func:`_printed_close`."""
    na, nb = _PRINTED.findall(a), _PRINTED.findall(b)
    return (_PRINTED.sub("#", a) == _PRINTED.sub("#", b) and len(na) == len(nb)
            and all(_printed_close(u, v) for u, v in zip(na, nb)))


# Exercise 3.7a (3P3R) as a modified D-H robot file whose ⁰T6 is the printed one (issue 10)
EX37A = """name = "ex37a"
convention = "modified"
base = [[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]
joints = [
  { type = "P", theta = 180, a = 0, alpha = 0, name = "d1" },
  { type = "P", theta = 90, a = 0, alpha = 90, name = "d2" },
  { type = "P", theta = 0, a = 0, alpha = 90, name = "d3" },
  { type = "R", a = 0, alpha = -90, name = "θ4" },
  { type = "R", a = 0, alpha = 90, name = "θ5" },
  { type = "R", a = 0, alpha = -90, name = "θ6" },
]
"""


# ---------------------------------------------------------------- chapter 4, route A (issue 11)

def _ch4_refs() -> dict:
    import json
    from pathlib import Path

    return json.loads((Path(__file__).resolve().parent / "data" / "ch4_lagrange_refs.json").read_text(encoding="utf-8"))


#: the ch4 digest's reference expressions (sympy syntax, q1/dq1/ddq1), computed there independently
CH4 = _ch4_refs()


def equivalent(a, b, rename=None, n=16, seed=3) -> bool:
    """robocalc's own equivalence of two expressions: both read by the safe parser and evaluated at
    seeded points; ``rename`` maps names of ``b`` onto names of ``a`` (a reference's q1 that is x)."""
    from robocalc import parsing

    na = parsing.parse_expression(str(a), shorthand=True)
    nb = parsing.parse_expression(str(b), shorthand=True)
    rename = rename or {}
    rng = np.random.default_rng(seed)
    env = {}
    for name in sorted(parsing.free_symbols(na) | {rename.get(s, s) for s in parsing.free_symbols(nb)}):
        angle = name.startswith("theta") and "d" not in name[5:]
        env[name] = rng.uniform(-math.pi, math.pi, n) if angle else \
            rng.uniform(0.2, 2.0, n) * (1 if name[0] in "mlgIJk" else rng.choice([-1, 1], n))
    envb = dict(env)
    for s, t in rename.items():
        if t in env:
            envb[s] = env[t]
    va = np.broadcast_to(parsing.evaluate(na, env), (n,))
    vb = np.broadcast_to(parsing.evaluate(nb, envb), (n,))
    return bool(np.allclose(va, vb, rtol=1e-9, atol=1e-9))


#: example 4.7's links in the robot TOML format: the book's pseudo-inertias (4.124) given as moments
#: about the frame axes (Jxx = 0, Jyy = Jzz = ml²/3), r̄ = [−l/2, 0, 0], actuator inertias I1act, I2act
EX47_LINKS_TOML = """[[links]]
mass = "m1"
com = ["-l/2", 0, 0]
inertia = [0, "m1*l^2/3", "m1*l^2/3", 0, 0, 0]
about = "frame"
motor_inertia = "I1act"
[[links]]
mass = "m2"
com = ["-l/2", 0, 0]
inertia = [0, "m2*l^2/3", "m2*l^2/3", 0, 0, 0]
about = "frame"
motor_inertia = "I2act"
"""
