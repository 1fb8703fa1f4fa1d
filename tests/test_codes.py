"""One catalogue of finding codes (cellplan/codes.py): the docs' table lists the same rows, every code the
code emits is in it, no code means two things."""

from __future__ import annotations

import re

from cellplan.codes import CODES, UNWAIVABLE, known_prefix, waivable

from .conftest import ROOT

ROW = re.compile(r"^\| (CP\d{3}) \| ([a-z /]+) \| (.*) \|$")


def test_the_docs_table_is_the_catalogue():
    rows = [ROW.match(l).groups() for l in (ROOT / "docs" / "cell-format.md").read_text().splitlines()
            if ROW.match(l)]
    codes = [r[0] for r in rows]
    assert len(codes) == len(set(codes)), "a code listed twice in docs/cell-format.md"
    assert {c: (s, m) for c, s, m in rows} == CODES


def test_every_code_the_package_emits_is_catalogued():
    used = set()
    for p in (ROOT / "cellplan").rglob("*.py"):
        used |= set(re.findall(r'"(CP\d{3})"', p.read_text(encoding="utf-8")))
    assert used - set(CODES) == set(), "codes emitted but not in cellplan/codes.py (and docs/cell-format.md)"


def test_prefixes_and_waivers():
    assert known_prefix("CP3") and known_prefix("CP411") and known_prefix("CP")
    assert not known_prefix("") and not known_prefix("X") and not known_prefix("CP9") and not known_prefix("cp3")
    assert not waivable("CP010", "error") and waivable("CP010", "warning") and waivable("CP310", "error")
    assert UNWAIVABLE <= set(CODES)


def test_sarif_rules_carry_their_meaning(run, tmp_path):
    import json

    r = run("check", ROOT / "cells" / "invalid" / "payload_exceeded.yaml", "--format", "sarif")
    rules = json.loads(r.stdout)["runs"][0]["tool"]["driver"]["rules"]
    assert rules and all(rule["shortDescription"]["text"] != rule["id"] for rule in rules)
    assert any("payload" in rule["shortDescription"]["text"] for rule in rules)
