# A one-robot machine-tending cell of about 20 program steps (the #25 figures): a UR10e takes a blank
# from the belt, loads the machine's chuck through a via point, unloads the finished part and puts it on
# an outfeed pallet. A light curtain guards the operator's side through a monitored zone; a reduced-speed
# zone by the machine door and a forbidden zone behind the pedestal. Lengths in mm, angles in deg.
cell:
  name: machine-tending
  description: UR10e tends a machine from a belt onto a pallet (bench cell).

robots:
  - name: arm
    model: ur10e
    base: {xyz: [0, 0, 800]}
    tool: {gripper: jaw}
    home: [0, -90, 90, -90, -90, 0]
    stopping: {time: 0.3 s, distance: 250}
    program:
      - wait: belt.infeed
      - move: {to: belt.infeed, offset: 100}
      - move: {to: belt.infeed, motion: linear, tcp_speed: 250 mm/s}
      - grip: true
      - move: {to: belt.infeed, offset: 100, motion: linear}
      - move: {joints: [60, -100, 100, -90, -90, 0]}
      - move: {to: chuck, offset: 150}
      - move: {to: chuck, motion: linear, tcp_speed: 200 mm/s}
      - release: true
      - move: {to: chuck, offset: 150, motion: linear}
      - dwell: 1.5 s
      - move: {to: chuck, motion: linear, tcp_speed: 200 mm/s}
      - grip: true
      - move: {to: chuck, offset: 150, motion: linear}
      - move: {joints: [60, -100, 100, -90, -90, 0]}
      - move: {to: outfeed, offset: 100}
      - move: {to: outfeed, motion: linear, tcp_speed: 250 mm/s}
      - release: true
      - move: {to: outfeed, offset: 100, motion: linear}
      - move: {joints: [0, -90, 90, -90, -90, 0]}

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
    shapes:
      - {kind: box, size: [90, 90, 180], pose: {xyz: [0, 0, 90]}}

conveyors:
  - name: belt
    kind: belt
    pose: {xyz: [0, -700, 800]}
    path: [[-1400, 0, 0], [600, 0, 0]]
    width: 300
    speed: 250 mm/s
    queue: 3
    stops:
      - {name: infeed, at: 1400, pose: {rpy: [180, 0, 0], xyz: [0, 0, 60]}}

feeders:
  - name: outfeed
    kind: pallet
    part: blank
    pose: {xyz: [-700, 150, 800]}
    pallet:
      rows: 3
      columns: 4
      pitch: [100, 100]
      first: {xyz: [-150, -100, 40], rpy: [180, 0, 0]}

targets:
  - {name: chuck, robot: arm, xyz: [700, 300, 1100], rpy: [180, 0, 0]}

obstacles:
  - {name: pedestal, kind: box, size: [300, 300, 800], pose: {xyz: [0, 0, 400]}}
  - {name: machine_wall, kind: box, size: [40, 1200, 1400], pose: {xyz: [1050, 300, 700]}}
  - {name: pallet_stand, kind: box, size: [500, 400, 780], pose: {xyz: [-700, 150, 390]}}

safety:
  fences:
    - name: perimeter
      path: [[-400, 1300], [-1400, 1300], [-1400, -1300], [1400, -1300], [1400, 1300], [400, 1300]]
      height: 2000
  light_curtains:
    - name: operator
      posts: [[-400, 1300], [400, 1300]]
      bottom: 300
      height: 1200
      resolution: 14
      response_time: 0.02 s
      protects: load_zone
  zones:
    - {name: load_zone, rule: monitored, box: [[-1000, -200, 700], [-300, 600, 1800]]}
    - {name: door, rule: reduced_speed, box: [[550, -300, 800], [1000, 900, 1800]], robots: [arm]}
    - {name: behind, rule: forbidden, box: [[-400, -1300, 0], [400, -1150, 2000]]}

products:
  - name: blank
    parts: [{name: blank, mass: 1.5 kg}]

cycle:
  units: 50
