"""`cellplan export` (issue 39): the exported URScript parsed back by a lark grammar of the subset it emits, its
moves rebuilt by UR's own rules and compared with the simulation that was certified; hand-worked UR timing;
the export lints; the CLI."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

lark = pytest.importorskip("lark")

from cellplan import transforms as tf  # noqa: E402
from cellplan.load import require_located  # noqa: E402
from cellplan.export.plan import PlanMove, RobotPlan, export_plans, plan_json  # noqa: E402
from cellplan.export.urscript import urscript  # noqa: E402
from cellplan.run import RunOptions, run_cell  # noqa: E402
from cellplan.sim.motion import trapezoid_time  # noqa: E402
from cellplan.sim.moves import nearest_solution  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CELLS = os.path.join(ROOT, "cells")
EXAMPLES = ["dual_arm_conveyor", "machine_tending", "gantry_palletizing", "scara_flashlight", "reach_verdicts"]

# the URScript subset the exporter writes, as its own grammar (independent of the exporter's code)
UR_GRAMMAR = r"""
start: comment* "def" NAME "(" ")" ":" body "end" NAME "(" ")"
body: stmt*
?stmt: movej | movel | movec | setout | sleep | wait | settcp | setpayload | loop
loop: "while" "(" "True" ")" ":" body "end"
movej: "movej" "(" list "," args ")"
movel: "movel" "(" "p" list "," args ")"
movec: "movec" "(" "p" list "," "p" list "," args ")"
settcp: "set_tcp" "(" "p" list ")"
setpayload: "set_payload" "(" NUMBER "," list ")"
setout: "set_standard_digital_out" "(" INT "," BOOL ")"
sleep: "sleep" "(" NUMBER ")"
wait: "while" "(" "not" "get_standard_digital_in" "(" INT ")" ")" ":" "sync" "(" ")" "end"
list: "[" NUMBER ("," NUMBER)* "]"
args: arg ("," arg)*
arg: NAME "=" NUMBER
comment: COMMENT
BOOL: "True" | "False"
NAME: /[A-Za-z_][A-Za-z0-9_]*/
NUMBER: /-?\d+(\.\d+)?([eE][-+]?\d+)?/
INT: /\d+/
COMMENT: /#[^\n]*/
%import common.WS
%ignore WS
%ignore COMMENT
"""
PARSER = lark.Lark(UR_GRAMMAR, parser="lalr")


def parse_urscript(text: str) -> list:
    """The statements of an exported URScript program in order: (kind, values, {arg: value})."""
    tree = PARSER.parse(text)
    out = []

    def nums(t):
        return [float(x) for x in t.children]

    def walk(node):
        for c in node.children:
            if not isinstance(c, lark.Tree):
                continue
            if c.data in ("body", "loop"):
                out.append(("loop", [], {})) if c.data == "loop" else None
                walk(c)
            elif c.data in ("movej", "movel"):
                args = {a.children[0].value: float(a.children[1]) for a in c.children[1].children}
                out.append((c.data, nums(c.children[0]), args))
            elif c.data == "movec":  # values: pose_to; args["via"]: pose_via
                args = {a.children[0].value: float(a.children[1]) for a in c.children[2].children}
                out.append(("movec", nums(c.children[1]), dict(args, via=nums(c.children[0]))))
            elif c.data == "setout":
                out.append(("setout", [int(c.children[0]), c.children[1] == "True"], {}))
            elif c.data == "sleep":
                out.append(("sleep", [float(c.children[0])], {}))
            elif c.data == "wait":
                out.append(("wait", [int(c.children[0])], {}))
            elif c.data in ("settcp", "setpayload"):
                out.append((c.data, [float(x) for x in (c.children[0].children if c.data == "settcp"
                                                        else [c.children[0]])], {}))

    walk(tree)
    return out


def exported_time(s) -> float:
    """The time a step's move must take on the controller: the simulated one; a move re-timed for a reduced-speed
    zone (slowed only inside it) runs whole at the lowest rate of its caps: its base move's time over that rate."""
    mv = s.move
    if getattr(mv, "cap", None) is not None and getattr(mv, "base", None) is not None and mv.cap.lowest < 1:
        return mv.base.duration / mv.cap.lowest
    return s.duration


