# expect: CP103
robots:
  - {name: arm, model: ur5e}
  - {name: arm, model: ur10e, base: {xyz: [1500, 0, 0]}}
