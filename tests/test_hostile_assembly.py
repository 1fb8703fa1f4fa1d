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


# -- H4: gravity keeps --seconds ------------------------------------------------------------------------------- #

def ring_cell(n: int) -> str:
    """The gravity chain closed into a ring by a contact that states no free direction (it constrains no split and
    holds nothing up): not a chain, so the general planner (AND/OR graph, state graph) takes it."""
    return chain_cell(n, gravity=True) + f"      - {{parts: [p{n - 1}, p0], kind: plane}}\n"


def test_a_gravity_ring_says_its_time_limit_stopped_the_state_graph(run, tmp_path):
    # 24 parts: the AND/OR graph is small, the state graph is not (millions of states: the old planner enumerated
    # 200,000 whatever --seconds said). A split cuts the open contact and one rest (two cut rests would move the
    # halves opposite ways), so the subassemblies are the chain's 24 x 25 / 2 intervals
    f = tmp_path / "ring.yaml"
    f.write_text(ring_cell(24))
    r = run("assembly", f, "--seconds", "2", "--json")
    assert r.exit_code == 0, r.output
    data = json.loads(r.output)
    assert data["method"] == "exact" and data["counts"]["subassemblies"] == 24 * 25 // 2
    assert any("state graph not enumerated (stopped by the time limit" in n for n in data["notes"]), data["notes"]
    assert data["best_source"] == "an order of the best tree"


WORK_BETWEEN_READS = 2_500  # feasibility tests the planner may make without reading the clock (splits() reads it
# every 2,048 candidate subsets; every other loop once per subassembly, state or candidate)


def test_a_long_gravity_chain_reads_the_clock_and_says_it_stopped(monkeypatch):
    # the reporter's 300-part chain under gravity (216 s with --seconds 5): the chain's AND/OR graph was built
    # without a clock (4.5 million splits) and each stability test cost minutes' worth of searches. Not elapsed
    # time but work: every feasibility test is counted and the count is reset when the planner reads the clock.
    import time as time_module

    from cellplan import assembly as A
    from cellplan.assembly.problem import Problem
    from cellplan.model import parse_cell

    real_clock, real_feasible = time_module.perf_counter, Problem.split_feasible
    work = {"since_read": 0, "most": 0}

    def clock():
        work["since_read"] = 0
        return real_clock()

    def feasible(self, S1, S2):
        work["since_read"] += 1
        work["most"] = max(work["most"], work["since_read"])
        assert work["since_read"] <= WORK_BETWEEN_READS, "the planner went on without reading its clock"
        return real_feasible(self, S1, S2)

    res = parse_cell(chain_cell(300, gravity=True))
    p = A.problem_from_product(res.cell.products[0], res.cell)
    monkeypatch.setattr(time_module, "perf_counter", clock)
    monkeypatch.setattr(Problem, "split_feasible", feasible)
    try:
        pl = A.plan(p, robots=1, best=3, anytime_seconds=1.0)
    except A.Infeasible as exc:  # no tree within the limit: said so, never claimed impossible
        assert "within the" in str(exc) and "longer --seconds" in str(exc) and not exc.explanation
    else:
        assert pl.method == "anytime"
        assert any("stopped by the time limit" in n for n in pl.notes), pl.notes
    assert 0 < work["most"] <= WORK_BETWEEN_READS


def test_the_stability_test_reads_the_planners_clock():
    from cellplan import assembly as A
    from cellplan.errors import TooLarge
    from cellplan.model import parse_cell

    res = parse_cell(chain_cell(5, gravity=True))
    p = A.problem_from_product(res.cell.products[0], res.cell)
    p.deadline = 0.0  # long past
    with pytest.raises(TooLarge, match="time limit"):
        p.stable(p.full)
    p.deadline = None
    assert p.stable(p.full)  # each part rests on the one below: standing on p0, all are held


def _reference_stable(p, S):
    """The definition (docs/assembly.md): from some standing part every other part of S is reached through parts
    that hold it (Problem.held), by plain search from every part."""
    members = [i for i in range(p.n) if S >> i & 1]
    for root in members:
        up, todo = {root}, [root]
        while todo:
            q = todo.pop()
            for x in members:
                if x not in up and p.adj[q] >> x & 1 and p.held(x, q, S):
                    up.add(x)
                    todo.append(x)
        if len(up) == len(members):
            return True
    return False


def test_the_linear_stability_test_agrees_with_the_definition():
    import random

    from cellplan import assembly as A
    from cellplan.model import parse_cell

    rnd = random.Random(36)
    dirs = ['"+z"', '"-z"', '"+x"', '"-x"']
    for trial in range(60):
        n = rnd.randint(2, 8)
        lines = ["products:", "  - name: random", "    gravity: -z",
                 "    parts: [" + ", ".join(f"p{i}" for i in range(n)) + "]", "    connections:"]
        pairs = [(i, rnd.randrange(i)) for i in range(1, n)]  # connected
        pairs += [(a, b) for a in range(n) for b in range(a) if rnd.random() < 0.25 and (a, b) not in pairs]
        for a, b in pairs:
            if rnd.random() < 0.5:
                a, b = b, a
            kind = rnd.choice(["plane", "plane", "cylindrical", "screw"])
            free = rnd.sample(dirs, rnd.randint(0, 2)) if rnd.random() < 0.8 else None
            tail = "" if free is None else f", free: [{', '.join(free)}]"
            lines.append(f"      - {{parts: [p{a}, p{b}], kind: {kind}{tail}}}")
        res = parse_cell("\n".join(lines) + "\n")
        assert not res.errors, res.errors
        p = A.problem_from_product(res.cell.products[0], res.cell)
        for S in range(1, 1 << n):
            if p.connected(S):
                assert p.stable(S) == _reference_stable(p, S), (trial, lines, bin(S))
