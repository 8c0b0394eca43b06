"""Independent reference matrices for the tests, written out from the book's definitions
(2.44)–(2.46) and (2.29) rather than taken from robocalc, so that the tests check the code."""

import math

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
