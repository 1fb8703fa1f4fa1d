# expect: CP001
robots:
  - name: r1
    base: {xyz: [0, 0, 0]
  - name: r2
