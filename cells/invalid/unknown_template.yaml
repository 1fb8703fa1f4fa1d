# expect: CP101
robots:
  - {name: r1, model: ur5x}
