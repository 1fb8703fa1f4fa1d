# Two 6-axis arms sharing a belt conveyor and a rotating table. An operator
# loads the table from outside, behind a light curtain; a fence closes the
# rest of the cell. The left UR10e takes housings from the belt and puts them
# on the table; the right UR5e takes finished units from the table back to the
# belt. Lengths in mm, angles in deg.
cell:
  name: dual-arm-belt
  description: UR10e and UR5e share a belt conveyor and a 4-position rotating table.

robots:
  - name: left
    model: ur10e
    serial_number: UR10E-20265501
    base: {xyz: [-600, 500, 800], rpy: [0, 0, -90]}
    tool: {gripper: vac}
    home: [90, -90, 90, -90, -90, 0]  # elbow up, wrist down: the configuration it keeps from pose to pose
    stopping: {time: 0.3 s, distance: 250}
  - name: right
    model: ur5e
    serial_number: UR5E-20264410
    base: {xyz: [600, 500, 800], rpy: [0, 0, -90]}
    tool: {gripper: jaw}
    home: [90, -90, 90, -90, -90, 0]
    stopping: {time: 0.25 s, distance: 200}

grippers:
  - name: vac
    kind: vacuum
    payload: 4 kg
    mass: 1.1 kg
    open_time: 0.05 s
    close_time: 0.12 s
    tcp: {xyz: [0, 0, 150]}
    vacuum:
      source: pump
      pattern: [2, 2]
      pitch: [60, 60]
      cup_diameter: 30
    shapes:
      - {kind: cylinder, radius: 50, length: 150, pose: {xyz: [0, 0, 75]}}
  - name: jaw
    kind: two_finger_parallel
    grip: external
    payload: 2 kg
    mass: 0.9 kg
    stroke: 40
    open_time: 0.1 s
    close_time: 0.1 s
    tcp: {xyz: [0, 0, 160]}
    shapes:  # the body and the open fingers, to the TCP
      - {kind: cylinder, radius: 40, length: 110, pose: {xyz: [0, 0, 55]}}
      - {kind: box, size: [70, 20, 50], pose: {xyz: [0, 0, 135]}}

conveyors:
  - name: belt
    kind: belt
    pose: {xyz: [0, 0, 800]}
    path: [[-1500, 0, 0], [1500, 0, 0]]
    width: 400
    speed: 200 mm/s
    queue: 3
    stops:
      - {name: infeed, at: 900, pose: {rpy: [180, 0, 0], xyz: [0, 0, 60]}}
      - {name: outfeed, at: 2100, pose: {rpy: [180, 0, 0], xyz: [0, 0, 60]}}

feeders:
  - name: table
    kind: rotating_table
    pose: {xyz: [0, 900, 800]}
    product: unit
    table: {positions: 4, radius: 300, index_time: 1.2 s, work_position: 1, pick: {xyz: [0, 0, 50], rpy: [180, 0, 0]}}

targets:
  - {name: table_left, robot: left, relative_to: table, xyz: [-300, 0, 50], rpy: [180, 0, 0]}
  - {name: table_right, robot: right, relative_to: table, xyz: [300, 0, 50], rpy: [180, 0, 0]}

obstacles:
  - {name: pedestal_left, kind: box, size: [300, 300, 800], pose: {xyz: [-600, 500, 400]}}
  - {name: pedestal_right, kind: box, size: [300, 300, 800], pose: {xyz: [600, 500, 400]}}
  - {name: table_disc, kind: cylinder, radius: 450, length: 40, pose: {xyz: [0, 900, 780]}}

safety:
  fences:
    - name: perimeter
      path: [[-500, 1800], [-1600, 1800], [-1600, -500], [1600, -500], [1600, 1800], [500, 1800]]
      height: 2000
      gates: [{name: service, at: 4000, width: 900, interlocked: true}]
  light_curtains:
    - name: loading
      posts: [[-500, 1800], [500, 1800]]
      bottom: 300
      height: 1200
      resolution: 14
      response_time: 0.02 s
      protects: table_zone
  zones:
    - {name: table_zone, rule: monitored, box: [[-450, 450, 700], [450, 1200, 1800]]}
    # the arms share the table: one of them below its approach height at a time (the other waits above it)
    - {name: table_share, rule: interference, robots: [left, right], applies_to: tcp,
       box: [[-450, 450, 780], [450, 1350, 900]]}
    - {name: operator, rule: forbidden, box: [[-500, 1350, 0], [500, 1800, 2000]]}

products:
  - name: unit
    parts:
      - {name: housing, mass: 1.2 kg}
      - {name: lid, mass: 0.4 kg}
    connections:
      - {parts: [lid, housing], kind: snap, free: ["+z"], cost: 2}

cycle:
  takt: 4 s

tasks:
  - {name: belt_to_table, robot: left, part: housing, from: belt.infeed, to: table_left,
     approach: 80, retreat: 80, blend: 30}
  - {name: table_to_belt, robot: right, part: housing, from: table, pick: 1, to: belt.outfeed,
     gripper: jaw, approach: 80, retreat: 80, blend: 30}
