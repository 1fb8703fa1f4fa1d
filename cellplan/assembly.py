"""Assembly planning (method.md §9): graphs of connections, AND/OR graphs, states, best plans.

Parts are bits of Python integers (masks), so subassemblies are ints and any
product size works. The disassembly view decides feasibility: a subassembly S
splits into S1 and S2 (both connected in the graph of connections) when some
direction d lets S1 translate away from S2: for every connection (a, b) between
them, d is one of the connection's free directions (``a`` moving away from
``b``; -d when ``a`` is in S2), no declared blocking pair forbids d, and no
precedence constraint is broken (a connection that must be made *before* one of
the connections of S cannot be made by the last task that completes S).

Costs (documented in docs/assembly.md):
* a task costs the sum of the costs of the connections it makes (defaults by
  kind: plane 1, cylindrical 2, prismatic 2, snap 3, press_fit 4, screw 5, weld 6);
* stability: an intermediate subassembly costs ``stability_weight`` (0.5) per
  residual degree of freedom of the connections inside it, in every intermediate
  state it stands in (sequences) or once (trees);
* optional gripper-change and robot-change costs between consecutive tasks.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from dataclasses import dataclass, field

import numpy as np

DEFAULT_COSTS = {"plane": 1.0, "cylindrical": 2.0, "prismatic": 2.0, "snap": 3.0, "press_fit": 4.0,
                 "screw": 5.0, "weld": 6.0}
RESIDUAL_DOF = {"plane": 3, "cylindrical": 2, "prismatic": 1, "screw": 0, "press_fit": 0, "weld": 0, "snap": 0}
STABILITY_WEIGHT = 0.5
SECONDS_PER_COST = 1.0  # task duration from its cost when no duration is given


class Infeasible(Exception):
    """The product cannot be assembled; ``explanation`` says which subassembly and which connections."""

    def __init__(self, message: str, explanation: dict):
        super().__init__(message)
        self.explanation = explanation


class TooLarge(Exception):
    pass


@dataclass(frozen=True)
class Conn:
    name: str
    a: int
    b: int
    kind: str
    dof: int
    cost: float
    duration: float
    free: tuple | None  # unit vectors in which part a can leave part b; None: any


@dataclass
class Problem:
    name: str
    parts: list[str]
    conns: list[Conn]
    blocking: list[tuple[int, int, tuple]] = field(default_factory=list)
    precedence: list[tuple[int, int]] = field(default_factory=list)  # (before, after) connection indices
    stability_weight: float = STABILITY_WEIGHT
    gripper_change: float = 0.0
    robot_change: float = 0.0
    task_gripper: dict = field(default_factory=dict)  # connection index -> gripper name
    task_robot: dict = field(default_factory=dict)  # connection index -> robot name

    def __post_init__(self):
        n = len(self.parts)
        self.n = n
        self.full = (1 << n) - 1
        self.adj = [0] * n
        for c in self.conns:
            self.adj[c.a] |= 1 << c.b
            self.adj[c.b] |= 1 << c.a
        # candidate directions: every direction any constraint names, and their opposites
        dirs: list[np.ndarray] = []

        def add(v):
            v = np.asarray(v, dtype=float)
            for w in (v, -v):
                if not any(np.allclose(w, u, atol=1e-9) for u in dirs):
                    dirs.append(w)

        for c in self.conns:
            for v in c.free or ():
                add(v)
        for _, _, ds in self.blocking:
            for v in ds:
                add(v)
        self.dirs = dirs
        all_bits = (1 << len(dirs)) - 1

        def mask_of(vectors, sign):
            m = 0
            for k, d in enumerate(dirs):
                if any(np.allclose(sign * d, v, atol=1e-9) for v in vectors):
                    m |= 1 << k
            return m

        # per connection: directions allowed for S1 when a ∈ S1 (a leaves b along d) or b ∈ S1 (a leaves along -d)
        self.allow_a = [all_bits if c.free is None else mask_of(c.free, 1) for c in self.conns]
        self.allow_b = [all_bits if c.free is None else mask_of(c.free, -1) for c in self.conns]
        self.block = [(1 << p, 1 << q, mask_of(ds, 1), mask_of(ds, -1)) for p, q, ds in self.blocking]
        self.all_dirs = all_bits
        self.constrained = any(c.free is not None for c in self.conns) or bool(self.blocking) or bool(self.precedence)
        self.conn_bits = [(1 << c.a, 1 << c.b) for c in self.conns]
        self.constrained_bits = [(1 << c.a, 1 << c.b) for c in self.conns if c.free is not None]
        self.in_cache: dict[int, tuple[float, float]] = {}

    # -- basic set functions ------------------------------------------------ #

    def connected(self, S: int) -> bool:
        if S == 0:
            return False
        reach = S & -S
        frontier = reach
        while frontier:
            nb = 0
            f = frontier
            while f:
                low = f & -f
                nb |= self.adj[low.bit_length() - 1]
                f ^= low
            frontier = nb & S & ~reach
            reach |= frontier
        return reach == S

    def inside(self, S: int) -> list[int]:
        """Connections with both parts in S."""
        return [k for k, (ba, bb) in enumerate(self.conn_bits) if ba & S and bb & S]

    def crossing(self, S1: int, S2: int) -> list[int]:
        return [k for k, (ba, bb) in enumerate(self.conn_bits) if (ba & S1 and bb & S2) or (ba & S2 and bb & S1)]

    def _inside_sums(self, S: int) -> tuple[float, float, float]:
        """(cost, residual DOF, duration) summed over the connections inside S (cached)."""
        v = self.in_cache.get(S)
        if v is None:
            if S & (S - 1) == 0:
                v = (0.0, 0.0, 0.0)
            else:
                ks = self.inside(S)
                v = (sum(self.conns[k].cost for k in ks), float(sum(self.conns[k].dof for k in ks)),
                     sum(self.conns[k].duration for k in ks))
            self.in_cache[S] = v
        return v

    def penalty(self, S: int) -> float:
        """Stability penalty of subassembly S (0 for single parts)."""
        return self.stability_weight * self._inside_sums(S)[1]

    def task_cost(self, S1: int, S2: int) -> float:
        """Cost of the task joining S1 and S2: the connections it makes."""
        return self._inside_sums(S1 | S2)[0] - self._inside_sums(S1)[0] - self._inside_sums(S2)[0]

    def task_duration(self, S1: int, S2: int) -> float:
        return self._inside_sums(S1 | S2)[2] - self._inside_sums(S1)[2] - self._inside_sums(S2)[2]

    def made(self, S1: int, S2: int) -> list[str]:
        """Names of the connections the task joining S1 and S2 makes."""
        return [self.conns[k].name for k in self.crossing(S1, S2)]

    def names(self, S: int) -> list[str]:
        return [self.parts[i] for i in range(self.n) if S >> i & 1]

    # -- feasibility ---------------------------------------------------------- #

    def split_directions(self, S1: int, S2: int) -> int:
        """Bit mask of candidate directions along which S1 can leave S2 (all bits: any direction)."""
        allowed = self.all_dirs
        for k, (ba, bb) in enumerate(self.conn_bits):
            if ba & S1 and bb & S2:
                allowed &= self.allow_a[k]
            elif ba & S2 and bb & S1:
                allowed &= self.allow_b[k]
        for bp, bq, m_pos, m_neg in self.block:
            if bp & S1 and bq & S2:
                allowed &= ~m_pos
            elif bp & S2 and bq & S1:
                allowed &= ~m_neg
        return allowed

    def split_feasible(self, S1: int, S2: int) -> bool:
        if not self.constrained:
            return True
        # with no constrained connection across the cut, only finitely many directions are blocked: free
        if self._any_constrained(S1, S2) and self.split_directions(S1, S2) == 0:
            return False
        if self.precedence:
            made = set(self.crossing(S1, S2))
            S = S1 | S2
            for before, after in self.precedence:
                if before in made:
                    ba, bb = self.conn_bits[after]
                    if ba & S and bb & S:
                        return False
        return True

    def _any_constrained(self, S1, S2) -> bool:
        for ba, bb in self.constrained_bits:
            if (ba & S1 and bb & S2) or (ba & S2 and bb & S1):
                return True
        return False

    # -- enumeration ---------------------------------------------------------- #

    def connected_subsets(self, S: int, v: int):
        """Every connected subset of S that contains bit v (each once)."""
        start = 1 << v
        stack = [(start, self._nbrs(start) & S & ~start, 0)]
        while stack:
            T, frontier, forbidden = stack.pop()
            yield T
            f = frontier & ~forbidden
            while f:
                u = f & -f
                f ^= u
                nT = T | u
                stack.append((nT, (frontier | self._nbrs(u)) & S & ~nT, forbidden))
                forbidden |= u

    def _nbrs(self, M: int) -> int:
        nb = 0
        while M:
            low = M & -M
            nb |= self.adj[low.bit_length() - 1]
            M ^= low
        return nb

    @property
    def acyclic(self) -> bool:
        """True when the graph of connections is a tree (every split cuts exactly one connection)."""
        if "_acyclic" not in self.__dict__:
            pairs = {frozenset((c.a, c.b)) for c in self.conns}
            self.__dict__["_acyclic"] = len(pairs) == len(self.conns) == self.n - 1 and self.connected(self.full)
        return self.__dict__["_acyclic"]

    def _component(self, start: int, S: int) -> int:
        reach = frontier = start
        while frontier:
            frontier = self._nbrs(frontier) & S & ~reach
            reach |= frontier
        return reach

    def splits(self, S: int):
        """Feasible splits (S1, S2) of S, S1 holding S's lowest part."""
        if self.acyclic:
            low = S & -S
            for ba, bb in self.conn_bits:
                if ba & S and bb & S:
                    T = self._component(ba, S & ~bb)
                    R = S ^ T
                    if not T & low:
                        T, R = R, T
                    if self.split_feasible(T, R):
                        yield T, R
            return
        v = (S & -S).bit_length() - 1
        for T in self.connected_subsets(S, v):
            if T == S:
                continue
            R = S ^ T
            if self.connected(R) and self.split_feasible(T, R):
                yield T, R


