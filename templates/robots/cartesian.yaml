# Generic cartesian gantry (ISO 9946 structure: cartesian, TTT + wrist roll):
# three mutually perpendicular translations, prism-shaped workspace.
# Accelerations (where not stated above): a generic structure, no maker's data: top speed
# reached in 0.25 s (4 x the velocity per second), as docs/simulate.md states.
units: {length: mm, angle: deg}
robot:
  payload: 50 kg
  max_tcp_speed: 2000 mm/s
  power_source: electric
  applications: [palletizing, material_handling]
  kinematics:
    vector:
      joints:
        - {name: x, type: T, e: x,  b: [0, 0, 2000], limits: [0, 3000], velocity: 2000, acceleration: 3000}
        - {name: y, type: T, e: y,  b: [0, 0, 0],    limits: [0, 2000], velocity: 2000, acceleration: 3000}
        - {name: z, type: T, e: -z, b: [0, 0, 0],    limits: [0, 1500], velocity: 1000, acceleration: 3000}
        - {name: c, type: R, e: -z, b: [0, 0, -150], limits: [-180, 180], velocity: 180, acceleration: 720}
      end: [0, 0, -100]
      flange: {rpy: [180, 0, 0]}   # mechanical interface z toward the tool (ISO 9787)
# generic collision geometry: begin
  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),
  # 60 mm capsules along each link (tools/generic_geometry.py).
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 60, length: 2000, pose: {xyz: [0, 0, 1000], rpy: [0, 0, 0]}}]}
    - {link: 3, shapes: [{kind: capsule, radius: 60, length: 150, pose: {xyz: [0, 0, 75], rpy: [0, 0, 0]}}]}
    - {link: 4, shapes: [{kind: capsule, radius: 60, length: 100, pose: {xyz: [0, 0, 50], rpy: [0, 0, 0]}}]}
# generic collision geometry: end
