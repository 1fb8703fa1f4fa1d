# expect: CP112
robots:
  - {name: arm, model: ur5e, tool: {gripper: big}}
grippers:
  - {name: big, kind: magnetic, mass: 2 kg, payload: 10 kg, magnetic: {type: permanent}}
products:
  - name: plate
    parts: [{name: plate, mass: 4 kg}]
tasks:
  - {name: lift, robot: arm, part: plate}
