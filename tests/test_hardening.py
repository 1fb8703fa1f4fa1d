"""Regression tests of the hardening issue: wrong results on bad data, hangs, unsafe file handling."""

from __future__ import annotations

import json
import math
import os
import stat

import numpy as np
import pytest

from .conftest import CELLS

ISO = CELLS / "iso9283"
HEAD = "test,pose,cycle,t_s,x_mm,y_mm,z_mm\n"


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def _rows(n, pose="P1", test="pose", t="0"):
    return "".join(f"{test},{pose},{c},{t},{1 + c * 1e-3},2,3\n" for c in range(1, n + 1))


# --------------------------------------------------------------------------- #
# wrong results


def test_nan_times_are_data_errors_not_a_pass(run, tmp_path):
    text = HEAD + _rows(30) + "".join(f"stabilization,P1,{c},nan,1,2,3\n" for c in range(1, 4))
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", text), "--spec", ISO / "spec.yaml")
    assert r.exit_code == 2
    assert "row 32: `t_s` = 'nan' is not finite" in r.output
    assert "2 more rows like it" in r.output  # one line per column, with the count
    assert "PASS" not in r.output


def test_every_non_finite_column_is_named(run, tmp_path):
    for col, row in (("cycle", "pose,P1,inf,0,1,2,3"), ("x_mm", "pose,P1,1,0,-inf,2,3"), ("z_mm", "pose,P1,1,0,1,2,NaN")):
        r = run("iso9283", "evaluate", _write(tmp_path, f"{col}.csv", HEAD + row + "\n"))
        assert r.exit_code == 2 and f"`{col}`" in r.output and "not finite" in r.output, r.output


def test_one_cycle_makes_repeatability_not_computable(run, tmp_path):
    spec = _write(tmp_path, "spec.yaml", "RP_mm: 0.1\n")
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", HEAD + _rows(1)), "--spec", spec, "--json")
    assert r.exit_code == 1  # a stated characteristic that cannot be computed is never a pass
    d = json.loads(r.stdout)
    (c,) = d["verdict"]["checks"]
    assert c["status"] == "not computable" and c["pass"] is False and "at least 2" in c["note"]
    assert d["poses"]["P1"]["RP_mm"] is None


def test_absurd_coordinates_are_data_errors(run, tmp_path):
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", HEAD + "pose,P1,1,0,1e300,2,3\n" + _rows(5)))
    assert r.exit_code == 2 and "beyond any physical range" in r.output


def test_a_stated_accuracy_without_commands_is_not_measured(run, tmp_path):
    spec = _write(tmp_path, "spec.yaml", "RP_mm: 10\nAP_mm: 10\nAD_mm: 10\n")
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", HEAD + _rows(30)), "--spec", spec, "--json")
    assert r.exit_code == 1
    status = {c["family"]: c["status"] for c in json.loads(r.stdout)["verdict"]["checks"]}
    assert status == {"RP": "pass", "AP": "not measured", "AD": "not measured"}


def test_planted_cache_entry_is_rebuilt(tmp_path, monkeypatch):
    from cellplan import cache
    from cellplan.kinematics import robot_chain
    from cellplan.model import parse_cell
    from cellplan.reach import workspace as W
    from cellplan.reach.workspace_build import build

    monkeypatch.setenv("CELLPLAN_CACHE_DIR", str(tmp_path / "c"))
    chain = robot_chain(parse_cell("robots:\n  - {name: r, model: scara}\n").cell.robots[0])
    s = W.Settings(resolution=0.04, samples=100_000)
    good, cached = cache.cached_workspace(chain, s)
    assert not cached
    key = W.cache_key(chain, s)
    # a planted entry with the right key and a valid header, but a 42 m reach
    fake = W.Workspace(good.origin, good.resolution, good.reachable, good.dexterity, s, good.symmetric,
                       max_reach=42.0, max_distance=42.0)
    assert cache.write_entry("workspace", key, fake.to_bytes())
    ws, cached = cache.cached_workspace(chain, s)
    assert not cached and ws.max_reach == pytest.approx(good.max_reach)
    # a corrupted payload under an intact header: the checksum catches it
    path = next((tmp_path / "c").glob("workspace-*.bin"))
    data = bytearray(path.read_bytes())
    data[-10] ^= 0xFF
    path.write_bytes(bytes(data))
    assert cache.read_entry("workspace", key) is None
    ws, cached = cache.cached_workspace(chain, s)
    assert not cached and np.array_equal(ws.reachable, build(chain, s).reachable)
    # an entry of another key is never used
    assert cache.read_entry("workspace", key + "x") is None


