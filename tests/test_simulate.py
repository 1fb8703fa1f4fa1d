"""Cycle simulation (method.md §6): profiles against closed forms and ruckig, cycle times worked by hand."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cellplan.model import parse_cell
from cellplan.sim import motion as M
from cellplan.sim.simulate import simulate

from .conftest import CELLS


# --------------------------------------------------------------------------- #
# [P1]

def test_p1_durations_closed_forms():
    # trapezoid: |dq| = 2 ≥ v²/a = 0.5 → 2/1 + 1/2 = 2.5 s; triangle: |dq| = 0.2 → 2·sqrt(0.2/2)
    assert M.trapezoid_time(2.0, 1.0, 2.0) == pytest.approx(2.5)
    assert M.trapezoid_time(-0.2, 1.0, 2.0) == pytest.approx(2 * math.sqrt(0.1))


def test_p1_positions_and_velocities():
    p = M.ptp([0.0, 1.0], [2.0, 0.5], [1.0, 1.0], [2.0, 2.0])
    assert p.duration == pytest.approx(2.5)
    t = np.linspace(0, p.duration, 2001)
    q, qd = p.at(t)
    # joint 1: t_c = v/a = 0.5 s; q(t) = a t²/2, then a t_c (t - t_c/2), then q_f - a (t - t_f)²/2
    a, tc, T = 2.0, 0.5, 2.5
    ref = np.where(t <= tc, a * t * t / 2, np.where(t <= T - tc, a * tc * (t - tc / 2), 2.0 - a * (t - T) ** 2 / 2))
    assert np.max(np.abs(q[:, 0] - ref)) < 1e-12
    # joint 2 runs its own acceleration over the same 2.5 s: [P1] t_c = T/2 - sqrt((T² a - 4|dq|)/a)/2
    tc2 = T / 2 - 0.5 * math.sqrt((T * T * 2.0 - 4 * 0.5) / 2.0)
    assert p.tc[1] == pytest.approx(tc2)
    assert q[-1] == pytest.approx([2.0, 0.5]) and np.allclose(qd[[0, -1]], 0)
    assert np.max(np.abs(qd[:, 0])) == pytest.approx(1.0) and np.max(np.abs(qd[:, 1])) < 1.0
    # the velocity is the derivative of the position
    assert np.max(np.abs(np.gradient(q[:, 1], t) - qd[:, 1])) < 5e-3


@pytest.mark.parametrize("seed", range(5))
def test_ptp_duration_equals_ruckig_with_a_huge_jerk(seed):
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(seed)
    q0, q1 = rng.uniform(-3, 3, 6), rng.uniform(-3, 3, 6)
    v, a = rng.uniform(0.5, 3, 6), rng.uniform(1, 10, 6)
    ours = M.ptp(q0, q1, v, a).duration
    T, _ = M.ptp_jerk_limited(q0, q1, v, a, np.full(6, 1e9))
    assert abs(ours - T) < 1e-3
    assert ruckig is not None


def test_jerk_limited_is_ruckigs_time_optimal_profile():
    pytest.importorskip("ruckig")
    from ruckig import InputParameter, Result, Ruckig, Trajectory

    q0, q1, v, a, j = [0.0, 0.0], [1.0, -0.4], [1.0, 2.0], [2.0, 2.0], [10.0, 10.0]
    T, at = M.ptp_jerk_limited(q0, q1, v, a, j)
    inp = InputParameter(2)
    inp.current_position, inp.target_position = q0, q1
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = v, a, j
    tr = Trajectory(2)
    assert Ruckig(2).calculate(inp, tr) == Result.Working
    assert T == pytest.approx(tr.duration)  # joint 1 is the slowest: the synchronised duration is its own
    q, _ = at([0.0, T])
    assert q[0] == pytest.approx(q0) and q[1] == pytest.approx(q1)


# --------------------------------------------------------------------------- #
# [P2]

def test_p2_via_points_continuity_rest_and_error():
    vp = M.via_points([0, 2, 4, 7], [0.0, 1.0, 0.3, 2.0], 3.0)
    t = np.linspace(0, 7, 70001)
    q, qd = vp.at(t)
    assert q[0] == 0.0 and qd[0] == 0.0 and q[-1] == pytest.approx(2.0) and abs(qd[-1]) < 1e-12
    assert np.max(np.abs(np.diff(q))) < 1e-3 and np.max(np.abs(np.diff(qd))) <= 3.0 * 1e-4 + 1e-12  # C1
    for k in (1, 2):  # e_k = q_k − q(t_k) = −(v_{k,k+1} − v_{k−1,k})·Δt_k/8
        assert vp.q[k] - vp.at([vp.t[k]])[0][0] == pytest.approx(vp.via_error(k))
    # first segment: v_12 = (q_2 − q_1)/(t_2 − t_1 − Δt_1/2) with Δt_1 from its closed form
    dt1 = 2 - math.sqrt(4 - 2 * 1.0 / 3.0)
    assert vp.dt[0] == pytest.approx(dt1) and vp.v[0] == pytest.approx(1.0 / (2 - dt1 / 2))
    with pytest.raises(ValueError):
        M.via_points([0, 1], [0, 5], 1.0)  # too small an acceleration for the segment


# --------------------------------------------------------------------------- #
# hand-worked cycles on a gantry whose axes move 1 m/s, 2 m/s²

GANTRY = """
cell: {{name: hand}}
robots:
  - name: g
    kinematics:
      vector:
        joints:
          - {{name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
          - {{name: y, type: T, e: y, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
          - {{name: z, type: T, e: z, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}}
    max_tcp_speed: 1000 mm/s
    home: [0, 0, 0]
    tool: {{gripper: jaw}}
grippers:
  - {{name: jaw, kind: two_finger_parallel, close_time: 0.3 s, open_time: 0.2 s}}
{extra}
targets:
  - {{name: drop, xyz: [1000, 200, 0]}}
tasks:
  - {{name: move, robot: g, from: {source}, to: drop}}
"""


def _gantry(source="fixture", extra=None):
    extra = extra or "feeders:\n  - {name: fixture, kind: fixture_table, picks: [{xyz: [0, 0, 0]}]}"
    res = parse_cell(GANTRY.format(extra=extra, source=source))
    assert res.ok, [f.text() for f in res.errors]
    return res.cell


def test_gantry_pick_and_place_cycle_by_hand():
    # pick→drop: x moves 1 m (1/1 + 1/2 = 1.5 s), y 0.2 m in the same 1.5 s; back the same; grip 0.3, release 0.2
    r = simulate(_gantry(), units=6)
    assert r.cycle_time == pytest.approx(1.5 + 0.2 + 1.5 + 0.3) and r.steady
    assert r.first_unit == pytest.approx(0.3 + 1.5 + 0.2)  # home is the pick: grip, move, release
    assert r.robots["g"].waiting == 0


def test_a_starving_conveyor_makes_the_robot_wait_the_arrival_gap():
    extra = ("conveyors:\n  - {name: belt, kind: belt, path: [[-300, 0, 0], [2000, 0, 0]], speed: 100 mm/s, "
             "spacing: 500, stops: [{name: s, at: 300}]}")
    r = simulate(_gantry("belt.s", extra), units=6)
    assert r.cycle_time == pytest.approx(5.0)  # a part every 500 mm / 100 mm/s, the robot needs 3.5 s
    waits = [e for e in r.entries if e.kind == "wait" and e.unit >= 2]
    assert waits and all(e.end - e.start == pytest.approx(5.0 - 3.5) for e in waits)
    first = next(e for e in r.entries if e.kind == "wait")
    assert first.end == pytest.approx(3.0) and first.waits_for == "part at belt.s"  # 300 mm at 100 mm/s


def test_a_feeder_reload_by_hand():
    extra = ("feeders:\n  - {name: fixture, kind: fixture_table, capacity: 3, reload_time: 10 s, "
             "picks: [{xyz: [0, 0, 0]}]}")
    r = simulate(_gantry("fixture", extra), units=12)
    # after the 3rd grip: 1.5 + 0.2 + 1.5 = 3.2 s back at the feeder, the refill (10 s) started at that grip's end
    assert r.cycle_time == pytest.approx((3 * 3.5 + 10 - 3.2) / 3) and r.steady
    reloads = [e for e in r.entries if e.kind == "reload"]
    assert len(reloads) == 3 and all(e.end - e.start == pytest.approx(10.0) for e in reloads)


TABLE = """
cell: {name: table}
robots:
  - name: a
    base: {xyz: [-1500, 0, 0]}
    kinematics: &gantry
      vector:
        joints:
          - {name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: y, type: T, e: y, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: z, type: T, e: z, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
    home: [0, 0, 0]
    tool: {gripper: jaw}
  - name: b
    base: {xyz: [2000, 0, 0]}
    kinematics: *gantry
    home: [-1500, 0, 0]
    tool: {gripper: jaw}
grippers:
  - {name: jaw, kind: two_finger_parallel, close_time: 0.3 s, open_time: 0.2 s}
feeders:
  - {name: fixture, kind: fixture_table, pose: {xyz: [-1500, 0, 0]}, picks: [{xyz: [0, 0, 0]}]}
  - name: turntable
    kind: rotating_table
    table: {positions: 2, radius: 500, index_time: 4 s, work_position: 1}
targets:
  - {name: load, relative_to: turntable, xyz: [-500, 0, 0]}
  - {name: out, xyz: [1500, 0, 0]}
tasks:
  - {name: load_table, robot: a, from: fixture, to: load}
  - {name: unload_table, robot: b, from: turntable, to: out}
"""


def test_two_robots_handshake_on_a_rotating_table_by_hand():
    res = parse_cell(TABLE)
    assert res.ok, [f.text() for f in res.errors]
    r = simulate(res.cell, units=8)
    # the table indexes (4 s) when a's release (0.2 s) and b's grip (0.3 s) are done; both robots are back
    # 3.5 s after they started there, so the 4 s index binds: cycle = 0.3 + 4 = 4.3 s
    assert r.cycle_time == pytest.approx(4.3) and r.steady
    idx = [e for e in r.entries if e.kind == "index"]
    assert all(e.end - e.start == pytest.approx(4.0) for e in idx)
    assert r.bottleneck in ("turntable", "b")
    assert any(w == "turntable indexing" for w, _ in r.robots["a"].waits)


# --------------------------------------------------------------------------- #
# linear moves, example cells, the command

def test_linear_moves_stay_on_the_line_within_joint_speed_limits():
    from cellplan.load import require_checked

    cell = require_checked(CELLS / "dual_arm_conveyor.yaml")
    r = simulate(cell, units=2)
    checked = 0
    for name, steps in r.programs.items():
        b = r.builders[name]
        for s in steps:
            if s.kind != "linear" or s.duration <= 0:
                continue
            t = np.linspace(0, s.duration, 200)
            q, qd = s.move.at(t)
            p = b.kin.tcp(q)[:, :3, 3]
            a, c = p[0], p[-1]
            u = (c - a) / np.linalg.norm(c - a)
            dev = np.linalg.norm((p - a) - np.outer((p - a) @ u, u), axis=1)
            assert dev.max() < 1e-5  # < 0.01 mm
            assert np.all(np.abs(qd) <= b.lim.velocity * (1 + 1e-6))
            checked += 1
    assert checked >= 8


@pytest.mark.parametrize("name", ["dual_arm_conveyor.yaml", "gantry_palletizing.yaml", "scara_flashlight.yaml",
                                  "reach_verdicts.yaml"])
def test_every_example_cell_simulates(run, name):
    r = run("simulate", CELLS / name, "--json", "--units", "5")
    d = json.loads(r.stdout)
    assert d["cycle_time_s"] > 0 and d["timeline"]
    # the timing holds and every motion is certified collision-free, every safety distance kept
    assert not [f for f in d["findings"] if f["severity"] == "error"], d["findings"]
    # certified on the geometry checked; the bodies it does not enclose (skeleton capsules of template arms, a
    # gripper without shapes) are named, and then the cell is not called certified (CP316 warnings)
    assert r.exit_code == 0 and d["collisions"] == [] and d["certified"] == (not d["certified_except"]), r.output
    warned = {b for f in d["findings"] if f["code"] == "CP316" for b in f["message"].split(":")[0].split(", ")}
    assert warned == set(d["certified_except"])
    r = run("simulate", CELLS / name, "--json", "--units", "5", "--collision", "off")
    assert r.exit_code == 0 and json.loads(r.stdout)["collisions"] == []


def test_takt_missed_is_a_located_finding_and_exit_1(run):
    r = run("simulate", CELLS / "invalid" / "takt_missed.yaml", "--units", "6")
    assert r.exit_code == 1 and "CP304" in r.output and "misses the takt" in r.output


def test_same_cell_same_bytes_and_outputs(run, tmp_path):
    a = run("simulate", CELLS / "dual_arm_conveyor.yaml", "--json", "--units", "4").stdout
    b = run("simulate", CELLS / "dual_arm_conveyor.yaml", "--json", "--units", "4").stdout
    assert a == b
    g, t = tmp_path / "g.png", tmp_path / "t.csv"
    r = run("simulate", CELLS / "dual_arm_conveyor.yaml", "--units", "3", "--gantt", g, "--trajectory", t,
            "--sample", "10ms", "--collision", "off")
    assert r.exit_code == 0 and g.read_bytes().startswith(b"\x89PNG")
    head = t.read_text().splitlines()
    assert head[0] == "t_s,robot,q1,q2,q3,q4,q5,q6,x_mm,y_mm,z_mm" and len(head) > 100


APPROACH = GANTRY.replace("to: drop}}", "to: drop, approach: 200, retreat: 200, blend: {blend}}}")


def _approach_cell(blend, source="fixture", extra=None):
    extra = extra or "feeders:\n  - {name: fixture, kind: fixture_table, picks: [{xyz: [0, 0, 0]}]}"
    res = parse_cell(APPROACH.format(extra=extra, source=source, blend=blend))
    assert res.ok, [f.text() for f in res.errors]
    return res.cell


def test_blend_flies_by_the_approach_points():
    stop = simulate(_approach_cell(0), units=6)
    fly = simulate(_approach_cell(50), units=6)
    assert fly.cycle_time < stop.cycle_time - 0.05  # the fly-by saves time at the four approach/retreat points
    # never more than the moves spend within the blend radius: four points, both moves at most half
    overlaps = [s.overlap for s in fly.programs["g"] if s.unit == 3]
    assert stop.cycle_time - fly.cycle_time == pytest.approx(sum(overlaps), abs=1e-9)
    assert all(o <= 0.5 * s.duration + 1e-12 for o, s in zip(overlaps, fly.programs["g"]))


def test_signal_latency_is_added_to_the_waits_and_reported():
    extra = ("conveyors:\n  - {name: belt, kind: belt, path: [[-300, 0, 0], [2000, 0, 0]], speed: 100 mm/s, "
             "spacing: 500, stops: [{name: s, at: 300}], latency: {sensor: 20 ms, scan: 10 ms}}")
    r = simulate(_gantry("belt.s", extra), units=6)
    plain = simulate(_gantry("belt.s", extra.replace(", latency: {sensor: 20 ms, scan: 10 ms}", "")), units=6)
    assert r.cycle_time == pytest.approx(5.0)  # the arrival period still sets the pace
    assert r.first_unit == pytest.approx(plain.first_unit + 0.03)  # every part is known 30 ms late
    first = next(e for e in r.entries if e.kind == "wait")
    assert first.end == pytest.approx(3.03) and "+30 ms signal" in first.waits_for
    assert r.latency["g"] == pytest.approx(0.03 * 6)  # reported separately: 30 ms in each of the six waits


PROGRAMS = """
cell: {name: handshake}
robots:
  - name: a
    kinematics: &gantry
      vector:
        joints:
          - {name: x, type: T, e: x, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: y, type: T, e: y, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
          - {name: z, type: T, e: z, limits: [-5000, 5000], velocity: 1000, acceleration: 2000}
    home: [0, 0, 0]
    tool: {gripper: jaw}
    program:
      - grip: true
      - move: {to: handover}
      - release: true
      - set: ready
      - move: {joints: [0, 0, 0]}
  - name: b
    base: {xyz: [0, 3000, 0]}
    kinematics: *gantry
    home: [1000, -2000, 0]
    tool: {gripper: jaw}
    program:
      - wait: ready
      - grip: true
      - dwell: 2 s
      - release: true
grippers:
  - {name: jaw, kind: two_finger_parallel, close_time: 0.3 s, open_time: 0.2 s}
targets:
  - {name: handover, xyz: [1000, 1000, 0]}
"""


def test_explicit_programs_with_a_signal_handshake_by_hand():
    res = parse_cell(PROGRAMS)
    assert res.ok, [f.text() for f in res.errors]
    r = simulate(res.cell, units=5)
    # a: grip 0.3, move x 1 m and y 1 m (1.5 s), release 0.2, set, back (1.5 s): 3.5 s a unit
    # b waits for `ready` (a's release end), grips 0.3, dwells 2, releases 0.2: 2.5 s, within a's 3.5 s
    assert r.cycle_time == pytest.approx(3.5) and r.steady
    sets = [e for e in r.entries if e.lane == "a" and "set ready" in e.step]
    gets = [e for e in r.entries if e.lane == "b" and e.kind == "grip"]
    assert [g.start for g in gets] == pytest.approx([s.end for s in sets])
    assert r.robots["b"].waits[0][0] == "signal ready"


def test_program_references_are_checked(run, tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text(PROGRAMS.replace("wait: ready", "wait: redy").replace("to: handover", "to: handovr"))
    r = run("validate", p)
    assert r.exit_code == 1 and r.output.count("CP102") == 2 and "did you mean `ready`" in r.output


def test_ptp_keeps_the_arm_configuration_it_is_in():
    """From a pose on one IK branch, the next target is taken on that branch even when another branch's
    solution needs a (slightly) smaller largest joint change: here 146° on the same branch against 145.5°
    on another one (a shoulder flip), worked out from the solutions themselves."""
    from cellplan.kinematics import chain as K
    from cellplan.kinematics import ik
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.sim.moves import branch_of, nearest_solution

    cell = parse_cell("robots:\n  - {name: a, model: ur5e}\n").cell
    ch = robot_kinematics(cell.robots[0], cell).chain
    q_ref = np.radians([-56, -72, 103, 59, 90, 34.0])
    q_goal = q_ref + np.radians([146, 10, -8, 0, 0, 0])
    T = K.fk(ch, q_goal)
    here = branch_of(ch, q_ref)
    assert here and branch_of(ch, q_goal) == here
    every = [(float(np.max(np.abs(q - q_ref))), s.branch, q) for s in ik.solve(ch, T[None], reference=q_ref)[0].solutions
             for q in ik.turn_variants(ch, s.joints)]
    smallest = min(every, key=lambda x: x[0])
    assert smallest[1] != here  # the nearest solution overall is on another branch ...
    q = nearest_solution(ch, T, q_ref)
    assert branch_of(ch, q) == here  # ... and is not taken
    assert np.allclose(K.fk(ch, q), T, atol=1e-9)
    assert math.degrees(np.max(np.abs(q - q_ref))) == pytest.approx(146.0, abs=1e-6)
    assert math.degrees(smallest[0]) < 146.0


def test_a_target_off_the_branch_takes_another_one():
    """A SCARA's elbow-left pose whose target only the other elbow reaches within the joint limits."""
    from cellplan.kinematics import chain as K
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.sim.moves import branch_of, nearest_solution

    cell = parse_cell("robots:\n  - {name: a, model: scara}\n").cell
    ch = robot_kinematics(cell.robots[0], cell).chain
    lo, hi = np.asarray(ch.lower), np.asarray(ch.upper)
    q_ref = np.where(ch.revolute, 0.0, (lo + hi) / 2)
    q_ref[1] = 0.6 * hi[1]  # elbow bent one way
    q_goal = q_ref.copy()
    q_goal[1] = 0.6 * lo[1]  # the other way
    q_goal[0] = lo[0] + 0.05  # near the first joint's limit: the mirrored elbow of this pose is out of its range
    T = K.fk(ch, q_goal)
    q = nearest_solution(ch, T, q_ref)
    assert q is not None and np.allclose(K.fk(ch, q), T, atol=1e-9)
    assert branch_of(ch, q_ref) and branch_of(ch, q) != branch_of(ch, q_ref)


def test_steady_cycle_leaves_out_the_drain_of_the_last_units():
    """Finish intervals 4 s apart after a start-up, the last unit 1 s early (nothing follows it): 4 s, steady;
    a 4/3 s alternation with the same drain: 3.5 s; no rhythm at all: the mean of the second half, not steady."""
    from cellplan.sim.simulate import steady_cycle

    def ends(gaps):
        return list(np.cumsum([10.0] + gaps))

    assert steady_cycle(ends([5, 4, 4, 4, 4, 4, 4, 4, 4, 3])) == (pytest.approx(4.0), True)
    assert steady_cycle(ends([4, 3] * 6 + [2.5])) == (pytest.approx(3.5), True)
    assert steady_cycle(ends([4, 4, 4, 4, 4, 4, 4, 4])) == (pytest.approx(4.0), True)  # no drain: as before
    t, steady = steady_cycle(ends([1, 7, 2, 9, 3, 3.5, 8, 1.5, 6, 2]))
    assert not steady and t == pytest.approx(np.mean([3.5, 8, 1.5, 6, 2]))


def test_a_robot_s_time_adds_up_to_the_run_with_fly_bys():
    # new-user try: busy time summed the blended moves' overlaps twice (right: 82.00 + 72.33 + 0 s in a 152.26 s run)
    from cellplan.model import load_cell

    from .conftest import CELLS

    r = simulate(load_cell(CELLS / "handover_buffer.yaml").cell)
    assert any(e.kind != "wait" and f.kind != "wait" and e.lane == f.lane and f.start < e.end - 1e-9 and e.id < f.id
               and f.start >= e.start for e, f in zip(r.entries, r.entries[1:]))  # blended moves overlap
    for name, u in r.robots.items():
        assert u.busy + u.waiting + u.idle == pytest.approx(r.makespan, abs=1e-9), name
