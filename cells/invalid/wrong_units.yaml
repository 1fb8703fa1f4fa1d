# expect: CP010
# A mass where a length is expected, and an unknown unit.
robots:
  - name: r1
    base: {xyz: ["0.85 kg", 0, "12 furlong"]}
    model: ur5e
