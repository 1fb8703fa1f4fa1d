"""`cellplan reach` and `cellplan ik` on real cells: every verdict, reasons, JSON, exit codes."""

import json

import numpy as np
import pytest

from cellplan.model import load_cell
from cellplan.reach.taskposes import task_poses

from .conftest import CELLS


def test_every_verdict_on_the_verdict_cell(run):
    r = run("reach", CELLS / "reach_verdicts.yaml", "--json", "--resolution", "20mm")
    assert r.exit_code == 1, r.output  # unreachable poses are errors
    (robot,) = json.loads(r.stdout)["robots"]
    got = {t["name"]: t for t in robot["targets"]}
    for name, t in got.items():
        if name.startswith("swap:"):
            assert t["verdict"] == "configuration_change"
            continue
        expected = name.split("_within")[0].rsplit("_", 1)[0] if not name.startswith(("ok", "right")) else "ok"
        if name == "orientation_within_tolerance":
            expected = "ok"
        assert t["verdict"] == expected, (name, t)
    assert got["unreachable_far"]["reason"] == "900 mm from axis 1, reach is 600 mm"
    assert got["unreachable_high"]["reason"].startswith("outside joint 3 limits")
    assert got["orientation_tilted"]["reason"].startswith(
        "position reachable within the joint limits, but not with this orientation: the smallest orientation error "
        "found with the position held is 30.0°")
    assert got["joint_margin_bottom"]["joint_margin"] == {"value": pytest.approx(2.0, abs=1e-6), "unit": "mm"}  # joint 3
    assert got["singular_stretched"]["manipulability"] < 1e-6
    ok = got["ok_front"]
    assert ok["ok"] and ok["joints"] is not None and ok["position_error_mm"] < 1e-6
    assert set(ok) >= {"name", "ok", "verdict", "reason", "joints", "position_error_mm", "orientation_error_deg",
                       "joint_margin", "manipulability"}



def test_task_poses_cover_pallet_slots_and_offsets():
    cell = load_cell(CELLS / "gantry_palletizing.yaml").cell
    poses = task_poses(cell)
    places = [p for p in poses if ":place[" in p.name and not p.name.endswith(("approach", "retreat"))]
    assert len(places) == 3 * 4 * 3
    appr = {p.name: p for p in poses}
    a, b = appr["stack:place[r1c1l1]"], appr["stack:place[r1c1l1]:approach"]
    # approach 150 mm back along the tool axis (tool points down: 150 mm up)
    np.testing.assert_allclose(b.pose[:3, 3] - a.pose[:3, 3], [0, 0, 0.15], atol=1e-12)
    # slot (1, 1, 1) = pallet frame · first slot pose
    np.testing.assert_allclose(a.pose[:3, 3], [1.5 - 0.45, 0.6 - 0.4, 0.15 + 0.25], atol=1e-12)
    top = appr["stack:place[r3c4l3]"]
    np.testing.assert_allclose(top.pose[:3, 3] - a.pose[:3, 3], [3 * 0.3, 2 * 0.4, 2 * 0.25], atol=1e-12)


def test_targets_are_in_world_units():
    cell = load_cell(CELLS / "scara_flashlight.yaml").cell
    (home,) = [p for p in task_poses(cell) if p.name == "home"]
    np.testing.assert_allclose(home.pose[:3, 3], [0, 0.52, 0.16], atol=1e-12)
    (ap,) = [p for p in task_poses(cell) if p.name == "assembly_point"]
    np.testing.assert_allclose(ap.pose[:3, 3], [0, 0.48, 0.08], atol=1e-12)  # relative to the fixture


def test_ik_cli_pose_and_csv(run, tmp_path):
    r = run("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--pose", "-600,-300,900,180,0,0", "--json")
    assert r.exit_code == 0
    res = json.loads(r.stdout)["results"][0]
    assert res["reachable"] and len(res["solutions"]) == 8
    assert all(s["position_error_mm"] < 1e-6 and s["orientation_error_deg"] < 1e-6 for s in res["solutions"])
    csv = tmp_path / "poses.csv"
    csv.write_text("name;x_mm;y_mm;z_mm;roll_deg;pitch_deg;yaw_deg\n"
                   "near;-600;-300;900;180;0;0\nfar;-600;-1500,5;900;180;0;0\n")
    r = run("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--poses", csv, "--json")
    assert r.exit_code == 1
    near, far = json.loads(r.stdout)["results"]
    assert near["reachable"] and not far["reachable"]
    assert "mm from the shoulder" in far["reason"]
    bad = tmp_path / "bad.csv"
    bad.write_text("name,x_mm,y_mm\np,1,2\n")
    r = run("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--poses", bad)
    assert r.exit_code == 2 and "missing column" in r.output
    assert run("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left").exit_code == 2
    assert run("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--pose", "1,2").exit_code == 2