# --------------------------------------------------------------------------- #
# building a problem from the cell model


def problem_from_product(product, cell=None, stability_weight: float = STABILITY_WEIGHT,
                         gripper_change: float = 0.0, robot_change: float = 0.0, derived_free=None) -> Problem:
    """``derived_free``: connection index -> free directions derived from part shapes (for connections
    that state none; see :func:`cellplan.geometry.derive_product_free_directions`)."""
    names = list(product.part_names)
    index = {n: i for i, n in enumerate(names)}
    conns = []
    cnames = []
    for k, c in enumerate(product.connections):
        name = product.connection_name(k)
        cnames.append(name)
        cost = c.cost if c.cost is not None else DEFAULT_COSTS[c.kind]
        dur = c.duration if c.duration is not None else cost * SECONDS_PER_COST
        free = c.free if c.free is not None else (derived_free or {}).get(k)
        conns.append(Conn(name, index[c.parts[0]], index[c.parts[1]], c.kind, c.residual_dof, cost, dur,
                          None if free is None else tuple(tuple(v) for v in free)))
    blocking = [(index[b.parts[0]], index[b.parts[1]], tuple(tuple(v) for v in b.directions)) for b in product.blocking]
    precedence = [(cnames.index(p.before), cnames.index(p.after)) for p in product.precedence]
    tg, tr = {}, {}
    if cell is not None:
        for t in cell.tasks:
            if t.connection in cnames:
                k = cnames.index(t.connection)
                tr[k] = t.robot
                g = t.gripper
                if g is None:
                    try:
                        g = cell.robot(t.robot).tool.gripper
                    except KeyError:
                        g = None
                if g is not None:
                    tg[k] = g
    return Problem(product.name, names, conns, blocking, precedence, stability_weight, gripper_change, robot_change,
                   tg, tr)


