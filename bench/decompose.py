"""Concave meshes kept (#41): convex pieces that contain a closed mesh and keep its openings (safety/concave.py).
Seconds (wall) to decompose and prove the enclosure (every vertex of the mesh inside a piece) of a machine
enclosure with a door opening (walls 50 mm, door 700 x 800 mm) and of a machine model of 100,000+ triangles
(a sphere with a boss and a bore through both), with the piece count and how far the opening's centre lies
from every piece.

    python bench/decompose.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def enclosure():
    import trimesh

    outer = trimesh.creation.box((1600, 1400, 2200))
    outer.apply_translation((0, 0, 1100))
    inner = trimesh.creation.box((1500, 1300, 2100))
    inner.apply_translation((0, 0, 1100))
    door = trimesh.creation.box((400, 700, 800))
    door.apply_translation((-800, 0, 1300))  # front wall x = -800..-750: y -350..350, z 900..1700
    return outer.difference(inner).difference(door), np.array([-775.0, 0, 1300])


def machine():
    import trimesh

    body = trimesh.creation.icosphere(subdivisions=6, radius=500)
    boss = trimesh.creation.cylinder(radius=300, height=1400, sections=4096)
    bore = trimesh.creation.cylinder(radius=200, height=1600, sections=4096)
    return body.union(boss).difference(bore), np.array([0.0, 0, 0])


def main() -> None:
    from cellplan.safety.concave import decompose, outside

    for name, (mesh, opening) in (("enclosure", enclosure()), ("machine", machine())):
        t = time.perf_counter()
        d = decompose(mesh.vertices, mesh.faces)
        dt = time.perf_counter() - t
        gap = float(outside(d.pieces, opening[None]).min())
        print(f"{name}: {len(mesh.faces)} triangles, {len(d.pieces)} pieces in {dt:.2f} s (grown {d.grown} "
              f"vertices, hulls {d.excess * 100:.2f} % over the solid), the opening's centre {gap:.1f} mm outside")


if __name__ == "__main__":
    main()
