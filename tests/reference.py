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
