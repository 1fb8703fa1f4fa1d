"""Seeded mutation fuzzing of the example cells and of small motion/timeline cells: no internal error, no NaN in
JSON, no zero-length cycle passed, every early stop located. No wall-clock assertion: a hang is caught by the
suite's own limits, not by timing a shared CI machine."""

from __future__ import annotations

import json
import random
import re

import pytest

from .conftest import CELLS
from .test_simulate import PROGRAMS

VALUES = ["nan", ".inf", "-.inf", "1e308", "-1", "0", "1e-300", "abc", "''", "[]", "{}", "null", "!!bool arm",
          "!!int '1.5'", "&a x", "*a", "[1, 2", "'", "1e12 mm", "90 rad", "-0", "true", "~", "0x10"]
SEED, FILES = 20261214, 300


def mutate(text: str, rng: random.Random) -> str:
    lines = text.splitlines()
    for _ in range(rng.randint(1, 3)):
        if not lines:
            break
        i = rng.randrange(len(lines))
        op = rng.random()
        if op < 0.45 and re.search(r":\s*\S", lines[i]):
            key, _, _ = lines[i].partition(":")
            lines[i] = f"{key}: {rng.choice(VALUES)}"
        elif op < 0.6:
            nums = list(re.finditer(r"-?\d+(\.\d+)?", lines[i]))
            if nums:
                m = rng.choice(nums)
                lines[i] = lines[i][:m.start()] + rng.choice(VALUES) + lines[i][m.end():]
        elif op < 0.72:
            del lines[i]
        elif op < 0.84:
            lines.insert(i, lines[i])
        elif op < 0.92:
            lines[i] = " " * rng.randint(0, 6) + lines[i].lstrip()
        else:
            lines = lines[: i + 1]
    return "\n".join(lines) + "\n"


def strict_json(text: str):
    def bad(c):
        raise ValueError(f"non-finite number {c} in JSON")

    return json.loads(text, parse_constant=bad)


@pytest.fixture(scope="module")
def mutants(tmp_path_factory):
    rng = random.Random(SEED)
    sources = sorted(CELLS.glob("*.yaml")) + sorted((CELLS / "invalid").glob("*.yaml"))
    folder = tmp_path_factory.mktemp("fuzz")
    out = []
    for k in range(FILES):
        src = rng.choice(sources)
        p = folder / f"m{k:03d}_{src.stem}.yaml"
        p.write_text(mutate(src.read_text(), rng))
        out.append(p)
    return out


def test_validate_survives_mutations(run, mutants):
    for p in mutants:
        r = run("validate", "--format", "json", p)
        assert r.exit_code in (0, 1, 2), (p, r.output)
        assert "internal error" not in r.output and "CP000" not in r.output, (p.read_text(), r.output)
        strict_json(r.stdout)


def test_commands_survive_mutations_that_validate(run, mutants):
    valid = [p for p in mutants if run("validate", p).exit_code == 0][:25]
    assert len(valid) >= 10  # the mutations leave enough cells valid to exercise the commands
    for p in valid:
        for args in (("reach", p, "--no-workspace", "--json"), ("assembly", p, "--json", "--seconds", "2"),
                     ("iso9283", "plan", p, "--json"), ("fk", p, "--joints", "0,0,0,0,0,0", "--json"),
                     ("ik", p, "--pose", "400,100,300,180,0,0", "--json"),
                     ("workspace", p, "--json", "--resolution", "100mm", "--samples", "20000")):
            r = run(*args)
            assert r.exit_code in (0, 1, 2), (args, r.output)
            assert "internal error" not in r.output, (args, p.read_text(), r.output)
            if r.exit_code in (0, 1) and r.stdout.strip().startswith("{"):
                strict_json(r.stdout)


# --------------------------------------------------------------------------- #
# motion and timeline cells: `simulate` (collision off on every valid mutant, certified on a sample)

