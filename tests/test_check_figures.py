"""`check --json` and JUnit carry the figures a CI trends (issue #35): cycle time, takt and its verdict, units per
hour, the smallest clearance of each class, each safety device's margin and the requirement rows; keys the same
for every file, null with a reason for what was not computed, never NaN."""

from __future__ import annotations

import json
import math

import pytest

from .conftest import CELLS
from .test_check import FAR, POST, write
from .test_collision import A_DEG, V_DEG, arm_cell
from .test_json_docs import documented, walk


def strict(text: str):
    def bad(c):
        raise ValueError(f"non-finite number {c} in JSON")

    return json.loads(text, parse_constant=bad)


def figures(run, *paths):
    r = run("check", *paths, "--format", "json", "--jobs", "1")
    assert r.exit_code in (0, 1, 2), r.output
    return r.exit_code, [f["figures"] for f in strict(r.stdout)["files"]]


def swing_cell(tmp_path, units=3, requirements="requirements: {takt: 5 s, clearance: 4}", name="arm.yaml"):
    """The one-joint arm of test_collision swinging -30° → 30° → -30° per unit past a post 5 mm from its tip."""
    text = arm_cell(FAR + "\n" + POST, -30, 30, extra=requirements).replace(
        "cycle: {units: 1}", f"cycle: {{units: {units}}}").replace(
        "      - move: {joints: [30]}", "      - move: {joints: [30]}\n      - move: {joints: [-30]}")
    return write(tmp_path, name, text)


def swing_time() -> float:
    """Hand-worked: a 60° trapezoid at 573°/s and 6000°/s² (it reaches full speed: 60° > v²/a = 54.7°)."""
    v, a, dq = math.radians(V_DEG), math.radians(A_DEG), math.radians(60)
    assert dq > v * v / a
    return dq / v + v / a


def test_figures_of_a_hand_worked_cell(run, tmp_path):
    rc, (fig,) = figures(run, swing_cell(tmp_path))
    assert rc == 0
    ct = 2 * swing_time()  # two swings a unit, no waits: the steady state is their sum
    assert fig["cycle_time_s"] == pytest.approx(ct, abs=1e-5) and fig["cycle_time_reason"] is None
    assert fig["units_per_hour"] == pytest.approx(3600 / ct, rel=1e-5)
    assert fig["takt_s"] == 5.0 and fig["takt_met"] is True and fig["takt_reason"] is None
    env = fig["clearance"]["environment"]
    # the tip (r 10 mm at 1000 mm) passes the post (r 20 mm at 1035 mm) 5 mm away, half way through the first swing
    assert (env["a"], env["b"]) == ("arm/link1", "post") and env["reason"] is None
    assert env["min_mm"] == pytest.approx(5.0, abs=0.05) and env["lower_bound_mm"] <= env["min_mm"]
    assert env["lower_bound_mm"] >= 5.0 - (0.5 + 0.05 * 5.0)  # within the figure's stated tolerance
    assert env["time_s"] == pytest.approx(swing_time() / 2, abs=2e-3)
    for cls in ("robot", "self"):  # one robot with one link: no such pair
        assert fig["clearance"][cls] == {"min_mm": None, "lower_bound_mm": None, "a": None, "b": None,
                                         "time_s": None, "reason": f"no pair of class {cls} is checked in this cell"}
    assert fig["safety_devices"] == []
    takt, clear = fig["requirements"]
    assert takt == {"requirement": "takt", "value": pytest.approx(ct, abs=1e-5), "limit": 5.0, "lower_bound": None,
                    "unit": "s", "verdict": "pass", "value_reason": None}
    assert clear["requirement"] == "clearance (environment)" and clear["unit"] == "mm" and clear["limit"] == 4.0
    assert clear["value"] == pytest.approx(env["min_mm"], abs=1e-3) and clear["verdict"] == "pass"
    assert clear["lower_bound"] == pytest.approx(env["lower_bound_mm"], abs=1e-3)
    # a takt below the cycle time and a clearance above what is proven: both rows fail, with the same figures
    rc, (bad,) = figures(run, swing_cell(tmp_path, requirements="requirements: {takt: 0.3 s, clearance: 6}"))
    assert rc == 1 and [r["verdict"] for r in bad["requirements"]] == ["fail", "fail"]
    assert bad["requirements"][0]["value"] == takt["value"] and bad["takt_met"] is False


