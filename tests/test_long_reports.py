"""Reports and text on long content (#35): `check --report` of a cell with 150 configuration changes and a
5,000-character task name renders (it was exit 3: a reportlab LayoutError on a 14,383-character reason), the
findings are printed, a reason is bounded in text and whole in JSON, a configuration change names two branches.
"""

from __future__ import annotations

import json
import random
import re

import pytest

NAME = "sort" + "_1234567890" * 500  # a task name of 5,004 characters: every pose name holds it

# a SCARA (l2 = 325, l3 = 275 mm) and a 5 x 30 tray across its front: the left half of the tray is reached on
# one elbow only, the right half (and the place target) on the other; one target beyond the 600 mm reach
CELL = f"""cell: {{name: many-changes}}
robots:
  - {{name: scara, model: scara, tool: {{gripper: finger}}}}
grippers:
  - {{name: finger, kind: two_finger_parallel, stroke: 20, tcp: {{xyz: [0, 0, 90]}},
     shapes: [{{kind: cylinder, radius: 25, length: 90, pose: {{xyz: [0, 0, 45]}}}}]}}
feeders:
  - name: tray
    kind: pallet
    pose: {{xyz: [0, -300, 150]}}
    capacity: 150
    pallet:
      rows: 5
      columns: 30
      pitch: [30, 26]
      first: {{xyz: [-377, -60, 50], rpy: [180, 0, 0]}}
targets:
  - {{name: too_far, robot: scara, xyz: [0, 900, 200], rpy: [180, 0, 0]}}
  - {{name: right, robot: scara, xyz: [389.7, -225, 200], rpy: [180, 0, 0]}}
tasks:
  - {{name: {NAME}, robot: scara, from: tray, to: right}}
"""


@pytest.fixture
def cell(tmp_path):
    f = tmp_path / "many.yaml"
    f.write_text(CELL)
    return f


def _pages(pdf):
    from pypdf import PdfReader

    return [p.extract_text() for p in PdfReader(str(pdf)).pages]


def test_a_report_of_many_long_reach_rows_renders(run, cell, tmp_path):
    out = tmp_path / "out.pdf"
    r = run("check", cell, "--skip", "simulate", "--report", out)
    assert r.exit_code == 1, r.output  # was 3: LayoutError, and the findings were replaced by CP000
    assert "CP000" not in r.output and "internal error" not in r.output
    assert re.search(r"many\.yaml:\d+:\d+: error\[CP410\]: scara: pose `too_far` unreachable", r.output)
    assert "warning[CP411]" in r.output and "configuration_change" in r.output
    assert max(len(line) for line in r.output.splitlines()) <= 1100  # findings text: bounded
    pages = _pages(out)
    text = "\n".join(pages)
    assert "Cell report: many-changes" in text and "Reach" in text and "Findings" in text
    # the reach table (the appendix: every pose, the CLI's columns): 152 rows over several pages, its header on each
    heads = [p for p in pages if re.search(r"robot\s+pose\s+verdict\s+joint\s+margin\s+manipulability", p)]
    assert len(heads) >= 3
    assert text.count("configuration_change") >= 150
    assert "characters not shown: the JSON output has them all" in " ".join(text.split())
    # numbers are never split: every run of digits next to an underscore (the name's groups) is whole, even where
    # the name is broken into lines (or ends in an ellipsis: a finding quotes a name's first characters)
    groups = 0
    for m in re.finditer(r"\d+", text):
        near = text[m.start() - 1:m.start()] + text[m.end():m.end() + 1]
        if "_" in near:
            groups += 1
            assert m.group() == "1234567890" or (text[m.end():m.end() + 1] == "…"
                                                 and "1234567890".startswith(m.group())), (m.group(), near)
    assert groups > 10_000


def test_the_reason_names_two_branches_and_is_whole_in_json(run, cell):
    r = run("reach", cell, "--json", "--no-workspace")
    assert r.exit_code == 1, r.output  # too_far
    (robot,) = json.loads(r.stdout)["robots"]
    changes = [t for t in robot["targets"] if t["verdict"] == "configuration_change"]
    assert len(changes) >= 100
    for t in changes:
        reason = t["reason"]
        assert reason.startswith(f"task `{NAME}` needs different arm configurations: `{NAME}:")  # whole in JSON
        assert sorted(re.findall(r"elbow [AB]", reason)) == ["elbow A", "elbow B"]  # the two branches, once each
        assert reason.count(NAME) <= 5  # the task and the poses either side of one change, not all 151 poses
        m = re.search(r"\(change (\d+) of (\d+) in its (\d+) poses\)$", reason)
        assert m and 1 <= int(m.group(1)) <= int(m.group(2)) and m.group(3) == "151"
    text = run("reach", cell, "--no-workspace")
    lines = text.output.splitlines()
    assert max(len(line) for line in lines) <= 1000 and "characters not shown" in text.output
    assert len(text.output) < 200_000  # it was 978 KB for 154 poses of a shorter name


