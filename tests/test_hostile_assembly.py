"""Hostile assembly products (#36): long chains and gravity.

I4: the text output of a product whose counts pass 10^308 (a float's range) printed nothing but an internal
error (`OverflowError: int too large to convert to float`); the counts are exact Python integers and the text
prints them exactly below 10^15, in scientific notation computed in integers beyond.
H4: with `gravity:` the planner did not keep `--seconds` (the state graph, the chain's AND/OR graph and the
stability test read no clock); the result says when its own time limit stopped it."""

from __future__ import annotations

import json
import math

import pytest

from cellplan.render import assembly as RA


def chain_cell(n: int, gravity: bool = False) -> str:
    """A chain of ``n`` parts stacked along z: part i+1 rests on part i (free to leave it upwards only)."""
    lines = ["products:", "  - name: chain"]
    if gravity:
        lines.append("    gravity: -z")
    lines.append("    parts: [" + ", ".join(f"p{i}" for i in range(n)) + "]")
    lines.append("    connections:")
    free = ', free: ["+z"]' if gravity else ""
    lines += [f"      - {{parts: [p{i + 1}, p{i}], kind: plane{free}}}" for i in range(n - 1)]
    return "\n".join(lines) + "\n"


# -- I4: counts beyond a float ---------------------------------------------------------------------------------- #

COUNTS = [
    (0, "0"),
    (10 ** 15 - 1, "999,999,999,999,999"),
    (10 ** 15, "1.0000e+15 (16 digits)"),
    (123_455_000_000_000_000, "1.2346e+17 (18 digits)"),  # half up
    (123_454_999_999_999_999, "1.2345e+17 (18 digits)"),
    (10 ** 400 - 1, "1.0000e+400 (400 digits)"),  # rounds up into the next power: still 400 digits
    (12_345_678 * 10 ** 4995, "1.2346e+5002 (5003 digits)"),  # past the 4,300 digits str() converts
    (10 ** 20000, "1.0000e+20000 (20001 digits)"),
]


@pytest.mark.parametrize("value, text", COUNTS, ids=[t for _, t in COUNTS])  # ids: str() of a huge int raises
def test_count_text_by_hand(value, text):
    assert RA.count_text(value) == text


def test_count_text_matches_the_decimal_digits():
    # independent reference: the decimal string of 199! (373 digits: 394328933682...)
    v = math.factorial(199)
    s = str(v)
    lead = int(s[:5]) + (int(s[5]) >= 5)
    assert RA.count_text(v) == f"{s[0]}.{str(lead)[1:]}e+{len(s) - 1} ({len(s)} digits)"


def test_a_200_part_chain_prints_its_counts(run, tmp_path):
    f = tmp_path / "chain.yaml"
    f.write_text(chain_cell(200))
    r = run("assembly", f)
    assert r.exit_code == 0, r.output
    line = next(x for x in r.output.splitlines() if x.startswith("assembly sequences"))
    assert line.split()[-3:] == ["3.9433e+372", "(373", "digits)"]  # 199! (a tree of connections: (N-1)!)
    assert "internal error" not in r.output
    data = json.loads(run("assembly", f, "--json").output)
    assert data["counts"]["sequences"] == math.factorial(199)
    assert data["counts"]["trees"] == math.comb(398, 199) // 200  # Catalan(199)
    trees = next(x for x in r.output.splitlines() if x.startswith("assembly trees"))
    assert trees.endswith(RA.count_text(math.comb(398, 199) // 200))