# --------------------------------------------------------------------------- #
# the AND/OR graph


@dataclass
class AndOr:
    problem: Problem
    arcs: dict  # subassembly mask -> list of (S1, S2)
    exact: bool = True

    @property
    def nodes(self) -> list[int]:
        return sorted(self.arcs, key=lambda m: (-bin(m).count("1"), m))

    @property
    def all_nodes(self) -> set[int]:
        """Every subassembly of the graph, single parts included."""
        return set(self.arcs) | {1 << i for i in range(self.problem.n)}

    @property
    def hyperarc_count(self) -> int:
        return sum(len(v) for v in self.arcs.values())

    def trees(self, S: int) -> int:
        """Number of feasible assembly trees of S (exact Python integers)."""
        if S & (S - 1) == 0:
            return 1
        memo = self.__dict__.setdefault("_trees", {})
        if not memo:
            for node in sorted(self.arcs, key=lambda m: bin(m).count("1")):
                memo[node] = sum((memo.get(a, 1) if a & (a - 1) else 1) * (memo.get(b, 1) if b & (b - 1) else 1)
                                 for a, b in self.arcs[node])
        return memo.get(S, 0)

    def solvable(self, S: int) -> bool:
        return self.trees(S) > 0


def build_and_or(p: Problem, limit: int = 2_000_000) -> AndOr:
    """Top-down AND/OR graph of the feasible subassemblies (each once) and their feasible splits."""
    arcs: dict[int, list] = {}
    if p.n == 1:
        return AndOr(p, {p.full: []})
    path = _path_order(p)
    stack = [p.full]
    count = 0
    while stack:
        S = stack.pop()
        if S in arcs or S & (S - 1) == 0:
            continue
        if path is not None:
            lst = list(_path_splits(p, path, S))
        else:
            lst = list(p.splits(S))
        count += len(lst)
        if count > limit:
            raise TooLarge(f"more than {limit} hyperarcs")
        arcs[S] = lst
        for a, b in lst:
            for x in (a, b):
                if x & (x - 1) and x not in arcs:
                    stack.append(x)
    return AndOr(p, arcs)


def _path_order(p: Problem):
    """Parts in order along the path if the graph of connections is a simple path (chain products)."""
    if p.n < 3 or len(p.conns) != p.n - 1:
        return None
    deg = [bin(a).count("1") for a in p.adj]
    if max(deg) > 2 or deg.count(1) != 2:
        return None
    start = deg.index(1)
    order, prev, cur = [start], -1, start
    while len(order) < p.n:
        nxt = [j for j in range(p.n) if p.adj[cur] >> j & 1 and j != prev]
        if not nxt:
            return None
        prev, cur = cur, nxt[0]
        order.append(cur)
    return order


def _path_splits(p: Problem, order, S):
    """Splits of a connected subset of a chain: an interval cut between neighbours."""
    idx = [i for i in order if S >> i & 1]
    low = S & -S
    prefix = 0
    for k in range(len(idx) - 1):
        prefix |= 1 << idx[k]
        T, R = prefix, S ^ prefix
        if not T & low:
            T, R = R, T
        if p.split_feasible(T, R):
            yield T, R


# --------------------------------------------------------------------------- #
# best tree


@dataclass
class Tree:
    """An assembly tree: ``node`` split into ``left`` and ``right`` (None for a single part)."""

    node: int
    left: "Tree | None" = None
    right: "Tree | None" = None

    def tasks(self) -> list[tuple[int, int]]:
        """(S1, S2) of every task, children before parents (a valid assembly order)."""
        if self.left is None:
            return []
        return self.left.tasks() + self.right.tasks() + [(self.left.node, self.right.node)]


def tree_cost(p: Problem, tree: Tree, root: bool = True) -> float:
    if tree.left is None:
        return 0.0
    c = p.task_cost(tree.left.node, tree.right.node) + tree_cost(p, tree.left, False) + tree_cost(p, tree.right, False)
    return c + (0.0 if root else p.penalty(tree.node))


def best_tree(g: AndOr) -> tuple[float, Tree]:
    p = g.problem
    memo: dict[int, tuple[float, Tree]] = {}

    def inner(S):  # best cost of building S, counting S's own penalty as an intermediate
        if S & (S - 1) == 0:
            return 0.0, Tree(S)
        if S in memo:
            return memo[S]
        best = (math.inf, None)
        for a, b in g.arcs.get(S, ()):
            ca, ta = inner(a)
            if ca == math.inf:
                continue
            cb, tb = inner(b)
            if cb == math.inf:
                continue
            c = ca + cb + p.task_cost(a, b) + p.penalty(a) + p.penalty(b)
            if c < best[0]:
                best = (c, Tree(S, ta, tb))
        memo[S] = best
        return best

    import sys

    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 10 * p.n + 1000))
    try:
        return inner(p.full)
    finally:
        sys.setrecursionlimit(old)