def test_runs_of_one_arm_configuration():
    """The fewest runs with a common branch, in order (hand-worked): {A,B},{A} keep A; {B},{B,C} keep B; {C}."""
    from cellplan.reach.cells import _change_reason, _runs

    runs = _runs([{"A", "B"}, {"A"}, {"B"}, {"B", "C"}, {"C"}])
    assert runs == [(0, 1, {"A"}), (2, 3, {"B"}), (4, 4, {"C"})]
    names = ["p0", "p1", "p2", "p3", "p4"]
    assert _change_reason("t", names, runs, 0) == ("task `t` needs different arm configurations: `p0` … `p1` "
                                                   "(2 poses): A, `p2` … `p3` (2 poses): B (change 1 of 2 in its 5 poses)")
    assert _change_reason("t", names, runs, 4).endswith("`p2` … `p3` (2 poses): B, `p4`: C (change 2 of 2 in its 5 poses)")
    assert _change_reason("t", ["a", "b"], _runs([{"up"}, {"down", "x"}]), 1) == (
        "task `t` needs different arm configurations: `a`: up, `b`: down (or 1 more)")


def test_clip_keeps_both_ends_and_whole_numbers():
    from cellplan.render.text import clip

    assert clip("short", 400) == "short"
    text = "a" * 300 + "_" + "9" * 50 + "_" + "b" * 300
    c = clip(text, 400)
    m = re.fullmatch(r"(a+_?9*) … \[([\d,]+) characters not shown: the JSON output has them all\] … (9*_?b+)", c)
    assert m, c
    head, hidden, tail = m.group(1), int(m.group(2).replace(",", "")), m.group(3)
    assert len(head) + hidden + len(tail) == len(text)
    assert head.count("9") in (0, 50) and tail.count("9") in (0, 50)  # the number whole on one side or hidden
    words = clip("word " * 1000, 400)
    assert len(words) < 500 and " … [" in words


def test_pieces_never_split_a_number_that_fits():
    """Seeded random words of letters, digits and punctuation: the pieces give the word back, each fits the line,
    and no number that fits a line is split."""
    from cellplan.render.pdf import _width, pieces

    rng = random.Random(35)
    alphabet = "abcxyz_:/.[]()-" + "0123456789" * 3
    for _ in range(300):
        word = "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 120)))
        width = rng.uniform(20, 120)
        got = pieces(word, width, "Helvetica", 8)
        assert "".join(got) == word
        numbers = [m for m in re.finditer(r"[-+]?\d+(?:[.,:]\d+)*", word) if _width(m.group(), "Helvetica", 8) <= width]
        cuts, at = set(), 0
        for p in got[:-1]:
            at += len(p)
            cuts.add(at)
        for m in numbers:
            assert not any(m.start() < c < m.end() for c in cuts), (word, got, m.group())
        for p in got:
            if _width(p, "Helvetica", 8) > width:  # only a run of one kind wider than the line by itself
                assert len(p) == 1 or p.isalpha() or p.isdigit(), (word, got, p)


def test_a_table_of_long_cells_and_many_columns_builds():
    """A 12-column table (as the ISO 13855 inputs) of 60 rows with 2,000-character words and numbers: pages, not
    a LayoutError; every number whole in the text."""
    from cellplan.render.pdf import Report

    rep = Report("t" * 5000, {})
    rows = [[f"c{j}" for j in range(12)]]
    for i in range(60):
        rows.append([f"{i * 1000003:,}", "x" * 2000, f"{i / 7:.6f}", "word " * 200] + [f"{-i * 12.5:.1f}"] * 8)
    rep.table(rows)
    rep.heading("End", 2)
    from pypdf import PdfReader
    import io

    reader = PdfReader(io.BytesIO(rep.build()))
    text = "\n".join(p.extract_text() for p in reader.pages)
    assert len(reader.pages) > 5 and "End" in text
    for i in (7, 23, 59):
        assert f"{i * 1000003:,}" in text and f"{i / 7:.6f}" in text and f"{-i * 12.5:.1f}" in text


