# Machine tending: a UR10e takes a blank from the belt, loads a CNC mill through its interlocked door,
# waits while the mill cuts, unloads the finished part onto an outfeed pallet. A light curtain guards the
# operator's side (the pallet exchange), a reduced-speed zone covers the mill's door opening, a
# forbidden zone the service aisle behind the pedestal. The cycle is the robot's loop plus the part of the
# process it cannot overlap (docs/simulate.md, machines). Lengths in mm, angles in deg.
cell:
  name: machine-tending
  description: UR10e tends a CNC mill from a belt onto a pallet.
  units: {length: mm, angle: deg}

robots:
  - name: arm
    model: ur10e
    base: {xyz: [0, 0, 800]}
    tool: {gripper: jaw}
    home: [0, -90, 90, -90, -90, 0]
    stopping: {time: 0.3 s, distance: 250}

grippers:
  - name: jaw
    kind: two_finger_parallel
    grip: external
    payload: 4 kg
    mass: 1.2 kg
    stroke: 40
    open_time: 0.15 s
    close_time: 0.15 s
    tcp: {xyz: [0, 0, 180]}
    shapes:  # the body and the open fingers, to the TCP
      - {kind: cylinder, radius: 45, length: 120, pose: {xyz: [0, 0, 60]}}
      - {kind: box, size: [80, 24, 60], pose: {xyz: [0, 0, 150]}}

conveyors:
  - name: belt
    kind: belt
    part: blank
    pose: {xyz: [0, -700, 800]}
    path: [[-1400, 0, 0], [600, 0, 0]]
    width: 300
    speed: 250 mm/s
    spacing: 5000            # a blank every 20 s
    stops:
      - {name: infeed, at: 1400, pose: {rpy: [180, 0, 0], xyz: [0, 0, 60]}}

feeders:
  - name: mill
    kind: machine
    part: blank
    pose: {xyz: [700, 300, 1000]}        # the chuck's face, inside the door
    picks: [{xyz: [0, 0, 100], rpy: [180, 0, 0]}]
    process:
      time: 18 s                          # the cutting program
      load_time: 1 s                      # the chuck clamps
      unload_time: 0.5 s                  # and unclamps
      door: {open_time: 2 s, close_time: 2 s}
  - name: outfeed
    kind: pallet
    part: blank
    pose: {xyz: [-700, 150, 800]}
    pallet:
      rows: 3
      columns: 4
      pitch: [100, 100]
      first: {xyz: [-150, -100, 40], rpy: [180, 0, 0]}

obstacles:
  - {name: pedestal, kind: box, size: [300, 300, 800], pose: {xyz: [0, 0, 400]}}
  - {name: mill_table, kind: box, size: [300, 300, 900], pose: {xyz: [700, 300, 450]}}
  - {name: mill_wall, kind: box, size: [40, 1200, 1400], pose: {xyz: [1050, 300, 700]}}
  - {name: pallet_stand, kind: box, size: [500, 400, 780], pose: {xyz: [-700, 150, 390]}}

safety:
  fences:
    - name: perimeter
      path: [[-400, 1700], [-1400, 1700], [-1400, -1300], [1400, -1300], [1400, 1700], [400, 1700]]
      height: 2000
  light_curtains:
    - name: operator
      posts: [[-400, 1700], [400, 1700]]
      bottom: 300
      height: 1200
      resolution: 14
      response_time: 0.02 s
      protects: exchange
  zones:
    - {name: exchange, rule: monitored, box: [[-1000, -100, 800], [-400, 450, 1500]]}
    - {name: door, rule: reduced_speed, box: [[550, -100, 1050], [1000, 700, 1800]], robots: [arm]}
    - {name: aisle, rule: forbidden, box: [[-400, -1300, 0], [400, -1150, 2000]]}

products:
  - name: blank
    parts: [{name: blank, mass: 1.5 kg, shape: {kind: box, size: [60, 60, 40], pose: {xyz: [0, 0, 20]}}}]

tasks:
  - {name: load, robot: arm, from: belt.infeed, to: mill, part: blank, approach: 150, retreat: 150}
  - {name: unload, robot: arm, from: mill, to: outfeed, part: blank, approach: 150, retreat: 150}

cycle:
  takt: 48 s
  units: 8

requirements:
  takt: 48 s