def test_a_cell_without_a_cycle_time_has_nulls_with_reasons(run, tmp_path):
    """One unit: no cycle time (it needs two). Null, never a number or NaN, and the takt is not judged."""
    rc, (fig,) = figures(run, swing_cell(tmp_path, units=1))
    assert rc == 1  # CP403: not measured is not a pass
    assert fig["cycle_time_s"] is None and "fewer than two units" in fig["cycle_time_reason"]
    assert fig["units_per_hour"] is None
    assert fig["takt_s"] == 5.0 and fig["takt_met"] is None and "not judged" in fig["takt_reason"]
    takt = fig["requirements"][0]
    assert takt["requirement"] == "takt" and takt["value"] is None and takt["verdict"] == "not judged"
    assert takt["limit"] == 5.0 and "fewer than two units" in takt["value_reason"]
    assert fig["clearance"]["environment"]["min_mm"] == pytest.approx(5.0, abs=0.05)  # the swing was still checked


def test_figures_keys_are_the_same_for_every_file_and_documented(run, tmp_path):
    good = swing_cell(tmp_path)
    one = swing_cell(tmp_path, units=1, name="one.yaml")
    files = [good, one, CELLS / "invalid_product.yaml", CELLS / "invalid/tabs.yaml", CELLS / "invalid/wrong_types.yaml"]
    r = run("check", *files, "--format", "json", "--jobs", "1")
    d = strict(r.stdout)
    figs = [f["figures"] for f in d["files"]]

    def keys(fig):
        seen: dict = {}
        walk(fig, "", seen)
        return {k for k in seen if "[]" not in k}  # the keys of lists' items: checked where the lists have items

    assert all(keys(f) == keys(figs[0]) for f in figs), [sorted(keys(f) ^ keys(figs[0])) for f in figs]
    none, tabs = figs[2], figs[3]
    assert none["cycle_time_s"] is None and "no tasks or robot programs" in none["cycle_time_reason"]
    assert tabs["cycle_time_s"] is None and "the file has errors" in tabs["cycle_time_reason"]
    assert all(c["reason"] for c in tabs["clearance"].values())
    doc = {**documented()["validate"], **documented()["check"]}
    seen: dict = {}
    walk(d, "", seen)
    seen.pop("")
    for key, types in seen.items():
        assert key in doc, f"check --json: `{key}` is not in docs/json.md"
        allowed = doc[key] | ({"int"} if "number" in doc[key] else set())
        assert types <= allowed, f"check: `{key}` is {types}, documented as {doc[key]}"


