"""Pure mathematics of the book, one concept a module: no printing, no typer, no file I/O.

numpy for numbers; sympy only inside the functions that need symbols (imported lazily,
so that a numeric command starts fast).
"""
