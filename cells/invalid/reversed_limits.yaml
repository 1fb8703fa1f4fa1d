# expect: CP104
robots:
  - name: r1
    kinematics:
      dh:
        joints:
          - {type: R, d: 300, limits: [170, -170]}
          - {type: R, a: 400}
