"""Derive enclosing collision capsules for the UR templates from Universal Robots' own collision meshes (#23).

Source: Universal_Robots_ROS2_Description (BSD-3-Clause, see templates/robots/LICENSE-UR; the copy in
../shared/data/robots/ur_description_ros2): meshes/<model>/collision/*.stl placed as urdf/ur_macro.xacro places
them (collision origins, shoulder and elbow offsets from config/<model>/physical_parameters.yaml, the wrists'
visual offsets from config/<model>/visual_parameters.yaml), the joints from config/<model>/default_kinematics.yaml.

How: each mesh is taken into cellplan's link frame P_k (the URDF link frame, found by forward kinematics by hand
from default_kinematics.yaml, and the constant transform inv(P_k(q)) · Rz(π) · U_k(q), checked constant over random
configurations); it is cut into convex pieces that provably contain its solid (cellplan.safety.convex, [C3]);
each piece gets the smallest capsule about its principal axis that holds all its hull's vertices (a capsule is
convex, so it holds the piece, so the union holds the mesh); the radius gets 0.5 mm and is rounded up, and the
capsule is re-fitted to the rounded axis before it is written. The templates' `links:` get the shapes between
the lines `# derived collision geometry: begin` and `# ... end` (masses and centres of mass kept).

    python tools/derive_ur_geometry.py            # rewrite templates/robots/ur*.yaml
    python tools/derive_ur_geometry.py --check    # only print the margins
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
UR = ROOT.parent / "shared" / "data" / "robots" / "ur_description_ros2"
MODELS = ("ur5", "ur5e", "ur10", "ur10e")
NAMES = ("shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3")
FILES = ("base", "shoulder", "upperarm", "forearm", "wrist1", "wrist2", "wrist3")
MARGIN = 0.0005  # m added to every radius (then rounded up to 0.1 mm)
BEGIN, END = "# derived collision geometry: begin", "# derived collision geometry: end"


def T(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    from cellplan import transforms as tf

    return tf.pose_to_matrix(np.asarray(xyz, float), np.asarray(rpy, float))


def urdf_link_frames(model: str, q) -> list[np.ndarray]:
    """U_0..U_6: base_link_inertia and the six URDF link frames in base_link, by hand from default_kinematics."""
    kin = yaml.safe_load((UR / "config" / model / "default_kinematics.yaml").read_text())["kinematics"]
    P = T(rpy=(0, 0, np.pi))  # base_link -> base_link_inertia
    out = [P]
    for n, qi in zip(NAMES, q):
        k = kin[n]
        P = P @ T((k["x"], k["y"], k["z"]), (k["roll"], k["pitch"], k["yaw"])) @ T(rpy=(0, 0, qi))
        out.append(P)
    return out


def collision_origins(model: str) -> list[np.ndarray]:
    """Each mesh's <collision><origin> in its URDF link (ur_macro.xacro)."""
    off = yaml.safe_load((UR / "config" / model / "physical_parameters.yaml").read_text())["offsets"]
    vis = yaml.safe_load((UR / "config" / model / "visual_parameters.yaml").read_text())["mesh_files"]
    h = np.pi / 2
    return [T(rpy=(0, 0, np.pi)), T(rpy=(0, 0, np.pi)), T((0, 0, off["shoulder_offset"]), (h, 0, -h)),
            T((0, 0, off["elbow_offset"]), (h, 0, -h)), T((0, 0, vis["wrist_1"]["visual_offset"]), (h, 0, 0)),
            T((0, 0, vis["wrist_2"]["visual_offset"])), T((0, 0, vis["wrist_3"]["visual_offset"]), (h, 0, 0))]


def link_meshes(model: str):
    """Per link k = 0..6: the collision mesh (trimesh) with its vertices in cellplan's link frame P_k (m)."""
    import trimesh

    from cellplan.kinematics.links import link_frames

    chain = template_chain(model)
    B = T(rpy=(0, 0, np.pi))
    q = np.zeros(6)
    P = link_frames(chain, q)[0]
    U = urdf_link_frames(model, q)
    O = collision_origins(model)
    out = []
    for k in range(7):
        m = trimesh.load(UR / "meshes" / model / "collision" / f"{FILES[k]}.stl")
        X = np.linalg.inv(P[k]) @ B @ U[k] @ O[k]
        m.apply_transform(X)
        out.append(m)
    return out


def template_chain(model: str):
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.model import parse_cell

    cell = parse_cell(f"robots:\n  - name: r\n    model: {model}\n").cell
    return robot_kinematics(cell.robots[0], cell).chain


