"""The UR templates' collision geometry encloses Universal Robots' own collision meshes (#23).

Independent reference: the meshes of ../shared/data/robots/ur_description_ros2 placed by forward kinematics written
here by hand from UR's default_kinematics.yaml and ur_macro.xacro's collision origins (not by cellplan's chains),
at random configurations; every vertex, and points sampled inside each solid, must lie inside the convex pieces
the template's geometry gives that link (UR's meshes, shipped unchanged and covered by [C3] pieces), placed where
cellplan's collision check places them (collision.bodies); inside a piece is decided by scipy's hull."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from .conftest import SHARED

UR = SHARED / "data" / "robots" / "ur_description_ros2"
FILES = ("base", "shoulder", "upperarm", "forearm", "wrist1", "wrist2", "wrist3")
JOINTS = ("shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3")

pytestmark = pytest.mark.skipif(not UR.is_dir(), reason="../shared/data/robots/ur_description_ros2 is not beside")


def pose(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    """URDF origin: Rz(yaw) Ry(pitch) Rx(roll), then the translation."""
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    H = np.eye(4)
    H[:3, :3] = Rz @ Ry @ Rx
    H[:3, 3] = xyz
    return H


def mesh_frames(model: str, q) -> list:
    """World pose of each collision mesh (base, shoulder, ..., wrist 3) at joints q, the robot's base frame being
    UR's `base` (= base_link turned by π about z, as the controller reports poses)."""
    kin = yaml.safe_load((UR / "config" / model / "default_kinematics.yaml").read_text())["kinematics"]
    off = yaml.safe_load((UR / "config" / model / "physical_parameters.yaml").read_text())["offsets"]
    vis = yaml.safe_load((UR / "config" / model / "visual_parameters.yaml").read_text())["mesh_files"]
    h = math.pi / 2
    origins = [pose(rpy=(0, 0, math.pi)), pose(rpy=(0, 0, math.pi)), pose((0, 0, off["shoulder_offset"]), (h, 0, -h)),
               pose((0, 0, off["elbow_offset"]), (h, 0, -h)), pose((0, 0, vis["wrist_1"]["visual_offset"]), (h, 0, 0)),
               pose((0, 0, vis["wrist_2"]["visual_offset"])), pose((0, 0, vis["wrist_3"]["visual_offset"]), (h, 0, 0))]
    H = pose(rpy=(0, 0, math.pi)) @ pose(rpy=(0, 0, math.pi))  # base -> base_link -> base_link_inertia
    out = [H @ origins[0]]
    for k, name in enumerate(JOINTS):
        j = kin[name]
        H = H @ pose((j["x"], j["y"], j["z"]), (j["roll"], j["pitch"], j["yaw"])) @ pose(rpy=(0, 0, q[k]))
        out.append(H @ origins[k + 1])
    return out


def inside_pieces(points, pieces, H) -> np.ndarray:
    """(N,) points (world, m) within any of the convex ``pieces`` of a body whose frame is at ``H`` (4, 4)."""
    from scipy.spatial import ConvexHull

    ok = np.zeros(len(points), bool)
    for p in pieces:
        assert p.hull is not None, "a UR template's link piece is a convex piece of UR's mesh"
        M = H @ p.local
        local = (points - M[:3, 3]) @ M[:3, :3]  # into the piece's frame
        eq = ConvexHull(p.hull).equations  # n·x + d <= 0 inside
        ok |= np.all(local @ eq[:, :3].T + eq[:, 3] <= 1e-9, axis=1)
    return ok


@pytest.mark.parametrize("model", ["ur5", "ur5e", "ur10", "ur10e"])
def test_template_geometry_holds_the_makers_meshes(model):
    import trimesh

    from cellplan.model import parse_cell
    from cellplan.collision.bodies import robot_bodies

    cell = parse_cell(f"robots:\n  - name: r\n    model: {model}\n").cell
    rb = robot_bodies(cell, cell.robots[0])
    assert not any(b.skeleton for b in rb.bodies)  # no skeleton capsules left on a UR template
    by_link: dict = {}
    for b in rb.bodies:
        by_link.setdefault(b.link, []).extend(b.pieces)
    assert sorted(by_link) == list(range(7))
    from .conftest import ROOT

    for f in FILES:  # the shipped meshes are UR's, unchanged (BSD-3: the licence beside them)
        shipped = ROOT / "templates" / "robots" / "meshes" / model / f"{f}.stl"
        assert shipped.read_bytes() == (UR / "meshes" / model / "collision" / f"{f}.stl").read_bytes()
    assert (ROOT / "templates" / "robots" / "LICENSE-UR").is_file()
    meshes = [trimesh.load(UR / "meshes" / model / "collision" / f"{f}.stl") for f in FILES]
    rng = np.random.default_rng(7)
    solid = []
    for m in meshes:  # points inside each solid (rejection sampling in its bounding box)
        lo, hi = m.bounds
        pts = rng.uniform(lo, hi, (4000, 3))
        solid.append(pts[m.contains(pts)][:400])
    for _ in range(6):
        q = rng.uniform(-math.pi, math.pi, 6)
        frames = rb.frames(q)[0]
        for k, (m, H) in enumerate(zip(meshes, mesh_frames(model, q))):
            pts = np.vstack([m.vertices, solid[k]]) @ H[:3, :3].T + H[:3, 3]
            held = inside_pieces(pts, by_link[k], frames[k])
            assert held.all(), f"{model} link {k}: {int((~held).sum())} of {len(pts)} points outside at q={q}"


