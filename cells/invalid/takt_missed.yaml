# expect simulate: CP304
# The gantry palletizer with a takt it cannot hold: every carton takes about 3.9 s,
# the cell must make one every 3 s. `cellplan simulate` exits 1 with CP304.
cell:
  name: gantry-too-slow
robots:
  - name: gantry
    model: cartesian
    tool: {gripper: suction}
grippers:
  - {name: suction, kind: vacuum, payload: 25 kg, mass: 8 kg, close_time: 0.15 s, open_time: 0.1 s,
     tcp: {xyz: [0, 0, 120]}, vacuum: {source: venturi}}
conveyors:
  - name: infeed
    kind: roller
    pose: {xyz: [0, 1000, 700]}
    path: [[-1000, 0, 0], [400, 0, 0]]
    speed: 0.3 m/s
    stops:
      - {name: end, at: 1300, pose: {xyz: [0, 0, 250], rpy: [180, 0, 0]}}
targets:
  - {name: drop, xyz: [1500, 600, 650], rpy: [180, 0, 0]}
tasks:
  - {name: stack, robot: gantry, from: infeed.end, to: drop, approach: 150, retreat: 150}
cycle:
  takt: 3 s
