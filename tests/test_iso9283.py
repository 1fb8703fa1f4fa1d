"""ISO 9283 / 9946: metrics against independent computations, plan geometry, bad data, PDFs."""

import json
import math
import shutil
import subprocess

import numpy as np
import pytest

from cellplan.iso import characteristics as I
from cellplan.iso import plan as IP

from . import iso_synth
from .conftest import CELLS

ISO = CELLS / "iso9283"


def test_hand_computed_pose_characteristics():
    # four attained points around (1, 2, 3) mm, command at the origin
    att = np.array([[1, 2, 3], [1.2, 2, 3], [1, 2.2, 3], [0.8, 1.8, 3]]) * 1e-3
    ap = I.position_accuracy(att, [0, 0, 0])
    g = att.mean(axis=0)
    assert ap["AP"] == pytest.approx(math.sqrt(1.0 ** 2 + 2.0 ** 2 + 3.0 ** 2) * 1e-3)
    assert (ap["APx"], ap["APy"], ap["APz"]) == pytest.approx(tuple(g))
    l = np.linalg.norm(att - g, axis=1)
    # l = (0, 0.2, 0.2, 0.2828) mm: mean 0.17071, S = sqrt(0.043431 / 3) = 0.12032 -> RP = 0.53167 mm
    assert I.position_repeatability(att)["RP"] == pytest.approx(l.mean() + 3 * l.std(ddof=1))
    assert I.position_repeatability(att)["RP"] == pytest.approx(0.53167e-3, rel=1e-4)
    # distance: two pairs 10 mm and 10.2 mm apart, command 10 mm: AD = 10 - 10.1, RD = 3 * S_D
    d = I.distance_characteristics([[0, 0, 0], [0, 0, 0]], [[0.010, 0, 0], [0.0102, 0, 0]], [0, 0, 0], [0.01, 0, 0])
    assert d["AD"] == pytest.approx(-0.0001) and d["RD"] == pytest.approx(3 * np.std([0.01, 0.0102], ddof=1))


def test_orientation_characteristics_wrap_angles():
    a = np.radians([[179.9, 0, 0], [-179.9, 0, 0], [180.0, 0, 0]])
    r = I.orientation_repeatability(a)
    assert math.degrees(r["RPa"]) == pytest.approx(3 * np.std([179.9, 180.1, 180.0], ddof=1), abs=1e-9)
    acc = I.orientation_accuracy(a, np.radians([180, 0, 0]))
    assert abs(acc["APa"]) < 1e-9


@pytest.mark.parametrize("seed", range(5))
def test_seeded_clusters_against_independent_computation(seed):
    rng = np.random.default_rng(seed)
    cmd = rng.uniform(-1, 1, 3)
    offset = rng.normal(0, 1e-4, 3)
    att = cmd + offset + rng.normal(0, 2e-5, (30, 3))
    ap = I.position_accuracy(att, cmd)
    assert ap["AP"] == pytest.approx(np.linalg.norm(np.mean(att, axis=0) - cmd), rel=1e-12)
    assert ap["AP"] == pytest.approx(np.linalg.norm(offset), abs=2e-5)  # known barycentre
    rp = I.position_repeatability(att)["RP"]
    d = np.sqrt(((att - att.mean(0)) ** 2).sum(1))
    assert rp == pytest.approx(d.mean() + 3 * np.sqrt(((d - d.mean()) ** 2).sum() / 29))
    # for an isotropic 3D normal spread σ, l̄ ≈ 1.596 σ: RP in the right range for the known spread
    assert 2e-5 * 2.0 < rp < 2e-5 * 4.5


