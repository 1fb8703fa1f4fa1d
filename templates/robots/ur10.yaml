# Universal Robots UR10 (CB3).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (CB3 table, standard DH); the same values as the ur10_robot.urdf of
# the ROS ur_description package. Payload 10 kg, reach 1300 mm, base and
# shoulder 120°/s, other joints 180°/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 10 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  controller: UR CB3 control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 127.3,   a: 0,      alpha: 90,  limits: [-360, 360], velocity: 120}
        - {name: shoulder_lift, type: R, d: 0,       a: -612,   alpha: 0,   limits: [-360, 360], velocity: 120}
        - {name: elbow,         type: R, d: 0,       a: -572.3, alpha: 0,   limits: [-180, 180], velocity: 180}
        - {name: wrist_1,       type: R, d: 163.941, a: 0,      alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 115.7,   a: 0,      alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 92.2,    a: 0,      alpha: 0,   limits: [-360, 360], velocity: 180}
# derived collision geometry: begin
  # Link masses and centres of mass: UR's physical_parameters.yaml (its cogs are in the URDF link
  # frames; here in cellplan's P_k). UR publishes no inertia tensors: each link is taken as a solid
  # 50 mm sphere about its centre of mass (docs/iso9283.md). The base mass does not enter the dynamics.
  # Collision geometry: Universal Robots' own collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), unchanged copies in
  # meshes/ur10/, placed in cellplan's link frames; derived and checked by tools/derive_ur_geometry.py
  # and tests/test_ur_geometry.py. The collision check covers each with convex pieces that contain it.
  links:
    - {link: 0, shapes: [{kind: mesh, file: meshes/ur10/base.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [0, 0, 180]}}]}
    - {link: 1, mass: 7.1 kg, com: [21, -27, 127.3], shapes: [{kind: mesh, file: meshes/ur10/shoulder.stl, mesh_units: m, pose: {xyz: [0, 0, 127.3], rpy: [0, 0, 180]}}]}
    - {link: 2, mass: 12.7 kg, com: [-232, 0, 158], shapes: [{kind: mesh, file: meshes/ur10/upperarm.stl, mesh_units: m, pose: {xyz: [0, 0, 220.941], rpy: [90, 0, -90]}}]}
    - {link: 3, mass: 4.27 kg, com: [-332.3, 0, 68], shapes: [{kind: mesh, file: meshes/ur10/forearm.stl, mesh_units: m, pose: {xyz: [0, 0, 49.042], rpy: [90, 0, -90]}}]}
    - {link: 4, mass: 2 kg, com: [0, -18, 170.94], shapes: [{kind: mesh, file: meshes/ur10/wrist1.stl, mesh_units: m, pose: {xyz: [0, 0, 49.041], rpy: [90, 0, 0]}}]}
    - {link: 5, mass: 2 kg, com: [0, 18, 108.7], shapes: [{kind: mesh, file: meshes/ur10/wrist2.stl, mesh_units: m, pose: {xyz: [0, 0, -0.1], rpy: [0, 0, 0]}}]}
    - {link: 6, mass: 0.365 kg, com: [0, 0, 66.2], shapes: [{kind: mesh, file: meshes/ur10/wrist3.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [90, 0, 0]}}]}
# derived collision geometry: end
