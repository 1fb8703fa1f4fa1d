"""Write the generic structure templates' collision geometry as the model's definition (#23): capsules of the
stated radius along each link (along the joint axis, then across to the next joint: the same capsules the check
would otherwise put on the kinematic skeleton as an approximation). For a generic structure there is no real arm
to enclose: the template *is* the robot, and its link radius is part of its definition.

    python tools/generic_geometry.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
GENERIC = {"anthropomorphic": 60, "cartesian": 60, "cylindrical": 60, "polar": 60, "scara": 60}  # link radius, mm
BEGIN, END = "# generic collision geometry: begin", "# generic collision geometry: end"


def _n(x: float, digits: int = 2) -> str:
    v = round(float(x), digits) + 0.0
    return f"{v:.{digits}f}".rstrip("0").rstrip(".") if v != 0 else "0"


def capsule(a, b, r):
    L = float(np.linalg.norm(b - a))
    if L < 1e-6:
        return None
    u = (b - a) / L
    rpy = np.degrees([-np.arcsin(np.clip(u[1], -1, 1)), np.arctan2(u[0], u[2]), 0.0])
    c = (a + b) / 2 * 1e3
    return (f"{{kind: capsule, radius: {r}, length: {_n(L * 1e3, 1)}, pose: {{xyz: [{_n(c[0])}, {_n(c[1])}, "
            f"{_n(c[2])}], rpy: [{_n(rpy[0], 3)}, {_n(rpy[1], 3)}, 0]}}}}")


def block(model: str, r: int) -> list[str]:
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.model import parse_cell

    text = (ROOT / "templates" / "robots" / f"{model}.yaml").read_text()
    if BEGIN in text:  # the geometry of the template without it (the chain does not depend on it)
        lines = text.splitlines()
        text = "\n".join(lines[:lines.index(BEGIN)] + lines[lines.index(END) + 1:])
    tmp = ROOT / "templates" / "robots" / f".{model}.tmp.yaml"
    tmp.write_text(text)
    try:
        cell = parse_cell(f"robots:\n  - name: r\n    model: {tmp}\n").cell
    finally:
        tmp.unlink()
    ch = robot_kinematics(cell.robots[0], cell).chain
    out = [BEGIN, f"  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),",
           f"  # {r} mm capsules along each link (tools/generic_geometry.py).", "  links:"]
    for k in range(len(ch.types) + 1):
        nxt = ch.fixed[k][:3, 3]
        mid = np.array([0.0, 0.0, nxt[2]])
        caps = [c for c in (capsule(np.zeros(3), mid, r), capsule(mid, nxt, r)) if c]
        if caps:
            out.append(f"    - {{link: {k}, shapes: [{', '.join(caps)}]}}")
    return out + [END]


def main():
    for model, r in GENERIC.items():
        path = ROOT / "templates" / "robots" / f"{model}.yaml"
        lines = path.read_text().splitlines()
        new = block(model, r)
        if BEGIN in lines:
            lines = lines[:lines.index(BEGIN)] + new + lines[lines.index(END) + 1:]
        else:
            assert not any(l.startswith("  links:") for l in lines), f"{model}: has `links:` already"
            lines += new
        path.write_text("\n".join(lines) + "\n")
        print(f"{model}: {len(new) - 5} links with {r} mm capsules")


if __name__ == "__main__":
    main()
