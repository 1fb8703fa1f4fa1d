# Generic SCARA (ISO 9946 structure: SCARA, RRT + wrist roll), method.md §2
# vector parameters: e = (z, z, -z, -z); b_0 = (0, 0, l1), b_1 = (0, l2, 0),
# b_2 = (0, l3, 0). Dimensions close to a 6 kg / 600 mm class SCARA.
# Accelerations (where not stated above): a generic structure, no maker's data: top speed
# reached in 0.25 s (4 x the velocity per second), as docs/simulate.md states.
units: {length: mm, angle: deg}
robot:
  payload: 6 kg
  max_tcp_speed: 6000 mm/s
  power_source: electric
  applications: [assembly, material_handling]
  kinematics:
    vector:
      joints:
        - {name: j1, type: R, e: z,  b: [0, 0, 400], limits: [-132, 132], velocity: 420, acceleration: 1680}
        - {name: j2, type: R, e: z,  b: [0, 325, 0], limits: [-141, 141], velocity: 720, acceleration: 2880}
        - {name: j3, type: T, e: -z, b: [0, 275, 0], limits: [0, 200],    velocity: 1100, acceleration: 4400}
        - {name: j4, type: R, e: -z, b: [0, 0, 0],   limits: [-360, 360], velocity: 2000, acceleration: 8000}
      end: [0, 0, -40]
      flange: {rpy: [180, 0, 0]}   # mechanical interface z toward the tool (ISO 9787)
# generic collision geometry: begin
  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),
  # 60 mm capsules along each link (tools/generic_geometry.py).
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 60, length: 400, pose: {xyz: [0, 0, 200], rpy: [0, 0, 0]}}]}
    - {link: 1, shapes: [{kind: capsule, radius: 60, length: 325, pose: {xyz: [0, 162.5, 0], rpy: [-90, 0, 0]}}]}
    - {link: 2, shapes: [{kind: capsule, radius: 60, length: 275, pose: {xyz: [0, 137.5, 0], rpy: [-90, 0, 0]}}]}
    - {link: 4, shapes: [{kind: capsule, radius: 60, length: 40, pose: {xyz: [0, 0, 20], rpy: [0, 0, 0]}}]}
# generic collision geometry: end