def test_a_box_touching_the_real_upper_arm_is_a_contact(tmp_path):
    """The #23 case: a box just clear of the DH skeleton but touching the UR5e's real upper arm (the shoulder
    offset puts the tube 138 mm beside the DH line) is a contact, where the skeleton capsules said 135 mm clear."""
    from cellplan.model import parse_cell
    from cellplan.run import RunOptions, run_cell

    q = [0, -90, 0, -90, 0, 0]  # the upper arm straight up, the tube beside the DH line along -y of joint 2's axis
    frames = mesh_frames("ur5e", np.radians(q))
    import trimesh

    v = trimesh.load(UR / "meshes" / "ur5e" / "collision" / "upperarm.stl").vertices
    w = v @ frames[2][:3, :3].T + frames[2][:3, 3]
    top = w[np.argmax(w[:, 2])]  # the real arm's highest point: a box 2 mm into it from above
    text = f"""robots:
  - name: arm
    model: ur5e
    home: {q}
    program:
      - move: {{joints: {q}}}
      - dwell: 0.1 s
obstacles:
  - {{name: box, kind: box, size: [60, 60, 60], pose: {{xyz: [{top[0] * 1e3:.1f}, {top[1] * 1e3:.1f},
      {(top[2] + 0.03 - 0.002) * 1e3:.1f}]}}}}
cycle: {{units: 2}}
"""
    cell = parse_cell(text).cell
    col = run_cell(cell, RunOptions()).safety.collision
    assert any(c.b == "box" for c in col.collisions), col.clearance[:3]


def joint_axes(model: str, q) -> list:
    """(origin, axis) of each joint in the base frame, by hand from default_kinematics.yaml."""
    kin = yaml.safe_load((UR / "config" / model / "default_kinematics.yaml").read_text())["kinematics"]
    H = pose(rpy=(0, 0, math.pi)) @ pose(rpy=(0, 0, math.pi))
    out, frames = [], []
    for k, name in enumerate(JOINTS):
        j = kin[name]
        H = H @ pose((j["x"], j["y"], j["z"]), (j["roll"], j["pitch"], j["yaw"]))
        out.append((H[:3, 3].copy(), H[:3, 2].copy()))
        H = H @ pose(rpy=(0, 0, q[k]))
        frames.append(H.copy())
    return out, frames


@pytest.mark.parametrize("model", ["ur5", "ur5e", "ur10", "ur10e"])
def test_template_masses_give_urs_gravity_torques(model):
    """The templates' link masses and centres of mass (UR's physical_parameters.yaml) in the dynamic model
    (pinocchio, built from the template) give the gravity torques worked here by hand from UR's own numbers:
    G_j = -Σ_k m_k g · (z_j × (c_k - o_j)), c_k UR's cog placed by the hand FK."""
    from cellplan.kinematics.dynamics import LinkInertia, chain_dynamics
    from cellplan.kinematics.robot import robot_kinematics
    from cellplan.model import parse_cell

    cell = parse_cell(f"robots:\n  - name: r\n    model: {model}\n").cell
    robot = cell.robots[0]
    links = {li.link: LinkInertia(li.mass, np.asarray(li.com)) for li in robot.links if li.mass}
    assert sorted(links) == [1, 2, 3, 4, 5, 6]
    dyn = chain_dynamics(robot_kinematics(robot, cell).chain, links)
    ip = yaml.safe_load((UR / "config" / model / "physical_parameters.yaml").read_text())["inertia_parameters"]
    g = np.array([0, 0, -9.81])
    rng = np.random.default_rng(11)
    for _ in range(5):
        q = rng.uniform(-math.pi, math.pi, 6)
        axes, frames = joint_axes(model, q)
        cs = [frames[k] @ np.array([*(ip["center_of_mass"][f"{n}_cog"][a] for a in "xyz"), 1.0])
              for k, n in enumerate(JOINTS)]
        ms = [ip[f"{n}_mass"] for n in JOINTS]
        G = [-sum(m * g @ np.cross(z, c[:3] - o) for m, c in zip(ms[j:], cs[j:])) for j, (o, z) in enumerate(axes)]
        assert dyn.gravity(q) == pytest.approx(G, rel=1e-5, abs=1e-4)  # the template rounds to 0.01 mm


def test_cell_report_states_the_iso13855_inputs_and_the_input_hashes(run, tmp_path):
    """The signable report: every device's ISO 13855 terms, and the SHA-256 of the cell file and of each robot
    template (hashed here with hashlib, not by the code under test)."""
    import hashlib

    import pypdf

    from .conftest import CELLS, ROOT

    pdf = tmp_path / "r.pdf"
    assert run("check", CELLS / "dual_arm_conveyor.yaml", "--report", pdf).exit_code == 0
    text = " ".join(p.extract_text() for p in pypdf.PdfReader(pdf).pages).replace("\n", " ")
    assert "ISO 13855 inputs" in text and "320 (20 + 300)" in text and "1600" in text  # T = 20 ms + 300 ms, K
    for f in (CELLS / "dual_arm_conveyor.yaml", ROOT / "templates" / "robots" / "ur10e.yaml",
              ROOT / "templates" / "robots" / "ur5e.yaml"):
        assert hashlib.sha256(f.read_bytes()).hexdigest() in text.replace(" ", ""), f.name
    assert "Assumptions" in text and "CP130" in text and "What is not simulated" in text
    # every robot link and gripper enclosed: the PASS is qualified only by the housing the example gives no `shape`
    assert "PASS, except: left/part housing, right/part housing" in text
