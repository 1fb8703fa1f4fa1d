"""Gravity in assembly planning (#26): a state whose parts are not held against gravity is not "best".

Hand-worked case: a base A, a plate L resting on it and a pin P through the plate's hole (it slides out either way)
standing in a blind hole of the base. Every sequence makes the same three connections; the stability penalty
([A2], 0.5 per residual DOF) of the one intermediate state decides: {P, L} (cylindrical, 2 DOF) 1.0, {A, P} and
{A, L} (plane, 3 DOF) 1.5. Without gravity the best sequence joins pin and plate first; under gravity -z that pair
cannot hold the pin (nor the plate on the pin), so the best joins a part to the base first."""

from __future__ import annotations

from cellplan import assembly as A
from cellplan.model import parse_cell

PRODUCT = """products:
  - name: pinned
    parts: [base, plate, pin]
    connections:
      - {name: c1, parts: [plate, base], kind: plane, free: ["+z"]}
      - {name: c2, parts: [pin, plate], kind: cylindrical, free: ["+z", "-z"]}
      - {name: c3, parts: [pin, base], kind: plane, free: ["+z"]}
"""


def plan(text):
    res = parse_cell(text)
    assert not res.errors, res.errors
    prod = res.cell.products[0]
    return A.plan(A.problem_from_product(prod, res.cell), robots=1, best=3)


def first_pair(pl):
    a, b = pl.sequences[0][1][0]
    return set(pl.problem.names(a | b))


def test_gravity_keeps_the_best_sequence_buildable():
    free = plan(PRODUCT)
    assert first_pair(free) == {"pin", "plate"} and free.sequences[0][0] < free.sequences[1][0]
    heavy = plan(PRODUCT.replace("    parts: [base, plate, pin]", "    gravity: -z\n    parts: [base, plate, pin]"))
    p = heavy.problem
    bits = {n: 1 << i for i, n in enumerate(p.parts)}
    assert not p.stable(bits["pin"] | bits["plate"])
    assert p.stable(bits["pin"] | bits["base"]) and p.stable(bits["plate"] | bits["base"])
    assert p.stable(bits["pin"] | bits["plate"] | bits["base"])
    assert "base" in first_pair(heavy)
    assert not any("stable" in n for n in heavy.notes)  # a stable sequence exists: nothing to say


def test_no_stable_sequence_is_said():
    # a fastened base is gone: pin and plate alone can only be built through an unstable state
    text = """products:
  - name: loose
    gravity: -z
    parts: [plate, pin]
    connections:
      - {name: c2, parts: [pin, plate], kind: cylindrical, free: ["+z", "-z"]}
"""
    pl = plan(text)
    assert any("no sequence keeps every state stable" in n and ("pin" in n or "plate" in n) for n in pl.notes), pl.notes


def test_a_screw_holds_whatever_the_direction():
    text = PRODUCT.replace("    parts: [base, plate, pin]", "    gravity: -z\n    parts: [base, plate, pin]").replace(
        "kind: cylindrical", "kind: screw")
    p = plan(text).problem
    bits = {n: 1 << i for i, n in enumerate(p.parts)}
    assert p.stable(bits["pin"] | bits["plate"])