def frames_are_constant(model: str, n: int = 25) -> float:
    """The largest change of inv(P_k(q)) · Rz(π) · U_k(q) over random q: 0 when cellplan's link frames and UR's
    URDF links are rigidly attached (same joint values)."""
    from cellplan.kinematics.links import link_frames

    chain = template_chain(model)
    B = T(rpy=(0, 0, np.pi))
    rng = np.random.default_rng(0)
    ref, worst = None, 0.0
    for _ in range(n):
        q = rng.uniform(-np.pi, np.pi, 6)
        P = link_frames(chain, q)[0]
        X = [np.linalg.inv(P[k]) @ B @ U for k, U in enumerate(urdf_link_frames(model, q))]
        ref = ref or X
        worst = max(worst, max(float(np.abs(a - b).max()) for a, b in zip(X, ref)))
    return worst


def fit_capsule(v: np.ndarray, u: np.ndarray):
    """The smallest capsule with axis direction ``u`` holding points ``v`` (N, 3): (a, b, radius)."""
    c = v.mean(axis=0)
    t = (v - c) @ u
    radial = np.linalg.norm((v - c) - np.outer(t, u), axis=1)
    # the axis through the radial centre: the middle of the points' extent across u
    w = v - np.outer(t, u)
    e1 = np.cross(u, [1.0, 0, 0] if abs(u[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)
    c = c + e1 * 0.5 * ((w @ e1).max() + (w @ e1).min() - 2 * c @ e1) + e2 * 0.5 * (
        (w @ e2).max() + (w @ e2).min() - 2 * c @ e2)
    t = (v - c) @ u
    radial = np.linalg.norm((v - c) - np.outer(t, u), axis=1)
    R = float(radial.max())
    s = np.sqrt(np.maximum(R * R - radial * radial, 0.0))
    t0, t1 = float(np.min(t + s)), float(np.max(t - s))
    if t1 < t0:
        t0 = t1 = 0.5 * (t0 + t1)
    return c + t0 * u, c + t1 * u, R


def refit(v: np.ndarray, centre, rpy_deg, length: float) -> float:
    """The radius a capsule (centre, rpy in degrees, length) needs to hold ``v``."""
    from cellplan import transforms as tf

    R = tf.rpy_to_matrix(np.radians(rpy_deg))
    p = (v - centre) @ R  # in the capsule's frame
    z = np.clip(p[:, 2], -length / 2, length / 2)
    return float(np.max(np.linalg.norm(p - np.stack([0 * z, 0 * z, z], axis=1), axis=1)))


PER_CAPSULE = 0.05  # a capsule more must save this fraction of the volume (each one costs the check time)


def capsules_of(mesh):
    """Capsules (centre mm, rpy deg, radius mm, length mm, hull vertices) whose union holds the mesh's solid: the
    slab decomposition of [C3] (1 to 6 parallel slabs across the longest axis; each slab's hull holds the solid
    within it) whose capsules have the least volume, one capsule per slab hull."""
    import trimesh

    from cellplan.safety import convex

    T_, extents = trimesh.bounds.oriented_bounds(mesh)
    u = np.linalg.inv(T_)[:3, int(np.argmax(extents))]
    u = u * (1.0 if u[np.argmax(np.abs(u))] > 0 else -1.0)
    best = None
    for n in range(1, 7):
        hulls = [mesh.convex_hull] if n == 1 else convex._slabs(mesh, u, n)
        if not hulls:
            continue
        caps = _capsules([np.asarray(h.vertices, float) for h in hulls])
        vol = sum(np.pi * R * R * L + 4 / 3 * np.pi * R ** 3 for _, _, R, L, _ in caps) * (1 + PER_CAPSULE * (n - 1))
        if best is None or vol < best[0]:
            best = (vol, caps)
    return best[1]


def _capsules(pieces):
    out = []
    for hv in pieces:
        best = None
        for u in _axes(hv):
            a, b, R = fit_capsule(hv, u)
            vol = np.pi * R * R * np.linalg.norm(b - a) + 4 / 3 * np.pi * R ** 3
            if best is None or vol < best[0]:
                best = (vol, a, b, R, u)
        _, a, b, R, u = best
        L = float(np.linalg.norm(b - a))
        uu = u if L > 0 else np.array([0, 0, 1.0])
        rpy = np.round(np.degrees([-np.arcsin(np.clip(uu[1], -1, 1)), np.arctan2(uu[0], uu[2]), 0.0]), 3)
        centre = np.round((a + b) / 2 * 1e3, 2) / 1e3
        L = np.ceil(L * 1e4) / 1e4  # 0.1 mm up
        R = refit(hv, centre, rpy, L) + MARGIN
        R = np.ceil(R * 1e4) / 1e4
        out.append((centre * 1e3, rpy, R * 1e3, L * 1e3, hv))
    return out


def _axes(v):
    c = v - v.mean(axis=0)
    w, vec = np.linalg.eigh(c.T @ c)
    return [vec[:, 2], np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])]


