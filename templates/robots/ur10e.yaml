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
  # Collision capsules enclosing Universal Robots' collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), in cellplan's
  # link frames; derived and checked by tools/derive_ur_geometry.py and tests/test_ur_geometry.py.
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 95.7, length: 40.9, pose: {xyz: [-0.05, 0, 20.41], rpy: [0, 0, 0]}}]}
    - {link: 1, mass: 7.369 kg, com: [21, -27, 180.7], shapes: [{kind: capsule, radius: 114.3, length: 5.2, pose: {xyz: [-0.01, -9.11, 178.11], rpy: [0, 0, 0]}}]}
    - {link: 2, mass: 13.051 kg, com: [-232.7, 0, 158], shapes: [{kind: capsule, radius: 115.5, length: 574.7, pose: {xyz: [-286.15, 0.11, 170.58], rpy: [-0.02, -92.274, 0]}}]}
    - {link: 3, mass: 3.989 kg, com: [-331.55, 0, 68], shapes: [{kind: capsule, radius: 80.5, length: 566.5, pose: {xyz: [-282.09, 0, 43.61], rpy: [0, 90, 0]}}]}
    - {link: 4, mass: 2.1 kg, com: [0, -18, 181.15], shapes: [{kind: capsule, radius: 73.8, length: 19.4, pose: {xyz: [0, -8.99, 163.61], rpy: [-90, 0, 0]}}]}
    - {link: 5, mass: 1.98 kg, com: [0, 18, 112.85], shapes: [{kind: capsule, radius: 67.8, length: 21.9, pose: {xyz: [0.01, 8.97, 116.37], rpy: [-90, 0, 0]}}]}
    - {link: 6, mass: 0.615 kg, com: [0, 0, 90.55], shapes: [{kind: capsule, radius: 51.3, length: 10.9, pose: {xyz: [-0.13, 2.98, 91.55], rpy: [84.526, 176.881, 0]}}]}
# derived collision geometry: end
