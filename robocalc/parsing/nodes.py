"""AST of the safe parser. Sums and products are n-ary, so a long ``1+1+...`` stays shallow."""

from __future__ import annotations

from dataclasses import dataclass, field


class Node:
    """Base class of expression nodes; ``line`` and ``col`` are 1-based."""

    __slots__ = ()


@dataclass(slots=True)
class Num(Node):
    text: str           # the literal as written, used for exact values ("0.5" -> 1/2)
    value: float
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Const(Node):
    name: str           # "pi" or "e"
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Sym(Node):
    name: str           # canonical name, e.g. "theta1"
    raw: str = ""       # as written, e.g. "θ1" or "q1"
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Neg(Node):
    operand: Node
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Add(Node):
    terms: list[Node] = field(default_factory=list)
    signs: list[int] = field(default_factory=list)     # +1 / -1 for each term
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Mul(Node):
    factors: list[Node] = field(default_factory=list)
    ops: list[str] = field(default_factory=list)       # "*" or "/" for each factor
    locs: list[tuple[int, int]] = field(default_factory=list)  # (line, col) of each operator
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Pow(Node):
    base: Node
    exp: Node
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Call(Node):
    name: str           # canonical function name ("tan" for "tg")
    args: list[Node] = field(default_factory=list)
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class Unit(Node):
    operand: Node
    unit: str           # "deg" or "rad"
    line: int = 1
    col: int = 1


@dataclass(slots=True)
class ListVal:
    """A bracketed list ``[...]``: rows of items (nodes or nested lists). Not an expression."""

    rows: list[list]
    line: int = 1
    col: int = 1


def where(line: int, col: int) -> str:
    return f"at column {col}" if line == 1 else f"at line {line}, column {col}"
