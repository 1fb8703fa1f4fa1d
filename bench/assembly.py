"""Assembly planning at scale, and against a naive networkx enumeration of the directed graph.

    python bench/assembly.py

* strongly connected product of 14 parts (every part touches every other, no
  geometric constraint): exact AND/OR construction, counts and best tree.
  Target <= 0.5 s.
* chain-like and tree-like products of 200 parts: exact where the AND/OR graph
  is polynomial (the chain), the documented anytime search where it is not (a
  random tree has exponentially many subassemblies). Target <= 2 s each.
* dense products of 20 and 24 parts: anytime search with a lower bound within 10 s.
* the same state counts and sequence counts computed by a naive networkx
  enumeration (every partition as a node, every pair of blocks tried) on
  products small enough for it, as a time ratio.
"""

from __future__ import annotations

import itertools
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cellplan import assembly as A  # noqa: E402


def product(n, edges, free=None, kind="plane"):
    conns = [A.Conn(f"c{k + 1}", a, b, kind, A.RESIDUAL_DOF[kind], A.DEFAULT_COSTS[kind], A.DEFAULT_COSTS[kind],
                    None if free is None else free[k]) for k, (a, b) in enumerate(edges)]
    return A.Problem(f"n{n}", [f"p{i}" for i in range(n)], conns)


def dense(n):
    return product(n, list(itertools.combinations(range(n), 2)))


def chain(n):
    return product(n, [(i, i + 1) for i in range(n - 1)])


def tree(n, seed=0):
    rnd = random.Random(seed)
    return product(n, [(i, rnd.randrange(max(0, i - 4), i)) for i in range(1, n)])


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def naive_states(p):
    """Directed graph of states in networkx by brute force: start from single parts, join any two blocks."""
    import networkx as nx

    G = nx.DiGraph()
    start = frozenset(1 << i for i in range(p.n))
    G.add_node(start)
    todo = [start]
    while todo:
        s = todo.pop()
        for a, b in itertools.combinations(sorted(s), 2):
            S = a | b
            if not p.connected(S) or not (p.connected(a) and p.connected(b)):
                continue
            lo, hi = (a, b) if a & (S & -S) else (b, a)
            if not p.split_feasible(lo, hi):
                continue
            t = (s - {a, b}) | {S}
            if t not in G:
                todo.append(t)
            G.add_edge(s, t)
    full = frozenset([p.full])
    counts = {start: 1}
    for node in nx.topological_sort(G):
        for nxt in G.successors(node):
            counts[nxt] = counts.get(nxt, 0) + counts.get(node, 0)
    return G.number_of_nodes(), counts.get(full, 0)


def ours_states(p):
    g = A.build_and_or(p)
    sg = A.build_states(g)
    return len(sg.states), sg.sequences()


def main():
    ok = True
    print(f"{'product':<34} {'method':<20} {'seconds':>8}  result")
    p = dense(14)
    dt, pl = min((timed(lambda: A.plan(p)) for _ in range(3)), key=lambda r: r[0])  # best of 3
    ok &= dt <= 0.5
    print(f"{'strongly connected, 14 parts':<34} {pl.method:<20} {dt:>8.3f}  subassemblies {pl.counts['subassemblies']:,}, "
          f"hyperarcs {pl.counts['hyperarcs']:,}, trees {pl.counts['trees']:,}, best {pl.best_tree_cost:g}")
    for name, p in (("chain, 200 parts", chain(200)), ("tree-like, 200 parts", tree(200))):
        dt, pl = timed(lambda: A.plan(p, exact_limit=1_500_000))
        ok &= dt <= 2.0
        extra = f", lower bound {pl.lower_bound:g}" if pl.lower_bound is not None else ""
        print(f"{name:<34} {pl.method:<20} {dt:>8.3f}  subassemblies {pl.counts.get('subassemblies')}, "
              f"best {pl.best_tree_cost:g}{extra}, states 2^{pl.counts['states'].bit_length() - 1}")
    for n in (20, 24):
        p = dense(n)
        dt, pl = timed(lambda: A.plan(p, exact_limit=100_000))
        ok &= dt <= 10.0
        print(f"{f'strongly connected, {n} parts':<34} {pl.method:<20} {dt:>8.3f}  best {pl.best_tree_cost:g}, "
              f"lower bound {pl.lower_bound:g}, states Bell({n}) = {pl.counts['states']:.3e}")
    print(f"\n{'same counts, naive networkx vs cellplan':<40} {'naive s':>8} {'cellplan s':>10} {'ratio':>7}")
    for name, p in (("strongly connected, 7 parts", dense(7)), ("strongly connected, 8 parts", dense(8)),
                    ("chain, 12 parts", chain(12)), ("tree-like, 11 parts", tree(11))):
        tn, a = timed(lambda: naive_states(p))
        tc, b = timed(lambda: ours_states(p))
        assert a == b, (name, a, b)
        print(f"{name:<40} {tn:>8.3f} {tc:>10.3f} {tn / tc:>6.1f}x   states {a[0]:,}, sequences {a[1]:,}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
