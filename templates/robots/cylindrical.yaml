# Generic cylindrical robot (ISO 9946 structure: cylindrical, RTT): a column
# turning about z, a vertical lift and a radial arm; cylinder-shaped workspace.
# Accelerations (where not stated above): a generic structure, no maker's data: top speed
# reached in 0.25 s (4 x the velocity per second), as docs/simulate.md states.
units: {length: mm, angle: deg}
robot:
  payload: 10 kg
  max_tcp_speed: 1500 mm/s
  power_source: electric
  applications: [material_handling]
  kinematics:
    vector:
      joints:
        - {name: turn,   type: R, e: z, b: [0, 0, 300], limits: [-170, 170], velocity: 120, acceleration: 480}
        - {name: lift,   type: T, e: z, b: [0, 0, 0],   limits: [0, 800],    velocity: 800, acceleration: 3200}
        - {name: radial, type: T, e: x, b: [300, 0, 0], limits: [0, 600],    velocity: 1000, acceleration: 4000}
      end: [100, 0, 0]
      flange: {rpy: [0, 90, 0]}   # mechanical interface z toward the tool (ISO 9787)
# generic collision geometry: begin
  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),
  # 60 mm capsules along each link (tools/generic_geometry.py).
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 60, length: 300, pose: {xyz: [0, 0, 150], rpy: [0, 0, 0]}}]}
    - {link: 2, shapes: [{kind: capsule, radius: 60, length: 300, pose: {xyz: [150, 0, 0], rpy: [0, 90, 0]}}]}
    - {link: 3, shapes: [{kind: capsule, radius: 60, length: 100, pose: {xyz: [0, 0, 50], rpy: [0, 0, 0]}}]}
# generic collision geometry: end
