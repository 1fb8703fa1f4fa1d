"""Seeded mutation fuzzing of the example cells and of small motion/timeline cells: no internal error, no NaN in
JSON, no zero-length cycle passed, every early stop located. No wall-clock assertion: a hang is caught by the
suite's own limits, not by timing a shared CI machine."""

from __future__ import annotations

import json
import random
import re

import numpy as np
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
# (#36) program robots with stations: a handover at a buffer under an interference zone, with the loader standing
# in the zone at its home, and a program that loads and unloads the machine-tending example's mill
from .test_part_flow import PROGRAM as _MILL_PROGRAM, cell_text as _handover  # noqa: E402

MOTION_CELLS["handover"] = _handover(zone=True, units=4).replace("q0=-60", "q0=0").replace(
    "home: [-60]", "home: [0]", 1)
_mill = (CELLS / "machine_tending.yaml").read_text().replace(
    "    stopping: {time: 0.3 s, distance: 250}\n", "    stopping: {time: 0.3 s, distance: 250}\n" + _MILL_PROGRAM)
MOTION_CELLS["mill_program"] = _mill[:_mill.index("tasks:\n")] + _mill[_mill.index("cycle:\n"):]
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


# --------------------------------------------------------------------------- #
# hostile inputs around the cell (the second campaign's classes): configuration, study ranges, names, degenerate
# meshes, planted cache entries. Seeded; no internal error, and nothing outside the cell changes a verdict.

HOSTILE = 24


def _cell(tmp, name="c.yaml", extra=""):
    p = tmp / name
    p.write_text("robots:\n  - {name: a, model: scara}\ntargets:\n  - {name: t, robot: a, xyz: [0, 450, 200], "
                 "rpy: [180, 0, 0]}\n" + extra)
    return p


def test_hostile_configuration(run, tmp_path):
    rng = random.Random(SEED + 2)
    pool = ['"X"', '""', '"CP"', '"CP3"', '"cp3"', '"CP9999"', "5", '"CP31"', '" CP4"', '"CP0"', "[]", '"CP41 "']
    for k in range(HOSTILE):
        d = tmp_path / f"c{k}"
        d.mkdir()
        cell = _cell(d)
        key = rng.choice(["select", "ignore"])
        vals = ", ".join(rng.choice(pool) for _ in range(rng.randint(0, 3)))
        body = rng.choice([f"{key} = [{vals}]\n", f"{key} = {rng.choice(pool)}\n", "[[x]]\n" * 3, "a = [" * 300])
        name = rng.choice(["cellplan.toml", "pyproject.toml"])
        (d / name).write_text(("[tool.cellplan]\n" if name == "pyproject.toml" and "=" in body[:20] else "") + body)
        r = run("check", cell, "--only", "validate")
        assert r.exit_code in (0, 1, 2), (body, r.output)
        assert "internal error" not in r.output and "CP000" not in r.output, (body, r.output)
        if r.exit_code == 2:
            assert len(r.output.strip().splitlines()) == 1 and name in r.output, (body, r.output)


def test_hostile_study_ranges(run, tmp_path):
    rng = random.Random(SEED + 3)
    vals = ["0", "10", "-10", "5", "0", "-1", ".nan", ".inf", "a", "1e-9", "1e12", "[]", "null"]
    for k in range(HOSTILE):
        spec = rng.choice([f"{{from: {rng.choice(vals)}, to: {rng.choice(vals)}, step: {rng.choice(vals)}}}",
                           "[" + ", ".join(rng.choice(vals) for _ in range(rng.randint(0, 3))) + "]",
                           rng.choice(vals)])
        s = tmp_path / f"s{k}.yaml"
        s.write_text(f"study:\n  cell: {CELLS / 'reach_verdicts.yaml'}\n  vary:\n    targets[0].xyz[0]: {spec}\n"
                     "  metrics: [reachable]\n")
        r = run("sweep", s, "--json", "--no-cache")
        assert r.exit_code in (0, 1, 2), (spec, r.output)
        assert "internal error" not in r.output, (spec, r.output)
        if r.exit_code == 2 and "CP420" in r.output:
            assert f"{s}:4:" in r.output, (spec, r.output)  # located at the range


def test_hostile_names(run, tmp_path):
    rng = random.Random(SEED + 4)
    chars = ["\x00", "\x01", "\x1b", "\x7f", "\u200b", "\u200e", "\u202a", "\u202e", "\u2066", "\ufeff", "é", "日", " "]
    for k in range(HOSTILE):
        c = rng.choice(chars)
        if c == "\x00":
            continue
        p = _cell(tmp_path, f"n{k}.yaml").read_text().replace("name: a,", f'name: "a\\u{ord(c):04x}b",')
        (tmp_path / f"n{k}.yaml").write_text(p.replace("robot: a,", f'robot: "a\\u{ord(c):04x}b",'))
        for fmt in ("text", "junit", "github", "json"):
            r = run("validate", tmp_path / f"n{k}.yaml", "--format", fmt)
            assert "internal error" not in r.output
            bad = c not in ("é", "日", " ")
            assert (r.exit_code == 1) == bad and ("U+" in r.output) == bad, (repr(c), fmt, r.output)
            assert not bad or c not in r.output, (repr(c), fmt)


def test_hostile_meshes(run, tmp_path):
    import trimesh

    rng = np.random.default_rng(SEED + 5)
    for k in range(HOSTILE):
        n = int(rng.integers(1, 6))
        kind = k % 4
        v = rng.normal(size=(3 * n, 3))
        if kind == 0:
            v[:] = v[0]  # every vertex the same
        elif kind == 1:
            v = np.outer(rng.normal(size=3 * n), rng.normal(size=3))  # collinear
        elif kind == 2:
            v *= 10.0 ** rng.integers(20, 300)  # far beyond any cell
        f = np.arange(3 * n).reshape(n, 3)
        trimesh.Trimesh(v, f, process=False).export(tmp_path / f"m{k}.stl")
        cell = _cell(tmp_path, f"m{k}.yaml", f"obstacles:\n  - {{name: w, kind: mesh, file: m{k}.stl}}\n")
        r = run("validate", cell)
        assert "internal error" not in r.output and "CP000" not in r.output, r.output
        if kind < 3:
            assert r.exit_code == 1 and "CP107" in r.output, (kind, r.output)
        r = run("check", cell, "--skip", "simulate")
        assert r.exit_code in (0, 1) and "CP000" not in r.output, r.output


def test_planted_cache_bytes_change_no_verdict(run, tmp_path, cache_dir):
    """Random bytes over every entry of a warm cache: the same findings as the clean run."""
    rng = random.Random(SEED + 6)
    cell = CELLS / "scara_flashlight.yaml"
    args = ("check", cell, "--format", "json", "--jobs", "1")
    clean = run(*args)
    entries = sorted(cache_dir.rglob("*.bin"))
    for round_ in range(3):
        for e in entries:
            data = bytearray(e.read_bytes())
            for _ in range(rng.randint(1, 8)):
                data[rng.randrange(len(data))] = rng.randrange(256)
            e.write_bytes(bytes(data))
        again = run(*args)
        assert again.exit_code == clean.exit_code and json.loads(again.stdout) == json.loads(clean.stdout)
