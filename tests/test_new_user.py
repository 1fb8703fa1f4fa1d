"""What a new user hits at the terminal and in CI (issue: the CLI in CI)."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys

import pytest

from .conftest import CELLS, ROOT, needs_shared


def test_dash_writes_to_stdout(run):
    r = run("schema", "-o", "-")
    assert r.exit_code == 0 and json.loads(r.stdout)["$schema"]
    r = run("assembly", CELLS / "scara_flashlight.yaml", "--export", "json", "-o", "-")
    assert r.exit_code == 0 and json.loads(r.stdout)["directed"]


def test_plot_suffixes(run, tmp_path):
    pdf = tmp_path / "ws.pdf"
    r = run("workspace", CELLS / "scara_flashlight.yaml", "--resolution", "40mm", "--samples", "50000", "--plot", pdf)
    assert r.exit_code == 0 and pdf.read_bytes().startswith(b"%PDF")
    r = run("workspace", CELLS / "scara_flashlight.yaml", "--plot", tmp_path / "ws.jpg")
    assert r.exit_code == 2 and ".png, .svg or .pdf" in r.output


def test_all_turns_in_text(run):
    args = ("ik", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--pose", "-600,300,900,180,0,0")
    plain, turns = run(*args), run(*args, "--all-turns")
    assert plain.exit_code == 0 and turns.exit_code == 0
    assert turns.output.count("\n") > plain.output.count("\n")  # every in-limit 2π variant listed
    assert " 1.1 " in turns.output or "1.1  " in turns.output


def test_new_files_get_the_umask(tmp_path):
    out = tmp_path / "s.json"
    subprocess.run(f"umask 022; {sys.executable} -m cellplan.cli schema -o {out}", shell=True, check=True, cwd=ROOT)
    assert stat.S_IMODE(os.stat(out).st_mode) == 0o644


@needs_shared  # cells/shared_robots/ur5_pallet.yaml reads ../shared/data/robots
def test_validate_takes_folders_and_refuses_an_empty_file(run, tmp_path):
    r = run("validate", CELLS)  # the files `check cells/` takes: less what cells/.cellplanignore names
    assert r.exit_code == 0 and "gantry_palletizing.yaml" in r.output and "invalid/tabs.yaml" not in r.output
    r = run("validate", CELLS / "invalid")
    assert r.exit_code in (1, 2) and "invalid/tabs.yaml" in r.output
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    r = run("validate", empty)
    assert r.exit_code == 1 and "CP007" in r.output


def test_did_you_mean_for_robots_and_fk_limits(run):
    r = run("fk", CELLS / "dual_arm_conveyor.yaml", "--robot", "lefft", "--joints", "0,0,0,0,0,0")
    assert r.exit_code == 2 and "did you mean `left`" in r.output
    r = run("fk", CELLS / "gantry_palletizing.yaml", "--joints", "100,100,99999,0")
    assert r.exit_code == 1 and "OUTSIDE LIMITS 0.000..1500.000 mm" in r.output


def test_select_and_ignore_codes(run):
    bad = CELLS / "invalid" / "product_errors.yaml"  # CP102, CP105 (unusable) and CP122
    every = run("validate", "--format", "json", bad)
    codes = {f["code"] for f in json.loads(every.stdout)["files"][0]["findings"]}
    assert len(codes) >= 2
    from cellplan.codes import UNWAIVABLE

    every = json.loads(every.stdout)["files"][0]["findings"]
    kept = {f["code"] for f in every if f["severity"] == "error" and f["code"] in UNWAIVABLE}
    waivable = sorted(codes - kept)
    assert waivable and kept  # the example has both kinds
    one = waivable[0]
    sel = run("validate", "--format", "json", "--select", one, bad)
    assert {f["code"] for f in json.loads(sel.stdout)["files"][0]["findings"]} == {one} | kept
    ign = run("validate", "--format", "json", "--ignore", one, bad)
    assert one not in {f["code"] for f in json.loads(ign.stdout)["files"][0]["findings"]}
    # errors that make the file unusable are never selected or ignored away (docs/ci.md)
    ign = run("validate", "--format", "json", "--ignore", ",".join(sorted(codes)), bad)
    assert {f["code"] for f in json.loads(ign.stdout)["files"][0]["findings"]} == kept


def test_progress_on_stderr_when_not_a_terminal(tmp_path):
    env = dict(os.environ, CELLPLAN_CACHE_DIR=str(tmp_path / "c"))
    r = subprocess.run([sys.executable, "-m", "cellplan.cli", "workspace", str(CELLS / "dual_arm_conveyor.yaml"),
                        "--robot", "left", "--resolution", "20mm", "--json"], capture_output=True, text=True,
                       env=env, cwd=ROOT)
    assert r.returncode == 0 and json.loads(r.stdout)["robot"] == "left"
    assert "cellplan: " in r.stderr and "%" in r.stderr  # a line every few seconds, also into a pipe


def test_init_writes_a_valid_cell_to_start_from(run, tmp_path):
    out = tmp_path / "cell.yaml"
    r = run("init", "--robot", "ur5e", "-o", out)
    assert r.exit_code == 0 and "next: cellplan validate" in r.output
    v = run("validate", "--strict", out)
    assert v.exit_code == 0, v.output
    assert run("reach", out, "--no-workspace").exit_code == 0  # every task pose of the starter cell is reached
    assert run("simulate", out, "--units", "3").exit_code == 0  # and it holds its takt
    assert run("init", "-o", out).exit_code == 2  # never replaces a file
    listed = run("init", "--list").output.split()
    assert "ur5e" in listed and "scara" in listed
    assert "did you mean `ur5e`" in run("init", "--robot", "ur5").output or "ur5" in listed


@pytest.mark.parametrize("template", ["cartesian", "cylindrical", "polar", "scara", "ur10e", "ur5", "ur10"])
def test_every_starter_cell_passes_check(run, tmp_path, template):
    """`cellplan init --robot T` for structures the arm layout does not suit (a gantry, cylindrical, polar):
    the fixture and the drop where the template reaches, the fence around it — `cellplan check` passes, with
    nothing the certification leaves out (the starter's gripper has shapes; the CB3 arms' base and upper arm,
    13.5 and 19 mm apart on the way to the pick, are not a contact)."""
    out = tmp_path / f"{template}.yaml"
    assert run("init", "--robot", template, "-o", out).exit_code == 0
    r = run("check", out, "--format", "json")
    assert r.exit_code == 0, r.output
    found = json.loads(r.stdout)["files"][0]["findings"]
    assert not [f for f in found if f["severity"] in ("error", "warning")], found


def test_validate_reads_a_cell_from_standard_input(tmp_path):
    from click.testing import CliRunner

    from cellplan.cli import cli

    good = (CELLS / "scara_flashlight.yaml").read_text()
    r = CliRunner().invoke(cli, ["validate", "-"], input=good)
    assert r.exit_code == 0, r.output
    r = CliRunner().invoke(cli, ["validate", "-"], input="robots:\n  - {name: a, model: ur5e, speed: 2}\n")
    assert r.exit_code == 1 and "<stdin>:2:" in r.output and "CP011" in r.output
    r = CliRunner().invoke(cli, ["validate", "-"], input="x" * (4 * 1024 * 1024 + 10))
    assert r.exit_code == 2 and "limit" in r.output


def test_large_json_is_compact_and_the_same_document(monkeypatch, capsys):
    """A document over the limit is written compact (json's C encoder), one under it indented: the same object."""
    import json

    from cellplan.cli import common

    doc = {"results": [{"name": f"p{i}", "joints": [1.5, -2.25]} for i in range(50)]}
    common.emit_json(doc)
    small = capsys.readouterr().out
    monkeypatch.setattr(common, "JSON_INDENT_LIMIT", 100)
    common.emit_json(doc)
    big = capsys.readouterr().out
    assert "\n  " in small and "\n" not in big.strip() and json.loads(small) == json.loads(big) == doc