def ur_movej_time(dq, a, v) -> float:
    """UR's rule: the leading axis (largest change) on a trapezoid of a and v (triangle when it cannot reach v)."""
    d = float(np.max(np.abs(dq)))
    return d / v + v / a if d >= v * v / a else 2 * math.sqrt(d / a)


def pose_of(p6) -> np.ndarray:
    """A UR pose p[x, y, z, rx, ry, rz] as (4, 4)."""
    r = np.asarray(p6[3:], float)
    ang = float(np.linalg.norm(r))
    H = tf.rot_axis(r / ang, ang) if ang > 0 else np.eye(4)
    H = np.array(H, float)
    H[:3, 3] = p6[:3]
    return H


@pytest.fixture(scope="module")
def runs():
    out = {}
    for name in EXAMPLES:
        cell, _ = require_located(os.path.join(CELLS, f"{name}.yaml"))
        out[name] = run_cell(cell, RunOptions(collision="off"))
    return out


@pytest.mark.parametrize("name", EXAMPLES)
def test_urscript_round_trip_gives_the_simulated_joint_targets_and_times(runs, name):
    run = runs[name]
    plans, _ = export_plans(run)
    assert plans
    for p in plans:
        text, _ = urscript(p, run.cell.cell.name)
        stmts = parse_urscript(text)
        b = run.sim.builders[p.name]
        # the simulated steps of the loop's units, independent of the plan: moves and gripper/dwell times
        sim = [s for s in run.sim.programs[p.name] if s.unit in p.units]
        sim_moves = [s for s in sim if s.move is not None]
        loop = stmts.index(("loop", [], {}))
        start = next(s for s in stmts[:loop] if s[0] == "movej")[1]
        np.testing.assert_allclose(np.degrees(start), np.degrees(sim_moves[0].move.q0), atol=1e-6)
        q, H = np.array(start), b.kin.tcp(np.array(start), "base")
        H = H[0] if H.ndim == 3 else H
        moves = [s for s in stmts[loop + 1:] if s[0] in ("movej", "movel")]
        assert len(moves) == len(sim_moves)
        busy_ur = busy_sim = 0.0
        for (kind, vals, args), s in zip(moves, sim_moves):
            if kind == "movej":
                assert s.kind == "ptp"
                q1 = np.array(vals)
                T = args["t"] if "t" in args else ur_movej_time(q1 - q, args["a"], args["v"])
                if "t" in args and args["t"] == 0:
                    T = 0.0
                H1 = b.kin.tcp(q1, "base")
                H1 = H1[0] if H1.ndim == 3 else H1
            else:
                assert s.kind == "linear"
                H1 = pose_of(vals)
                q1 = nearest_solution(b.chain, H1, q)
                assert q1 is not None
                L = float(np.linalg.norm(H1[:3, 3] - H[:3, 3]))
                T = args["t"] if "t" in args else (float(trapezoid_time(L, args["v"], args["a"])) if L > 0 else 0.0)
            np.testing.assert_allclose(np.degrees(q1), np.degrees(s.move.q1), atol=1e-6,
                                       err_msg=f"{name} {p.name} {s.step}")
            # 1e-8 s: a triangular leading axis has tc = T/2 - sqrt(T²a - 4|dq|)/2 with T²a - 4|dq| at roundoff,
            # whose square root is ~1e-8 relative (the simulation's own tc, not the export's)
            assert T == pytest.approx(exported_time(s), abs=1e-8), (name, p.name, s.step)
            busy_ur += T
            busy_sim += exported_time(s)
            q, H = q1, H1
        sleeps = sum(v[0] for k, v, _ in stmts if k == "sleep")
        timed = sum(s.duration for s in sim if s.move is None)
        assert busy_ur + sleeps == pytest.approx(busy_sim + timed, abs=1e-8 * len(moves))


