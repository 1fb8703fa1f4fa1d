# expect: CP120
# T = 0.02 s + 0.3 s, d = 30 mm: ISO 13855 asks S = 1600 T + 8 (d - 14) = 640 mm, the curtain is at 300 mm.
robots:
  - {name: arm, model: ur5e, stopping: {time: 0.3 s}}
safety:
  zones:
    - {name: cell, rule: monitored, box: [[-500, -500, 0], [500, 500, 2000]]}
  light_curtains:
    - {name: lc, posts: [[-500, 800], [500, 800]], height: 1500, resolution: 30, response_time: 0.02 s,
       protects: cell}
