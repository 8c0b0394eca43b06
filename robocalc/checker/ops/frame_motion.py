"""Operations of §3.9: joint motion → frame motion, D = J·D_q → Δ → dT → T_new, with a given J
(Example 3.15, exercise 3.5), by the book's recipe or the exact one (J read as the §3.7
point-velocity Jacobian). D_q is radians for R joints: a ``vector`` argument is plain numbers."""

from __future__ import annotations

from robocalc.checker.ops.base import table
from robocalc.errors import InputError

OPERATIONS, op = table()

_WHAT = ("D", "Delta", "dT", "T_new", "T_Delta")


@op("frame_motion.given", J="matrix", dq="vector", T="matrix", what="str", rows="strings?", recipe="str?")
def _given(J, dq, T, what, rows=None, recipe="book"):
    """D (the rows J gives), Δ (3.56), dT = Δ·T (3.54), T_new = T + dT (3.62) or ᵀΔ (3.69) from a given
    J, D_q and T (§3.9); recipe "book" (D straight into Δ) or "exact" ([[I,[p]×],[0,I]]·J)."""
    from robocalc.core import frame_motion as fm

    if what not in _WHAT:
        raise InputError(f"'what' is one of {', '.join(_WHAT)}, not {what!r}")
    res = fm.frame_motion(J, dq, T, recipe=recipe or "book", rows=rows)
    m = res.chosen
    if what == "D":
        return m.D[res.rows]
    return getattr(m, what)
