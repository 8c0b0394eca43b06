"""Safety bounds of the parser; change the fields of :data:`LIMITS` to tune them."""

from __future__ import annotations


class Limits:
    """The bounds as class defaults; an instance's fields may be changed (tests, embedders)."""

    max_input: int = 1_000_000      # characters of one argument, file or stdin (1 MB)
    max_expr: int = 100_000         # characters of one scalar, angle or symbolic expression
    max_depth: int = 100            # nesting of (), [], calls, unary signs and powers
    max_number_len: int = 100       # characters of one number literal
    max_exponent: int = 1000        # |n| in 1e<n>, and exact/symbolic powers x^n
    max_entries: int = 10_000       # entries of one vector or matrix
    max_dim: int = 100              # rows and columns of one matrix
    max_exact_bits: int = 40_000    # size of an exact integer/rational built by to_sympy


LIMITS = Limits()