def iter_trees(g: AndOr, S: int, limit: int):
    """Up to ``limit`` feasible trees of S."""
    if S & (S - 1) == 0:
        yield Tree(S)
        return
    n = 0
    for a, b in g.arcs.get(S, ()):
        for ta in iter_trees(g, a, limit):
            for tb in iter_trees(g, b, limit):
                yield Tree(S, ta, tb)
                n += 1
                if n >= limit:
                    return


# --------------------------------------------------------------------------- #
# the directed graph of assembly states


@dataclass
class StateGraph:
    """Assembly states (partitions into subassemblies, as sorted tuples of masks) and tasks between them.

    Built in the disassembly view from the full assembly; ``edges[s]`` lists
    (state after splitting one block, (S1, S2)). Only states from which the
    single parts can still be reached (states on complete sequences) are kept.
    """

    problem: Problem
    states: list  # every state reached from the full assembly
    on_paths: list  # those on some complete sequence
    edges: dict  # state -> list of (next state, (S1, S2)), between states on paths

    @property
    def edge_count(self) -> int:
        return sum(len(v) for v in self.edges.values())

    def sequences(self) -> int:
        """Number of complete sequences (paths from the full assembly to the single parts)."""
        final = tuple(sorted(1 << i for i in range(self.problem.n)))
        count: dict = {final: 1}
        for s in sorted(self.on_paths, key=len, reverse=True):
            if s == final:
                continue
            count[s] = sum(count.get(t, 0) for t, _ in self.edges.get(s, ()))
        start = (self.problem.full,)
        return count.get(start, 0)


def build_states(g: AndOr, limit: int = 200_000) -> StateGraph:
    p = g.problem
    start = (p.full,)
    seen = {start}
    order = [start]
    edges: dict = {}
    queue = [start]
    while queue:
        s = queue.pop()
        out = []
        for i, B in enumerate(s):
            for a, b in g.arcs.get(B, ()):
                t = tuple(sorted(s[:i] + s[i + 1:] + (a, b)))
                out.append((t, (a, b)))
                if t not in seen:
                    seen.add(t)
                    order.append(t)
                    queue.append(t)
                    if len(seen) > limit:
                        raise TooLarge(f"more than {limit} states")
        edges[s] = out
    good = [s for s in order if all(g.solvable(B) for B in s)]
    goodset = set(good)
    edges = {s: [(t, ab) for t, ab in edges.get(s, []) if t in goodset] for s in good}
    return StateGraph(p, order, good, edges)


def state_penalty(p: Problem, s) -> float:
    return sum(p.penalty(B) for B in s)


def best_sequences(sg: StateGraph, k: int = 1) -> list[tuple[float, list]]:
    """The k cheapest complete sequences, exact: [(cost, [(S1, S2) in assembly order])].

    Cost = task costs + the stability penalty of every intermediate state +
    gripper and robot changes between consecutive tasks.
    """
    p = sg.problem
    final = tuple(sorted(1 << i for i in range(p.n)))
    start = (p.full,)
    if start not in sg.edges and start != final:
        return []
    # search in assembly order: from the single parts (final) towards the full assembly,
    # label = (state, last task's gripper, robot); K-best by Dijkstra-like enumeration
    rev: dict = {}
    for s, outs in sg.edges.items():
        for t, ab in outs:
            rev.setdefault(t, []).append((s, ab))
    heap = [(0.0, 0, final, None, None, ())]
    counter = itertools.count(1)
    done: dict = {}
    results = []
    while heap and len(results) < k:
        cost, _, s, g_last, r_last, path = heapq.heappop(heap)
        key = (s, g_last, r_last)
        done[key] = done.get(key, 0) + 1
        if done[key] > k:
            continue
        if s == start:
            results.append((cost, list(path)))
            continue
        for prev, (a, b) in rev.get(s, ()):
            made = p.crossing(a, b)
            c = p.task_cost(a, b)
            if prev != start:
                c += state_penalty(p, prev)
            g_now = _label(p.task_gripper, made)
            r_now = _label(p.task_robot, made)
            if g_last is not None and g_now is not None and g_now != g_last:
                c += p.gripper_change
            if r_last is not None and r_now is not None and r_now != r_last:
                c += p.robot_change
            heapq.heappush(heap, (cost + c, next(counter), prev, g_now if g_now is not None else g_last,
                                  r_now if r_now is not None else r_last, path + ((a, b),)))
    return results


def _label(mapping, made):
    for k in made:
        if k in mapping:
            return mapping[k]
    return None


def sequence_cost(p: Problem, seq) -> float:
    """Cost of a sequence of tasks (S1, S2) in assembly order (as :func:`best_sequences` counts it)."""
    state = {1 << i for i in range(p.n)}
    cost = 0.0
    g_last = r_last = None
    for i, (a, b) in enumerate(seq):
        made = p.crossing(a, b)
        cost += p.task_cost(a, b)
        state -= {a, b}
        state.add(a | b)
        if i < len(seq) - 1:
            cost += sum(p.penalty(B) for B in state)
        g_now, r_now = _label(p.task_gripper, made), _label(p.task_robot, made)
        if g_last is not None and g_now is not None and g_now != g_last:
            cost += p.gripper_change
        if r_last is not None and r_now is not None and r_now != r_last:
            cost += p.robot_change
        g_last = g_now if g_now is not None else g_last
        r_last = r_now if r_now is not None else r_last
    return cost


