"""What a simulation run is given besides the cell: the motion plan (every robot's poses solved once), the speed
plan (moves slowed down for reduced-speed zones) and the pauses (presence scenarios).

The motion plan is built once per cell run and read by every simulation of it: the slow-down rounds and the
presence scenarios re-time moves, they never re-solve a pose. Its poses are solved in one batched IK call
per robot ([K5]); each step's joint solution is then picked by the branch rule of docs/simulate.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model import schema as S


@dataclass(frozen=True)
class Pause:
    """A stop of ``seconds`` before a robot's first step of a unit, and why (a presence scenario)."""

    seconds: float
    reason: str


@dataclass(frozen=True)
class InterferencePlan:
    """Interference zones (method.md §15) and the moves that may enter each (decided by the cell run's zone check
    over intervals): zone → its robots; (zone, robot) → ids of the moves that may be inside, and of those that end
    inside (a grip or dwell after them is inside too). Move ids are the motion plan's own moves, shared by every
    simulation of a run."""

    robots: dict[str, tuple[str, ...]] = field(default_factory=dict)
    inside: dict[tuple[str, str], frozenset] = field(default_factory=dict)
    end_inside: dict[tuple[str, str], frozenset] = field(default_factory=dict)
    start_inside: frozenset = frozenset()  # (zone, robot) pairs whose robot stands in the zone before it moves


@dataclass(frozen=True)
class SpeedPlan:
    """The moves re-timed for reduced-speed zones (method.md §16): robot → {move key: sim.retime.SpeedCap}. A move
    not named runs at its programmed speed; a named one keeps its path and is slowed only where its caps say (the
    stretch inside a zone, with the slowing down before it and the speeding up after). The keys are the moves'
    ``key`` (sim.program.ProgramBuilder)."""

    caps: dict = field(default_factory=dict)

    def slowed(self, changes: dict) -> SpeedPlan:
        """A new plan with the caps of ``changes`` (robot → {move key: SpeedCap}) merged in (the smaller cap)."""
        out = {r: dict(m) for r, m in self.caps.items()}
        for robot, moves in changes.items():
            for key, cap in moves.items():
                mine = out.setdefault(robot, {})
                mine[key] = cap.merged(mine.get(key))
        return SpeedPlan(out)

    @property
    def factors(self) -> dict:
        """Robot → {move key: the lowest rate its caps ask for} (the CP314 summary)."""
        return {r: {k: c.lowest for k, c in m.items()} for r, m in self.caps.items()}


class MotionPlan:
    """Every robot's program builder for one cell and PTP profile: the solved poses (IK once per pose, batched)
    and the moves built so far, shared by every simulation of the cell run."""

    def __init__(self, cell: S.Cell, profile: str = "trapezoid"):
        from .program import ProgramBuilder

        self.cell, self.profile = cell, profile
        self.robots = [r for r in cell.robots if r.program or any(t.robot == r.name for t in cell.tasks)]
        self.builders = {r.name: ProgramBuilder(cell, r, profile) for r in self.robots}

    def builder(self, robot: str):
        """The :class:`sim.program.ProgramBuilder` of ``robot``."""
        return self.builders[robot]

    def planned(self) -> dict[str, dict[bytes, np.ndarray]]:
        """Robot -> {sim.program.pose_key(world TCP pose): the joints its program moves to at that pose}: the
        solutions the simulation used (reach reports these, so its margins are the simulated pose's)."""
        return {name: dict(b.chosen) for name, b in self.builders.items()}

    @property
    def solved(self) -> int:
        """How many distinct poses were solved (IK calls made, batched)."""
        return sum(b.poses_solved for b in self.builders.values())