def test_stabilization_and_drift_known_signals():
    t = np.arange(0, 1, 0.001)
    dev = 0.3e-3 * np.exp(-6 * t) * np.cos(2 * np.pi * 8 * t)
    xyz = np.stack([dev, 0 * t, 0 * t], 1)
    s = I.stabilization(t, xyz, band=0.05e-3, reference=np.zeros(3))
    # the envelope falls below the band at ln(6)/6 = 0.2986 s; the last crossing of the cosine lies before it
    assert 0.25 < s["time"] <= math.log(6) / 6 + 1e-3
    assert s["overshoot"] == pytest.approx(0.3e-3)
    tt = np.arange(0, 8 * 3600 + 1, 10.0)
    p = np.stack([2e-5 * tt / tt[-1], 0 * tt, 0 * tt], 1)
    d = I.drift(tt, p)
    w = d["window"]
    # a linear ramp of 0.02 mm: the means of the first and last w samples differ by 0.02 (N - w) / (N - 1) mm
    assert d["dAP"] == pytest.approx(2e-5 * (tt.size - w) / (tt.size - 1), rel=1e-9)
    assert d["dRP"] == pytest.approx(0.0, abs=1e-12)


def test_plan_geometry(run, tmp_path):
    out = tmp_path / "plan.json"
    r = run("iso9283", "plan", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--centre", "-600,-100,1000",
            "--json", "--csv", tmp_path / "seq.csv")
    assert r.exit_code == 0, r.output
    plan = json.loads(r.stdout)
    a = plan["edge_mm"]
    c = np.array(plan["centre_mm"])
    assert a > 300
    P = {k: np.array(v["xyz_mm"]) for k, v in plan["poses"].items()}
    np.testing.assert_allclose(P["P1"], c, atol=1e-3)
    corners = IP.cube_corners(c, a)
    diag = plan["plane"]["diagonal_mm"]
    assert diag == pytest.approx(a * math.sqrt(3), rel=1e-6)
    for name, k in (("P2", 0), ("P3", 1), ("P4", 6), ("P5", 7)):
        frac = np.linalg.norm(P[name] - corners[k]) / diag
        assert 0.08 <= frac <= 0.12  # (10 ± 2) % of the diagonal from the corner
        n = np.array(plan["plane"]["normal"])
        assert abs((P[name] - c) @ n) < 1e-6  # on the measuring plane
    # every pose and the cube's corners are reachable with the tool down
    from cellplan.kinematics import ik
    from cellplan.model import load_cell; from cellplan.kinematics import robot_kinematics
    from cellplan import transforms as tf

    cell = load_cell(CELLS / "dual_arm_conveyor.yaml").cell
    kin = robot_kinematics(cell.robot("left"), cell)
    pts = np.concatenate([np.array(list(P.values())), corners]) * 1e-3
    T = np.broadcast_to(tf.pose_to_matrix([0, 0, 0], np.radians([180, 0, 0])), (len(pts), 4, 4)).copy()
    T[:, :3, 3] = pts
    assert ik.solve_arrays(kin.tcp_chain, T).success.all()
    rows = (tmp_path / "seq.csv").read_text().splitlines()
    assert rows[0].startswith("test,cycle,step,pose") and len(rows) > 1000
    # 30 pose cycles P5 -> P4 -> P3 -> P2 -> P1 after starting at P1
    pose_rows = [r.split(",") for r in rows[1:] if r.startswith("pose,")][:11]
    assert [r[3] for r in pose_rows] == ["P1", "P5", "P4", "P3", "P2", "P1", "P5", "P4", "P3", "P2", "P1"]


