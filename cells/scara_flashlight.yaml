# SCARA assembly cell: builds the 4-part flashlight of method.md §9
# (cup, stick, receptacle, bottom) on a fixture table. Sticks come from a
# vibratory bowl, bottoms and cups from a magazine feeder, receptacles sit
# in the fixture. All lengths in mm, angles in deg.
cell:
  name: flashlight-scara
  description: One SCARA joins cup, stick, receptacle and bottom on a fixture.
  units: {length: mm, angle: deg}
  checks:
    reach: {joint_margin: 3 deg, min_manipulability: 1.0e-4}

robots:
  - name: scara
    model: scara
    serial_number: SC-2026-0042
    base: {xyz: [0, 0, 0]}
    tool: {gripper: finger}
    stopping: {time: 0.25 s, distance: 180}
    encoders:
      - {joint: 1, counts_per_turn: 8192, gear_ratio: 80}
      - {joint: 2, counts_per_turn: 8192, gear_ratio: 50}
      - {joint: 3, counts_per_turn: 8192, gear_ratio: 1, lead: 20}
      - {joint: 4, counts_per_turn: 8192, gear_ratio: 30}

grippers:
  - name: finger
    kind: two_finger_parallel
    grip: external
    closure: force
    payload: 1.5 kg
    mass: 0.6 kg
    stroke: 20
    force: 80 N
    open_time: 0.08 s
    close_time: 0.1 s
    tcp: {xyz: [0, 0, 90]}
    shapes:
      - {kind: box, size: [60, 40, 90], pose: {xyz: [0, 0, 45]}}

feeders:
  - name: bowl
    kind: vibratory_bowl
    part: stick
    pose: {xyz: [-350, 300, 0]}
    picks: [{name: exit, xyz: [0, 0, 120], rpy: [180, 0, 0]}]
    rate: 30
    capacity: 400
  - name: mag_bottom
    kind: magazine
    part: bottom
    pose: {xyz: [350, 300, 0]}
    picks: [{name: tube1, xyz: [0, 0, 100], rpy: [180, 0, 0]}]
    tubes: 2
    rate: 20
    capacity: 60
    reload_time: 45 s
  - name: mag_cup
    kind: magazine
    part: cup
    pose: {xyz: [350, 150, 0]}
    picks: [{name: tube1, xyz: [0, 0, 100], rpy: [180, 0, 0]}]
    rate: 20
    capacity: 60
    reload_time: 45 s
  - name: fixture
    kind: fixture_table
    part: receptacle
    pose: {xyz: [0, 480, 0]}
    picks: [{name: nest, xyz: [0, 0, 80], rpy: [180, 0, 0]}]

targets:
  - {name: home, robot: scara, xyz: [0, 520, 160], rpy: [180, 0, 0]}
  - {name: assembly_point, robot: scara, xyz: [0, 0, 80], rpy: [180, 0, 0], relative_to: fixture}

obstacles:
  - {name: table, kind: box, size: [1200, 900, 40], pose: {xyz: [0, 350, -20]}}
  # (the SCARA's own column is its link 0, a body of the robot: an obstacle drawn round it would be a contact)

safety:
  fences:
    - name: guard
      path: [[-800, -400], [800, -400], [800, 1100], [-800, 1100], [-800, -400]]
      height: 1400
      gates: [{name: front, at: 3000, width: 800}]
  zones:
    - {name: loading, rule: reduced_speed, box: [[250, 100, 0], [500, 400, 600]], robots: [scara]}

products:
  - name: flashlight
    parts:
      - {name: cup, mass: 0.05 kg}
      - {name: stick, mass: 0.08 kg}
      - {name: receptacle, mass: 0.12 kg}
      - {name: bottom, mass: 0.05 kg}
    connections:
      - {name: c1, parts: [cup, stick], kind: plane, free: ["+z"]}
      - {name: c2, parts: [cup, receptacle], kind: screw, free: ["+z"], cost: 5, duration: 4 s}
      - {name: c3, parts: [stick, receptacle], kind: cylindrical, free: ["+z", "-z"], cost: 2, duration: 2 s}
      - {name: c4, parts: [bottom, stick], kind: plane, free: ["-z"]}
      - {name: c5, parts: [bottom, receptacle], kind: screw, free: ["-z"], cost: 5, duration: 4 s}

tasks:
  - {name: insert_stick, robot: scara, part: stick, from: bowl, pick: exit, to: assembly_point,
     approach: 50, retreat: 50, connection: c3}
  - {name: screw_bottom, robot: scara, part: bottom, from: mag_bottom, pick: tube1, to: assembly_point,
     approach: 40, retreat: 40, connection: c5}
  - {name: screw_cup, robot: scara, part: cup, from: mag_cup, pick: tube1, to: assembly_point,
     approach: 40, retreat: 40, connection: c2}
