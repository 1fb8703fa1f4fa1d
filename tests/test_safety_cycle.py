"""Safety in the simulated cycle: ISO 13855 / ISO/TS 15066 formulas by hand, reduced-speed, monitored and
forbidden zones on a swinging arm with closed-form times, curtain distances against the swept volume,
presence scenarios."""

from __future__ import annotations

import math

import numpy as np

import pytest

from cellplan.model import parse_cell
from cellplan.safety.iso13855 import iso13855_device_distance, separation_distance
from cellplan.run import RunOptions, run_cell


def analyse(cell, mode="certified"):
    """The cell run's cycle and safety report (cellplan.run), as the commands get them."""
    run = run_cell(cell, RunOptions(collision=mode))
    return run.sim, run.safety

from .test_collision import arm_cell, ptp_time_of

FAR = "  - {name: far, kind: box, size: [10, 10, 10], pose: {xyz: [0, 0, -3000]}}"


def cell_of(text):
    res = parse_cell(text)
    assert not res.errors, res.errors
    return res.cell


@pytest.mark.parametrize("kind, kw, mm", [
    ("multi_beam", {}, 1600 * 0.2 + 850),
    ("single_beam", {}, 1600 * 0.2 + 1200),
    ("mat", {}, 1600 * 0.2 + 1200),
    ("parallel", {"height": 0.5}, 1600 * 0.2 + 1200 - 0.4 * 500),
    ("parallel", {"height": 1.0}, 1600 * 0.2 + 850),  # 1200 - 400 = 800 < 850: C at least 850 mm
    ("curtain", {"d": 0.014}, 2000 * 0.2),  # C = 0, 400 mm ≤ 500 mm
    ("curtain", {"d": 0.030}, 500),  # 2000·0.2 + 8·16 = 528 > 500, so 1600·0.2 + 128 = 448, raised to 500
])
def test_iso13855_device_kinds(kind, kw, mm):
    assert iso13855_device_distance(kind, 0.2, **kw) * 1e3 == pytest.approx(mm)


def test_iso13855_2024_edition_adds_z():
    a = iso13855_device_distance("multi_beam", 0.2)
    assert iso13855_device_distance("multi_beam", 0.2, edition="2024", Z=0.1) == pytest.approx(a + 0.1)
    assert iso13855_device_distance("multi_beam", 0.2, edition="2010", Z=0.1) == pytest.approx(a)
    with pytest.raises(ValueError):
        iso13855_device_distance("multi_beam", 0.2, edition="2019")


def test_separation_distance_by_hand():
    # 2000 mm/s gives 2·0.4 + 0.1 + 0.2 = 1.1 m > 0.5 m, so 1600 mm/s: 1.6·0.4 + 1·0.1 + 0.2 = 0.94 m
    assert separation_distance(1.0, 0.1, 0.3, 0.2) == pytest.approx(0.94)
    # slow and short: 2·0.15 + 0 + 0.05 = 0.35 m < 0.5 m stays at 2000 mm/s
    assert separation_distance(0.0, 0.05, 0.1, 0.05) == pytest.approx(0.35)
    assert separation_distance(0.5, 0.1, 0.2, 0.1, C=0.05, Z_d=0.02, Z_r=0.01, v_human=1.6) == pytest.approx(
        1.6 * 0.3 + 0.05 + 0.1 + 0.05 + 0.03)


def zone_cell(rule, box, extra_zone=""):
    z = f"safety:\n  zones:\n    - {{name: z, rule: {rule}, box: {box}{extra_zone}}}\n"
    return arm_cell(FAR, -30, 30, extra=z)


def test_reduced_speed_zone_slows_the_move_down():
    # the tip reaches ω·R = 10 rad/s · 1 m; inside the zone (x 0.9..1.1 m) it must stay at 250 mm/s
    cell = cell_of(zone_cell("reduced_speed", "[[900, -600, -100], [1100, 600, 100]]"))
    res, rep = analyse(cell, mode="off")
    z = rep.zones[0]
    assert z.verdict == "pass" and 0.2 < z.max_speed <= 0.25 * (1 + 1e-6)
    assert any(f.code == "CP314" for f in rep.findings)
    free, _ = analyse(cell_of(arm_cell(FAR, -30, 30)), mode="off")
    assert res.makespan > free.makespan * 5  # the whole swing lies in the zone: it runs at a fortieth of the speed


