"""Assembly planning (method.md §9): closed forms, the reference product by hand, brute force."""

import itertools
import json
import math
import random

import pytest

from cellplan import assembly as A
from cellplan.assembly.andor import path_order
from cellplan.model import load_cell

from .conftest import CELLS


def generated(n, edges, free=None, kind="plane"):
    parts = [f"p{i}" for i in range(n)]
    conns = [A.Conn(f"c{k + 1}", a, b, kind, A.RESIDUAL_DOF[kind], A.DEFAULT_COSTS[kind], A.DEFAULT_COSTS[kind],
                    None if free is None else free[k]) for k, (a, b) in enumerate(edges)]
    return A.Problem("gen", parts, conns)


def dense(n):
    return generated(n, list(itertools.combinations(range(n), 2)))


def chain(n):
    return generated(n, [(i, i + 1) for i in range(n - 1)])


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 7])
def test_strongly_connected_closed_forms(n):
    p = dense(n)
    g = A.build_and_or(p)
    sg = A.build_states(g)
    assert len(g.arcs) + n == 2 ** n - 1  # AND/OR nodes incl. single parts
    assert len(sg.states) == A.bell(n)  # every partition is a state
    assert g.trees(p.full) == math.prod(range(1, 2 * n - 2, 2))  # (2n - 3)!!
    assert sg.sequences() == math.factorial(n) * math.factorial(n - 1) // 2 ** (n - 1)
    d = A.dense_exact(p)
    assert (d.subassemblies, d.hyperarcs, d.trees) == (2 ** n - 1, g.hyperarc_count, g.trees(p.full))
    assert d.cost == pytest.approx(A.best_tree(g)[0])
    cf = A.closed_form_counts(p)
    assert cf["states"] == A.bell(n) and cf["hyperarcs"] == g.hyperarc_count


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 8])
def test_chain_closed_forms(n):
    p = chain(n)
    g = A.build_and_or(p)
    sg = A.build_states(g)
    assert len(g.arcs) + n == n * (n + 1) // 2
    assert len(sg.states) == 2 ** (n - 1)
    assert sg.sequences() == math.factorial(n - 1)
    assert g.trees(p.full) == math.comb(2 * (n - 1), n - 1) // n  # Catalan(n - 1)
    cf = A.closed_form_counts(p)
    assert (cf["subassemblies"], cf["states"], cf["sequences"], cf["trees"], cf["hyperarcs"]) == (
        n * (n + 1) // 2, 2 ** (n - 1), math.factorial(n - 1), g.trees(p.full), g.hyperarc_count)


def test_counts_stay_exact_when_astronomical():
    p = chain(200)
    cf = A.closed_form_counts(p)
    assert cf["states"] == 2 ** 199 and cf["sequences"] == math.factorial(199)
    assert A.bell(30) == 846749014511809332450147
    pl = A.plan(p)
    assert pl.counts["subassemblies"] == 200 * 201 // 2 and pl.method.startswith("exact")
    assert pl.counts["trees"] == math.comb(398, 199) // 200


def reference():
    cell = load_cell(CELLS / "scara_flashlight.yaml").cell
    return A.problem_from_product(cell.products[0], cell)


def test_reference_product_by_hand():
    # Cup C, Stick S, Receptacle R, Bottom B; c1 C-S (+z), c2 C-R (+z), c3 S-R (±z), c4 B-S (-z), c5 B-R (-z).
    # Splits of CSRB (S1 leaves S2): C|SRB along +z; B|CSR along -z; CS|RB along +z; CR|SB along +z.
    # S|CRB is blocked (c1 needs -z, c4 needs +z), R|CSB too (c2 -z, c5 +z); C and B do not touch.
    # SRB splits 3 ways (S|RB, R|SB, B|SR), CSR 3 ways (C|SR, S|CR, R|CS), every pair once.
    # AND/OR nodes: CSRB, SRB, CSR, CS, CR, SR, SB, RB and the 4 parts = 12; hyperarcs 4 + 3 + 3 + 5 = 15.
    # Trees: C|SRB 3 + B|CSR 3 + CS|RB 1 + CR|SB 1 = 8.
    # States: [CSRB]; [C,SRB] [B,CSR] [CS,RB] [CR,SB]; [C,S,RB] [C,R,SB] [B,C,SR] [B,S,CR] [B,R,CS]; singles = 11.
    # Edges 4 + (3 + 3 + 2 + 2) + 5 = 19; sequences 3 + 3 + 2 + 2 = 10.
    # Dead ends (the textbook's v8 and v10, Fig. 8.19): [CSB, R] (from [CS, B, R] or [C, SB, R]) and [CRB, S]
    # (from [CR, B, S] or [C, RB, S]) can be built from the parts, but R|CSB and S|CRB are blocked:
    # 13 states, 11 on complete sequences, 19 + 4 = 23 edges.
    p = reference()
    g = A.build_and_or(p)
    sg = A.build_states(g)
    assert len(g.arcs) + p.n == 12 and g.hyperarc_count == 15 and g.trees(p.full) == 8
    assert len(sg.states) == 13 and len(sg.on_paths) == 11 and sg.edge_count == 23 and sg.sequences() == 10
    dead = {tuple(sorted(tuple(p.names(B)) for B in s)) for s in sg.dead_ends}
    assert dead == {(("cup", "stick", "bottom"), ("receptacle",)), (("cup", "receptacle", "bottom"), ("stick",))}
    full_splits = {frozenset((tuple(p.names(a)), tuple(p.names(b)))) for a, b in g.arcs[p.full]}
    assert full_splits == {frozenset(x) for x in [(("cup",), ("stick", "receptacle", "bottom")),
                                                  (("bottom",), ("cup", "stick", "receptacle")),
                                                  (("cup", "stick"), ("receptacle", "bottom")),
                                                  (("cup", "receptacle"), ("stick", "bottom"))]}
    # method.md's sequence: screw cup to receptacle, insert stick, screw bottom = ({c2}, {c1, c3}, {c4, c5})
    seqs = _all_sequences(sg)
    as_sets = {tuple(frozenset(p.conns[k].name for k in p.crossing(a, b)) for a, b in s) for s in seqs}
    assert (frozenset({"c2"}), frozenset({"c1", "c3"}), frozenset({"c4", "c5"})) in as_sets


def _all_sequences(sg):
    """Every complete sequence by depth-first search (assembly order)."""
    p = sg.problem
    final = tuple(sorted(1 << i for i in range(p.n)))
    out = []

    def walk(s, path):
        if s == final:
            out.append(list(reversed(path)))
            return
        for t, ab in sg.edges.get(s, ()):
            walk(t, path + [ab])

    walk((p.full,), [])
    return out


def _all_trees(g):
    return list(A.iter_trees(g, g.problem.full, 10 ** 6))


def random_product(seed, max_parts=6):
    rnd = random.Random(seed)
    n = rnd.randint(3, max_parts)
    edges = [(i, rnd.randrange(i)) for i in range(1, n)]  # spanning tree
    for a, b in itertools.combinations(range(n), 2):
        if (a, b) not in edges and (b, a) not in edges and rnd.random() < 0.35:
            edges.append((a, b))
    kinds = list(A.DEFAULT_COSTS)
    dirs = [(0, 0, 1), (0, 0, -1), (1, 0, 0)]
    conns = []
    for k, (a, b) in enumerate(edges):
        kind = rnd.choice(kinds)
        free = None if rnd.random() < 0.4 else tuple(rnd.sample(dirs, rnd.randint(1, 2)))
        conns.append(A.Conn(f"c{k + 1}", a, b, kind, A.RESIDUAL_DOF[kind], rnd.randint(1, 6), rnd.randint(1, 5), free))
    return A.Problem(f"r{seed}", [f"p{i}" for i in range(n)], conns)


class Oracle:
    """An assembly planner written from docs/assembly.md alone (frozensets of part names, no cellplan code):
    feasibility by free directions, every sequence from the separate parts, every tree, their costs."""

    def __init__(self, parts, conns, weight=0.5):
        self.parts = list(parts)
        self.conns = [(c.name, parts[c.a], parts[c.b], c.cost, c.dof, c.free) for c in conns]
        self.weight = weight

    def connected(self, S):
        S = set(S)
        seen, todo = set(), [next(iter(S))]
        while todo:
            x = todo.pop()
            if x in seen:
                continue
            seen.add(x)
            todo += [b if a == x else a for _, a, b, *_ in self.conns if x in (a, b) and {a, b} <= S]
        return seen == S

    def crossing(self, A, B):
        return [c for c in self.conns if (c[1] in A and c[2] in B) or (c[1] in B and c[2] in A)]

    def feasible(self, A, B):
        """A leaves B along some d: for a connection (a, b), d when a is in A, -d when a is in B."""
        cross = self.crossing(A, B)
        if not cross:
            return False
        cands = {tuple(v) for c in cross if c[5] for v in c[5]}
        cands |= {tuple(-x for x in v) for v in cands}
        if all(c[5] is None for c in cross):
            return True
        for d in cands:
            nd = tuple(-x for x in d)
            if all(c[5] is None or (d if c[1] in A else nd) in {tuple(v) for v in c[5]} for c in cross):
                return True
        return False

    def dof(self, S):
        return sum(c[4] for c in self.conns if c[1] in S and c[2] in S)

    def sequences(self):
        """Every complete sequence (assembly order) with its cost: tasks + the penalty of each intermediate state."""
        out = []

        def walk(state, cost, path):
            if len(state) == 1:
                out.append((cost, path))
                return
            blocks = sorted(state, key=sorted)
            for i, A in enumerate(blocks):
                for B in blocks[i + 1:]:
                    if self.connected(A | B) and self.feasible(A, B):
                        new = (state - {A, B}) | {A | B}
                        c = cost + sum(x[3] for x in self.crossing(A, B))
                        if len(new) > 1:
                            c += self.weight * sum(self.dof(X) for X in new)
                        walk(new, c, path + [(A, B)])

        walk(frozenset(frozenset([x]) for x in self.parts), 0.0, [])
        return out

    def tree_costs(self, S=None, root=True):
        """Costs of every assembly tree of S: task costs + the penalty of each intermediate subassembly once."""
        S = frozenset(self.parts) if S is None else S
        if len(S) == 1:
            return [0.0]
        out = []
        items = sorted(S)
        for r in range(1, len(items)):
            for A in itertools.combinations(items, r):
                A = frozenset(A)
                B = S - A
                if min(sorted(A)) > min(sorted(B)) or not (self.connected(A) and self.connected(B)):
                    continue
                if not self.feasible(A, B):
                    continue
                task = sum(x[3] for x in self.crossing(A, B)) + (0.0 if root else self.weight * self.dof(S))
                out += [task + a + b for a in self.tree_costs(A, False) for b in self.tree_costs(B, False)]
        return out


def test_oracle_reproduces_the_hand_worked_reference_product():
    """The oracle itself against the counts worked by hand for method.md's 4-part product (10 sequences, 8 trees)."""
    p = reference()
    o = Oracle(p.parts, p.conns, p.stability_weight)
    assert len(o.sequences()) == 10 and len(o.tree_costs()) == 8


@pytest.mark.parametrize("seed", range(25))
def test_best_costs_equal_brute_force(seed):
    p = random_product(seed)
    o = Oracle(p.parts, p.conns, p.stability_weight)
    seqs = sorted(c for c, _ in o.sequences())
    if not seqs:
        with pytest.raises(A.Infeasible):
            A.plan(p)
        return
    g = A.build_and_or(p)
    assert g.trees(p.full) == len(o.tree_costs())
    cost, _ = A.best_tree(g)
    assert cost == pytest.approx(min(o.tree_costs()))
    sg = A.build_states(g)
    assert sg.sequences() == len(seqs)
    best = A.best_sequences(sg, 3)
    assert [c for c, _ in best] == pytest.approx(seqs[:3])


def _brute_makespan(p, tree, robots):
    tasks = tree.tasks()
    dur = [p.task_duration(a, b) for a, b in tasks]
    node = {a | b: i for i, (a, b) in enumerate(tasks)}
    preds = [[node[x] for x in t if x in node] for t in tasks]
    best = math.inf
    for perm in itertools.permutations(range(len(tasks))):
        pos = {t: k for k, t in enumerate(perm)}
        if any(pos[j] > pos[i] for i in perm for j in preds[i]):
            continue
        for assign in itertools.product(range(robots), repeat=len(tasks)):
            free = [0.0] * robots
            end = {}
            for i in perm:
                s = max([free[assign[i]]] + [end[j] for j in preds[i]])
                end[i] = s + dur[i]
                free[assign[i]] = end[i]
            best = min(best, max(end.values()))
    return best


@pytest.mark.parametrize("seed", range(8))
def test_schedule_equals_brute_force(seed):
    k = 0
    while True:  # the first feasible random product of at most 5 parts from this seed
        p = random_product(100 + 37 * seed + k, max_parts=5)
        g = A.build_and_or(p)
        if g.solvable(p.full):
            break
        k += 1
    trees = _all_trees(g)
    for robots in (2, 3):
        sched, tree = A.best_schedule(p, g, robots)
        brute = min(_brute_makespan(p, t, robots) for t in trees)
        assert sched.makespan == pytest.approx(brute)
        # every task starts after the tasks that built its inputs, one task at a time per robot
        by_robot = {}
        ends = {}
        for i, (a, b), r, s, e in sched.tasks:
            ends[a | b] = e
            by_robot.setdefault(r, []).append((s, e))
        for i, (a, b), r, s, e in sched.tasks:
            for x in (a, b):
                if x in ends:
                    assert s >= ends[x] - 1e-9
        for iv in by_robot.values():
            iv.sort()
            assert all(x[1] <= y[0] + 1e-9 for x, y in zip(iv, iv[1:]))


def test_precedence_and_blocking_change_the_plan():
    p = chain(3)
    base = A.build_and_or(p).trees(p.full)
    q = A.Problem("prec", p.parts, p.conns, precedence=[(1, 0)])  # c2 before c1
    g = A.build_and_or(q)
    for t in A.iter_trees(g, q.full, 100):
        order = [set(q.crossing(a, b)) for a, b in t.tasks()]
        assert order.index({1}) < order.index({0})
    assert g.trees(q.full) < base
    r = A.Problem("blk", p.parts, [A.Conn(c.name, c.a, c.b, c.kind, c.dof, c.cost, c.duration, ((0, 0, 1),))
                                   for c in p.conns], blocking=[(0, 1, ((0, 0, 1),))])
    assert A.build_and_or(r).trees(r.full) < base


def test_infeasible_product_exits_1_and_says_why(run):
    r = run("assembly", CELLS / "invalid_product.yaml", "--json")
    assert r.exit_code == 1
    data = json.loads(r.stdout)
    assert data["feasible"] is False
    assert set(data["explanation"]["subassembly"]) == {"cap", "pin", "base"}
    reasons = " ".join(x for s in data["explanation"]["splits"] for x in s["blocked_by"])
    assert "c1" in reasons and "c2" in reasons
    r = run("assembly", CELLS / "invalid_product.yaml")
    assert r.exit_code == 1 and "NOT FEASIBLE" in r.output


def test_cli_json_keys_and_exports(run, tmp_path):
    r = run("assembly", CELLS / "scara_flashlight.yaml", "--robots", "2", "--best", "2", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    for key in ("product", "parts", "connections", "subassemblies", "hyperarcs", "states", "states_on_paths",
                "directed_edges", "best", "schedule", "counts"):
        assert key in d, key
    assert set(d["counts"]) >= {"subassemblies", "hyperarcs", "trees", "states", "states_on_paths", "directed_edges",
                                "sequences"} and all(isinstance(v, int) for k, v in d["counts"].items() if k != "source")
    assert len(d["subassemblies"]) == 12 and len(d["states"]) == 13 and len(d["states_on_paths"]) == 11
    assert d["counts"]["sequences"] == 10 and d["counts"]["states"] == 13 and d["counts"]["directed_edges"] == 23
    assert d["best"][0]["cost"] == pytest.approx(15.5) and len(d["best"]) == 2
    assert d["schedule"]["robots"] == 2 and d["schedule"]["makespan_s"] < d["schedule"]["makespan_one_robot_s"]
    for fmt in ("graphml", "dot", "json"):
        out = tmp_path / f"g.{fmt}"
        assert run("assembly", CELLS / "scara_flashlight.yaml", "--export", fmt, "-o", out).exit_code == 0
        text = out.read_text()
        assert "{cup, receptacle}" in text
    import networkx as nx

    G = nx.read_graphml(tmp_path / "g.graphml")
    assert sum(1 for _, k in G.nodes(data="kind") if k == "subassembly") == 12
    for kind in ("connections", "directed", "andor"):
        png = tmp_path / f"{kind}.png"
        assert run("assembly", CELLS / "scara_flashlight.yaml", "--plot", kind, "-o", png).exit_code == 0
        assert png.read_bytes()[:4] == b"\x89PNG"
    assert run("assembly", CELLS / "scara_flashlight.yaml", "--plot", "andor").exit_code == 2


def test_anytime_search_beyond_the_exact_limit():
    p = dense(20)
    pl = A.plan(p, anytime_seconds=1.0, exact_limit=10_000)
    assert pl.method == "anytime" and pl.lower_bound is not None
    assert pl.best_tree_cost >= pl.lower_bound
    assert pl.counts["states"] == A.bell(20) and pl.counts["subassemblies"] == 2 ** 20 - 1
    tasks = pl.best_tree.tasks()
    assert len(tasks) == 19
    assert A.tree_cost(p, pl.best_tree) == pytest.approx(pl.best_tree_cost)


@pytest.mark.parametrize("n,blocked", [(6, None), (9, 3), (12, None), (12, 5)])
def test_chain_planner_equals_the_general_one(n, blocked):
    free = [((0, 0, 1),)] * (n - 1)
    if blocked is not None:
        free[blocked] = ()  # this connection frees no direction: the chain cannot be split there
    kinds = ["plane", "screw", "cylindrical", "snap"]
    conns = [A.Conn(f"c{k + 1}", k, k + 1, kinds[k % 4], A.RESIDUAL_DOF[kinds[k % 4]], 1 + k % 3, 1.0, free[k])
             for k in range(n - 1)]
    p = A.Problem("chain", [f"p{i}" for i in range(n)], conns)
    order = path_order(p)
    if blocked is not None:
        with pytest.raises(A.Infeasible):
            A.chain_exact(p, order)
        return
    d = A.chain_exact(p, order)
    g = A.build_and_or(p)
    cost, _ = A.best_tree(g)
    assert d.cost == pytest.approx(cost)
    assert (d.subassemblies, d.hyperarcs, d.trees) == (len(g.arcs) + n, g.hyperarc_count, g.trees(p.full))
    assert A.tree_cost(p, d.tree) == pytest.approx(d.cost)


def test_free_directions_from_meshes():
    import trimesh

    from cellplan.assembly.shapes import free_directions

    # a peg in a tube: it can only leave along the tube's axis
    tube = trimesh.creation.annulus(r_min=0.010, r_max=0.020, height=0.040)
    peg = trimesh.creation.cylinder(radius=0.010, height=0.040)
    assert set(free_directions(peg, tube)) == {(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)}
    # a box resting on another: everything but down
    low = trimesh.creation.box((0.1, 0.1, 0.1))
    top = trimesh.creation.box((0.1, 0.1, 0.1))
    top.apply_translation((0, 0, 0.1))
    assert (0.0, 0.0, -1.0) not in free_directions(top, low) and len(free_directions(top, low)) == 5


def test_cli_derives_free_directions_from_shapes(run, tmp_path):
    cell = tmp_path / "stack.yaml"
    cell.write_text(
        "products:\n"
        "  - name: stack\n"
        "    parts:\n"
        "      - {name: base, shape: {kind: box, size: [100, 100, 20]}}\n"
        "      - {name: plate, shape: {kind: box, size: [100, 100, 10]}, pose: {xyz: [0, 0, 15]}}\n"
        "      - {name: stop, shape: {kind: box, size: [20, 100, 10]}, pose: {xyz: [60, 0, 15]}}\n"
        "      - {name: pin, shape: {kind: cylinder, radius: 5, length: 60}, pose: {xyz: [0, 0, 20]}}\n"
        "    connections:\n"
        "      - {parts: [plate, base], kind: plane}\n"
        "      - {parts: [stop, plate], kind: plane}\n"
        "      - {parts: [stop, base], kind: plane}\n"
        "      - {parts: [pin, plate], kind: cylindrical, free: ['+z']}\n")
    r = run("assembly", cell, "--derive-free", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    free = {c["name"]: c["free"] for c in d["connections"]}
    assert [0.0, 0.0, -1.0] not in free["c1"] and len(free["c1"]) == 5  # the plate lies on the base
    assert [-1.0, 0.0, 0.0] not in free["c2"] and [1.0, 0.0, 0.0] in free["c2"]  # the stop sits at +x
    assert free["c4"] == [[0.0, 0.0, 1.0]]  # stated, kept (the pin overlaps: nothing to derive anyway)
    assert any("derived from the part shapes" in n for n in d["notes"])


def test_text_prints_the_best_tree_and_the_figures_mark_dead_ends(run):
    r = run("assembly", CELLS / "scara_flashlight.yaml")
    assert "├─ {cup, receptacle}  (joins by c2)" in r.output and "└─ {stick, bottom}  (joins by c4)" in r.output
    from cellplan.render import assembly as RA

    cell = load_cell(CELLS / "scara_flashlight.yaml").cell
    pl = A.plan(A.problem_from_product(cell.products[0], cell), best=1)
    G = RA.graph(pl, "directed")
    assert sum(d["dead"] for _, d in G.nodes(data=True)) == 2 and G.number_of_nodes() == 13
    assert sum(d["best"] for _, _, d in G.edges(data=True)) == 3  # the best sequence's three tasks
    H = RA.graph(pl, "andor")
    assert sum(d["best"] for _, d in H.nodes(data=True) if d["kind"] == "hyperarc") == 3
