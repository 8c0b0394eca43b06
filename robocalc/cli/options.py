"""Options shared by every command (``--json``, ``--precision``, ``--exact``, ...).

They may stand anywhere on the command line: ``main`` moves them in front of the
sub-command, where the root callback reads them into :data:`current`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class Options:
    json: bool = False
    precision: int = 4
    precision_given: bool = False
    exact: bool = False
    steps: bool = False
    lang: str | None = None
    rad: bool = False        # bare angles in input, and angles in output, are radians
    force: bool = False      # go on with a not-quite-orthonormal matrix (book's rounding)


current = Options()

# flag -> takes a value?
GLOBAL_FLAGS: dict[str, bool] = {
    "--json": False,
    "--precision": True,
    "--exact": False,
    "--steps": False,
    "--lang": True,
    "--rad": False,
    "--force": False,
}


def hoist_global_flags(argv: list[str]) -> list[str]:
    """Move the shared flags (wherever typed) to the front, before the sub-command.

    ``--`` ends option processing, as usual; values after it are left alone.
    """
    front: list[str] = []
    rest: list[str] = []
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg == "--":
            rest.extend(argv[i:])
            break
        name = arg.split("=", 1)[0]
        if name in GLOBAL_FLAGS:
            front.append(arg)
            if GLOBAL_FLAGS[name] and "=" not in arg and i + 1 < len(argv):
                front.append(argv[i + 1])
                i += 1
        else:
            rest.append(arg)
        i += 1
    return front + rest