def test_monitored_zone_entry_times():
    # the tip enters y ≥ 0 at θ = 0 and leaves y ≤ sin 10° at θ = 10°
    y1 = math.sin(math.radians(10)) * 1000
    cell = cell_of(zone_cell("monitored", f"[[900, 0, -100], [1100, {y1}, 100]]"))
    _, rep = analyse(cell, mode="off")
    (robot, body, a, b), = rep.zones[0].entries
    assert robot == "arm" and body == "TCP"
    assert a == pytest.approx(ptp_time_of(0.0, -30, 30), abs=2.5e-3)
    assert b == pytest.approx(ptp_time_of(10.0, -30, 30), abs=2.5e-3)


def test_forbidden_zone_entry_is_certified():
    cell = cell_of(zone_cell("forbidden", "[[900, 300, -100], [1100, 600, 100]]"))
    _, rep = analyse(cell)
    (c,) = rep.collision.zone_entries
    assert c.a == "arm/link1" and c.b == "z"
    # the 10 mm tip sphere meets y = 0.3 m when sin θ = 0.29
    assert c.time == pytest.approx(ptp_time_of(math.degrees(math.asin(0.29)), -30, 30), abs=1e-3)
    assert any(f.code == "CP311" for f in rep.findings)


CURTAIN = """safety:
  light_curtains:
    - {{name: lc, posts: [[1300, -1000], [1300, 1000]], height: 1500, resolution: 14, response_time: 20 ms,
       protects: arm}}
"""


@pytest.mark.parametrize("stop_mm, verdict", [(0, "pass"), (100, "fail")])
def test_curtain_distance_against_the_swept_volume(stop_mm, verdict):
    # the tip sphere reaches x = 1.01 m at θ = 0: 290 mm from the curtain; S = 2000 · (0.02 + 0.1) = 240 mm
    text = arm_cell(FAR, -30, 30, extra=CURTAIN.format()).replace(
        "    home: [-30]", f"    home: [-30]\n    stopping: {{time: 0.1 s, distance: {stop_mm}}}")
    _, rep = analyse(cell_of(text))
    (d,) = rep.distances
    assert d.required == pytest.approx(0.240)
    # a proven lower bound of the nearest approach, within 1 % (+ 0.05 mm) of the true 289.5 mm (290 mm to the
    # curtain's plane, less half the 1 mm sheet it is modelled as)
    assert 0.2895 * 0.99 - 5e-5 <= d.actual + stop_mm / 1e3 <= 0.2895 + 1e-6
    assert d.verdict == verdict and d.body == "arm/link1"
    assert any(f.code == "CP315" for f in rep.findings) == (verdict == "fail")


def test_presence_scenario_cycle_time():
    # one swing each way per unit; a stop of 3 s + 0.2 s stopping + 0.5 s restart every 2 units adds 1.85 s per unit
    text = arm_cell(FAR, -30, 30, extra=CURTAIN.format() + """scenarios:
  - {name: loading, device: lc, every: 2, duration: 3 s, restart_delay: 0.5 s}
""").replace("    home: [-30]", "    home: [-30]\n    stopping: {time: 0.2 s}").replace(
        "      - move: {joints: [30]}", "      - move: {joints: [30]}\n      - move: {joints: [-30]}").replace(
        "cycle: {units: 1}", "cycle: {units: 8}")
    res, rep = analyse(cell_of(text), mode="off")
    (sc,) = rep.scenarios
    name, ct, lost = sc.name, sc.cycle_time, sc.lost
    assert name == "loading" and lost == pytest.approx(3.7)
    assert ct == pytest.approx(res.cycle_time + 3.7 / 2, abs=1e-6)


