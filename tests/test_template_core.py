"""Start-up (#38): a template's robot is validated by the cell's validator (model.loader._through_cell) instead of a
RobotTemplate validator of its own; every shipped template reads exactly as its own schema reads it, and a broken
template still gets its own schema's findings."""

from __future__ import annotations

import pytest

from cellplan import yamlio
from cellplan.model import loader
from cellplan.model import schema as S

from .conftest import ROOT

TEMPLATES = sorted((ROOT / "templates" / "robots").glob("*.yaml"))


@pytest.mark.parametrize("path", TEMPLATES, ids=lambda p: p.stem)
def test_a_template_reads_as_its_own_schema_reads_it(path):
    doc = yamlio.load(path)
    ctx = loader._context(doc)
    units = doc.data.get("units")
    if isinstance(units, dict):
        ctx["units"] = loader.U.defaults_for(units.get("length", "mm"), units.get("angle", "deg"))
    fast = loader._through_cell(doc.data["robot"], ctx)
    own = S.RobotTemplate.model_validate(doc.data["robot"], context=ctx)
    assert fast is not None and type(fast) is S.RobotTemplate
    assert fast.model_dump() == own.model_dump() and fast.model_fields_set == own.model_fields_set


def test_a_broken_template_gets_its_own_schema_s_findings(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((ROOT / "templates" / "robots" / "ur5e.yaml").read_text().replace("robot:\n", "robot:\n  colour: red\n", 1))
    loader._template_cache.pop(str(bad.resolve()), None)
    template, findings = loader.load_template(bad)
    assert template is None and findings and any("colour" in f.text() for f in findings)