def test_a_report_that_fails_keeps_the_findings(run, cell, tmp_path, monkeypatch):
    """A bug in the report is exit 3 (CP000), and the findings of the check are still printed."""
    import cellplan.render.pdf_cell as P

    def broken(*args, **kwargs):
        raise RuntimeError("the report is broken")

    monkeypatch.setattr(P, "cell_report_pdf", broken)
    r = run("check", cell, "--skip", "simulate", "--report", tmp_path / "out.pdf")
    assert r.exit_code == 3
    assert "error[CP410]: scara: pose `too_far` unreachable" in r.output
    assert "error[CP000]: internal error writing the report" in r.output and "the report is broken" in r.output


def test_findings_text_is_bounded_and_json_whole():
    from cellplan.errors import Finding, Severity
    from cellplan.render.findings import TEXT_CHARS, as_json, as_text

    message = "a reason " + "with many words " * 2000
    f = Finding(Severity.WARNING, "CP411", message, "cell.yaml", 3, 1)
    text = as_text([("cell.yaml", [f])], False)
    assert max(len(line) for line in text.splitlines()) <= TEXT_CHARS + 100 and "characters not shown" in text
    assert json.loads(as_json([("cell.yaml", [f])], False))["files"][0]["findings"][0]["message"] == message


def test_a_long_title_keeps_its_numbers_whole_and_the_footer_one_line():
    """The cell's name is the report's title: the heading (and a paragraph naming it) breaks it between its digit
    groups, the page footer holds a shortened one (it ran into "page 1 of N")."""
    import io

    from pypdf import PdfReader

    from cellplan.render.pdf import Report, escape
    from cellplan.render.text import shorten

    rep = Report("Cell report: " + NAME, {})
    rep.title_block([("Cell", NAME), ("Result", "PASS")])
    rep.para(f"<b>PASS</b>: bottleneck {escape(NAME[:1500])}.")
    (page,) = PdfReader(io.BytesIO(rep.build())).pages
    lines = page.extract_text().splitlines()
    footer = next(line for line in lines if "page 1 of 1" in line)
    assert len(footer) < 120 and "…" in footer
    groups = re.findall(r"(?<=_)\d+|\d+(?=_)", "\n".join(lines))
    assert len(groups) > 50 and set(groups) <= {"1234567890"} | {"1234567890"[:k] for k in range(1, 10)}
    assert shorten("cell_1234567890_1234567890", 20) == "cell_1234567890_…" and shorten("ok", 20) == "ok"


def test_thirteen_columns_of_numbers_keep_every_number_and_header_whole():
    """The ISO 9283 pose table (13 columns): with 6 pt padding its words do not fit, so the cells get 2 pt and
    every header word and number stays on one line (equal widths split "-0.0213" between its digits)."""
    import io

    from pypdf import PdfReader

    from cellplan.render.pdf import Report

    head = ["pose", "cycles", "AP", "APx", "APy", "APz", "RP", "RPa", "RPb", "RPc", "RPa", "RPb", "RPc"]
    body = [[f"P{i}", "30", "0.0635", "0.0509", "-0.0213", "0.0315", "0.0278", "0.0095", "-0.0046", "0.0015",
             "0.0053", "0.0052", "0.0053"] for i in range(1, 6)]
    rep = Report("ISO 9283", {})
    rep.table([head] + body)
    text = PdfReader(io.BytesIO(rep.build())).pages[0].extract_text()
    lines = text.splitlines()
    assert any(line.split()[:2] == ["pose", "cycles"] for line in lines)
    for i in range(1, 6):
        assert any(line.split()[:5] == [f"P{i}", "30", "0.0635", "0.0509", "-0.0213"] for line in lines), text


def test_numbered_bodies_of_one_geometry_are_one_range():
    # the palletizer's 50 placed cartons were one 900-character row of the collision geometry table
    from cellplan.collision.ids import BodyId
    from cellplan.render.safety import geometry_rows

    src = "a placed part's `shape`"
    geo = [(BodyId.placed("pallet", f"placed carton {n}"), src) for n in range(1, 51)]
    geo += [(BodyId.placed("nest", "placed pin 3"), src), (BodyId.placed("nest", "placed pin 4"), src),
            (BodyId.placed("nest", "placed pin 7"), src)]
    assert geometry_rows(geo) == [["pallet/placed carton 1–50", src],
                                  ["nest/placed pin 3, placed pin 4, placed pin 7", src]]