# --------------------------------------------------------------------------- #
# counting without enumerating


def bell(n: int) -> int:
    row = [1]
    for _ in range(n - 1):
        nxt = [row[-1]]
        for v in row:
            nxt.append(nxt[-1] + v)
        row = nxt
    return row[-1]


def closed_form_counts(p: Problem) -> dict | None:
    """Exact counts for unconstrained products of known shape (complete graph, tree graph)."""
    if p.constrained:
        return None
    n, L = p.n, len(p.conns)
    if n < 2:
        return None
    pairs = {frozenset((c.a, c.b)) for c in p.conns}
    if len(pairs) == n * (n - 1) // 2:
        return {"subassemblies": 2 ** n - 1, "hyperarcs": (3 ** n - 2 ** (n + 1) + 1) // 2, "states": bell(n),
                "states_on_paths": bell(n), "sequences": math.factorial(n) * math.factorial(n - 1) // 2 ** (n - 1),
                "trees": math.prod(range(1, 2 * n - 2, 2)), "source": "closed form (strongly connected)"}
    if p.acyclic:
        out = {"subassemblies": _subtree_count(p), "states": 2 ** (n - 1), "states_on_paths": 2 ** (n - 1),
               "sequences": math.factorial(n - 1), "source": "closed form (tree of connections)"}
        if _path_order(p) is not None or n == 2:
            out["trees"] = math.comb(2 * (n - 1), n - 1) // n  # Catalan(n - 1)
            out["hyperarcs"] = (n - 1) * n * (n + 1) // 6
        return out
    return None


def _subtree_count(p: Problem) -> int:
    """Number of connected subsets of a tree graph: Σ_v Π_children (1 + f(child)), rooted anywhere."""
    root = 0
    parent = {root: -1}
    order = [root]
    for v in order:
        for u in range(p.n):
            if p.adj[v] >> u & 1 and u not in parent:
                parent[u] = v
                order.append(u)
    f = {}
    for v in reversed(order):
        f[v] = math.prod(1 + f[u] for u in order if parent.get(u) == v)
    return sum(f.values())


# --------------------------------------------------------------------------- #
# schedules with several robots


@dataclass
class Schedule:
    robots: int
    makespan: float
    tasks: list  # (task index, (S1, S2), robot, start, end)
    single_robot: float

    @property
    def gain(self) -> float:
        return self.single_robot - self.makespan


def schedule_tree(p: Problem, tree: Tree, robots: int, exact_limit: int = 11) -> Schedule:
    """Smallest makespan of one tree's tasks on ``robots`` identical robots (a task after the two
    tasks that built its inputs). Exact (branch and bound over list orders) up to ``exact_limit``
    tasks, critical-path list scheduling beyond."""
    tasks = tree.tasks()
    m = len(tasks)
    dur = [p.task_duration(a, b) for a, b in tasks]
    node_task = {a | b: i for i, (a, b) in enumerate(tasks)}
    preds = []
    for a, b in tasks:
        preds.append([node_task[x] for x in (a, b) if x in node_task])
    total = sum(dur)
    if m == 0:
        return Schedule(robots, 0.0, [], 0.0)
    succ = [[] for _ in range(m)]
    for i, ps in enumerate(preds):
        for j in ps:
            succ[j].append(i)
    tail = [0.0] * m  # longest path to the end, including the task
    for i in reversed(range(m)):
        tail[i] = dur[i] + max((tail[j] for j in succ[i]), default=0.0)

    def list_schedule(order):
        free = [0.0] * robots
        end = [0.0] * m
        out = []
        for i in order:
            ready = max((end[j] for j in preds[i]), default=0.0)
            r = min(range(robots), key=lambda k: (max(free[k], ready), k))
            s = max(free[r], ready)
            end[i] = s + dur[i]
            free[r] = end[i]
            out.append((i, r, s, end[i]))
        return max(end), out

    order = sorted(range(m), key=lambda i: (-tail[i], i))
    order = _topological(order, preds)
    best_ms, best_out = list_schedule(order)
    lb = max(max(tail), total / robots)
    if m <= exact_limit and best_ms > lb + 1e-12:
        best = [best_ms, best_out]

        def rec(prefix, placed, free, end):
            cur = max(end.values(), default=0.0)
            remaining = sum(dur[i] for i in range(m) if i not in placed)
            bound = max(cur, (sum(free) + remaining) / robots,
                        max((max((end[j] for j in preds[i] if j in end), default=0.0) + tail[i]
                             for i in range(m) if i not in placed), default=0.0))
            if bound >= best[0] - 1e-12:
                return
            if len(placed) == m:
                best[0] = cur
                best[1] = list(prefix)
                return
            for i in range(m):
                if i in placed or any(j not in placed for j in preds[i]):
                    continue
                ready = max((end[j] for j in preds[i]), default=0.0)
                r = min(range(robots), key=lambda k: (max(free[k], ready), k))
                s = max(free[r], ready)
                nf = list(free)
                nf[r] = s + dur[i]
                end[i] = s + dur[i]
                placed.add(i)
                prefix.append((i, r, s, s + dur[i]))
                rec(prefix, placed, nf, end)
                prefix.pop()
                placed.discard(i)
                del end[i]

        rec([], set(), [0.0] * robots, {})
        best_ms, best_out = best
    rows = sorted(((i, tasks[i], r, s, e) for i, r, s, e in best_out), key=lambda t: (t[3], t[2]))
    return Schedule(robots, best_ms, rows, total)


