# expect: CP102
# The task takes its part from a feeder that does not exist (`bowel`).
robots:
  - {name: scara, model: scara}
feeders:
  - {name: bowl, kind: vibratory_bowl, rate: 20, picks: [{xyz: [300, 300, 0]}]}
tasks:
  - {name: t1, robot: scara, from: bowel, to: home}
targets:
  - {name: home, xyz: [0, 500, 100]}
