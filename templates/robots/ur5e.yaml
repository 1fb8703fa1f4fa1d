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
  # Collision capsules enclosing Universal Robots' collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), in cellplan's
  # link frames; derived and checked by tools/derive_ur_geometry.py and tests/test_ur_geometry.py.
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 76.1, length: 50.7, pose: {xyz: [-0.01, 0.01, 25.32], rpy: [0, 0, 0]}}]}
    - {link: 1, mass: 3.761 kg, com: [0, -1.93, 136.89], shapes: [{kind: capsule, radius: 89.4, length: 3.1, pose: {xyz: [0, -7.15, 160.49], rpy: [0, 0, 0]}}]}
    - {link: 2, mass: 8.058 kg, com: [-212.5, 0, 113.36], shapes: [{kind: capsule, radius: 95.1, length: 410.5, pose: {xyz: [-219.34, 0, 135.03], rpy: [0, 90, 0]}}]}
    - {link: 3, mass: 2.846 kg, com: [-242.2, 0, 26.5], shapes: [{kind: capsule, radius: 73.0, length: 386.8, pose: {xyz: [-198.82, -0.54, 12.83], rpy: [0.117, -94.167, 0]}}]}
    - {link: 4, mass: 1.37 kg, com: [0, -16.34, 131.5], shapes: [{kind: capsule, radius: 66.8, length: 19.0, pose: {xyz: [0.01, 1.35, 123.13], rpy: [0, 0, 0]}}]}
    - {link: 5, mass: 1.3 kg, com: [0, 16.34, 97.9], shapes: [{kind: capsule, radius: 57.3, length: 21.5, pose: {xyz: [0, 2.42, 96.2], rpy: [-90, 0, 0]}}]}
    - {link: 6, mass: 0.365 kg, com: [0, 0, 98.44], shapes: [{kind: capsule, radius: 44.6, length: 1.9, pose: {xyz: [0.08, 0.1, 76.56], rpy: [83.003, 73.141, 0]}}]}
# derived collision geometry: end
