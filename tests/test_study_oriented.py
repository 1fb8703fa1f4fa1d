"""Layout studies score `boundary_margin` with the tool's orientation (#41): the margin `requirements.boundary_margin`
reads (reach.orient's oriented margin), not the position-only distance to the workspace boundary, which called a
pick retreat safe 644 mm inside the boundary where it fails 160 mm higher with the tool down (a study found 14 of 15
pedestal positions infeasible that this margin had called safe). Reference: the reach verdicts of the pose moved
straight up (the full IK), just below and just beyond the scored margin."""

from __future__ import annotations

import pytest

from cellplan.study.score import score

from .test_oriented_reach import UR10E, pose, reach

RETREAT = UR10E + "targets:\n  - {name: retreat, robot: pal, xyz: [0, -850, 900], rpy: [180, 0, 0]}\n"


def test_a_study_scores_the_boundary_margin_with_the_tools_orientation(tmp_path):
    row = score((RETREAT, str(tmp_path / "pal.yaml"), ["boundary_margin"]))
    m = row["boundary_margin"]  # mm
    assert m is not None and m < 200  # was the position-only 644 mm
    r = reach(RETREAT)

    def up(dz):
        return r.check(pose((0, -850, 900 + dz), (180, 0, 0))[None])[0]

    assert up(m - 3).ok and not up(m + 3).ok  # the tool-down retreat stops being reachable at the margin