def test_ur_movej_parameters_by_hand():
    """Joint 1 moves 1 rad (v 1 rad/s, a 4 rad/s²: 1.25 s alone), joint 2 0.9 rad (v 0.5, a 2: 0.9/0.5 + 0.5/2 =
    2.05 s): the move takes 2.05 s. Joint 1 leads (the largest change); over 2.05 s at a = 4 its trapezoid
    accelerates for tc = 2.05/2 - sqrt((2.05² · 4 - 4 · 1)/4)/2 = 0.130223 s to v = 0.520894 rad/s, and UR's rule
    1/v + v/4 gives 2.05 s back."""
    from cellplan.export.plan import _ptp_parameters
    from cellplan.sim.moves import Limits, joint_move

    lim = Limits(np.array([1.0, 0.5]), np.array([4.0, 2.0]), None, 1.0, 4.0)
    mv = joint_move(np.zeros(2), np.array([1.0, -0.9]), lim)
    assert mv.duration == pytest.approx(2.05, abs=1e-12)
    lead, a, v, trap = _ptp_parameters(mv)
    assert (lead, a, trap) == (0, 4.0, True)
    assert v == pytest.approx(4 * (1.025 - 0.5 * math.sqrt(2.05 ** 2 - 1)), abs=1e-12)
    assert v == pytest.approx(0.520894, abs=1e-6)
    assert ur_movej_time([1.0, 0.9], a, v) == pytest.approx(2.05, abs=1e-12)


def _plan(moves) -> RobotPlan:
    return RobotPlan("r", "ur5e", ("R",) * 6, np.eye(4), np.eye(4), 0.0, (0.0, 0.0, 0.0), np.zeros(6), tuple(moves), (1,))


def _lin(label, x, blend=0.0):
    H = np.eye(4)
    H[0, 3] = x
    return PlanMove("linear", label, "t", 1, q0=np.zeros(6), q=np.zeros(6), pose=H, duration=0.1, blend=blend)


def test_ur_blend_lints_by_hand():
    """Targets at x = 0, 50, 100, 300 mm: a 30 mm blend at 50 mm is more than half the 50 mm segments either side;
    30 + 30 mm on the 50 mm segment from 50 to 100 mm overlap; a 30 mm blend at 100 mm with a 200 mm segment after
    is more than half of the 50 mm one before. A 20 mm blend between 100 mm segments passes."""
    from cellplan.export.lints import ur_blends

    found = ur_blends(_plan([_lin("a", 0.0), _lin("b", 0.05, 0.03), _lin("c", 0.1, 0.03), _lin("d", 0.3)]))
    msgs = [(f.step, "overlap" in f.message) for f in found]
    assert ("b", False) in msgs and ("c", True) in msgs and ("c", False) in msgs
    assert all(f.code == "CP501" and f.severity == "warning" for f in found)
    assert ur_blends(_plan([_lin("a", 0.0), _lin("b", 0.1, 0.02), _lin("c", 0.2, 0.02), _lin("d", 0.3)])) == []


def test_a_blend_into_a_wait_is_a_located_lint(runs):
    """The two-arm example blends each move to an approach point (30 mm) into the wait for the part or the place:
    four CP501, each at its task's line."""
    from cellplan.export.lints import blended_stops
    from cellplan.model.locate import located

    run = runs["dual_arm_conveyor"]
    cell, locate = require_located(os.path.join(CELLS, "dual_arm_conveyor.yaml"))
    text = open(os.path.join(CELLS, "dual_arm_conveyor.yaml"), encoding="utf-8").read().splitlines()
    plans, _ = export_plans(run)
    found = [located(f, locate) for p in plans for f in blended_stops(p)]
    assert sorted((f.robot, f.step) for f in found) == [("left", "to pick approach"), ("left", "to place approach"),
                                                        ("right", "to pick approach"), ("right", "to place approach")]
    for f in found:
        assert f.line is not None and f"name: {'belt_to_table' if f.robot == 'left' else 'table_to_belt'}" in text[f.line - 1]


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "cellplan.cli", *args], capture_output=True, text=True, cwd=ROOT,
                          env=dict(os.environ, PYTHONPATH=ROOT))


