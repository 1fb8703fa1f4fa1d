# Universal Robots UR5e (e-Series).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (support article, standard DH, e-Series table) and the UR5e
# technical specifications: payload 5 kg, reach 850 mm, joint ranges ±360°,
# joint speeds 180°/s, typical TCP speed 1 m/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 5 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  power: 570 W
  controller: UR e-Series control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  applications: [material_handling, assembly, tool_manipulation, inspection]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 162.5, a: 0,      alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: shoulder_lift, type: R, d: 0,     a: -425,   alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: elbow,         type: R, d: 0,     a: -392.2, alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: wrist_1,       type: R, d: 133.3, a: 0,      alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 99.7,  a: 0,      alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 99.6,  a: 0,      alpha: 0,   limits: [-360, 360], velocity: 180}
# derived collision geometry: begin
  # Link masses and centres of mass: UR's physical_parameters.yaml (its cogs are in the URDF link
  # frames; here in cellplan's P_k). UR publishes no inertia tensors: each link is taken as a solid
  # 50 mm sphere about its centre of mass (docs/iso9283.md). The base mass does not enter the dynamics.
  # Collision geometry: Universal Robots' own collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), unchanged copies in
  # meshes/ur5e/, placed in cellplan's link frames; derived and checked by tools/derive_ur_geometry.py
  # and tests/test_ur_geometry.py. The collision check covers each with convex pieces that contain it.
  links:
    - {link: 0, shapes: [{kind: mesh, file: meshes/ur5e/base.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [0, 0, 180]}}]}
    - {link: 1, mass: 3.761 kg, com: [0, -1.93, 136.89], shapes: [{kind: mesh, file: meshes/ur5e/shoulder.stl, mesh_units: m, pose: {xyz: [0, 0, 162.5], rpy: [0, 0, 180]}}]}
    - {link: 2, mass: 8.058 kg, com: [-212.5, 0, 113.36], shapes: [{kind: mesh, file: meshes/ur5e/upperarm.stl, mesh_units: m, pose: {xyz: [0, 0, 138], rpy: [90, 0, -90]}}]}
    - {link: 3, mass: 2.846 kg, com: [-242.2, 0, 26.5], shapes: [{kind: mesh, file: meshes/ur5e/forearm.stl, mesh_units: m, pose: {xyz: [0, 0, 7], rpy: [90, 0, -90]}}]}
    - {link: 4, mass: 1.37 kg, com: [0, -16.34, 131.5], shapes: [{kind: mesh, file: meshes/ur5e/wrist1.stl, mesh_units: m, pose: {xyz: [0, 0, 6.3], rpy: [90, 0, 0]}}]}
    - {link: 5, mass: 1.3 kg, com: [0, 16.34, 97.9], shapes: [{kind: mesh, file: meshes/ur5e/wrist2.stl, mesh_units: m, pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}]}
    - {link: 6, mass: 0.365 kg, com: [0, 0, 98.44], shapes: [{kind: mesh, file: meshes/ur5e/wrist3.stl, mesh_units: m, pose: {xyz: [0, 0, 0.7], rpy: [90, 0, 0]}}]}
# derived collision geometry: end
