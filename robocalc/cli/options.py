"""Options shared by every command (``--json``, ``--precision``, ``--exact``, ...).

They may stand anywhere on the command line: ``main`` moves them in front of the
sub-command, where the root callback reads them into :data:`current`.
"""

from __future__ import annotations

# plain classes, not dataclasses: every command imports this module, and making a dataclass
# costs ~0.7 ms of start-up each (issue 9 item 3)
class Options:
    """The shared options of one command line (set by the root callback)."""

    _FIELDS = {"json": False, "precision": 4, "precision_given": False, "exact": False, "steps": False,
               "lang": None,
               "rad": False,      # bare angles in input, and angles in output, are radians
               "force": False}    # go on with a not-quite-orthonormal matrix (book's rounding)

    def __init__(self, **values):
        unknown = set(values) - set(self._FIELDS)
        if unknown:
            raise TypeError(f"unknown options: {sorted(unknown)}")
        for name, default in self._FIELDS.items():
            setattr(self, name, values.get(name, default))

    def __eq__(self, other):
        return type(other) is Options and vars(self) == vars(other)

    def __repr__(self) -> str:
        return "Options(" + ", ".join(f"{k}={v!r}" for k, v in vars(self).items()) + ")"


current = Options()


class SharedOption:
    """An option every command takes, anywhere on the line (declared once, in SHARED_OPTIONS)."""

    __slots__ = ("flag", "dest", "help", "value", "metavar", "limits")

    def __init__(self, flag: str, dest: str, help: str, value: type | None = None, metavar: str = "",
                 limits: tuple[int, int] | None = None):
        self.flag = flag                  # --json
        self.dest = dest                  # the Options field it sets
        self.help = help                  # help text (en)
        self.value = value                # the type of its value (int, str); None for a switch
        self.metavar = metavar
        self.limits = limits

    @property
    def takes_value(self) -> bool:
        return self.value is not None


#: the shared options, in help order: the root callback, the argv hoisting and every
#: sub-command's --help are made from this table
SHARED_OPTIONS: tuple[SharedOption, ...] = (
    SharedOption("--json", "json", "Print JSON (stable shape) instead of tables."),
    SharedOption("--precision", "precision", "Digits after the decimal point (default 4).", int, "N", (0, 17)),
    SharedOption("--exact", "exact", "Exact values (√3/2, π/6) where they exist."),
    SharedOption("--steps", "steps", "Show the intermediate results of the book's method."),
    SharedOption("--lang", "lang", "en or mk (default: $ROBOCALC_LANG or en).", str, "LANG"),
    SharedOption("--rad", "rad", "Bare angles (input and output) are radians."),
    SharedOption("--force", "force", "Accept a not-quite-orthonormal matrix (book's rounding)."),
)

# flag -> takes a value?
GLOBAL_FLAGS: dict[str, bool] = {o.flag: o.takes_value for o in SHARED_OPTIONS}


def apply(values: dict) -> None:
    """Set :data:`current` from the shared options' parsed values ({dest: value})."""
    o = current
    for opt in SHARED_OPTIONS:
        v = values.get(opt.dest)
        if opt.dest == "precision":
            if v is not None:
                o.precision, o.precision_given = v, True
        else:
            setattr(o, opt.dest, v if opt.takes_value else bool(v))


def help_epilog() -> str:
    """The shared options as a paragraph for every sub-command's --help (one option a line)."""
    names = [f"{o.flag} {o.metavar}" if o.takes_value else o.flag for o in SHARED_OPTIONS]
    width = max(map(len, names))
    lines = ["Shared options (anywhere on the line):"]
    lines += [f"{name.ljust(width)}  {o.help}" for name, o in zip(names, SHARED_OPTIONS)]
    return "\n".join(lines)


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
