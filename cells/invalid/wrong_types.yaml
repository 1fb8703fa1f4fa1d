# expect: CP010, CP012
conveyors:
  - name: belt
    kind: belt
    path: [[0, 0, 0], [1000, 0, 0]]
    speed: fast
  - kind: chain
    path: [[0, 0, 0], [1000, 0, 0]]
    speed: 100
