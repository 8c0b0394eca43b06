"""robocalc: calculator and exercise checker for "Вовед во роботиката" (Lazarevska, 2021).

The package is layered: ``robocalc.core`` holds the pure mathematics (numpy for numbers,
sympy only where symbols are asked for), ``robocalc.parsing`` the safe input parser,
``robocalc.checker`` the exercise checker, and ``robocalc.cli`` the thin typer layer.
"""

__version__ = "0.1.0"
