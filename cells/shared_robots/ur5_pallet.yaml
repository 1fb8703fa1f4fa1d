# A UR5 loaded from its URDF (../shared/data/robots beside the checkout; kept apart from
# cells/*.yaml because it needs that folder) picking
# from a 3 x 4 injection-moulded pallet onto a fixture. Lengths in mm, angles in deg.
cell:
  name: ur5-urdf-pallet
  description: URDF robot (UR5, CB3) with collision meshes; pallet picking.

robots:
  - name: ur5
    base: {xyz: [0, 0, 750]}
    kinematics:
      urdf:
        file: ../../../shared/data/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
        base_link: base_link
        tip_link: tool0
        package_dirs: [../../../shared/data/robots]
    payload: 5 kg
    max_tcp_speed: 1000 mm/s
    tool: {gripper: suction}
    home: [0, -90, 90, -90, -90, 0]  # elbow up, wrist down: the configuration it keeps
    stopping: {time: 0.3 s}

grippers:
  - name: suction
    kind: vacuum
    payload: 1 kg
    mass: 0.4 kg
    tcp: {xyz: [0, 0, 120]}
    vacuum: {source: venturi, cups: [{xyz: [0, 0, 0], diameter: 40}]}
    shapes:  # the venturi body and the cup's stem, to the TCP
      - {kind: cylinder, radius: 30, length: 100, pose: {xyz: [0, 0, 50]}}
      - {kind: cylinder, radius: 20, length: 20, pose: {xyz: [0, 0, 110]}}

feeders:
  - name: tray
    kind: pallet
    part: cap
    pose: {xyz: [450, -150, 750]}
    pallet:
      material: injection_moulded
      rows: 3
      columns: 4
      pitch: [100, 100]
      first: {xyz: [-150, -100, 30], rpy: [180, 0, 0]}
  - name: press
    kind: fixture_table
    pose: {xyz: [0, 450, 750]}
    picks: [{name: nest, xyz: [0, 0, 60], rpy: [180, 0, 0]}]

products:
  - name: capped_bottle
    parts: [{name: cap, mass: 0.02 kg}, {name: bottle, mass: 0.3 kg}]
    connections:
      - {parts: [cap, bottle], kind: screw, free: ["+z"]}

tasks:
  - {name: load_cap, robot: ur5, part: cap, from: tray, to: press, approach: 60, retreat: 60}