def test_cli_exports_a_folder_a_plan_and_refuses_bad_arguments(tmp_path):
    cell = os.path.join(CELLS, "dual_arm_conveyor.yaml")
    r = _cli("export", cell, "--format", "urscript", "-o", str(tmp_path / "ur"))
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path / "ur")) == ["left.script", "right.script"]
    assert "Traceback" not in r.stderr and "warning[CP501]" in r.stderr
    parse_urscript((tmp_path / "ur" / "left.script").read_text())
    r = _cli("export", cell, "--format", "plan", "--robot", "right")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert [x["robot"] for x in doc["robots"]] == ["right"]
    kinds = [m["kind"] for m in doc["robots"][0]["moves"]]
    assert kinds.count("ptp") == 2 and kinds.count("linear") == 4 and "wait" in kinds
    r = _cli("export", cell, "--format", "urscript", "--robot", "nobody")
    assert r.returncode == 2 and "Traceback" not in r.stderr and "nobody" in r.stderr
    r = _cli("export", cell, "--format", "urscript", "-o", str(tmp_path / "one.script"))
    assert r.returncode == 2 and "folder" in r.stderr


def test_plan_json_is_strict_and_in_mm_and_degrees(runs):
    plans, _ = export_plans(runs["dual_arm_conveyor"])
    doc = plan_json(plans, "x")
    json.dumps(doc, allow_nan=False)
    left = doc["robots"][0]
    assert left["tool_flange"]["xyz_mm"] == [0.0, 0.0, 150.0]
    assert left["base_world"]["xyz_mm"] == [-600.0, 500.0, 800.0]
    ptp = next(m for m in left["moves"] if m["kind"] == "ptp")
    assert ptp["blend_mm"] == 30.0 and ptp["speed_unit"] == "deg/s"


def test_the_plans_of_every_example_follow_the_documented_schema(runs):
    import re

    jsonschema = pytest.importorskip("jsonschema")
    doc = open(os.path.join(ROOT, "docs", "json.md"), encoding="utf-8").read()
    part = doc[doc.index("## `cellplan export --format plan`"):]
    schema = json.loads(re.search(r"```json\n(.*?)\n```", part, re.S).group(1))
    for name, run in runs.items():
        plans, _ = export_plans(run)
        jsonschema.validate(json.loads(json.dumps(plan_json(plans, name))), schema)


def test_a_grip_carries_the_part_and_the_export_costs_little(runs):
    """The two-arm example's left arm grips a 1.2 kg housing with its 1.1 kg vacuum gripper (TCP 150 mm out, its
    centre of gravity taken half way, 75 mm): 2.3 kg at (1.1 · 75 + 1.2 · 150) / 2.3 = 114.13 mm after the grip,
    1.1 kg at 75 mm after the release. Translating the plan costs far under the issue's 1 s of CPU."""
    import time

    from cellplan.cli.export import programs

    run = runs["dual_arm_conveyor"]
    t = time.process_time()
    for fmt in ("plan", "urscript", "rapid", "krl"):
        programs(run, fmt)
    assert time.process_time() - t < 1.0
    text, _ = urscript(export_plans(run, "left")[0][0], "")
    loads = [s[1] for s in parse_urscript(text) if s[0] == "setpayload"]
    assert loads[0] == [1.1]
    m = [x for x in export_plans(run, "left")[0][0].moves if x.kind in ("grip", "release")]
    assert m[0].load[0] == pytest.approx(2.3) and m[0].load[1][2] == pytest.approx((1.1 * 0.075 + 1.2 * 0.15) / 2.3)
    assert m[1].load[0] == pytest.approx(1.1) and m[1].load[1] == pytest.approx((0.0, 0.0, 0.075))
    assert "set_payload(2.3, [0, 0, 0.11413043478" in text