def test_evaluate_example_data_with_pdf(run, tmp_path):
    pdf = tmp_path / "report.pdf"
    args = ["iso9283", "evaluate", ISO / "measurements.csv", "--commands", ISO / "plan.json", "--spec",
            ISO / "spec.yaml", "--json"]
    r = run(*args, "--pdf", pdf)
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert set(d["poses"]) == {"P1", "P2", "P3", "P4", "P5"}
    for p in d["poses"].values():
        # the generator's barycentre offset is (0.05, -0.02, 0.03) mm: |offset| = 0.0616 mm
        assert p["AP_mm"] == pytest.approx(0.0616, abs=0.006)
        assert p["APx_mm"] == pytest.approx(0.05, abs=0.006) and p["cycles"] == 30
        assert p["APa_deg"] == pytest.approx(0.01, abs=0.002)
        assert set(p) >= {"AP_mm", "APx_mm", "APy_mm", "APz_mm", "APa_deg", "APb_deg", "APc_deg", "RP_mm",
                          "RPa_deg", "RPb_deg", "RPc_deg", "cycles"}
    assert d["drift"]["dAP_mm"] == pytest.approx(0.0224, abs=0.006)  # 0.02 x and -0.01 z over 8 h
    assert d["drift"]["duration_h"] == pytest.approx(8.0)
    for k, v in d["stabilization"].items():
        assert 0.2 < v["time_s"] < 0.31 and d["overshoot"][k]["overshoot_mm"] == pytest.approx(0.3, abs=0.01)
    assert d["verdict"]["pass"] and d["verdict"]["stated"] > 30
    # the PDF holds the numbers, renders, and is byte-identical when made again
    pypdf = pytest.importorskip("pypdf")
    text = "\n".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages)
    for needle in ("ISO 9283 performance acceptance test", "UR10E-20265501", "Tester signature", "PASS",
                   f"{d['poses']['P1']['RP_mm']:.4f}", "Pose stabilisation time and overshoot", "page 1"):
        assert needle in text, needle
    pdf2 = tmp_path / "again.pdf"
    assert run(*args, "--pdf", pdf2).exit_code == 0
    assert pdf.read_bytes() == pdf2.read_bytes()
    if shutil.which("pdftoppm"):
        subprocess.run(["pdftoppm", "-r", "30", "-png", str(pdf), str(tmp_path / "page")], check=True)
        assert len(list(tmp_path.glob("page*.png"))) >= 3


def test_failed_characteristic_exits_1(run, tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text("RP_mm: 0.01\n")  # tighter than the data
    r = run("iso9283", "evaluate", ISO / "measurements.csv", "--commands", ISO / "plan.json", "--spec", spec)
    assert r.exit_code == 1 and "FAIL RP P1" in r.output


def test_without_commands_accuracy_is_not_measured(run, tmp_path):
    pdf = tmp_path / "r.pdf"
    r = run("iso9283", "evaluate", ISO / "measurements.csv", "--json", "--pdf", pdf)
    assert r.exit_code == 0
    d = json.loads(r.stdout)
    assert d["accuracy_measured"] is False and d["poses"]["P1"]["AP_mm"] is None and d["poses"]["P1"]["RP_mm"] > 0
    import pypdf

    assert "Accuracy was not measured" in "".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages)