def yaml_lines(model: str, keep: dict) -> tuple[list[str], list[str]]:
    """The template's `links:` block and a line per link on the margin over the mesh."""
    lines = [BEGIN, "  # Link masses and centres of mass: UR's physical_parameters.yaml (its cogs are in the URDF link",
             "  # frames; here in cellplan's P_k). UR publishes no inertia tensors: each link is taken as a solid",
             "  # 50 mm sphere about its centre of mass (docs/iso9283.md). The base mass does not enter the dynamics.",
             "  # Collision capsules enclosing Universal Robots' collision meshes (Universal_Robots_ROS2_Description,",
             "  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), in cellplan's",
             "  # link frames; derived and checked by tools/derive_ur_geometry.py and tests/test_ur_geometry.py.",
             "  links:"]
    report = []
    for k, mesh in enumerate(link_meshes(model)):
        caps = capsules_of(mesh)
        shapes = ", ".join(f"{{kind: capsule, radius: {R:.1f}, length: {L:.1f}, pose: {{xyz: "
                           f"[{_n(c[0], 2)}, {_n(c[1], 2)}, {_n(c[2], 2)}], rpy: [{_n(r[0], 3)}, {_n(r[1], 3)}, "
                           f"{_n(r[2], 3)}]}}}}" for c, r, R, L, _ in caps)
        extra = keep.get(k, "")
        lines.append(f"    - {{link: {k}{extra}, shapes: [{shapes}]}}")
        vol = sum(np.pi * (R * 1e-3) ** 2 * L * 1e-3 + 4 / 3 * np.pi * (R * 1e-3) ** 3 for _, _, R, L, _ in caps)
        report.append(f"{model} link {k} ({FILES[k]}): {len(caps)} capsule(s), mesh volume "
                      f"{mesh.volume * 1e6:.0f} cm³, capsules {vol * 1e6:.0f} cm³ (at most; they overlap)")
    lines.append(END)
    return lines, report


def _n(x: float, digits: int) -> str:
    """A number as written in the template: no "-0", no trailing zeros."""
    v = round(float(x), digits) + 0.0
    return f"{v:.{digits}f}".rstrip("0").rstrip(".") if v != 0 else "0"


def link_masses(model: str) -> dict:
    """link k -> ", mass: ... kg, com: [x, y, z]" (mm, frame P_k) from UR's physical_parameters.yaml: the masses as
    given, each centre of mass (given in its URDF link frame, ur_macro.xacro's <inertial><origin>) taken into P_k
    by the same constant transform as the meshes."""
    from cellplan.kinematics.links import link_frames

    ip = yaml.safe_load((UR / "config" / model / "physical_parameters.yaml").read_text())["inertia_parameters"]
    q = np.zeros(6)
    P = link_frames(template_chain(model), q)[0]
    U = urdf_link_frames(model, q)
    B = T(rpy=(0, 0, np.pi))
    out = {}
    for k, name in enumerate(NAMES, 1):
        c = ip["center_of_mass"][f"{name}_cog"]
        p = (np.linalg.inv(P[k]) @ B @ U[k] @ np.array([c["x"], c["y"], c["z"], 1.0]))[:3] * 1e3
        out[k] = f", mass: {ip[name + '_mass']:g} kg, com: [{_n(p[0], 2)}, {_n(p[1], 2)}, {_n(p[2], 2)}]"
    return out


def rewrite(model: str, check: bool) -> list[str]:
    path = ROOT / "templates" / "robots" / f"{model}.yaml"
    text = path.read_text()
    lines, report = yaml_lines(model, link_masses(model))
    if check:
        return report
    old = text.splitlines()
    if BEGIN in text:
        a, b = old.index(BEGIN), old.index(END)
        new = old[:a] + lines + old[b + 1:]
    else:
        start = next((i for i, l in enumerate(old) if l.startswith("  links:")), None)
        if start is not None:  # the masses' block: replaced by the merged one
            end = start + 1
            while end < len(old) and old[end].startswith("    - {link:"):
                end += 1
            new = old[:start] + lines + old[end:]
        else:
            new = old + lines
    path.write_text("\n".join(new) + "\n")
    return report


def main():
    check = "--check" in sys.argv
    for model in MODELS:
        dev = frames_are_constant(model)
        assert dev < 1e-8, f"{model}: cellplan's link frames and UR's URDF links are not rigidly attached ({dev})"
        for line in rewrite(model, check):
            print(line)


if __name__ == "__main__":
    main()
