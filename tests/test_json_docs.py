"""docs/json.md lists every key of every command's JSON with its type: checked against real outputs."""

from __future__ import annotations

import json
import re

import pytest

from .conftest import CELLS, ROOT

C = CELLS
RUNS = {
    "simulate": [["simulate", C / "dual_arm_conveyor.yaml", "--json", "--units", "4"],
                 ["simulate", C / "invalid/takt_missed.yaml", "--json", "--units", "4"]],
    "validate": [["validate", "--format", "json", C / "dual_arm_conveyor.yaml", C / "invalid/bad_reference.yaml"]],
    "fk": [["fk", C / "dual_arm_conveyor.yaml", "--robot", "left", "--joints", "0,-90,90,-90,-90,0", "--json"],
           ["fk", C / "gantry_palletizing.yaml", "--joints", "100,100,100,0", "--json"],
           ["fk", C / "gantry_palletizing.yaml", "--joints", "100,100,99999,0", "--json"]],
    "ik": [["ik", C / "dual_arm_conveyor.yaml", "--robot", "left", "--pose", "-600,300,900,180,0,0", "--json"],
           ["ik", C / "dual_arm_conveyor.yaml", "--robot", "left", "--pose", "-6000,300,900,180,0,0", "--json"]],
    "reach": [["reach", C / "reach_verdicts.yaml", "--json", "--no-workspace"],
              ["reach", C / "scara_flashlight.yaml", "--json", "--resolution", "40mm"]],
    "workspace": [["workspace", C / "scara_flashlight.yaml", "--json", "--resolution", "40mm", "--samples", "100000"],
                  ["workspace", C / "reach_verdicts.yaml", "--json", "--resolution", "60mm", "--samples", "100000"]],
    "assembly": [["assembly", C / "scara_flashlight.yaml", "--json", "--robots", "2"],
                 ["assembly", C / "invalid_product.yaml", "--json"]],
    "iso9283 plan": [["iso9283", "plan", C / "scara_flashlight.yaml", "--json"]],
    "iso9283 evaluate": [["iso9283", "evaluate", C / "iso9283/measurements.csv", "--commands", C / "iso9283/plan.json",
                          "--spec", C / "iso9283/spec.yaml", "--json"]],
}
DYN = ("poses", "poses_world", "stabilization", "overshoot", "multidirectional", "robots", "latency")


def tname(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, int):
        return "int"
    return {float: "number", str: "str", list: "list", dict: "object"}[type(v)]


def walk(v, path, out):
    out.setdefault(path, set()).add(tname(v))
    if isinstance(v, dict):
        for k, x in v.items():
            key = "*" if path.split(".")[-1] in DYN else k
            walk(x, f"{path}.{key}" if path else key, out)
    elif isinstance(v, list):
        for x in v:
            walk(x, path + "[]", out)


def documented() -> dict:
    doc = (ROOT / "docs" / "json.md").read_text(encoding="utf-8")
    out, cmd = {}, None
    for line in doc.splitlines():
        m = re.match(r"## `cellplan (.+?)(?: --json| --format json)`", line)
        if m:
            cmd = m.group(1)
            out[cmd] = {}
        elif cmd and line.startswith("| `"):
            key = line.split("`")[1]
            out[cmd][key] = set(line.split("|")[2].strip().split("/"))
    return out


@pytest.mark.parametrize("cmd", sorted(RUNS))
def test_json_keys_and_types_are_documented(run, cmd):
    doc = documented()[cmd]
    seen: dict = {}
    for args in RUNS[cmd]:
        r = run(*args)
        assert r.exit_code in (0, 1), r.output
        walk(json.loads(r.stdout), "", seen)
    seen.pop("")
    undocumented = sorted(set(seen) - set(doc))
    assert not undocumented, f"keys missing from docs/json.md ({cmd}): {undocumented}"
    for key, types in seen.items():
        allowed = doc[key] | ({"int"} if "number" in doc[key] else set())
        assert types <= allowed, f"{cmd}: `{key}` is {types}, documented as {doc[key]}"
