"""Where the certified check's bodies are and how far apart (collision.cycle's items, method.md §11): robots'
link frames at a time, their pieces placed when a distance first needs them, and the distance of two bodies (a
sphere bound when far, else exact with fcl; a robot body and a fixed one with its [C9] certificate)."""

from __future__ import annotations

import math

import numpy as np

from .bodies import nearest_pieces
from .bounds import local_box, turned_box
from .directed import gap_certificate, joint_axes, nearest_of

FAR = 0.2  # m: pairs whose bounding spheres are this far apart use the sphere distance (a lower bound)


def place_all(items, rbs, tracks, t, held_now, memo=None):
    """The link frames of every robot of ``tracks`` at ``t`` (into ``held_now``; kept in ``memo`` by (robot, t));
    each moving body's pieces are placed there when a distance first needs them (:func:`place_pieces`): most pairs are
    decided by their spheres."""
    memo = {} if memo is None else memo
    frames = {n: link_frames(rbs[n], tr, t, memo) for n, tr in tracks.items()}
    held_now.clear()
    held_now.update(frames)
    for it in items:
        if it.robot in frames:
            it.pending = frames[it.robot][it.body.link]


def link_frames(rb, tr, t: float, memo: dict) -> np.ndarray:
    """A robot's world link frames (n + 1, 4, 4) at ``t`` (``rb``: its collision.bodies.RobotBodies, ``tr``: its
    sim.track.Track), kept in ``memo`` by (robot, t)."""
    got = memo.get((tr.robot, t))
    if got is None:
        got = memo[(tr.robot, t)] = rb.frames(tr.q(t))[0]
    return got


def place_pieces(it) -> None:
    """Put a body's pieces at the frame :func:`place_all` gave it (once per placement)."""
    H = it.pending
    if H is not None:
        for p in it.body.pieces:
            p.place(H)
        it.pending = None


def pair_distance(A, B, rbs, frames, far=FAR, cert=None):
    """Distance of two bodies at the current placement: exact (fcl) when their spheres are within ``far`` (and to
    a safety device, always), else the spheres' distance, a lower bound. ``cert`` (a robot body and a fixed one):
    a list whose first item gets the exact distance's [C9] certificate (collision.directed; None: none)."""
    if B.body.kind == "device":
        return exact_distance(A, B)
    ca = frames[A.robot][A.body.link][:3, 3]
    if B.placed is not None:  # the parts lying there now: each by its box first
        st, B = B.placed, B.placed.view(A)
        key = (A.body.name, B.members, far, cert is not None) if A.body.link == 0 else None  # a robot's base: it
        if key is not None and key in st.still:  # never moves ([C1]: no joint moves it), so the parts decide
            got, c = st.still[key]
            if cert is not None:
                cert[0] = c
            return got
        low = B.lows(ca, A.body.radius) if B.members else np.array([math.inf])
        G = None
        box = body_box(A.body, frames[A.robot][A.body.link]) if B.members else None
        if box is not None:  # and by the body's box along the world axes (its link-local box turned there)
            G = B.gaps(*box)
            low = np.maximum(low, np.sqrt(np.einsum("ij,ij->i", G, G)))
        if float(low.min()) > far:
            got = (float(low.min()), None, None)
            if cert is not None and G is not None:  # [C9] from the boxes: the motion along the way across each gap
                cert[0] = gap_certificate(G, low, *joint_axes(frames[A.robot], rbs[A.robot]))
        else:
            place_pieces(A)
            low = np.maximum(low, B.box_lows(A.body.pieces))
            got = directed_distance(A, B, rbs, frames, cert, low) if cert is not None else \
                nearest_pieces(A.body.pieces, B.body.pieces, low)[0]
        if key is not None:
            st.still[key] = (got, cert[0] if cert is not None else None)
        return got
    ra = A.body.radius
    if B.robot is not None:
        z = ca - frames[B.robot][B.body.link][:3, 3]
        lb = math.sqrt(float(z @ z)) - ra - B.body.radius
    else:
        if B.spheres is None:  # the fixed pieces' sphere centres (N, 3) and radii (N,), once
            B.spheres = (np.array(B.centre, float).reshape(-1, 3), np.array([p.gr for p in B.body.pieces]))
        c, r = B.spheres
        if len(r) == 1:
            z = c[0] - ca
            lb = math.sqrt(float(z @ z)) - float(r[0]) - ra
        else:
            z = c - ca
            lb = float(np.min(np.sqrt(np.einsum("ij,ij->i", z, z)) - r)) - ra
    if lb > far:
        return lb, None, None
    if cert is not None:
        place_pieces(A)
        return directed_distance(A, B, rbs, frames, cert)
    return exact_distance(A, B)


def body_box(body, H) -> tuple | None:
    """The centre (3,) and half extents (3,) of a box along the world axes holding robot body ``body``'s pieces at its
    link frame ``H`` (4, 4): its box in the link frame (collision.bounds.local_box), turned and moved there; None
    without pieces."""
    got = local_box(body)
    if got is None:
        return None
    c, h = got
    return turned_box(c, h, H)


def directed_distance(A, B, rbs, frames, cert, low=None):
    """:func:`exact_distance` of robot body ``A`` (placed) and fixed body ``B`` with its [C9] certificate into ``cert[0]``."""
    got, cert[0] = nearest_of(A, B, frames, rbs[A.robot], low)
    return got[0]


def exact_distance(A, B):
    """fcl distance of two bodies (min over their pieces, collision.bodies.nearest_pieces) and the closest points;
    when they overlap, 0 and a contact point."""
    place_pieces(A)
    place_pieces(B)
    return nearest_pieces(A.body.pieces, B.body.pieces)[0]
