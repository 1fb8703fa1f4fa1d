"""Cell validation: example cells are clean, every invalid cell gives its codes, output formats."""

import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from cellplan.errors import Severity
from cellplan.model import load_cell, parse_cell

from .conftest import CELLS, ROOT

GOOD = sorted(CELLS.glob("*.yaml"))
BAD = sorted((CELLS / "invalid").glob("*.yaml"))


def expected_codes(path):
    """The codes a file of cells/invalid/ must produce: `# expect: CODES` (validate) or
    `# expect simulate: CODES` (a valid file whose simulated cycle fails)."""
    first = path.read_text(encoding="utf-8", errors="replace").splitlines()[0]
    m = re.match(r"#\s*expect( simulate)?:\s*(.*)", first)
    assert m, f"{path} must start with '# expect: CODES' or '# expect simulate: CODES'"
    return {c.strip() for c in m.group(2).split(",")}


def command_of(path) -> str:
    return "simulate" if path.read_text(encoding="utf-8", errors="replace").startswith("# expect simulate") \
        else "validate"


def test_there_are_enough_examples():
    assert len(GOOD) >= 3 and len(BAD) >= 15


@pytest.mark.parametrize("path", GOOD, ids=lambda p: p.name)
def test_example_cells_validate_cleanly(path):
    res = load_cell(path)
    assert res.ok, [f.text() for f in res.findings]
    assert not res.warnings, [f.text() for f in res.warnings]


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_invalid_cells_produce_their_codes(path, run):
    want = expected_codes(path)
    if command_of(path) == "simulate":
        assert run("validate", path).exit_code == 0
        r = run("simulate", path, "--json", "--units", "6")
        assert r.exit_code == 1, r.output
        assert want <= {f["code"] for f in json.loads(r.stdout)["findings"] if f["severity"] == "error"}
        return
    r = run("validate", "--format", "json", path)
    assert r.exit_code == 1, r.output
    data = json.loads(r.stdout)
    (entry,) = data["files"]
    assert entry["ok"] is False
    got = {f["code"] for f in entry["findings"] if f["severity"] == "error"}
    assert want <= got, (want, got)
    for f in entry["findings"]:  # every finding is located
        assert f["line"] is not None and f["column"] is not None, f


def test_all_errors_of_a_file_are_reported():
    res = load_cell(CELLS / "invalid" / "many_errors.yaml")
    keys = {f.key for f in res.errors}
    assert {"cell.unts", "robots[0].payload", "robots[0].kinematics.vector.joints[0].type", "feeders[0].name"} <= keys


def test_unknown_key_suggests_the_nearest():
    res = load_cell(CELLS / "invalid" / "unknown_key.yaml")
    (f,) = res.errors
    assert (f.line, f.column) == (8, 45)
    assert "did you mean `limits`" in f.hint


def test_text_format_is_file_line_col(run):
    r = run("validate", CELLS / "invalid" / "bad_reference.yaml")
    assert r.exit_code == 1
    assert re.search(r"bad_reference.yaml:8:36: error\[CP102\]: unknown feeder or conveyor stop `bowel`", r.output)
    assert "did you mean `bowl`" in r.output


def test_github_format(run):
    r = run("validate", "--format", "github", CELLS / "invalid" / "many_errors.yaml")
    lines = r.output.strip().splitlines()
    assert len(lines) == 4
    for line in lines:
        assert re.match(r"::error file=[^,]+many_errors.yaml,line=\d+,col=\d+(,title=CP\d+)?::\S", line), line


def test_junit_format(run):
    r = run("validate", "--format", "junit", *GOOD, CELLS / "invalid" / "tabs.yaml")
    root = ET.fromstring(r.output)
    cases = root.findall(".//testcase")
    assert len(cases) == len(GOOD) + 1
    failed = [c.get("name") for c in cases if c.find("failure") is not None]
    assert len(failed) == 1 and failed[0].endswith("tabs.yaml")
    assert r.exit_code == 1


def test_exit_codes(run, tmp_path):
    assert run("validate", *GOOD).exit_code == 0
    assert run("validate", *GOOD, CELLS / "invalid" / "tabs.yaml").exit_code == 1
    assert run("validate", tmp_path / "missing.yaml").exit_code == 2
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(b"\x00\x01\x02\xff" * 100)
    r = run("validate", garbage, *GOOD)
    assert r.exit_code == 2
    assert "NUL byte" in r.output
    assert run("validate", "--format", "yaml", GOOD[0]).exit_code == 2


def test_strict_makes_warnings_fail(run, tmp_path):
    p = tmp_path / "warn.yaml"
    p.write_text("feeders:\n  - {name: bowl, kind: vibratory_bowl}\n")
    res = load_cell(p)
    assert res.ok and {f.code for f in res.warnings} == {"CP116", "CP117"}
    assert run("validate", p).exit_code == 0
    assert run("validate", "--strict", p).exit_code == 1


def test_only_robots_is_valid_and_an_empty_file_is_an_error():
    assert parse_cell("robots:\n  - {name: a, model: ur5e}\n").ok
    for text in ("", "# only a comment\n", "{}\n"):
        res = parse_cell(text)
        assert not res.ok and [f.code for f in res.errors] == ["CP007"]
    assert not parse_cell("- just\n- a list\n").ok


def test_units_and_explicit_units_are_si():
    res = parse_cell(
        "cell: {units: {length: m, angle: rad}}\n"
        "robots:\n"
        "  - name: a\n"
        "    model: ur5e\n"
        "    base: {xyz: [1.5, '200 mm', 0], rpy: [0, 0, '90 deg']}\n"
        "    max_tcp_speed: 0.5\n"
    )
    assert res.ok, [f.text() for f in res.findings]
    r = res.cell.robots[0]
    assert r.base.xyz == pytest.approx((1.5, 0.2, 0.0))
    assert r.base.rpy[2] == pytest.approx(1.5707963267948966)
    assert r.max_tcp_speed == pytest.approx(0.5)
    # the template is read in its own units (mm), whatever the cell's
    assert r.kinematics.dh.joints[0].d == pytest.approx(0.1625)


