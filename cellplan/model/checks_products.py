"""Static checks of the products of a cell: parts, connections, blocking and precedence."""

from __future__ import annotations

import graphlib
from typing import TYPE_CHECKING

from ..errors import Severity
from . import schema as S

if TYPE_CHECKING:
    from .checks import Report

E, W, I = Severity.ERROR, Severity.WARNING, Severity.INFO


def check_products(cell: S.Cell, rep: "Report"):
    """CP103, CP122, CP123, CP105 (precedence cycles), CP102: the parts, connections and constraints of products."""
    for i, p in enumerate(cell.products):
        loc = ("products", i)
        names = list(p.part_names)
        seen = set()
        for k, n in enumerate(names):
            if n in seen:
                rep.add(E, "CP103", f"duplicate part `{n}` in product `{p.name}`", loc + ("parts", k))
            seen.add(n)
        conn_names = []
        pairs = set()
        for k, c in enumerate(p.connections):
            conn_names.append(p.connection_name(k))
            a, b = c.parts
            for j, part in enumerate(c.parts):
                if part not in names:
                    rep.unknown("part", part, names, loc + ("connections", k, "parts", j))
            if a == b:
                rep.add(E, "CP122", f"connection {p.connection_name(k)} joins `{a}` to itself",
                        loc + ("connections", k, "parts"))
            key = frozenset((a, b))
            if key in pairs and a != b:
                rep.add(W, "CP122", f"a second connection between `{a}` and `{b}`", loc + ("connections", k, "parts"),
                        "merge them into one connection")
            pairs.add(key)
        if len(set(conn_names)) != len(conn_names):
            dup = sorted({n for n in conn_names if conn_names.count(n) > 1})
            rep.add(E, "CP103", f"duplicate connection names: {', '.join(dup)}", loc + ("connections",))
        comps = _components(names, [c.parts for c in p.connections])
        if len(comps) > 1:
            rep.add(W, "CP123", f"product `{p.name}` falls apart: its connections join "
                    + " | ".join(", ".join(c) for c in comps), loc + ("connections",),
                    "add the missing connections, or split the product")
        for k, blk in enumerate(p.blocking):
            for j, part in enumerate(blk.parts):
                if part not in names:
                    rep.unknown("part", part, names, loc + ("blocking", k, "parts", j))
        for k, pr in enumerate(p.precedence):
            for side in ("before", "after"):
                ref = getattr(pr, side)
                if ref not in conn_names:
                    rep.unknown("connection", ref, conn_names, loc + ("precedence", k, side))
        if p.precedence:
            order: graphlib.TopologicalSorter[str] = graphlib.TopologicalSorter()
            for pr in p.precedence:
                order.add(pr.after, pr.before)
            try:
                order.prepare()
            except graphlib.CycleError as exc:
                cycle = exc.args[1]
                rep.add(E, "CP105", "precedence constraints form a cycle: " + " -> ".join(reversed(cycle)),
                        loc + ("precedence",))


def _components(nodes, edges) -> list[list[str]]:
    """Connected components of a small undirected graph (parts and connections)."""
    comp = {n: {n} for n in nodes}
    for a, b in edges:
        if a in comp and b in comp and comp[a] is not comp[b]:
            merged = comp[a] | comp[b]
            for n in merged:
                comp[n] = merged
    seen, out = set(), []
    for n in nodes:
        if id(comp[n]) not in seen:
            seen.add(id(comp[n]))
            out.append(sorted(comp[n], key=list(nodes).index))
    return out
