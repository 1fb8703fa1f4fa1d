"""Reports people read (#40): page 1 holds the figures a signer looks for, the reach section is a summary with the
worst poses (the CLI's columns) and every pose is in an appendix, no page is blank (rendered by pdftoppm)."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from .conftest import CELLS


def _pages(pdf):
    from pypdf import PdfReader

    return [p.extract_text() for p in PdfReader(str(pdf)).pages]


def blank_pages(pdf, tmp_path) -> list[int]:
    """Pages (1-based) with next to nothing between the running header and the footer, rendered by pdftoppm."""
    from matplotlib.image import imread

    out = tmp_path / "pg"
    subprocess.run(["pdftoppm", "-r", "30", "-gray", "-png", str(pdf), str(out)], check=True, timeout=120)
    blank = []
    for i, f in enumerate(sorted(tmp_path.glob("pg-*.png"), key=lambda p: int(p.stem.split("-")[-1])), 1):
        img = imread(str(f))
        img = img if img.ndim == 2 else img[..., 0]
        h = img.shape[0]
        body = img[int(0.08 * h):int(0.92 * h)]
        if (body < 0.8).mean() < 0.004:
            blank.append(i)
    return blank


@pytest.fixture(scope="module")
def two_arm_report(tmp_path_factory):
    from click.testing import CliRunner

    from cellplan.cli import cli

    d = tmp_path_factory.mktemp("rep")
    out = d / "cell.pdf"
    r = CliRunner().invoke(cli, ["check", str(CELLS / "dual_arm_conveyor.yaml"), "--report", str(out)],
                           catch_exceptions=False)
    assert r.exit_code == 0, r.output
    return out


def test_page_one_has_the_figures_a_signer_looks_for(two_arm_report):
    pages = _pages(two_arm_report)
    one = " ".join(pages[0].split())
    cycle = " ".join("\n".join(pages).split())
    ct = re.search(r"Cycle time (\d+\.\d{3}) s \(steady state\)", cycle).group(1)  # the Cycle section's figure
    assert f"cycle time {ct} s takt 4.000 s met" in one  # cycle.takt: 4 s in the cell file
    for cls in ("environment", "robot", "self"):
        assert re.search(rf"smallest clearance \({cls}\) \d+\.\d mm \S+ / \S+ at \d+\.\d{{3}} s proven ≥ \d+\.\d mm",
                         one), cls
    m = re.search(r"safety distance loading (\d+) mm S = (\d+) mm, margin \+(\d+) mm pass", one)
    assert m and int(m.group(1)) - int(m.group(2)) == pytest.approx(int(m.group(3)), abs=1)
    for robot, rated in (("left", 12.5), ("right", 5.0)):  # UR10e and UR5e
        m = re.search(rf"payload {robot} (\d+\.\d\d) kg (\d+) % of {rated:.1f} kg", one)
        assert m and round(float(m.group(1)) / rated * 100) == int(m.group(2))
    assert "verdict PASS" in one


@pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="no pdftoppm (poppler-utils; .ci/run installs it)")
def test_no_page_of_the_cell_report_is_blank(two_arm_report, tmp_path):
    assert blank_pages(two_arm_report, tmp_path) == []
    assert _no_split_numbers("\n".join(_pages(two_arm_report))) == []


def test_reach_is_a_summary_and_every_pose_is_in_the_appendix(run, tmp_path):
    from .test_long_reports import CELL

    f = tmp_path / "many.yaml"
    f.write_text(CELL)
    out = tmp_path / "out.pdf"
    r = run("check", f, "--skip", "simulate", "--report", out)
    assert r.exit_code == 1, r.output
    text = "\n".join(_pages(out))
    reach = text[text.index("\nReach\n"):text.index("\nAssembly\n") if "\nAssembly\n" in text else None]
    reach = reach[:reach.index("Assumptions")] if "Assumptions" in reach else reach
    m = re.search(r"scara (\d+) (\d+) (\d+) (\d+)", reach)  # robot, poses, ok, warning, error
    n, ok, warn, err = map(int, m.groups())
    assert n == ok + warn + err and n >= 150 and err >= 1 and warn >= 1
    shown = re.findall(r"^scara \S", reach, re.M)
    assert len(shown) == 10 + 1  # the ten that matter most (and the summary row)
    assert re.search(r"^scara \S*too_far\S* unreachable", reach, re.M)  # the error comes first
    appendix = text[text.index("Appendix: every reach pose"):]
    assert len(re.findall(r"^scara \S", appendix, re.M)) >= n  # every pose (a long name's row may wrap)
    if shutil.which("pdftoppm"):
        assert blank_pages(out, tmp_path) == []


def _no_split_numbers(text: str) -> list:
    """Lines that are a number's tail (1-4 digits alone) or end in a number's head ('0.' before a line of digits)."""
    lines = text.splitlines()
    bad = [ln for ln in lines if re.fullmatch(r"\s*\d{1,4}\s*", ln)]
    bad += [a + " | " + b for a, b in zip(lines, lines[1:]) if re.search(r"\d\.$", a) and re.match(r"\d", b)]
    return bad


@pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="no pdftoppm (poppler-utils; .ci/run installs it)")
def test_the_iso9283_reports_start_on_page_one_with_whole_numbers(run, tmp_path):
    pytest.importorskip("pinocchio")
    iso = CELLS / "iso9283"
    real = tmp_path / "real.pdf"
    assert run("iso9283", "evaluate", iso / "measurements.csv", "--commands", iso / "plan.json", "--spec",
               iso / "spec.yaml", "--pdf", real).exit_code in (0, 1)
    plan = tmp_path / "plan.json"
    r = run("iso9283", "plan", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--json")
    plan.write_text(getattr(r, "stdout", r.output))
    virtual = tmp_path / "virtual.csv"
    assert run("iso9283", "simulate", CELLS / "dual_arm_conveyor.yaml", "--robot", "left", "--plan", plan,
               "-o", virtual).exit_code == 0
    vpdf = tmp_path / "virtual.pdf"
    assert run("iso9283", "evaluate", virtual, "--commands", plan, "--pdf", vpdf).exit_code in (0, 1)
    for pdf in (real, vpdf):
        d = tmp_path / pdf.stem
        d.mkdir()
        assert blank_pages(pdf, d) == [], pdf.name  # the virtual report's title block left page 1 blank
        pages = _pages(pdf)
        assert "ISO 9283 performance acceptance test" in pages[0].split("\n", 1)[1]
        assert _no_split_numbers("\n".join(pages)) == []


@pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="no pdftoppm (poppler-utils; .ci/run installs it)")
@pytest.mark.parametrize("name", ["scara_flashlight.yaml", "machine_tending.yaml", "reach_verdicts.yaml",
                                  "shared_robots/ur5_pallet.yaml", "gantry_palletizing.yaml", "handover_buffer.yaml",
                                  "palletizer_interlocked.yaml"])
def test_example_cell_reports_have_no_blank_page_and_whole_numbers(run, tmp_path, name):
    out = tmp_path / "cell.pdf"
    r = run("check", CELLS / name, "--report", out)
    assert r.exit_code in (0, 1), r.output
    assert blank_pages(out, tmp_path) == []
    pages = _pages(out)
    assert "Key figures" in pages[0]
    assert _no_split_numbers("\n".join(pages)) == []