def _topological(order, preds):
    done, out = set(), []
    pending = list(order)
    while pending:
        for i in pending:
            if all(j in done for j in preds[i]):
                out.append(i)
                done.add(i)
                pending.remove(i)
                break
    return out


def best_schedule(p: Problem, g: AndOr | None, robots: int, candidates: list[Tree] | None = None,
                  tree_limit: int = 2000) -> tuple[Schedule, Tree]:
    """The smallest makespan over the feasible trees (all of them up to ``tree_limit``)."""
    trees = candidates if candidates is not None else list(iter_trees(g, p.full, tree_limit))
    best = None
    for t in trees:
        s = schedule_tree(p, t, robots)
        key = (round(s.makespan, 9), tree_cost(p, t))
        if best is None or key < best[0]:
            best = (key, s, t)
    return best[1], best[2]


# --------------------------------------------------------------------------- #
# infeasibility, and the anytime search beyond the exact limit


def explain_infeasible(g: AndOr) -> dict:
    """The smallest subassembly on the way down that cannot be split, and what blocks each split."""
    p = g.problem
    dead = [S for S, arcs in g.arcs.items() if not g.solvable(S) and all(g.solvable(a) and g.solvable(b)
                                                                       for a, b in arcs)]
    if not dead:
        dead = [S for S in g.arcs if not g.solvable(S)]
    S = min(dead, key=lambda m: (bin(m).count("1"), m))
    v = (S & -S).bit_length() - 1
    splits = []
    for T in p.connected_subsets(S, v):
        if T == S or not p.connected(S ^ T):
            continue
        R = S ^ T
        reasons = []
        for k in p.crossing(T, R):
            c = p.conns[k]
            if c.free is not None:
                reasons.append(f"{c.name}: {p.parts[c.a]} leaves {p.parts[c.b]} only along "
                               + (", ".join(_dir_text(v) for v in c.free) or "no direction"))
        for bp, bq, ds in p.blocking:
            if (T >> bp & 1 and R >> bq & 1) or (T >> bq & 1 and R >> bp & 1):
                reasons.append(f"blocking {p.parts[bp]} by {p.parts[bq]}: " + ", ".join(_dir_text(v) for v in ds))
        if p.precedence and p.split_directions(T, R) != 0:
            reasons.append("a precedence constraint")
        splits.append({"parts": [p.names(T), p.names(R)], "blocked_by": reasons})
    return {"subassembly": p.names(S), "splits": splits[:20]}


def _dir_text(v) -> str:
    v = tuple(float(x) for x in v)
    for name, axis in (("x", (1, 0, 0)), ("y", (0, 1, 0)), ("z", (0, 0, 1))):
        if np.allclose(v, axis):
            return "+" + name
        if np.allclose(v, [-a for a in axis]):
            return "-" + name
    return "[" + ", ".join(f"{x:.3g}" for x in v) + "]"


def anytime_tree(p: Problem, seconds: float = 10.0, seed: int = 0, restarts_max: int = 20
                 ) -> tuple[float, Tree, float, int]:
    """A feasible tree by greedy top-down splitting, then ``restarts_max`` randomised restarts (fixed
    seed: the same product gives the same plan), stopping early at ``seconds``.

    Returns (cost, tree, lower bound, restarts). The lower bound: every tree makes
    every connection once (the sum of the task costs) and has n - 2 intermediate
    subassemblies, each holding at least one connection.
    """
    rng = np.random.default_rng(seed)
    total_task = sum(c.cost for c in p.conns)
    min_pen = p.stability_weight * min((c.dof for c in p.conns), default=0)
    lower = total_task + max(p.n - 2, 0) * min_pen
    best = (math.inf, None)
    deadline = time.perf_counter() + seconds
    restarts = 0
    while restarts == 0 or (restarts < restarts_max and time.perf_counter() < deadline):
        restarts += 1
        greedy = restarts == 1
        t = _greedy_split(p, p.full, rng, greedy, deadline)
        if t is not None:
            c = tree_cost(p, t)
            if c < best[0]:
                best = (c, t)
            if c <= lower + 1e-12:
                break
    if best[1] is None:
        raise Infeasible(f"no feasible assembly found for `{p.name}` within {seconds:g} s", {})
    return best[0], best[1], lower, restarts


def _greedy_split(p: Problem, S: int, rng, greedy: bool, deadline: float, budget: int = 64):
    if S & (S - 1) == 0:
        return Tree(S)
    cands = []
    for k, (T, R) in enumerate(p.splits(S)):
        # prefer splits leaving stable halves (low penalty), balanced for parallel work
        score = p.penalty(T) + p.penalty(R) + p.task_cost(T, R)
        cands.append((score + (0 if greedy else rng.random() * 2.0), T, R))
        if k >= budget:
            break
    cands.sort(key=lambda x: x[0])
    for _, T, R in cands[:3]:
        lt = _greedy_split(p, T, rng, greedy, deadline)
        if lt is None:
            continue
        rt = _greedy_split(p, R, rng, greedy, deadline)
        if rt is not None:
            return Tree(S, lt, rt)
    return None


# --------------------------------------------------------------------------- #
# vectorised exact planning for unconstrained products (no free directions,
# blocking pairs or precedence): every split into two connected halves is feasible


@dataclass
class DenseResult:
    problem: Problem
    subassemblies: int
    hyperarcs: int
    trees: int
    cost: float
    tree: Tree


