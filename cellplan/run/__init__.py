"""One cell run: the pipeline every command that simulates goes through (check, simulate, sweep, the cell report).

load (cellplan.model) → motion plan (every pose solved once, sim.plan) → simulate → zones and the slow-down rounds
→ presence scenarios → safety (certified collisions, ISO 13855, ISO/TS 15066) → a typed :class:`CellRun`.
Pure: no printing, no file I/O; the analyses it calls know nothing of it (ARCHITECTURE.md).
"""

from .cell import SLOW_ROUNDS, CellRun, RunOptions, run_cell

__all__ = ["SLOW_ROUNDS", "CellRun", "RunOptions", "run_cell"]
