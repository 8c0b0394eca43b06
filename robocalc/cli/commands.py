"""The one table of command modules: which module of ``robocalc.cli`` registers which top-level
commands, in help order.

``robocalc.cli`` loads only the module of the command typed (start-up time matters) and all of
them for ``--help``; tests check the table against what each module's ``register(app)`` adds and
against the README. To add a command family: write ``robocalc/cli/<name>.py`` with
``register(app)`` and add one line here.
"""

from __future__ import annotations

COMMANDS: list[tuple[str, list[str]]] = [
    ("transform", ["point", "trans", "rot", "chain", "apply", "inverse", "axis-angle"]),
    ("frame", ["frame"]),                                   # frame check / complete / solve
    ("rotation", ["euler", "rpy", "angles", "convert"]),
    ("quaternion", ["quat"]),                               # quat mul / conj / ...
    ("coords", ["coords", "pose"]),                         # coords cartesian / cylindrical / ...
    ("robot", ["robots", "fk", "dh"]),
    ("ik", ["ik"]),
    ("differential", ["delta"]),                            # Δ (3.56), --apply, --relative-to, --from
    ("jacobian", ["jacobian"]),                             # chapter 3: J of a robot or a mapping
    ("frame_motion", ["diff-motion"]),                      # §3.9: D = J·D_q -> Δ -> dT -> T_new
    ("rates", ["velocity", "joint-rates"]),                # §3.10
    ("singularities", ["singularities"]),                   # §3.11: det J = 0 solved, or measures at --at Q
    ("lagrange", ["lagrange"]),                             # §4.2–4.5: τ, M, V, G, C from K and P (route A)
    ("dynamics", ["dynamics", "simulate"]),                 # §4.4: D-H dynamics (Uicker–Paul), Newton–Euler, simulation
    ("statics", ["statics", "wrench"]),                     # §4.5–4.6: τ = JᵀF, a wrench in another frame
    ("trajectory", ["traj"]),                               # chapter 5: traj poly / linear / cubic / … / line / taylor
    ("workspace", ["workspace"]),                           # §1.12: reach of an arm over its joint limits, --plot
    ("exercise", ["exercise"]),                             # exercise list / show / template
    ("checker", ["check", "grade", "key"]),
]

#: module names in help order
COMMAND_MODULES: list[str] = [module for module, _ in COMMANDS]
#: top-level command name -> the module that registers it
COMMAND_INDEX: dict[str, str] = {name: module for module, names in COMMANDS for name in names}