def _csv(tmp_path, text, name="m.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_bad_data_is_named_with_rows(run, tmp_path):
    head = "test,pose,cycle,t_s,x_mm,y_mm,z_mm\n"
    good = "".join(f"pose,P1,{c},0,{1 + c * 1e-4},2,3\n" for c in range(1, 6))
    # fewer cycles than the standard asks: warns, still computes, marks the report
    r = run("iso9283", "evaluate", _csv(tmp_path, head + good), "--json")
    assert r.exit_code == 0 and "5 cycles, ISO 9283 asks 30" in json.loads(r.stdout)["warnings"][0]
    cases = {
        "nan": (head + good + "pose,P1,6,0,nan,2,3\n", "nan.csv:7:5: error[CP210]: row 7: `x_mm` = 'nan' is not finite"),
        "missing": ("test,pose,cycle,x_mm,y_mm\n" + "pose,P1,1,1,2\n", "missing column(s): z"),
        "unknown pose": (head + good + "pose,P9,1,0,1,2,3\n", "cmd.csv:1:1: error[CP213]: the commands have no pose `P9`"),
        "mixed units": ("test,pose,cycle,t_s,x_mm,y_m,z_mm\n" + good, "mixed units"),
        "duplicate": (head + good + "pose,P1,1,0,1,2,3\n", "row 7 repeats row 2"),
        "unknown test": (head + good + "wobble,P1,1,0,1,2,3\n", "unknown test `wobble`"),
    }
    cmds = _csv(tmp_path, "pose,x_mm,y_mm,z_mm\nP1,1,2,3\n", "cmd.csv")
    for name, (text, message) in cases.items():
        r = run("iso9283", "evaluate", _csv(tmp_path, text, f"{name}.csv"), "--commands", cmds)
        assert r.exit_code == 2, (name, r.output)
        assert message in r.output, (name, r.output)


def test_bad_spec_is_located(run, tmp_path):
    spec = _csv(tmp_path, "RP_mm: abc\nRPmm: 0.1\n", "spec.yaml")
    r = run("iso9283", "evaluate", ISO / "measurements.csv", "--spec", spec)
    assert r.exit_code == 2
    assert "spec.yaml:1:1: error[CP201]: `RP_mm` must be a positive number" in r.output
    assert "did you mean `RP_mm`" in r.output


def test_semicolons_and_decimal_commas(run, tmp_path):
    plan = json.loads((ISO / "plan.json").read_text())
    text = iso_synth.make(plan, seed=3, drift_hours=0.1, decimal_comma=True)
    r = run("iso9283", "evaluate", _csv(tmp_path, text), "--commands", ISO / "plan.json", "--json")
    d = json.loads(r.stdout)
    assert d["poses"]["P3"]["APx_mm"] == pytest.approx(0.05, abs=0.006)
    assert any("drift" in w for w in d["warnings"])  # 0.1 h of drift, not 8 h


def test_iso9946_report(run, tmp_path):
    pdf = tmp_path / "iso9946.pdf"
    r = run("report", "iso9946", CELLS / "scara_flashlight.yaml", "-o", pdf, "--resolution", "20mm")
    assert r.exit_code == 0, r.output
    import pypdf

    text = "\n".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages)
    for needle in ("ISO 9946 robot characteristics", "Mechanical structure", "scara", "Maximum reach",
                   "Workspace centre c_w", "Load characteristics", "6 kg", "not given", "resolution", "page 2"):
        assert needle in text, needle
    # encoder resolution: 360° / (8192 counts × ratio 80) = 0.000549°
    assert "0.000549°" in text
    # missing data is shown as missing
    assert "Control system" in text
    again = tmp_path / "again.pdf"
    run("report", "iso9946", CELLS / "scara_flashlight.yaml", "-o", again, "--resolution", "20mm")
    assert pdf.read_bytes() == again.read_bytes()


def test_multidirectional_and_path_characteristics(run, tmp_path):
    # P1 approached from +x and from -x: barycentres 0.04 mm apart in x -> vAP = 0.04 mm
    rows = ["test,pose,cycle,t_s,x_mm,y_mm,z_mm,approach"]
    for c in range(1, 31):
        e = 0.001 * ((c % 3) - 1)
        rows.append(f"multidirectional,P1,{c},0,{100.02 + e},0,0,+x")
        rows.append(f"multidirectional,P1,{c},0,{99.98 + e},0,0,-x")
    # a path of two points, attained 0.05 mm and 0.01 mm off in y
    for c in range(1, 11):
        e = 0.002 * ((c % 2) - 0.5)
        rows.append(f"path,A,{c},0,0,{10.05 + e},0,")
        rows.append(f"path,B,{c},0,0,{20.01 + e},0,")
    data = _csv(tmp_path, "\n".join(rows) + "\n")
    cmds = _csv(tmp_path, "pose,x_mm,y_mm,z_mm\nP1,100,0,0\nA,0,10,0\nB,0,20,0\n", "cmd.csv")
    r = run("iso9283", "evaluate", data, "--commands", cmds, "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["multidirectional"]["P1"]["vAP_mm"] == pytest.approx(0.04, abs=1e-9)
    assert d["multidirectional"]["P1"]["directions"] == 2
    assert d["path"]["AT_mm"] == pytest.approx(0.05, abs=1e-9)
    # RT: l̄ + 3 S_l of the ±0.001 mm spread at each point
    l = np.full(10, 0.001)
    assert d["path"]["RT_mm"] == pytest.approx(l.mean() + 3 * l.std(ddof=1), abs=1e-9)
