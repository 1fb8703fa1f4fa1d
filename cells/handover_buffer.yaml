# Two 6-axis arms hand housings over at a buffer table (#37, docs/simulate.md "Part flow"): the left UR10e
# takes each housing from the belt's infeed and puts it on the buffer; the right UR5e takes it from the buffer
# to the outfeed. The buffer holds one part: the right arm waits for the put, the left for the buffer to be
# free, and an interference zone over the buffer lets one arm in at a time (each only when its part or its free
# place is ready, so the handover cannot deadlock). An operator reaches the area behind a light curtain.

cell:
  name: handover-buffer
  description: UR10e and UR5e hand housings over at a one-place buffer table beside a belt conveyor.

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
  - name: buffer                       # a robot puts into it and a robot picks from it: it holds only what was put there
    kind: fixture_table
    part: housing
    capacity: 1
    pose: {xyz: [0, 900, 800]}
    picks: [{xyz: [0, 0, 50], rpy: [180, 0, 0]}]

obstacles:
  - {name: pedestal_left, kind: box, size: [300, 300, 800], pose: {xyz: [-600, 500, 400]}}
  - {name: pedestal_right, kind: box, size: [300, 300, 800], pose: {xyz: [600, 500, 400]}}
  - {name: buffer_table, kind: box, size: [400, 400, 40], pose: {xyz: [0, 900, 780]}}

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
      protects: buffer_zone
  zones:
    - {name: buffer_zone, rule: monitored, box: [[-450, 450, 700], [450, 1200, 1800]]}
    # the arms share the space over the buffer: one of them in it at a time (the other waits outside it)
    - {name: buffer_share, rule: interference, robots: [left, right], applies_to: tcp,
       box: [[-300, 650, 780], [300, 1150, 1700]]}
    - {name: operator, rule: forbidden, box: [[-500, 1350, 0], [500, 1800, 2000]]}

products:
  - name: unit
    parts:
      - {name: housing, mass: 1.2 kg}
      - {name: lid, mass: 0.4 kg}
    connections:
      - {parts: [lid, housing], kind: snap, free: ["+z"], cost: 2}

cycle:
  takt: 8 s

tasks:
  # each arm comes to the buffer from its own side and leaves the same way (outside the shared space: x beyond
  # 300 mm), so the one that waits waits clear of the other
  - {name: belt_to_buffer, robot: left, part: housing, from: belt.infeed, to: buffer,
     approach: 80, retreat: 80, place_approach: {distance: 350, direction: "-x"},
     place_retreat: {distance: 350, direction: "-x"}, blend: 30}
  - {name: buffer_to_belt, robot: right, part: housing, from: buffer, to: belt.outfeed,
     gripper: jaw, approach: 80, retreat: 80, pick_approach: {distance: 350, direction: "+x"},
     pick_retreat: {distance: 350, direction: "+x"}, blend: 30}
