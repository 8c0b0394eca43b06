"""``robocalc traj linear|…``: one polynomial per joint (§5.5.1–5.5.3): the named families.

Values are joint values as typed (degrees for a revolute joint, as the book plans them): a
polynomial is linear in its data, so the core keeps them in the user's unit and ``--exact`` keeps
plain numbers as fractions. Several joints at once: ``traj linear 15,0 45,90 --tf 10``.
"""

from __future__ import annotations

from typing import Optional

import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.trajectory import AT, PLOT, SAMPLES, TIME, emit_trajectories, exact_number, number
from robocalc.errors import InputError

i18n.register({
    "tp.linear": {"en": "linear trajectory q(t) = q0 + (qf − q0)(t − t0)/(tf − t0) (5.6)",
                  "mk": "линеарна траекторија q(t) = q0 + (qf − q0)(t − t0)/(tf − t0) (5.6)"},
    "tp.linear_note": {"en": "q̇ is constant, so q̈ is infinite at the ends (a velocity jump from and to rest)",
                       "mk": "q̇ е константна, па q̈ е бесконечно на краевите (скок во брзината од и до мирување)"},
    "tp.joints_differ": {"en": "{a} has {n} joint values and {b} has {m}",
                         "mk": "{a} има {n} вредности на зглобови, а {b} има {m}"},
})


def _joint_values(text: str, exact: bool) -> list:
    """One or more joint values: ``15`` or ``15,0,30``."""
    from robocalc.cli.read import split_top

    parts = [p for p in split_top(text.strip().strip("[]"), ", ") if p.strip()]
    return [exact_number(p) if exact else number(p) for p in parts]


def joint_lists(named: dict[str, str], exact: bool) -> dict[str, list]:
    """Each named argument as a list of joint values, all of one length (a scalar is repeated)."""
    vals = {k: _joint_values(v, exact) for k, v in named.items()}
    n = max(len(v) for v in vals.values())
    for k, v in vals.items():
        if len(v) == 1 and n > 1:
            vals[k] = v * n
    first = next(iter(vals))
    for k, v in vals.items():
        if len(v) != n:
            raise InputError(i18n.t("tp.joints_differ", a=first, n=n, b=k, m=len(v)))
    return vals


def register(traj_app: typer.Typer) -> None:
    @traj_app.command("linear")
    def linear_cmd(
        q0: str = typer.Argument(..., help="Start value(s), e.g. 15 or 15,0."),
        qf: str = typer.Argument(..., help="End value(s)."),
        tf: str = typer.Option(..., "--tf", help="End time t_f."),
        t0: str = typer.Option("0", "--t0", help="Start time t_0."),
        samples: int = SAMPLES, at: Optional[str] = AT, time: str = TIME, plot: Optional[str] = PLOT,
    ) -> None:
        """Linear interpolation q(t) (5.6), example 5.1."""
        from robocalc.core import joint_polynomials as J

        exact = options.current.exact
        v = joint_lists({"q0": q0, "qf": qf}, exact)
        T0, TF = (exact_number(t0), exact_number(tf)) if exact else (number(t0), number(tf))
        trajs = [J.linear(a, b, TF, T0, exact=exact) for a, b in zip(v["q0"], v["qf"])]
        emit_trajectories(trajs, i18n.t("tp.linear"), samples=samples, at=at, time=time, plot=plot,
                          notes=[i18n.t("tp.linear_note")])