def test_cell_overrides_template_fields():
    res = parse_cell("robots:\n  - {name: a, model: ur5e, payload: 3 kg}\n")
    r = res.cell.robots[0]
    assert r.payload == 3.0 and r.manufacturer == "Universal Robots"


def test_model_is_immutable():
    res = load_cell(GOOD[0])
    with pytest.raises(Exception):
        res.cell.robots[0].name = "x"
    assert isinstance(res.cell.robots, tuple)


def test_mesh_paths_resolve_relative_to_the_file(tmp_path):
    import trimesh

    sub = tmp_path / "sub"
    sub.mkdir()
    trimesh.creation.box((0.1, 0.1, 0.1)).export(sub / "box.stl")
    cell = tmp_path / "c.yaml"
    cell.write_text("obstacles:\n  - {name: m, kind: mesh, file: sub/box.stl}\n")
    res = load_cell(cell)
    assert res.ok, [f.text() for f in res.findings]
    assert res.cell.obstacles[0].file == str(sub / "box.stl")


def test_inputs_are_never_modified(run):
    before = {p: p.read_bytes() for p in GOOD + BAD}
    run("validate", *GOOD, *BAD)
    assert {p: p.read_bytes() for p in GOOD + BAD} == before


def test_no_traceback_on_any_invalid_cell():
    out = subprocess.run([sys.executable, "-m", "cellplan.cli", "validate", *map(str, BAD)],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 1
    assert "Traceback" not in out.stdout + out.stderr


def test_schema_is_draft_2020_12_and_accepts_the_examples(run):
    jsonschema = pytest.importorskip("jsonschema")
    import yaml

    r = run("schema")
    assert r.exit_code == 0
    schema = json.loads(r.stdout)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    for p in GOOD:
        errs = [e.message for e in v.iter_errors(yaml.safe_load(p.read_text()))]
        assert not errs, (p, errs)
    bad = yaml.safe_load((CELLS / "invalid" / "unknown_key.yaml").read_text())
    assert list(v.iter_errors(bad))


def test_schema_output_file_written_atomically(run, tmp_path):
    out = tmp_path / "cell.schema.json"
    assert run("schema", "-o", out).exit_code == 0
    assert json.loads(out.read_text())["title"] == "cellplan cell file"
    assert [p.name for p in tmp_path.iterdir()] == ["cell.schema.json"]


def test_format_doc_is_up_to_date_and_lists_every_code():
    from cellplan.model import docs

    text = docs.DOC.read_text(encoding="utf-8")
    assert docs.updated(text) == text, "run: python -m cellplan.model.docs --write"
    import pathlib

    src = "".join(p.read_text() for p in pathlib.Path(ROOT / "cellplan").rglob("*.py"))
    used = set(re.findall(r'"(CP\d{3})"', src))
    documented = set(re.findall(r"^\| (CP\d{3}) \|", text, re.M))
    assert used <= documented, used - documented


def test_template_by_path_and_gravity_check(tmp_path):
    import shutil

    shutil.copy(ROOT / "templates" / "robots" / "irb120.yaml", tmp_path / "my_arm.yaml")
    cell = tmp_path / "c.yaml"
    cell.write_text("cell: {world: {gravity: [0, -9.81, 0]}}\nrobots:\n  - {name: a, model: my_arm.yaml}\n")
    res = load_cell(cell)
    assert res.ok and res.cell.robots[0].manufacturer == "ABB"
    assert [f.code for f in res.warnings] == ["CP126"]


def test_radians_written_as_degrees_are_flagged():
    res = parse_cell("robots:\n  - name: r\n    kinematics:\n      vector:\n        joints:\n"
                     "          - {type: R, e: z, limits: [-3.14, 3.14]}\n")
    assert [f.code for f in res.warnings] == ["CP110"] and "radians" in res.warnings[0].message


@pytest.mark.skipif(not (ROOT.parent / "shared" / "data" / "robots").is_dir(), reason="../shared not present")
def test_urdf_example_cell_validates_cleanly(run):
    path = CELLS / "shared_robots" / "ur5_pallet.yaml"
    res = load_cell(path)
    assert res.ok and not res.warnings, [f.text() for f in res.findings]
    r = run("reach", path, "--no-workspace")
    assert r.exit_code == 0, r.output


def test_gripper_defaults_of_method_md():
    # method.md §8: Venturi about 70 % vacuum, pump about 90 %; electromagnet up to ~100 °C, permanent ~500 °C
    res = parse_cell(
        "grippers:\n"
        "  - {name: v1, kind: vacuum, vacuum: {source: venturi}}\n"
        "  - {name: v2, kind: vacuum, vacuum: {source: pump}}\n"
        "  - {name: v3, kind: vacuum, vacuum: {source: pump, level: 80 %}}\n"
        "  - {name: m1, kind: magnetic, magnetic: {type: electro}}\n"
        "  - {name: m2, kind: magnetic, magnetic: {type: permanent}}\n"
    )
    g = {x.name: x for x in res.cell.grippers}
    assert [g[n].vacuum.effective_level for n in ("v1", "v2", "v3")] == pytest.approx([0.7, 0.9, 0.8])
    assert g["m1"].magnetic.effective_max_temperature == 100.0
    assert g["m2"].magnetic.effective_max_temperature == 500.0
