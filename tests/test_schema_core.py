"""Start-up (#38): a cell file without area scanners and interlocked guards is validated by schema.CellCore, whose
safety section leaves those two kinds out so their validators are not built. It must read every such file exactly
as the whole schema does, and a file that has either section (or misspells one) must meet the whole schema."""

from __future__ import annotations

import pytest

from cellplan.model import parse_cell
from cellplan.model import schema as S

from .conftest import CELLS

EXAMPLES = sorted(CELLS.glob("*.yaml")) + sorted((CELLS / "shared_robots").glob("*.yaml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_core_schema_reads_an_example_as_the_whole_one_does(path, monkeypatch):
    res = parse_cell(path.read_text(), str(path))
    if res.cell is None:
        pytest.skip("not a valid cell")
    assert isinstance(res.cell, S.CellCore)  # none of the examples has the two sections
    monkeypatch.setattr(S, "CellCore", S.Cell)  # the loader's path, with the whole schema
    whole = parse_cell(path.read_text(), str(path))
    assert type(whole.cell) is S.Cell
    assert whole.cell.model_dump() == res.cell.model_dump()
    assert whole.cell.safety.devices == res.cell.safety.devices
    assert [f.text() for f in whole.findings] == [f.text() for f in res.findings]


def test_a_file_with_a_scanner_meets_the_whole_schema():
    text = (CELLS / "gantry_palletizing.yaml").read_text().replace(
        "  zones:\n", "  area_scanners:\n    - {name: sc, field: [[800, -2400], [2200, -2400], [2200, -200]], "
        "height: 300, resolution: 70, response_time: 0.08 s, protects: gantry}\n  zones:\n", 1)
    res = parse_cell(text)
    assert res.ok, [f.text() for f in res.errors]
    assert type(res.cell) is S.Cell and res.cell.safety.device("sc") is not None


def test_a_misspelt_section_is_named_with_the_whole_schema_s_keys():
    text = (CELLS / "gantry_palletizing.yaml").read_text().replace("  zones:\n", "  area_scaners: []\n  zones:\n", 1)
    res = parse_cell(text)
    assert not res.ok
    assert any("area_scanners" in f.text() for f in res.errors), [f.text() for f in res.errors]
