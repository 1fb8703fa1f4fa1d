# expect: CP011
# A typo in a key: `limts` instead of `limits`; the message suggests the right key.
robots:
  - name: r1
    kinematics:
      vector:
        joints:
          - {type: R, e: z, b: [0, 0, 400], limts: [-170, 170]}
