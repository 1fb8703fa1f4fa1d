# Universal Robots UR10e (e-Series).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (support article, standard DH, e-Series table) and the UR10e
# technical specifications: payload 12.5 kg, reach 1300 mm, joint ranges ±360°,
# base and shoulder 120°/s, other joints 180°/s, typical TCP speed 1 m/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 12.5 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  power: 615 W
  controller: UR e-Series control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  applications: [material_handling, palletizing, assembly, tool_manipulation]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 180.7,  a: 0,       alpha: 90,  limits: [-360, 360], velocity: 120}
        - {name: shoulder_lift, type: R, d: 0,      a: -612.7,  alpha: 0,   limits: [-360, 360], velocity: 120}
        - {name: elbow,         type: R, d: 0,      a: -571.55, alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: wrist_1,       type: R, d: 174.15, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 119.85, a: 0,       alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 116.55, a: 0,       alpha: 0,   limits: [-360, 360], velocity: 180}
# derived collision geometry: begin
  # Link masses and centres of mass: UR's physical_parameters.yaml (its cogs are in the URDF link
  # frames; here in cellplan's P_k). UR publishes no inertia tensors: each link is taken as a solid
  # 50 mm sphere about its centre of mass (docs/iso9283.md). The base mass does not enter the dynamics.
  # Collision geometry: Universal Robots' own collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), unchanged copies in
  # meshes/ur10e/, placed in cellplan's link frames; derived and checked by tools/derive_ur_geometry.py
  # and tests/test_ur_geometry.py. The collision check covers each with convex pieces that contain it.
  links:
    - {link: 0, shapes: [{kind: mesh, file: meshes/ur10e/base.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [0, 0, 180]}}]}
    - {link: 1, mass: 7.369 kg, com: [21, -27, 180.7], shapes: [{kind: mesh, file: meshes/ur10e/shoulder.stl, mesh_units: m, pose: {xyz: [0, 0, 180.7], rpy: [0, 0, 180]}}]}
    - {link: 2, mass: 13.051 kg, com: [-232.7, 0, 158], shapes: [{kind: mesh, file: meshes/ur10e/upperarm.stl, mesh_units: m, pose: {xyz: [0, 0, 176.2], rpy: [90, 0, -90]}}]}
    - {link: 3, mass: 3.989 kg, com: [-331.55, 0, 68], shapes: [{kind: mesh, file: meshes/ur10e/forearm.stl, mesh_units: m, pose: {xyz: [0, 0, 39.3], rpy: [90, 0, -90]}}]}
    - {link: 4, mass: 2.1 kg, com: [0, -18, 181.15], shapes: [{kind: mesh, file: meshes/ur10e/wrist1.stl, mesh_units: m, pose: {xyz: [0, 0, 39.15], rpy: [90, 0, 0]}}]}
    - {link: 5, mass: 1.98 kg, com: [0, 18, 112.85], shapes: [{kind: mesh, file: meshes/ur10e/wrist2.stl, mesh_units: m, pose: {xyz: [0, 0, -0.15], rpy: [0, 0, 0]}}]}
    - {link: 6, mass: 0.615 kg, com: [0, 0, 90.55], shapes: [{kind: mesh, file: meshes/ur10e/wrist3.stl, mesh_units: m, pose: {xyz: [0, 0, -0.25], rpy: [90, 0, 0]}}]}
# derived collision geometry: end
