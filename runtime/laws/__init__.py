"""The built-in control laws as law files (docs/laws.md): mic.py, aoc.py, oic.py, and common.py,
the pieces they share. Law files are read by `coopdyn.load_law` (they need CasADi, so nothing
here is imported at run time)."""
