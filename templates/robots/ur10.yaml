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
  # Collision capsules enclosing Universal Robots' collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), in cellplan's
  # link frames; derived and checked by tools/derive_ur_geometry.py and tests/test_ur_geometry.py.
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 29.0, length: 137.8, pose: {xyz: [0.08, -54.08, 18.99], rpy: [-0.216, -89.784, 0]}}, {kind: capsule, radius: 28.8, length: 148.8, pose: {xyz: [-0.3, -12.44, 19], rpy: [0, 90, 0]}}, {kind: capsule, radius: 28.8, length: 148.8, pose: {xyz: [0.3, 29.34, 19], rpy: [0, 90, 0]}}, {kind: capsule, radius: 29.2, length: 137.8, pose: {xyz: [3.47, 71.09, 18.96], rpy: [0.05, -90.5, 0]}}]}
    - {link: 1, mass: 7.1 kg, com: [21, -27, 127.3], shapes: [{kind: capsule, radius: 109.6, length: 16.7, pose: {xyz: [-1.02, -6.8, 120.8], rpy: [12.729, -5.621, 0]}}]}
    - {link: 2, mass: 12.7 kg, com: [-232, 0, 158], shapes: [{kind: capsule, radius: 87.9, length: 59.4, pose: {xyz: [-583.13, 0.33, 179.55], rpy: [-0.797, -88.613, 0]}}, {kind: capsule, radius: 54.6, length: 187.6, pose: {xyz: [-393.59, 0, 175.94], rpy: [0, 90, 0]}}, {kind: capsule, radius: 54.7, length: 186.3, pose: {xyz: [-206.38, 0, 175.94], rpy: [-0.071, -89.999, 0]}}, {kind: capsule, radius: 113.2, length: 16.0, pose: {xyz: [-8.87, -0.05, 170.53], rpy: [-0.438, -86.467, 0]}}]}
    - {link: 3, mass: 4.27 kg, com: [-332.3, 0, 68], shapes: [{kind: capsule, radius: 75.0, length: 67.1, pose: {xyz: [-542.22, 0.25, 50.53], rpy: [0, 90, 0]}}, {kind: capsule, radius: 43.9, length: 167.2, pose: {xyz: [-365.07, 0, 48.23], rpy: [0.221, -90.093, 0]}}, {kind: capsule, radius: 43.9, length: 167.2, pose: {xyz: [-195.52, 0, 48.23], rpy: [0.221, -90.093, 0]}}, {kind: capsule, radius: 89.9, length: 38.5, pose: {xyz: [-13.81, -0.34, 48.53], rpy: [2.165, -88.63, 0]}}]}
    - {link: 4, mass: 2 kg, com: [0, -18, 170.94], shapes: [{kind: capsule, radius: 67.3, length: 17.5, pose: {xyz: [-0.27, -7.85, 159.48], rpy: [87.105, -14.019, 0]}}]}
    - {link: 5, mass: 2 kg, com: [0, 18, 108.7], shapes: [{kind: capsule, radius: 67.9, length: 16.6, pose: {xyz: [0.05, 7.06, 111.94], rpy: [-90, 0, 0]}}]}
    - {link: 6, mass: 0.365 kg, com: [0, 0, 66.2], shapes: [{kind: capsule, radius: 48.1, length: 0.1, pose: {xyz: [0, -0.96, 76.84], rpy: [0, 90, 0]}}]}
# derived collision geometry: end
