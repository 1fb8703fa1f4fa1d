# expect: CP011, CP010, CP012
# Every error in a file is reported, not only the first.
cell:
  name: many
  unts: {length: mm}
robots:
  - name: r1
    payload: -3 kg
    kinematics:
      vector:
        joints:
          - {type: X, e: z}
feeders:
  - {kind: pallet}
