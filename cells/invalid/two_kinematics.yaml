# expect: CP010
robots:
  - name: r1
    kinematics:
      vector: {joints: [{type: R, e: z}]}
      dh: {joints: [{type: R, d: 100}]}
