# Generic polar (spherical) robot (ISO 9946 structure: polar, RRT): turn
# about z, tilt about y, telescopic arm along x; spherical-shell workspace.
# Accelerations (where not stated above): a generic structure, no maker's data: top speed
# reached in 0.25 s (4 x the velocity per second), as docs/simulate.md states.
units: {length: mm, angle: deg}
robot:
  payload: 20 kg
  max_tcp_speed: 2000 mm/s
  power_source: hydraulic
  applications: [spot_welding, material_handling]
  kinematics:
    vector:
      joints:
        - {name: turn,      type: R, e: z, b: [0, 0, 700],   limits: [-150, 150], velocity: 90, acceleration: 360}
        - {name: tilt,      type: R, e: y, b: [0, 0, 0],     limits: [-45, 60],   velocity: 60, acceleration: 240}
        - {name: telescope, type: T, e: x, b: [500, 0, 0],   limits: [0, 700],    velocity: 700, acceleration: 2800}
      end: [150, 0, 0]
      flange: {rpy: [0, 90, 0]}   # mechanical interface z toward the tool (ISO 9787)
# generic collision geometry: begin
  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),
  # 60 mm capsules along each link (tools/generic_geometry.py).
  links:
    - {link: 0, shapes: [{kind: capsule, radius: 60, length: 700, pose: {xyz: [0, 0, 350], rpy: [0, 0, 0]}}]}
    - {link: 2, shapes: [{kind: capsule, radius: 60, length: 500, pose: {xyz: [250, 0, 0], rpy: [0, 90, 0]}}]}
    - {link: 3, shapes: [{kind: capsule, radius: 60, length: 150, pose: {xyz: [0, 0, 75], rpy: [0, 0, 0]}}]}
# generic collision geometry: end