def test_cli_collision_is_located_at_the_obstacle_and_figures(run, tmp_path):
    px, py = math.cos(math.radians(10)) * 1000, math.sin(math.radians(10)) * 1000
    post = f"  - {{name: post, kind: cylinder, radius: 20, length: 500, pose: {{xyz: [{px}, {py}, 0]}}}}"
    f = tmp_path / "arm.yaml"
    f.write_text(arm_cell(FAR + "\n" + post, -30, 30))
    line = next(i for i, t in enumerate(f.read_text().splitlines(), 1) if "name: post" in t)
    lay, cl = tmp_path / "lay.png", tmp_path / "cl.svg"
    r = run("simulate", f, "--layout", lay, "--clearance-plot", cl)
    assert r.exit_code == 1
    assert f"{f}:{line}:" in r.output and "CP310" in r.output and "arm/link1 touches post" in r.output
    assert lay.read_bytes().startswith(b"\x89PNG") and b"<svg" in cl.read_bytes()
    r = run("simulate", f, "--json", "--collision", "discrete", "--sample", "10ms")
    import json

    d = json.loads(r.stdout)
    assert d["collision_mode"] == "discrete" and d["certified"] is False
    assert run("simulate", f, "--collision", "maybe").exit_code == 2
    f.write_text(arm_cell(FAR, -30, 30))
    r = run("simulate", f, "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 0 and d["certified"] is True and d["collisions"] == []


def test_thin_reduced_speed_zone_crossed_fast_is_found():
    # the tip crosses a 1 mm slab (y 0..1 mm) at about 10 m/s: 0.1 ms inside, between two 2 ms samples; the interval
    # bound finds the entry, so the move is slowed down to the 250 mm/s the zone allows
    cell = cell_of(zone_cell("reduced_speed", "[[900, 0, -100], [1100, 1, 100]]"))
    _, rep = analyse(cell, mode="off")
    z = rep.zones[0]
    assert z.entries and z.max_speed > 0.2
    assert z.verdict == "pass" and z.max_speed <= 0.25 * (1 + 1e-6)
    assert any(f.code == "CP314" for f in rep.findings)


def test_thin_monitored_zone_entry_time():
    cell = cell_of(zone_cell("monitored", "[[900, 0, -100], [1100, 1, 100]]"))
    _, rep = analyse(cell, mode="off")
    (robot, body, a, b), = rep.zones[0].entries
    assert robot == "arm" and body == "TCP"
    assert a == pytest.approx(ptp_time_of(0.0, -30, 30), abs=1e-4)  # found between the samples


def test_forbidden_zone_entered_by_the_tcp_beyond_the_shapes():
    # the TCP sits 200 mm beyond the tip sphere (end at 1200 mm, the sphere at 1000 mm); the zone (x 1150..1250,
    # y ≥ 300 mm) is met by the TCP at sin θ = 0.25 and never by the sphere
    text = zone_cell("forbidden", "[[1150, 300, -100], [1250, 600, 100]]").replace("end: [1000, 0, 0]",
                                                                                  "end: [1200, 0, 0]")
    for mode in ("certified", "off"):
        _, rep = analyse(cell_of(text), mode=mode)
        assert not rep.collision.zone_entries  # the shapes never enter
        (f,) = [f for f in rep.findings if f.code == "CP311"]
        assert "TCP" in f.message and f.element == ("zone", "z")
        t = float(f.message.split(" at ")[1].split(" s")[0])
        assert t == pytest.approx(ptp_time_of(math.degrees(math.asin(0.25)), -30, 30), abs=2.5e-3)
        assert rep.zones[0].verdict == "fail"


def test_zone_distance_by_hand_and_against_the_point_test():
    from cellplan.safety.keepout import KeepOut

    box = KeepOut("b", "zone", np.eye(4), "box", (0.1, 0.2, 0.3))
    d = box.distance([[0.0, 0.0, 0.0], [0.4, 0.0, 0.0], [0.4, 0.6, 0.0], [0.1, 0.2, 0.3]])
    assert d == pytest.approx([0.0, 0.3, 0.5, 0.0])  # inside; 0.3 off a face; (0.3, 0.4) off an edge: 0.5
    prism = KeepOut("p", "zone", np.eye(4), "prism", ([(0, 0), (1, 0), (0, 1)], (0.0, 0.5)))
    assert prism.distance([[1.0, 1.0, 0.2], [0.2, 0.2, 0.9], [-0.3, -0.4, 0.25]]) == pytest.approx(
        [math.sqrt(0.5), 0.4, 0.5])
    rng = np.random.default_rng(3)
    pts = rng.uniform(-1.5, 1.5, (2000, 3))
    for ko in (box, prism, KeepOut("c", "zone", np.eye(4), "cylinder", (0.3, 0.2)),
               KeepOut("s", "zone", np.eye(4), "sphere", (0.4,)), KeepOut("k", "zone", np.eye(4), "capsule", (0.2, 0.3))):
        d = ko.distance(pts)
        assert np.array_equal(d <= 0, ko.contains(pts))
        # a point d away cannot reach the body by moving less than d: every neighbour within d/2 is still outside
        step = rng.normal(size=pts.shape)
        step *= (d / 2 / np.linalg.norm(step, axis=1))[:, None]
        assert not ko.contains(pts + step)[d > 1e-9].any()


@pytest.mark.parametrize("kind, kw", [("curtain", {"d": 0.014}), ("curtain", {"d": 0.030}), ("curtain", {"d": 0.05}),
                                      ("curtain", {"d": 0.014, "T": 0.02}), ("multi_beam", {}), ("mat", {}),
                                      ("parallel", {"height": 0.5}), ("single_beam", {})])
def test_iso13855_terms_rebuild_s(kind, kw):
    """The terms a report states (K, C, the floor) give back S: S = max(K·T + C, floor)."""
    from cellplan.safety.iso13855 import iso13855_terms

    T = kw.pop("T", 0.2)
    K, C, floor = iso13855_terms(kind, T, **kw)
    assert max(K * T + C, floor or 0.0) == pytest.approx(iso13855_device_distance(kind, T, **kw))


def test_speed_peak_between_samples_inside_a_reduced_speed_zone_is_found():
    # a triangular PTP of 2.646° (hand-worked [P1]: T = 2·sqrt(dq/a) = 42 ms) peaks at ω = a·T/2 = 2.199 rad/s, i.e.
    # 2.199 m/s at the 1 m tip, at t = 21 ms: between the 2 ms samples (20 and 22 ms, both 2.094 m/s). The zone holds the
    # whole swing and allows 2.15 m/s: the samples alone would pass it.
    from cellplan.safety.zones import zone_report
    from cellplan.sim.simulate import simulate
    from cellplan.sim.track import robot_tracks

    a = math.radians(6000.0)
    peak = a * 0.021 * 1.0
    text = zone_cell("reduced_speed", "[[900, -100, -100], [1100, 100, 100]]", ", speed: 2150").replace(
        "home: [-1.323]", "home: [-1.323]")
    cell = cell_of(text.replace("[-30]", "[-1.323]").replace("[30]", "[1.323]"))
    res = simulate(cell)
    (z,) = zone_report(cell, res, robot_tracks(res))
    assert peak - 1e-6 <= z.max_speed <= peak + 2.15e-3 + 1e-6  # a proven bound, within 0.1 % of the limit
    assert z.verdict == "fail" and z.fast_moves
    run = run_cell(cell, RunOptions(collision="off"))
    assert any(f.code == "CP314" for f in run.safety.findings) and run.safety.zones[0].verdict == "pass"
    # the slowed move, sampled every 10 µs (finite differences of the joint angle × the 1 m radius)
    (seg,) = [s for s in robot_tracks(run.sim)["arm"].segments if s.end - s.start > 0]
    t = np.arange(0.0, seg.end - seg.start, 1e-5)
    q, _ = seg.move.at(t)
    assert np.max(np.abs(np.diff(q[:, 0])) / 1e-5) <= 2.15 * (1 + 1e-6)


def test_forbidden_zone_entered_by_the_tool_line_of_a_shapeless_gripper():
    # a gripper without shapes, its TCP 200 mm along the flange's z: the line from the flange (z = 0) to the TCP
    # (z = 200 mm) crosses the zone (z 50..150 mm, y ≥ 300 mm) at sin θ = 0.3, where neither the TCP, the flange nor
    # the tip sphere ever is
    text = zone_cell("forbidden", "[[900, 300, 50], [1100, 600, 150]]").replace(
        "    home:", "    tool: {gripper: g}\n    home:") + (
        "grippers:\n  - {name: g, kind: two_finger_parallel, payload: 1 kg, mass: 0.5 kg, stroke: 10, "
        "tcp: {xyz: [0, 0, 200]}}\n")
    for mode in ("certified", "off"):
        _, rep = analyse(cell_of(text), mode=mode)
        (f,) = [f for f in rep.findings if f.code == "CP311"]
        assert "tool line" in f.message, f.message
        t = float(f.message.split(" at ")[1].split(" s")[0])
        assert t == pytest.approx(ptp_time_of(math.degrees(math.asin(0.3)), -30, 30), abs=2.5e-3)
    # the same cell with the zone moved 60 mm above the TCP's height: no entry
    _, rep = analyse(cell_of(text.replace("[[900, 300, 50], [1100, 600, 150]]", "[[900, 300, 260], [1100, 600, 300]]")))
    assert not [f for f in rep.findings if f.code == "CP311"]


def test_segment_distance_by_hand():
    from cellplan.safety.keepout import KeepOut

    box = KeepOut("b", "zone", np.eye(4), "box", (0.1, 0.1, 0.1))
    d = box.segment_distance([[0.3, -1, 0], [0.3, 0.3, 0.3], [0, 0, -1]], [[0.3, 1, 0], [0.5, 0.5, 0.5], [0, 0, 1]])
    # a line 0.2 m off a face; the nearest end (0.2, 0.2, 0.2) off a corner: √3·0.2; a segment through the box: 0
    assert d == pytest.approx([0.2, math.sqrt(3) * 0.2, 0.0], abs=1e-8)
    prism = KeepOut("p", "zone", np.eye(4), "prism", ([(0, 0), (1, 0), (1, 1), (0, 1)], (0.0, 1.0)))
    d = prism.segment_distance([[2, 0.5, 0.5], [0.5, 0.5, 2]], [[3, 0.5, 0.5], [0.5, 0.5, 0.5]])
    assert d[0] == pytest.approx(1.0, abs=1e-3) and d[0] <= 1.0 and d[1] == 0.0


def test_segment_distance_to_a_prism_is_a_bound_within_half_a_step_and_does_not_scale_with_length():
    # a non-convex (L-shaped) prism: the bound never above the distance of 10,000 points along each segment (the
    # distance there is exact) and at most SEGMENT_STEP/2 below it; a 1 km segment far off is decided in a few
    # points (#36: a 1 km tool line took 500,000 distance calls, 98 s)
    from cellplan.safety import keepout as KO

    L_shape = ([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], (0.0, 1.0))
    prism = KO.KeepOut("p", "zone", np.eye(4), "prism", L_shape)
    rng = np.random.default_rng(3)
    a, b = rng.uniform(-1, 3, (200, 3)), rng.uniform(-1, 3, (200, 3))
    got = prism.segment_distance(a, b)
    t = np.linspace(0, 1, 10001)
    dense = np.min([prism.distance(a + x * (b - a)) for x in t], axis=0)
    assert np.all(got <= dense + 1e-12) and np.all(got >= dense - KO.SEGMENT_STEP / 2 - 1e-12)
    calls = []
    real = prism.distance
    object.__setattr__(prism, "distance", lambda p: calls.append(len(np.atleast_2d(p))) or real(p))
    d = prism.segment_distance([[-5.0, 0.5, 0.5]], [[-5.0, 1000.5, 0.5]])  # 1 km, 5 m off the prism
    assert d[0] == pytest.approx(5.0, abs=KO.SEGMENT_STEP) and d[0] <= 5.0
    assert sum(calls) < 5000  # points every SEGMENT_STEP: 500,000


def test_segment_distance_to_a_prism_with_a_non_finite_end_is_0_and_ends():
    # review finding: a NaN end split its pieces for ever (memory); counted as inside (bound 0), never free
    from cellplan.safety import keepout as KO

    prism = KO.KeepOut("p", "zone", np.eye(4), "prism", ([(0, 0), (1, 0), (1, 1), (0, 1)], (0.0, 1.0)))
    d = prism.segment_distance([[np.nan, 0, 0], [2, 0.5, 0.5]], [[3, 0.5, 0.5], [np.inf, 0.5, 0.5]])
    assert list(d) == [0.0, 0.0]
