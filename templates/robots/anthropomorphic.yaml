# Generic anthropomorphic robot (ISO 9946 structure: articulated RRR with a
# spherical wrist): axis 2 perpendicular to axis 1, axis 3 parallel to axis 2,
# wrist axes 4-5-6 intersecting. Dimensions of a 6 kg / 900 mm class arm.
# Accelerations (where not stated above): a generic structure, no maker's data: top speed
# reached in 0.25 s (4 x the velocity per second), as docs/simulate.md states.
units: {length: mm, angle: deg}
robot:
  payload: 6 kg
  max_tcp_speed: 2000 mm/s
  power_source: electric
  applications: [material_handling, assembly, arc_welding]
  kinematics:
    vector:
      joints:
        - {name: a1, type: R, e: z, b: [0, 0, 0],    limits: [-170, 170], velocity: 360, acceleration: 1440}
        - {name: a2, type: R, e: y, b: [25, 0, 400], limits: [-100, 135], velocity: 300, acceleration: 1200}
        - {name: a3, type: R, e: y, b: [0, 0, 455],  limits: [-210, 66],  velocity: 360, acceleration: 1440}
        - {name: a4, type: R, e: x, b: [0, 0, 35],   limits: [-185, 185], velocity: 380, acceleration: 1520}
        - {name: a5, type: R, e: y, b: [420, 0, 0],  limits: [-120, 120], velocity: 390, acceleration: 1560}
        - {name: a6, type: R, e: x, b: [0, 0, 0],    limits: [-350, 350], velocity: 615, acceleration: 2460}
      end: [80, 0, 0]
      flange: {rpy: [0, 90, 0]}   # mechanical interface z toward the tool (ISO 9787)
# generic collision geometry: begin
  # Collision geometry: the model's definition (a generic structure: no maker's arm to enclose),
  # 60 mm capsules along each link (tools/generic_geometry.py).
  links:
    - {link: 1, shapes: [{kind: capsule, radius: 60, length: 400, pose: {xyz: [0, 0, 200], rpy: [0, 0, 0]}}, {kind: capsule, radius: 60, length: 25, pose: {xyz: [12.5, 0, 400], rpy: [0, 90, 0]}}]}
    - {link: 2, shapes: [{kind: capsule, radius: 60, length: 455, pose: {xyz: [0, -227.5, 0], rpy: [90, 0, 0]}}]}
    - {link: 3, shapes: [{kind: capsule, radius: 60, length: 35, pose: {xyz: [0, -17.5, 0], rpy: [90, 0, 0]}}]}
    - {link: 4, shapes: [{kind: capsule, radius: 60, length: 420, pose: {xyz: [0, 0, 210], rpy: [0, 0, 0]}}]}
    - {link: 6, shapes: [{kind: capsule, radius: 60, length: 80, pose: {xyz: [0, 0, 40], rpy: [0, 0, 0]}}]}
# generic collision geometry: end
