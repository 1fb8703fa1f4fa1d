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
  # Collision capsules enclosing Universal Robots' collision meshes (Universal_Robots_ROS2_Description,
  # BSD-3-Clause; the licence as shipped with it: templates/robots/LICENSE-UR), in cellplan's
  # link frames; derived and checked by tools/derive_ur_geometry.py and tests/test_ur_geometry.py.
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 23.6, length: 102.8, pose: {xyz: [29.43, -47.86, 12.78], rpy: [41.383, -85.136, 0]}}, {kind: capsule, radius: 22.4, length: 128.8, pose: {xyz: [14.71, -20.05, 11.99], rpy: [38.561, -87.91, 0]}}, {kind: capsule, radius: 21.4, length: 135.8, pose: {xyz: [-6.15, 4.55, 11.89], rpy: [39.33, -89, 0]}}, {kind: capsule, radius: 21.3, length: 130.9, pose: {xyz: [-28.03, 28.52, 11.82], rpy: [38.852, -89.328, 0]}}, {kind: capsule, radius: 18.2, length: 95.6, pose: {xyz: [-33.12, 59.1, 10.23], rpy: [45.816, -85.959, 0]}}]}
    - {link: 1, mass: 3.7 kg, com: [0, -1.93, 63.55], shapes: [{kind: capsule, radius: 87.8, length: 6.5, pose: {xyz: [-0.05, -5.38, 86.58], rpy: [0, 0, 0]}}]}
    - {link: 2, mass: 8.393 kg, com: [-212.5, 0, 113.36], shapes: [{kind: capsule, radius: 88.8, length: 7.5, pose: {xyz: [-416.79, 0.02, 132.27], rpy: [0, 0, 0]}}, {kind: capsule, radius: 57.1, length: 111.1, pose: {xyz: [-293.27, -0.04, 135.92], rpy: [0, 90, 0]}}, {kind: capsule, radius: 56.9, length: 111.6, pose: {xyz: [-132.14, 0.09, 135.96], rpy: [0, 90, 0]}}, {kind: capsule, radius: 88.8, length: 9.2, pose: {xyz: [-8.36, 0.21, 132.72], rpy: [0, 0, 0]}}]}
    - {link: 3, mass: 2.33 kg, com: [-242.25, 0, 26.5], shapes: [{kind: capsule, radius: 64.7, length: 37.7, pose: {xyz: [-376.05, 0.03, 11.66], rpy: [0, 90, 0]}}, {kind: capsule, radius: 38.8, length: 120.8, pose: {xyz: [-250.07, -0.31, 16.58], rpy: [0, 90, 0]}}, {kind: capsule, radius: 40.3, length: 114.0, pose: {xyz: [-119.32, -0.11, 16.6], rpy: [0, 90, 0]}}, {kind: capsule, radius: 66.2, length: 29.9, pose: {xyz: [-11.53, -0.74, 36.47], rpy: [1.409, -112.354, 0]}}]}
    - {link: 4, mass: 1.219 kg, com: [0, -16.34, 107.35], shapes: [{kind: capsule, radius: 57.4, length: 15.9, pose: {xyz: [0.14, 0.36, 106.15], rpy: [-90, 0, 0]}}]}
    - {link: 5, mass: 1.219 kg, com: [0, 16.34, 92.85], shapes: [{kind: capsule, radius: 57.0, length: 17.6, pose: {xyz: [-0.1, 0.1, 90.92], rpy: [-90, 0, 0]}}]}
    - {link: 6, mass: 0.1879 kg, com: [0, 0, 81.14], shapes: [{kind: capsule, radius: 41.8, length: 2.6, pose: {xyz: [-0.05, -0.9, 64.91], rpy: [86.932, -140.924, 0]}}]}
# derived collision geometry: end
