# One SCARA and a pose for every verdict of `cellplan reach` (a test fixture, and a
# tour of what the reach check says). Expected verdicts are in the target names.
cell:
  name: reach-verdicts
  description: Every reach verdict on a SCARA (l1 = 400, l2 = 325, l3 = 275 mm, stroke 200 mm).

robots:
  - {name: scara, model: scara, tool: {gripper: finger}}

grippers:
  - {name: finger, kind: two_finger_parallel, stroke: 20, tcp: {xyz: [0, 0, 90]},
     shapes: [{kind: cylinder, radius: 25, length: 90, pose: {xyz: [0, 0, 45]}}]}

feeders:
  - name: nest
    kind: fixture_table
    picks: [{name: left, xyz: [-389.7, -225, 200], rpy: [180, 0, 0]}]

targets:
  - {name: ok_front, robot: scara, xyz: [0, 450, 200], rpy: [180, 0, 0]}
  - {name: unreachable_far, robot: scara, xyz: [0, 900, 200], rpy: [180, 0, 0]}
  - {name: unreachable_high, robot: scara, xyz: [0, 450, 400], rpy: [180, 0, 0]}
  - {name: orientation_tilted, robot: scara, xyz: [0, 450, 200], rpy: [150, 0, 0]}
  - {name: orientation_within_tolerance, robot: scara, xyz: [0, 450, 200], rpy: [178, 0, 0], tolerance: 3}
  - {name: joint_margin_bottom, robot: scara, xyz: [0, 450, 72], rpy: [180, 0, 0]}
  - {name: singular_stretched, robot: scara, xyz: [0, 600, 200], rpy: [180, 0, 0]}
  - {name: right, robot: scara, xyz: [389.7, -225, 200], rpy: [180, 0, 0]}

tasks:
  # the left nest is reachable with elbow B only, the right target with elbow A only
  - {name: swap, robot: scara, from: nest, pick: left, to: right}