def dense_exact(p: Problem, max_parts: int = 14) -> DenseResult:
    """Best tree and exact counts by dynamic programming over all subsets, vectorised with numpy."""
    if p.constrained or p.n > max_parts:
        raise TooLarge("the vectorised exact planner takes unconstrained products of at most "
                       f"{max_parts} parts")
    n = p.n
    M = 1 << n
    masks = np.arange(M, dtype=np.int64)
    adj = np.array(p.adj, dtype=np.int64)
    low = masks & -masks
    reach = low.copy()
    for _ in range(n):
        nb = np.zeros(M, np.int64)
        for i in range(n):
            nb |= np.where((reach >> i) & 1, adj[i], 0)
        reach = reach | (nb & masks)
    conn = (reach == masks) & (masks > 0)
    size = np.zeros(M, np.int64)
    for i in range(n):
        size += (masks >> i) & 1
    cost_in = np.zeros(M)
    dof_in = np.zeros(M)
    for c in p.conns:
        both = ((masks >> c.a) & 1) & ((masks >> c.b) & 1)
        cost_in += both * c.cost
        dof_in += both * c.dof
    pen = np.where(size >= 2, p.stability_weight * dof_in, 0.0)
    # every pair (S1, S2) of disjoint subsets with S1 holding the lowest part of S1 ∪ S2: bit by bit,
    # each part is out, in S1 or in S2 once a lower part started S1
    s1 = np.zeros(0, np.int32)
    s2 = np.zeros(0, np.int32)
    for i in range(n):
        bit = np.int32(1 << i)
        s1 = np.concatenate([s1, s1 | bit, s1, [bit]])
        s2 = np.concatenate([s2, s2, s2 | bit, [0]])
    keep = s2 > 0
    S = s1 | s2
    if not conn[1:].all():  # a complete graph: every subset is connected
        keep &= conn[s1] & conn[s2]
    s1, s2, S = s1[keep], s2[keep], S[keep]
    size = size.astype(np.int8)
    order = np.argsort(size[S], kind="stable")
    s1, s2, S = s1[order], s2[order], S[order]
    task = cost_in[S] - cost_in[s1] - cost_in[s2]
    best = np.where(size == 1, 0.0, np.inf)
    inner = best.copy()  # best + own penalty: the cost of a subassembly used as an input
    trees = (size == 1).astype(np.int64)
    bounds = np.searchsorted(size[S], np.arange(2, n + 2))
    for k in range(2, n + 1):
        a, b = bounds[k - 2], bounds[k - 1]
        x1, x2, xs = s1[a:b], s2[a:b], S[a:b]
        cand = inner[x1] + inner[x2] + task[a:b]
        np.minimum.at(best, xs, cand)
        np.add.at(trees, xs, trees[x1] * trees[x2])
        layer = size == k
        inner[layer] = best[layer] + pen[layer]
    full = M - 1

    def rebuild(m):
        if m & (m - 1) == 0:
            return Tree(int(m))
        sel = np.nonzero(S == m)[0]
        cand = inner[s1[sel]] + inner[s2[sel]] + task[sel]
        j = sel[int(np.argmin(cand))]
        return Tree(int(m), rebuild(int(s1[j])), rebuild(int(s2[j])))

    return DenseResult(p, int(conn.sum()), int(len(S)), int(trees[full]), float(best[full]), rebuild(full))


# --------------------------------------------------------------------------- #
# one entry point


@dataclass
class Plan:
    problem: Problem
    method: str  # "exact", "exact (vectorised)", "anytime"
    counts: dict
    and_or: AndOr | None
    states: StateGraph | None
    best_tree: Tree
    best_tree_cost: float
    sequences: list  # [(cost, [(S1, S2), ...])], best first
    sequences_source: str
    schedule: Schedule | None
    lower_bound: float | None = None
    notes: list = field(default_factory=list)


def plan(p: Problem, robots: int = 1, best: int = 1, exact_limit: int = 2_000_000, state_limit: int = 200_000,
         anytime_seconds: float = 10.0, tree_limit: int = 2000) -> Plan:
    """Plan a product: counts, best tree, K best sequences and a schedule on ``robots`` robots.

    Raises :class:`Infeasible` when no assembly exists.
    """
    if p.n == 0:
        raise Infeasible("the product has no parts", {})
    if not p.connected(p.full):
        raise Infeasible(f"the connections of `{p.name}` do not join all its parts",
                         {"subassembly": p.names(p.full), "splits": []})
    counts: dict = {}
    closed = closed_form_counts(p)
    g = sg = None
    notes = []
    lower = None
    try:
        path = _path_order(p) if p.n > 30 and not (p.blocking or p.precedence) else None
        if path is not None:
            d = chain_exact(p, path)
            method = "exact (chain, vectorised)"
            cost, tree = d.cost, d.tree
            counts.update(subassemblies=d.subassemblies, hyperarcs=d.hyperarcs, trees=d.trees)
        elif not p.constrained and p.n <= 14 and len(p.conns) > 2 * p.n:
            d = dense_exact(p)
            method = "exact (vectorised)"
            cost, tree = d.cost, d.tree
            counts.update(subassemblies=d.subassemblies, hyperarcs=d.hyperarcs, trees=d.trees)
        else:
            if closed is not None and closed.get("hyperarcs", 0) > exact_limit:
                raise TooLarge(f"{closed['hyperarcs']:,} hyperarcs (closed form)")
            if closed is not None and "hyperarcs" not in closed and closed["subassemblies"] > exact_limit:
                raise TooLarge(f"{closed['subassemblies']:,} subassemblies (closed form)")
            g = build_and_or(p, exact_limit)
            method = "exact"
            if not g.solvable(p.full):
                expl = explain_infeasible(g)
                raise Infeasible(f"`{p.name}` cannot be assembled: subassembly {{{', '.join(expl['subassembly'])}}} "
                                 "cannot be split", expl)
            cost, tree = best_tree(g)
            counts.update(subassemblies=len(g.all_nodes), hyperarcs=g.hyperarc_count,
                          trees=g.trees(p.full))
    except TooLarge as exc:
        method = "anytime"
        t0 = time.perf_counter()
        cost, tree, lower, restarts = anytime_tree(p, anytime_seconds)
        cut = " (stopped by the time limit: a faster machine may find more)" if \
            time.perf_counter() - t0 >= anytime_seconds else ""
        notes.append(f"beyond the exact limit ({exc}): greedy search and {restarts - 1} randomised restarts"
                     f"{cut}; lower bound {lower:g}")
    seqs, source = [], "exact"
    if g is not None and (closed is None or closed["states"] <= state_limit):
        try:
            sg = build_states(g, state_limit)
            counts.update(states=len(sg.states), states_on_paths=len(sg.on_paths), directed_edges=sg.edge_count,
                          sequences=sg.sequences())
            seqs = best_sequences(sg, best)
        except TooLarge as exc:
            notes.append(f"state graph not enumerated ({exc})")
    if closed is not None:
        for k, v in closed.items():
            if k != "source":
                counts.setdefault(k, v)
        counts.setdefault("source", closed["source"])
    if not seqs:
        seq = tree.tasks()
        seqs, source = [(sequence_cost(p, seq), seq)], "an order of the best tree"
    sched = None
    if robots >= 1:
        if g is not None and counts.get("trees", 0) and counts["trees"] <= tree_limit:
            sched, _ = best_schedule(p, g, robots, tree_limit=tree_limit)
        else:
            sched = schedule_tree(p, tree, robots)
            notes.append("schedule of the best tree (the feasible trees are too many to try all)")
    return Plan(p, method, counts, g, sg, tree, cost, seqs, source, sched, lower, notes)


