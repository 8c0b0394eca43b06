"""The book's notation: C1 = cos θ1, S23 = sin(θ2+θ3), q1/th1/θ1 = θ1, qd1 = θ̇1, L1, d3, α2."""

from __future__ import annotations

import re

_THETADD = re.compile(r"(?:qdd|ddq|thdd|ddth|thetadd|ddtheta|θ\u0308|Θ\u0308)_?([0-9]+)$", re.I)
_THETAD = re.compile(r"(?:qd|dq|thd|dth|thetad|dtheta|θ\u0307|Θ\u0307)_?([0-9]+)$", re.I)
_THETA = re.compile(r"(?:q|th|theta|θ|Θ)_?([0-9]+)$", re.I)
_TRIG = re.compile(r"([cCsS])([1-9]+)$")
_LINK = re.compile(r"(l|d|a|alpha|α)_?([0-9]+)$", re.I)


def canonical(name: str) -> str | tuple[str, list[str]]:
    """Canonical variable name, or ``(func, [theta names])`` for C12-style shorthand."""
    for pat, stem in ((_THETADD, "thetadd"), (_THETAD, "thetad"), (_THETA, "theta")):
        m = pat.match(name)
        if m:
            return f"{stem}{int(m.group(1))}"
    m = _TRIG.match(name)
    if m:
        func = "cos" if m.group(1) in "cC" else "sin"
        return func, [f"theta{d}" for d in m.group(2)]
    m = _LINK.match(name)
    if m:
        stem = m.group(1).lower()
        return f"{'alpha' if stem in ('alpha', 'α') else stem}{int(m.group(2))}"
    return _GREEK.get(name, name)


#: a Greek letter written as itself names the variable spelled out (φ = phi, as θ1 = theta1)
_GREEK = {"θ": "theta", "Θ": "theta", "φ": "phi", "ϕ": "phi", "Φ": "phi", "ψ": "psi", "Ψ": "psi",
          "α": "alpha", "β": "beta", "γ": "gamma"}