def test_figures_agree_with_simulate_on_the_two_arm_example(run):
    """The two-arm cell: each class's figure is the smallest of simulate's rows of that class (classified here by
    the owners in the names), each device's margin is simulate's actual less its required distance."""
    cell = CELLS / "dual_arm_conveyor.yaml"
    _, (fig,) = figures(run, cell)
    sim = strict(run("simulate", cell, "--json").stdout)
    assert fig["cycle_time_s"] == sim["cycle_time_s"] and fig["units_per_hour"] == sim["units_per_hour"]
    assert fig["takt_s"] == sim["takt_s"] == 4.0 and fig["takt_met"] is sim["takt_met"] is True

    def cls(a, b):
        owners = [n.split("/")[0] if n.split("/")[0] in ("left", "right") else None for n in (a, b)]
        return "environment" if None in owners else "self" if owners[0] == owners[1] else "robot"

    for c in ("environment", "robot", "self"):
        rows = [r for r in sim["clearance"] if cls(r["a"], r["b"]) == c and r["min_mm"] is not None]
        best = min(rows, key=lambda r: r["min_mm"])
        got = fig["clearance"][c]
        assert (got["min_mm"], got["a"], got["b"]) == (best["min_mm"], best["a"], best["b"])
        assert got["lower_bound_mm"] == min(r["lower_bound_mm"] for r in rows)
    (dev,) = fig["safety_devices"]
    (ref,) = sim["safety_distances"]
    assert dev["device"] == ref["device"] == "loading" and dev["verdict"] == ref["verdict"] == "pass"
    assert (dev["required_mm"], dev["actual_mm"]) == (ref["required_mm"], ref["actual_mm"])
    assert dev["margin_mm"] == pytest.approx(ref["actual_mm"] - ref["required_mm"], abs=0.11)
    assert dev["margin_mm"] > 0 and dev["margin_reason"] is None


def test_junit_has_a_test_case_per_stage_with_the_figures_as_properties(run, tmp_path):
    from junitparser import Failure, Skipped  # an independent reader (what CI dashboards parse)
    from junitparser.xunit2 import JUnitXml  # the xunit2 flavour reads test cases' properties

    good = swing_cell(tmp_path)
    bad = swing_cell(tmp_path, requirements="requirements: {takt: 0.3 s}", name="slow.yaml")
    _, figs = figures(run, good, bad)
    r = run("check", good, bad, CELLS / "invalid/tabs.yaml", "--format", "junit", "--jobs", "1")
    assert r.exit_code == 1
    (suite,) = list(JUnitXml.fromstring(r.stdout.encode()))
    cases = {(c.classname, c.name): c for c in suite}
    stages = ("validate", "reach", "assembly", "simulate", "requirements")
    for f in (good, bad, CELLS / "invalid/tabs.yaml"):
        assert {k for k, n in cases if n == str(f)} == {f"cellplan.check.{s}" for s in stages}
    assert suite.tests == 15

    def props(case):
        return {p.name: p.value for p in case.properties()}

    sim = props(cases[("cellplan.check.simulate", str(good))])
    fig = figs[0]
    assert json.loads(sim["cycle_time_s"]) == fig["cycle_time_s"]
    assert json.loads(sim["units_per_hour"]) == fig["units_per_hour"] and sim["takt_met"] == "true"
    assert json.loads(sim["clearance.environment.min_mm"]) == fig["clearance"]["environment"]["min_mm"]
    assert sim["clearance.robot.min_mm"] == "null" and sim["clearance.robot.reason"].startswith("no pair")
    req = props(cases[("cellplan.check.requirements", str(good))])
    assert req["requirement.takt.verdict"] == "pass" and json.loads(req["requirement.takt.limit"]) == 5.0
    assert json.loads(req["requirement.takt.value"]) == fig["requirements"][0]["value"]
    # no products: the assembly stage is skipped with its reason, and is no failure
    (skip,) = cases[("cellplan.check.assembly", str(good))].result
    assert isinstance(skip, Skipped) and skip.message == "no products"
    for s in ("validate", "reach", "simulate", "requirements"):
        assert cases[(f"cellplan.check.{s}", str(good))].is_passed
    # the missed takt (CP403) fails the stage that judged it, and no other
    failed = {k for (k, n), c in cases.items() if n == str(bad) and any(isinstance(x, Failure) for x in c.result)}
    assert failed == {"cellplan.check.simulate"}
    (fail,) = cases[("cellplan.check.simulate", str(bad))].result
    assert "CP403" in fail.text
    # a file with errors: validation fails with them, every later stage with its CP409
    for s in stages:
        (fail,) = cases[(f"cellplan.check.{s}", str(CELLS / "invalid/tabs.yaml"))].result
        assert isinstance(fail, Failure) and ("CP006" if s == "validate" else f"stage `{s}` did not run") in fail.text