def chain_exact(p: Problem, order: list[int]) -> DenseResult:
    """Exact planning of a chain product (graph of connections a path) by interval dynamic programming,
    vectorised over intervals of one length. Every split cuts one connection; a split is feasible when
    that connection has a free direction (blocking pairs and precedence take the general planner)."""
    if p.blocking or p.precedence:
        raise TooLarge("the chain planner takes products without blocking pairs or precedence")
    n = len(order)
    pos = {v: i for i, v in enumerate(order)}
    edge = [None] * (n - 1)
    for k, c in enumerate(p.conns):
        i, j = sorted((pos[c.a], pos[c.b]))
        edge[i] = k
    cost = np.array([p.conns[k].cost for k in edge])
    dof = np.array([p.conns[k].dof for k in edge], dtype=float)
    feas = np.array([p.conns[k].free is None or len(p.conns[k].free) > 0 for k in edge])
    D = np.concatenate([[0.0], np.cumsum(dof)])  # D[j] - D[i]: DOF of edges i..j-1 (inside interval i..j)

    def pen(i, j):  # arrays of interval ends, inclusive; 0 for single parts
        return np.where(j > i, p.stability_weight * (D[j] - D[i]), 0.0)

    best = np.full((n, n), np.inf)
    arg = np.full((n, n), -1, dtype=np.int64)
    best[np.arange(n), np.arange(n)] = 0.0
    for L in range(2, n + 1):
        i = np.arange(n - L + 1)[:, None]
        j = i + L - 1
        k = i + np.arange(L - 1)[None, :]
        cand = (best[i, k] + pen(i, k) + best[k + 1, j] + pen(k + 1, j) + cost[k])
        cand = np.where(feas[k], cand, np.inf)
        a = np.argmin(cand, axis=1)
        rows = np.arange(n - L + 1)
        best[rows, rows + L - 1] = cand[rows, a]
        arg[rows, rows + L - 1] = rows + a
    if not np.isfinite(best[0, n - 1]):
        bad = [p.conns[edge[k]].name for k in range(n - 1) if not feas[k]]
        raise Infeasible(f"`{p.name}` cannot be assembled: connection(s) {', '.join(bad)} free no direction",
                         {"subassembly": p.names(p.full), "splits": [{"parts": [], "blocked_by": bad}]})

    def mask(i, j):
        m = 0
        for v in order[i:j + 1]:
            m |= 1 << v
        return m

    def rebuild(i, j):
        if i == j:
            return Tree(mask(i, i))
        k = int(arg[i, j])
        return Tree(mask(i, j), rebuild(i, k), rebuild(k + 1, j))

    import sys

    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 4 * n + 1000))
    try:
        tree = rebuild(0, n - 1)
    finally:
        sys.setrecursionlimit(old)
    if feas.all():
        trees = math.comb(2 * (n - 1), n - 1) // n
        subs = n * (n + 1) // 2
        arcs = (n - 1) * n * (n + 1) // 6
    else:
        T = [[0] * n for _ in range(n)]
        for v in range(n):
            T[v][v] = 1
        for L in range(2, n + 1):
            for i0 in range(n - L + 1):
                j0 = i0 + L - 1
                T[i0][j0] = sum(T[i0][kk] * T[kk + 1][j0] for kk in range(i0, j0) if feas[kk])
        trees = T[0][n - 1]
        reach = [(i0, j0) for i0 in range(n) for j0 in range(i0, n)
                 if (i0 == 0 or feas[i0 - 1]) and (j0 == n - 1 or feas[j0])]
        subs = len(reach)
        arcs = sum(int(feas[i0:j0].sum()) for i0, j0 in reach if j0 > i0)
    return DenseResult(p, subs, arcs, trees, float(best[0, n - 1]), tree)