def test_rotation_vectors_are_exact_at_every_angle():
    """UR's pose orientation (a rotation vector) and back, on seeded random rotations and at and near a half turn
    (a tool pointing down is one): within 1e-14. The acos of the trace lost half the digits near a half turn
    (1.5e-8 rad: a URScript pose turned by that much)."""
    from cellplan.export.plan import rotvec

    rng = np.random.default_rng(39)
    for i in range(4000):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        ang = (math.pi, math.pi - 1e-9, math.pi - 1e-4, 2.2, 1e-7)[i % 5] if i % 2 else rng.uniform(0, math.pi)
        R = np.array(tf.rot_axis(axis, ang))[:3, :3]
        back = pose_of([0, 0, 0, *rotvec(R)])[:3, :3]
        np.testing.assert_allclose(back, R, atol=1e-14)


def test_a_zone_slowed_move_runs_whole_at_the_zone_rate(runs):
    """The SCARA example's reduced-speed zone slows stretches of some moves. A controller cannot slow only inside the
    zone (UR's t= would spread the simulated time evenly: faster than certified inside the zone), so the export runs
    the whole move at the lowest rate r of its caps: speed r·v, acceleration r²·a, time T_base / r, never shorter
    than simulated; one CP501 per step says so."""
    from cellplan.export.lints import zone_slowed

    run = runs["scara_flashlight"]
    (p,), _ = export_plans(run)
    slowed = [s for s in run.sim.programs[p.name] if s.unit in p.units and getattr(s.move, "cap", None) is not None
              and s.move.cap.lowest < 1]
    assert slowed
    moves = [m for m in p.moves if m.kind in ("ptp", "linear")]
    sim = [s for s in run.sim.programs[p.name] if s.unit in p.units and s.move is not None]
    for m, s in zip(moves, sim):
        if s in slowed:
            r = s.move.cap.lowest
            assert m.duration == pytest.approx(s.move.base.duration / r) and m.duration >= s.duration - 1e-9
            assert m.simulated == s.duration
    found = zone_slowed(p)
    assert found and len({(f.task, f.step) for f in found}) == len(found)
    assert all("reduced-speed zone" in f.message for f in found)


def test_the_io_example_of_the_docs_numbers_the_two_arm_programs(tmp_path):
    """docs/export.md's `io:` example on the two-arm example: the waits on inputs 4 and 5, the gripper on output 2,
    the pick's done on 8, and the place's done (not in the table) on the first free output from 1: 1."""
    import re

    doc = open(os.path.join(ROOT, "docs", "export.md"), encoding="utf-8").read()
    block = re.search(r"```yaml\n(io:.*?)```", doc, re.S).group(1)
    path = tmp_path / "io.yaml"
    path.write_text(open(os.path.join(CELLS, "dual_arm_conveyor.yaml"), encoding="utf-8").read() + block)
    cell, _ = require_located(str(path))
    (p,), _ = export_plans(run_cell(cell, RunOptions(collision="off")), "left")
    assert p.inputs == {"source:belt.infeed": 4, "place:table_left": 5}
    assert p.outputs == {"vac": 2, "source_done:belt.infeed": 8, "place_done:table_left": 1}
    assert [m.port for m in p.moves if m.kind in ("grip", "release")] == [2, 2]


def test_a_loop_of_units_that_never_repeat_is_a_warning(runs):
    """The machine-tending arm winds a little more each unit: its 8 simulated units have no period, so the loop
    replays units 1-7 and starts over, which the cell does not do (CP502, at the robot); the two-arm cell's units
    repeat and export no such warning. (A 54-carton pallet simulated for 50 units was exported as a loop of 49
    cartons, with no word.)"""
    _, found = export_plans(runs["machine_tending"])
    got = [f for f in found if f.code == "CP502"]
    assert len(got) == 1 and got[0].robot == "arm" and "units 1-7" in got[0].message
    assert not [f for f in export_plans(runs["dual_arm_conveyor"])[1] if f.code == "CP502"]
