"""Seeded mutation fuzzing of the example cells: no internal error, no NaN in JSON, no run over its cap."""

from __future__ import annotations

import json
import random
import re
import time

import pytest

from .conftest import CELLS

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
    slow = []
    for p in mutants:
        t = time.perf_counter()
        r = run("validate", "--format", "json", p)
        dt = time.perf_counter() - t
        assert r.exit_code in (0, 1, 2), (p, r.output)
        assert "internal error" not in r.output and "CP000" not in r.output, (p.read_text(), r.output)
        strict_json(r.stdout)
        if dt > 10:
            slow.append((p.name, dt))
    assert not slow, slow


def test_commands_survive_mutations_that_validate(run, mutants):
    valid = [p for p in mutants if run("validate", p).exit_code == 0][:25]
    assert len(valid) >= 10  # the mutations leave enough cells valid to exercise the commands
    for p in valid:
        for args in (("reach", p, "--no-workspace", "--json"), ("assembly", p, "--json", "--seconds", "2"),
                     ("iso9283", "plan", p, "--json"), ("fk", p, "--joints", "0,0,0,0,0,0", "--json"),
                     ("ik", p, "--pose", "400,100,300,180,0,0", "--json"),
                     ("workspace", p, "--json", "--resolution", "100mm", "--samples", "20000")):
            t = time.perf_counter()
            r = run(*args)
            assert r.exit_code in (0, 1, 2), (args, r.output)
            assert "internal error" not in r.output, (args, p.read_text(), r.output)
            if r.exit_code in (0, 1) and r.stdout.strip().startswith("{"):
                strict_json(r.stdout)
            assert time.perf_counter() - t < 60, args
