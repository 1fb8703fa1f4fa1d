# Universal Robots UR5 (CB3).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (CB3 table, standard DH); the same values as the ur5_robot.urdf of
# the ROS ur_description package (see ../shared/data/robots/README.md).
# Payload 5 kg, reach 850 mm, joint ranges ±360°, joint speeds 180°/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 5 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  controller: UR CB3 control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 89.159, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: shoulder_lift, type: R, d: 0,      a: -425,    alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: elbow,         type: R, d: 0,      a: -392.25, alpha: 0,   limits: [-180, 180], velocity: 180}
        - {name: wrist_1,       type: R, d: 109.15, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 94.65,  a: 0,       alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 82.3,   a: 0,       alpha: 0,   limits: [-360, 360], velocity: 180}
# derived collision geometry: begin
  # Link masses and centres of mass: UR's physical_parameters.yaml (its cogs are in the URDF link
  # frames; here in cellplan's P_k). UR publishes no inertia tensors: each link is taken as a solid
  # 50 mm sphere about its centre of mass (docs/iso9283.md). The base mass does not enter the dynamics.
  # Collision geometry: Universal Robots' own collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), unchanged copies in
  # meshes/ur5/, placed in cellplan's link frames; derived and checked by tools/derive_ur_geometry.py
  # and tests/test_ur_geometry.py. The collision check covers each with convex pieces that contain it.
  links:
    - {link: 0, shapes: [{kind: mesh, file: meshes/ur5/base.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [0, 0, 180]}}]}
    - {link: 1, mass: 3.7 kg, com: [0, -1.93, 63.55], shapes: [{kind: mesh, file: meshes/ur5/shoulder.stl, mesh_units: m, pose: {xyz: [0, 0, 89.159], rpy: [0, 0, 180]}}]}
    - {link: 2, mass: 8.393 kg, com: [-212.5, 0, 113.36], shapes: [{kind: mesh, file: meshes/ur5/upperarm.stl, mesh_units: m, pose: {xyz: [0, 0, 135.85], rpy: [90, 0, -90]}}]}
    - {link: 3, mass: 2.33 kg, com: [-242.25, 0, 26.5], shapes: [{kind: mesh, file: meshes/ur5/forearm.stl, mesh_units: m, pose: {xyz: [0, 0, 16.5], rpy: [90, 0, -90]}}]}
    - {link: 4, mass: 1.219 kg, com: [0, -16.34, 107.35], shapes: [{kind: mesh, file: meshes/ur5/wrist1.stl, mesh_units: m, pose: {xyz: [0, 0, 16.15], rpy: [90, 0, 0]}}]}
    - {link: 5, mass: 1.219 kg, com: [0, 16.34, 92.85], shapes: [{kind: mesh, file: meshes/ur5/wrist2.stl, mesh_units: m, pose: {xyz: [0, 0, -0.35], rpy: [0, 0, 0]}}]}
    - {link: 6, mass: 0.1879 kg, com: [0, 0, 81.14], shapes: [{kind: mesh, file: meshes/ur5/wrist3.stl, mesh_units: m, pose: {xyz: [0, 0, 0.5], rpy: [90, 0, 0]}}]}
# derived collision geometry: end