def test_a_zip_bomb_entry_is_refused(monkeypatch):
    import io
    import zipfile

    from cellplan.reach import workspace as W

    monkeypatch.setattr(W, "MAX_DECOMPRESSED", 10_000_000)  # the same check, a smaller bomb
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("reachable.npy", b"\0" * (W.MAX_DECOMPRESSED + 1))
    assert len(buf.getvalue()) < 100_000
    with pytest.raises(ValueError, match="size limit"):
        W.Workspace.from_bytes(buf.getvalue(), W.Settings())


URDF = """<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="{axis}"/><limit lower="{lo}" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="{parent2}"/><child link="l2"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


def _urdf_cell(tmp_path, **kw):
    args = {"axis": "0 0 1", "lo": "-1", "parent2": "l1"} | kw
    (tmp_path / "r.urdf").write_text(URDF.format(**args))
    return _write(tmp_path, "cell.yaml", "robots:\n  - name: r\n    kinematics:\n      urdf: {file: r.urdf, "
                  "base_link: base, tip_link: l2}\n")


@pytest.mark.parametrize("kw,message", [({"axis": "0 0 0"}, "axis"), ({"axis": "nan 0 1"}, "axis"),
                                        ({"lo": "nan"}, "not finite")])
def test_bad_urdf_axes_and_limits_fail_validate(run, tmp_path, kw, message):
    r = run("validate", _urdf_cell(tmp_path, **kw))
    assert r.exit_code == 1 and "CP127" in r.output and message in r.output, r.output


def test_urdf_with_a_joint_cycle_terminates(run, tmp_path):
    cyc = URDF.replace('<parent link="base"/><child link="l1"/>', '<parent link="l2"/><child link="l1"/>')
    (tmp_path / "r.urdf").write_text(cyc.format(axis="0 0 1", lo="-1", parent2="l1"))
    cell = _write(tmp_path, "cell.yaml", "robots:\n  - name: r\n    kinematics:\n      urdf: {file: r.urdf, "
                  "base_link: l1, tip_link: l2}\n")
    r = run("validate", cell)
    assert r.exit_code in (1, 2) and "internal error" not in r.output, r.output
    assert "cycle" in r.output or "root" in r.output or "tree" in r.output


def test_bad_explicit_tags_cost_no_other_file(run, tmp_path):
    bad = _write(tmp_path, "bad.yaml", "robots:\n  - name: !!bool arm\n    model: ur5e\n")
    r = run("validate", "--format", "json", CELLS / "scara_flashlight.yaml", bad, CELLS / "gantry_palletizing.yaml")
    files = json.loads(r.stdout)["files"]
    assert [f["ok"] for f in files] == [True, False, True]
    assert "not a valid !!bool value" in files[1]["findings"][0]["message"]


@pytest.mark.parametrize("args", [("--joints", "1e300,0,0,0,0,0"), ("--joints", "nan,0,0,0,0,0")])
def test_non_finite_cli_numbers_are_usage_errors(run, args):
    r = run("fk", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", *args, "--json")
    assert r.exit_code == 2 and "finite" in r.output


def test_non_finite_options_are_usage_errors(run):
    r = run("assembly", CELLS / "scara_flashlight.yaml", "--seconds", "nan")
    assert r.exit_code == 2 and "finite" in r.output
    r = run("workspace", CELLS / "scara_flashlight.yaml", "--resolution", "0.5mm")
    assert r.exit_code == 2


def test_a_fifo_is_never_read(run, tmp_path):
    fifo = tmp_path / "cell.yaml"
    os.mkfifo(fifo)
    r = run("validate", fifo)
    assert r.exit_code == 2 and "not a regular file" in r.output


def test_memory_is_estimated_before_allocating(run):
    r = run("workspace", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--resolution", "1mm")
    assert r.exit_code == 2 and "GB" in r.output and "--resolution" in r.output


# --------------------------------------------------------------------------- #
# unsafe


def test_report_text_is_escaped(run, tmp_path):
    """A pose named like reportlab markup must neither crash the PDF nor embed a local image."""
    img = tmp_path / "x.png"
    img.write_bytes(b"\x89PNG\r\n\x1a\n")
    pose = f'<img src="{img}"/>'
    text = HEAD + _rows(30, pose=pose.replace(",", "")) + _rows(30, pose="<b>")
    pdf = tmp_path / "r.pdf"
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", text), "--pdf", pdf)
    assert r.exit_code == 0, r.output
    control = tmp_path / "control.pdf"
    run("iso9283", "evaluate", _write(tmp_path, "c.csv", HEAD + _rows(30, pose="A") + _rows(30, pose="B")),
        "--pdf", control)
    images = pdf.read_bytes().count(b"/Subtype /Image")
    assert images == control.read_bytes().count(b"/Subtype /Image") > 0  # the figures only, no planted image
    from pypdf import PdfReader

    text = "".join(page.extract_text() for page in PdfReader(pdf).pages)
    assert "<img" in text and "<b>" in text  # shown as text


def test_logo_must_be_an_image(run, tmp_path):
    tpl = _write(tmp_path, "t.yaml", "company: '<b>unclosed'\nlogo: /etc/hostname\n")
    r = run("iso9283", "evaluate", ISO / "measurements.csv", "--pdf", tmp_path / "r.pdf", "--template", tpl)
    assert r.exit_code == 2 and "PNG or JPEG" in r.output


def test_outputs_keep_modes_and_links(tmp_path):
    from cellplan.io import write_atomic

    old = os.umask(0o022)
    try:
        new = tmp_path / "new.txt"
        write_atomic(new, "a")
        assert stat.S_IMODE(new.stat().st_mode) == 0o644
        kept = tmp_path / "kept.txt"
        kept.write_text("x")
        kept.chmod(0o640)
        write_atomic(kept, "b")
        assert stat.S_IMODE(kept.stat().st_mode) == 0o640 and kept.read_text() == "b"
        target = tmp_path / "target.txt"
        target.write_text("x")
        link = tmp_path / "link.txt"
        link.symlink_to(target)
        write_atomic(link, "c")
        assert link.is_symlink() and target.read_text() == "c"
        write_atomic("/dev/null", "d")  # written through: the node stays a device
        assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    finally:
        os.umask(old)


def test_missing_output_folder_is_a_clean_error(run, tmp_path):
    r = run("schema", "-o", tmp_path / "nope" / "s.json")
    assert r.exit_code == 2 and "does not exist" in r.output


@pytest.mark.parametrize("home", ["", "/nonexistent/x"])
def test_cache_without_a_home_falls_back_to_a_temporary_folder(monkeypatch, home):
    from cellplan import cache

    for var in ("CELLPLAN_CACHE_DIR", "CELLPLAN_CACHE", "XDG_CACHE_HOME"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("HOME", home)
    folder, note = cache.cache_dir()
    assert note and str(folder).startswith(os.path.realpath(__import__("tempfile").gettempdir())[:4])
    assert not os.path.exists("/nonexistent")


def test_templates_resolve_inside_their_folders_only(run, tmp_path):
    for ref in ("/etc/passwd", "/proc/self/environ", "../../etc/passwd"):
        cell = _write(tmp_path, "c.yaml", f"robots:\n  - name: r\n    model: {ref}\n")
        r = run("validate", cell)
        assert r.exit_code == 1 and "CP101" in r.output, (ref, r.output)


def test_assembly_time_cap_holds_on_dense_products(run, tmp_path):
    """30 parts, 120 connections: the subset enumeration used to run before any limit applied."""
    import random

    rnd = random.Random(3)
    edges = {(i, rnd.randrange(i)) for i in range(1, 30)}
    while len(edges) < 120:
        a, b = rnd.sample(range(30), 2)
        if (b, a) not in edges:
            edges.add((a, b))
    conns = "\n".join(f"      - {{name: c{k}, parts: [p{a}, p{b}], kind: plane, free: [{rnd.choice(['+z', '-z', '+x'])}]}}"
                      for k, (a, b) in enumerate(sorted(edges)))
    cell = _write(tmp_path, "big.yaml", "products:\n  - name: big\n    parts: [" + ", ".join(f"p{i}" for i in range(30))
                  + "]\n    connections:\n" + conns + "\n")
    r = run("assembly", cell, "--seconds", "2", "--json")  # stopped by its own cap: not proven, or a plan
    assert r.exit_code in (0, 1) and "internal error" not in r.output
    d = json.loads(r.stdout)
    assert d["feasible"] or d["proven"] is False


def test_unknown_keys_cost_linear_time(run, tmp_path, monkeypatch):
    import difflib

    calls = []
    real = difflib.get_close_matches
    monkeypatch.setattr(difflib, "get_close_matches", lambda *a, **k: calls.append(1) or real(*a, **k))
    text = "robots:\n  - name: r\n    model: ur5e\n" + "".join(f"    zz{i}: 1\n" for i in range(10000))
    r = run("validate", _write(tmp_path, "keys.yaml", text))
    assert len(calls) <= 2 * 10000  # one look-up per unknown key at most (was quadratic: 27 s)
    assert r.exit_code == 1 and "9990 more error[CP011]" in r.output  # grouped, not 10,000 lines


@pytest.mark.parametrize("text", [
    "obstacles:\n  - {name: o, kind: box, size: [1e12, 1, 1]}\n",
    "obstacles:\n  - {name: o, kind: mesh, file: x.stl, scale: 1e308}\n",
    "obstacles:\n  - {name: o, kind: sphere, radius: .nan}\n",
])
def test_absurd_sizes_are_cp010(run, tmp_path, text):
    r = run("validate", _write(tmp_path, "c.yaml", text))
    assert r.exit_code == 1 and "CP010" in r.output, r.output


def test_mesh_limits_are_checked_before_loading(run, tmp_path, monkeypatch):
    import struct

    import trimesh

    def never(*a, **k):
        raise AssertionError("the mesh was loaded before its limits were checked")

    monkeypatch.setattr(trimesh, "load", never)

    huge = tmp_path / "huge.stl"
    with open(huge, "wb") as fh:  # 2 GB, sparse
        fh.seek(2 * 1024 ** 3)
        fh.write(b"\0")
    many = tmp_path / "many.stl"  # a binary STL whose header claims 10 million triangles
    many.write_bytes(b"\0" * 80 + struct.pack("<I", 10_000_000) + b"\0" * 50)
    (tmp_path / "bomb.zip").write_bytes(b"PK\x05\x06" + b"\0" * 18)
    for name, message in (("huge.stl", "limit for a mesh file"), ("bomb.zip", "not a mesh format")):
        r = run("validate", _write(tmp_path, "c.yaml", f"obstacles:\n  - {{name: o, kind: mesh, file: {name}}}\n"))
        assert r.exit_code == 1 and "CP107" in r.output and message in r.output, r.output
    from cellplan.model.meshes import precheck

    assert "triangles" in precheck(str(many)) or "triangles" in str(precheck(str(many)))


def test_package_urls_stay_inside_their_package(tmp_path):
    from cellplan.model.urdf import resolve_package

    pkg = tmp_path / "pkg" / "meshes"
    pkg.mkdir(parents=True)
    (pkg / "a.stl").write_text("solid a\nendsolid a\n")
    (tmp_path / "secret.stl").write_text("x")
    assert resolve_package("package://pkg/meshes/a.stl", [str(tmp_path)]) == str(pkg / "a.stl")
    assert resolve_package("package://pkg/../secret.stl", [str(tmp_path)]) is None
    assert resolve_package("package://pkg/meshes/../../secret.stl", [str(tmp_path)]) is None


def test_zero_variance_data_still_writes_the_pdf(run, tmp_path):
    text = "test,pose,cycle,t_s,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n" + "".join(
        f"pose,{p},{c},0,100,200,300,180,0,0\n" for p in ("P1", "P2", "P3", "P4", "P5") for c in range(1, 31)) + "".join(
        f"drift,P4,{c},{c * 1000},100,200,300,180,0,0\n" for c in range(1, 31))
    pdf = tmp_path / "r.pdf"
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", text), "--pdf", pdf)
    assert r.exit_code == 0, r.output
    assert pdf.read_bytes().startswith(b"%PDF")


def test_poses_file_over_the_limit_is_an_error_not_a_cut(tmp_path, monkeypatch):
    from cellplan import io
    from cellplan.errors import InputError

    monkeypatch.setattr(io, "MAX_TABLE_BYTES", 1000)
    p = _write(tmp_path, "poses.csv", "name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n" + "p,1,2,3,0,0,0\n" * 200)
    with pytest.raises(InputError, match="limit"):
        io.read_poses_csv(str(p))


def test_a_stray_quote_is_located(run, tmp_path):
    text = HEAD + _rows(3) + 'pose,P1,4,0,"1,2,3\n' + _rows(3)
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", text))
    assert r.exit_code == 2 and "internal error" not in r.output


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_a_full_stdout_is_a_clean_error():
    import subprocess
    import sys

    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "cellplan.cli", "schema"], stdout=full, stderr=subprocess.PIPE,
                           text=True)
    assert r.returncode == 2 and "No space left" in r.stderr and "Traceback" not in r.stderr


def test_one_cycle_still_writes_a_marked_report(run, tmp_path):
    pdf = tmp_path / "r.pdf"
    spec = _write(tmp_path, "spec.yaml", "RP_mm: 0.1\n")
    r = run("iso9283", "evaluate", _write(tmp_path, "m.csv", HEAD + _rows(1)), "--spec", spec, "--pdf", pdf)
    assert r.exit_code == 1 and pdf.read_bytes().startswith(b"%PDF")
    from pypdf import PdfReader

    text = "".join(p.extract_text() for p in PdfReader(pdf).pages)
    assert "not computable" in text and "PASS" not in text.split("Method")[0]


def test_schema_and_reference_errors_in_one_run(run, tmp_path):
    p = _write(tmp_path, "c.yaml", "robots:\n  - name: r1\n    model: ur5e\n    payload: lots\n"
               "tasks:\n  - {name: t, robot: r2, to: nowhere}\n")
    r = run("validate", p)
    assert r.exit_code == 1 and "CP010" in r.output and "unknown robot `r2`" in r.output
    assert "did you mean `r1`" in r.output and "unknown frame `nowhere`" in r.output


def test_unit_slips_are_warned(run, tmp_path):
    p = _write(tmp_path, "c.yaml", "robots:\n  - name: r\n    model: ur5e\n    base: {xyz: [0.8, 0, 0.5]}\n"
               "    tool: {tcp: {xyz: [0, 0, 0.15]}}\n")
    r = run("validate", p)
    assert r.output.count("CP129") == 2 and "were metres meant" in r.output and r.exit_code == 0
    r = run("fk", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--joints", "0,-1.57,1.57,-1.57,-1.57,0")
    assert "look like radians" in r.output and "--units rad" in r.output
