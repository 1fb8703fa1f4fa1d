# expect: CP004
robots:
  - name: r1
    model: ur5e
    model: ur10e