MOTION_CELLS = {
    # the signal handshake of tests/test_simulate.py, closed into a loop, with a linear move, an obstacle, a mat
    "handshake": PROGRAMS.replace("      - move: {joints: [0, 0, 0]}\n", "      - move: {joints: [0, 0, 0]}\n"
                                  "      - wait: back\n")
    .replace("      - dwell: 2 s\n", "      - move: {to: handover, motion: linear, tcp_speed: 500, offset: 100}\n"
             "      - dwell: 2 s\n")
    .replace("      - release: true\ngrippers:", "      - release: true\n      - set: back\ngrippers:")
    + """obstacles:
  - {name: post, kind: box, size: [100, 100, 100], pose: {xyz: [3000, 3000, 0]}}
safety:
  floor_mats:
    - {name: mat, polygon: [[2500, -500], [3500, -500], [3500, 500], [2500, 500]], response_time: 0.05 s, protects: a}
cycle: {takt: 10 s}
""",
    "arm": """cell: {name: arm}
robots:
  - name: a
    model: ur5e
    home: [0, -90, 90, -90, -90, 0]
    tool: {gripper: jaw}
    program:
      - move: {to: t1, offset: 50}
      - move: {to: t1, motion: linear, tcp_speed: 250}
      - grip: true
      - move: {to: t2, speed: 50}
      - release: true
      - move: {joints: [0, -90, 90, -90, -90, 0]}
grippers:
  - {name: jaw, kind: two_finger_parallel, stroke: 20, close_time: 0.3 s, open_time: 0.2 s}
targets:
  - {name: t1, xyz: [400, 200, 300], rpy: [180, 0, 0]}
  - {name: t2, xyz: [400, -200, 300], rpy: [180, 0, 0]}
obstacles:
  - {name: post, kind: box, size: [100, 100, 100], pose: {xyz: [-600, -600, 0]}}
cycle: {takt: 6 s}
""",
}
MOTION_VALUES = ["0", "1e-9", "-1", "[]", "[0]", "[90, -90]", "nan", "1e12", "ready", "back", "nowhere", "t1", "t2",
                 "handover", "0 s", "1e-6 %", "100 %", "linear", "ptp", "true", "[0, 0, 0, 0, 0, 0, 0]"]
MOTION_FILES = 60


def mutate_motion(text: str, rng: random.Random) -> str:
    """Mutations aimed at programs and timelines: values swapped, steps dropped, duplicated or reordered."""
    lines = text.splitlines()
    prog = [i for i, l in enumerate(lines) if l.lstrip().startswith("- ") and any(
        k in l for k in ("move", "grip", "release", "set", "wait", "dwell"))]
    for _ in range(rng.randint(1, 3)):
        op = rng.random()
        i = rng.choice(prog) if prog and op < 0.7 else rng.randrange(len(lines))
        if op < 0.25 and prog:
            del lines[i]
            prog = [k if k < i else k - 1 for k in prog if k != i]
        elif op < 0.45 and prog:
            j = rng.choice(prog)
            lines[i], lines[j] = lines[j], lines[i]
        elif op < 0.55 and prog:
            lines.insert(i, lines[i])
            prog = [k if k < i else k + 1 for k in prog] + [i]
        else:
            nums = list(re.finditer(r"-?\d+(\.\d+)?|\b(ready|back|t1|t2|handover|linear|true)\b", lines[i]))
            if nums:
                m = rng.choice(nums)
                lines[i] = lines[i][:m.start()] + rng.choice(MOTION_VALUES) + lines[i][m.end():]
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def motion_mutants(tmp_path_factory):
    rng = random.Random(SEED + 1)
    folder = tmp_path_factory.mktemp("fuzz_motion")
    out = []
    for k in range(MOTION_FILES):
        name = rng.choice(sorted(MOTION_CELLS))
        p = folder / f"m{k:03d}_{name}.yaml"
        p.write_text(mutate_motion(MOTION_CELLS[name], rng))
        out.append(p)
    return out


def _simulated_well(r, p):
    assert r.exit_code in (0, 1, 2), (p.read_text(), r.output)
    assert "internal error" not in r.output, (p.read_text(), r.output)
    if r.exit_code == 2:
        return None
    d = strict_json(r.stdout)
    if d["cycle_time_s"] == 0.0 or d["cycle_time_s"] is None:  # no zero-length cycle passes
        assert d["units_per_hour"] is None and d["takt_met"] is not True and d["cycle_time_reason"], p.read_text()
    if d["cycle_time_s"] == 0.0:
        assert any(f["code"] == "CP305" for f in d["findings"]), p.read_text()
    for f in d["findings"]:  # every early stop is located in the cell file
        if f["code"] in ("CP301", "CP303"):
            assert f["line"] is not None, (f, p.read_text())
    return d


def test_simulate_survives_motion_mutations(run, motion_mutants):
    valid = [p for p in motion_mutants if run("validate", p).exit_code == 0]
    assert len(valid) >= 15  # enough valid mutants to exercise the simulation
    stops = zero = 0
    for n, p in enumerate(valid):
        d = _simulated_well(run("simulate", p, "--json", "--collision", "off", "--units", "4"), p)
        if d is not None:
            stops += any(f["code"] in ("CP301", "CP303") for f in d["findings"])
            zero += d["cycle_time_s"] == 0.0
            txt = run("simulate", p, "--collision", "off", "--units", "4")
            assert "internal error" not in txt.output, (p.read_text(), txt.output)
        if n % 6 == 0:  # certified on a sample
            _simulated_well(run("simulate", p, "--json", "--units", "3"), p)
    assert stops >= 1  # the campaign reaches early stops
