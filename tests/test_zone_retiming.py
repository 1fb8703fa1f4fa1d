"""Reduced speed only inside the zone (method.md §16, #35): a move that crosses a reduced-speed zone keeps its path
and its own profile outside; it slows before it enters (at its acceleration limit), crosses at the limit and
speeds up after it leaves. References: the closed form of method.md §16 worked by hand for a gantry axis, the
retimed motion sampled every 10 µs, and the base move's own samples outside the slowed stretch."""

from __future__ import annotations

import numpy as np
import pytest

from cellplan.model import parse_cell
from cellplan.run import RunOptions, run_cell
from cellplan.sim.retime import RetimedMove, SpeedCap, retime
from cellplan.sim.moves import Limits, joint_move


def gantry(zone: str, q1: float = 2000) -> str:
    """A one-axis gantry along x (1,000 mm/s, 2,000 mm/s²) from 0 to ``q1`` mm, its TCP at the carriage."""
    return f"""
robots:
  - name: g
    kinematics:
      vector:
        joints: [{{name: x, type: T, e: x, limits: [0, 3000], velocity: 1000, acceleration: 2000}}]
        end: [0, 0, 0]
    home: [0]
    program:
      - move: {{joints: [{q1}]}}
obstacles:
  - {{name: far, kind: box, size: [10, 10, 10], pose: {{xyz: [0, 0, -3000]}}}}
safety:
  zones:
{zone}
cycle: {{units: 1}}
"""


def cell_of(text):
    res = parse_cell(text)
    assert not res.errors, res.errors
    return res.cell


SLAB = "    - {name: slab, rule: reduced_speed, box: [[900, -500, -500], [1100, 500, 500]], speed: 250 mm/s}"


def test_a_gantry_crossing_a_slab_by_hand():
    # hand-worked [P1]: 2 m at v = 1 m/s, a = 2 m/s²: T = 2/1 + 1/2 = 2.5 s, cruising over 0.25..1.75 m, so the
    # 200 mm slab at 0.9..1.1 m is crossed at cruise. Slowed to v_z = 0.25 m/s only there, the extra time is
    # L/v_z − L/v + (v − v_z)²/(a·v) = 0.8 − 0.2 + 0.28125 = 0.88125 s (method.md §16); a move slowed as a whole
    # would take 2/0.25 + 0.25/2 = 8.125 s.
    run = run_cell(cell_of(gantry(SLAB)), RunOptions(collision="off"))
    (z,) = run.safety.zones
    assert z.verdict == "pass"
    base_T, extra_hand, lower = 2.5, 0.88125, 0.2 / 0.25 - 0.2
    extra = run.sim.makespan - base_T
    # with the re-timing's stated margins: crossing at CAP_MARGIN of the limit, over the slab widened on each side by
    # one zone sample (PERIOD) and one knot's reach (REACH · GRID) of the base move at 1 m/s
    from cellplan.safety.zones import CAP_MARGIN, PERIOD
    from cellplan.sim.retime import GRID, REACH

    vz, L2 = 0.25 * CAP_MARGIN, 0.2 + 2 * (PERIOD + REACH * GRID) * 1.0
    extra_margins = L2 / vz - L2 / 1.0 + (1.0 - vz) ** 2 / (2.0 * 1.0)
    assert lower < extra_hand - 1e-6 <= extra <= extra_margins + 1e-6, (extra, extra_hand, extra_margins)
    (st,) = [s for s in run.sim.programs["g"] if s.move is not None]
    mv = st.move
    assert isinstance(mv, RetimedMove)
    t = np.arange(0.0, mv.duration, 1e-5)
    q, _ = mv.at(t)
    x = q[:, 0]
    v = np.diff(x) / 1e-5
    inside = (x[:-1] >= 0.9) & (x[:-1] <= 1.1)
    assert v[inside].max() <= 0.25  # never over the limit inside, sampled every 10 µs
    assert v[inside].min() >= 0.24  # and it crosses at the limit, not slower
    # before it slows down (0.9 − 0.234 m: the braking distance from 1 to 0.25 m/s) the move is the base move
    base = mv.base
    early = t < 0.6
    qb, _ = base.at(t[early])
    assert np.allclose(q[early], qb, atol=1e-9)
    # the path is the same: every position the base passes, the re-timed move passes
    assert x.min() == pytest.approx(0.0) and x.max() == pytest.approx(2.0)
    acc = np.diff(v) / 1e-5
    assert np.abs(acc).max() <= 2.0 * 1.02  # the axis' acceleration limit (1e-5 differences: 2 % slack)


def test_outside_the_zone_the_move_keeps_its_time():
    # the slab beyond the move's end: never entered, nothing re-timed
    far = SLAB.replace("[[900, -500, -500], [1100, 500, 500]]", "[[2500, -500, -500], [2700, 500, 500]]")
    run = run_cell(cell_of(gantry(far)), RunOptions(collision="off"))
    assert run.sim.makespan == pytest.approx(2.5)
    assert not run.speed.caps


def test_retime_keeps_the_base_where_nothing_is_capped_and_slows_where_it_is():
    lim = Limits(np.array([2.0]), np.array([8.0]), None, 1.0, 4.0)
    mv = joint_move(np.array([0.0]), np.array([2.0]), lim)
    assert retime(mv, SpeedCap.of([], []), mv.at, lim.acceleration) is mv
    assert retime(mv, SpeedCap.of([0.5], [1.0]), mv.at, lim.acceleration) is mv
    pts = np.arange(0.5, 0.6, 0.002)
    slow = retime(mv, SpeedCap.of(pts, np.full(len(pts), 0.5)), mv.at, lim.acceleration)
    assert slow.duration > mv.duration
    # the [C1] protocol: the variation bounds of the re-timed move hold (measured on a fine sampling)
    t = np.linspace(0, slow.duration, 301)
    q, _ = slow.at(t)
    W = slow.sample_variations(t, q)
    fine = slow.at(np.linspace(0, slow.duration, 30001))[0]
    meas = np.abs(np.diff(fine[::100], axis=0))
    assert np.all(W >= meas - 1e-9)
    X, Qd, Qdd = slow.rate_bounds()
    tt = np.linspace(0, slow.duration, 20001)
    _, qd = slow.at(tt)
    assert np.abs(qd).max() <= Qd.max() + 1e-9
    assert np.abs(np.diff(qd[:, 0]) / np.diff(tt)).max() <= Qdd.max() + 1e-6
