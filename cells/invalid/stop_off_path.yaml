# expect: CP118
conveyors:
  - name: chain
    kind: chain
    path: [[0, 0, 0], [2000, 0, 0]]
    speed: 150
    stops: [{name: s1, at: 2500}, {name: s2}]
