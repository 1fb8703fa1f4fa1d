# expect: CP010
robots:
  - name: r1
    kinematics:
      vector:
        joints:
          - {type: R, e: [0, 0, 0], b: [0, 0, 400]}
