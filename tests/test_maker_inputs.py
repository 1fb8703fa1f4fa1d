"""What a cell with a maker's meshes read at run time rests on, and how its geometry is named (#41).

The maker's URDF places the meshes on the links (model.template_geometry): it is one of the cell's inputs (the
report's SHA-256s, the study cache key), and the cell report's collision geometry names the maker's package and
the folder the meshes were read from. Checksums here are hashlib's; the expected texts are written out by hand.
The tests skip when ../shared/data/robots is absent."""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

import pytest

from cellplan.model import load_cell
from cellplan.model import template_geometry as TG

ROBOTS = Path(__file__).resolve().parents[2] / "shared" / "data" / "robots"
KR16_URDF = "kuka_kr16_support/urdf/kr16_2.urdf"
SOURCE = {"kr16": ("KUKA's collision meshes (ROS-Industrial kuka_kr16_support, BSD)", "kuka_kr16_support"),
          "irb2400": ("ABB's collision meshes (ROS-Industrial abb_irb2400_support, Apache-2.0)", "abb_irb2400_support")}


@pytest.fixture(autouse=True)
def _no_env(monkeypatch):
    monkeypatch.delenv(TG.ENV, raising=False)


def need_robots():
    if not (ROBOTS / KR16_URDF).is_file() or not (ROBOTS / "abb_irb2400_support").is_dir():
        pytest.skip(f"{ROBOTS} not here")


def own_copy(tmp_path) -> Path:
    """A copy of kuka_kr16_support (its URDF and collision meshes) in tmp_path/desc; the cell file c.yaml names it."""
    pkg = tmp_path / "desc" / "kuka_kr16_support"
    (pkg / "urdf").mkdir(parents=True)
    shutil.copy(ROBOTS / KR16_URDF, pkg / "urdf" / "kr16_2.urdf")
    shutil.copytree(ROBOTS / "kuka_kr16_support" / "meshes" / "kr16_2" / "collision",
                    pkg / "meshes" / "kr16_2" / "collision")
    (tmp_path / "c.yaml").write_text("robot_descriptions: [desc]\nrobots:\n  - {name: r, model: kr16}\n")
    return pkg / "urdf" / "kr16_2.urdf"


def test_the_makers_urdf_is_an_input_and_a_changed_urdf_changes_the_checksums_and_the_study_key(tmp_path):
    """The URDF that places KUKA's meshes is listed with the meshes (its SHA-256 in the report's inputs); an edit
    of it that keeps every frame (a comment) changes the study's cache key, the meshes unchanged."""
    need_robots()
    from cellplan.cli.common import input_hashes
    from cellplan.model import urdf as U
    from cellplan.model.inputs import cell_inputs
    from cellplan.study.score import VariantKeys

    urdf = own_copy(tmp_path)
    cell_file = str(tmp_path / "c.yaml")
    res = load_cell(cell_file)
    assert "CP316" not in [f.code for f in res.findings]  # the copy's meshes are used
    files = [f for _, f in cell_inputs(res.cell, cell_file)]
    assert os.path.realpath(urdf) in files
    assert files.index(os.path.realpath(urdf)) < min(i for i, f in enumerate(files) if f.endswith(".stl"))
    sha = hashlib.sha256(urdf.read_bytes()).hexdigest()
    assert ("maker's URDF (robot r)", "kr16_2.urdf", sha) in input_hashes(res.cell, cell_file)

    text = (tmp_path / "c.yaml").read_text()
    before = VariantKeys({}, cell_file, ("reachable",)).key(text, {})
    urdf.write_text(urdf.read_text().replace("</robot>", "<!-- edited -->\n</robot>"))
    U.load.cache_clear()
    after = VariantKeys({}, cell_file, ("reachable",)).key(text, {})
    assert before is not None and after is not None and before != after
    assert hashlib.sha256(urdf.read_bytes()).hexdigest() != sha

    (tmp_path / "d.yaml").write_text("robot_descriptions: [nowhere]\nrobots:\n  - {name: r, model: kr16}\n")
    res = load_cell(tmp_path / "d.yaml")  # no package found: no URDF (CP316 says so)
    assert [what for what, _ in cell_inputs(res.cell, str(tmp_path / "d.yaml"))] == [
        "cell file", "robot template `kr16` (robot r)"]


@pytest.mark.parametrize("name", sorted(SOURCE))
def test_the_geometry_names_the_makers_package_and_where_it_was_read(name, tmp_path):
    """The starter `init --robot NAME --descriptions ROBOTS` writes (as tests/test_maker_meshes.py makes it): each
    link body's geometry says whose meshes these are and the package folder they were read from."""
    need_robots()
    from click.testing import CliRunner

    from cellplan.cli import cli
    from cellplan.collision.bodies import robot_bodies

    out = tmp_path / f"{name}.yaml"
    r = CliRunner().invoke(cli, ["init", "--robot", name, "--descriptions", str(ROBOTS), "-o", str(out)])
    assert r.exit_code == 0, r.output
    res = load_cell(out)
    who, package = SOURCE[name]
    want = f"{who}, read from {os.path.realpath(ROBOTS / package)}, 1 convex piece"
    links = [b for b in robot_bodies(res.cell, res.cell.robots[0]).bodies if b.kind == "link"]
    assert len(links) == 7 and [b.source for b in links] == [want] * 7

    # `links:` written in the cell replace the maker's meshes: the geometry says `links` shapes, not the maker's
    out.write_text(out.read_text().replace("    model: ", "    links: [{link: 1, shapes: [{kind: box, size: [300, 300, "
                                           "400]}]}]\n    model: ", 1))
    res = load_cell(out)
    assert res.ok, [f.text() for f in res.findings]
    body = [b for b in robot_bodies(res.cell, res.cell.robots[0]).bodies if b.link == 1]
    assert [b.source for b in body] == ["`links` shapes: box (1 convex piece)"]


def test_the_simulate_text_names_the_makers_package(run, tmp_path):
    need_robots()
    out = tmp_path / "kr16.yaml"
    assert run("init", "--robot", "kr16", "--descriptions", ROBOTS, "-o", out).exit_code == 0
    r = run("simulate", out)
    where = os.path.realpath(ROBOTS / "kuka_kr16_support")
    row = [line for line in r.output.splitlines() if line.startswith("arm/link0–")]
    assert row == [f"arm/link0–6  {SOURCE['kr16'][0]}, read from {where}, 1 convex piece"], r.output
