# ABB IRB 120 (3 kg / 0.58 m).
# Source: ABB, "Product specification IRB 120" (3HAC035960-001): dimensions
# (base to axis 2: 290 mm, upper arm 270 mm, axis 3 offset 70 mm, forearm
# 302 mm, axis 5 to flange 72 mm), axis working ranges and maximum speeds.
# Standard DH derived from those dimensions; with the offsets below the
# all-zero pose is ABB's calibration pose: flange at x = 374 mm, z = 630 mm,
# tool0 z pointing along base x. Joint senses follow ABB's (axis 2 and 3
# positive forward/down, about base y at zero).
# Collision geometry: generic. ABB's meshes of the IRB 120 were not at hand, so a cell with this
# template is checked with capsules on the kinematic skeleton (`collision.link_radius`), which need
# not enclose the real arm: `check` says so (CP316) and the cell report's verdict is qualified.
units: {length: mm, angle: deg}
robot:
  manufacturer: ABB
  payload: 3 kg
  max_tcp_speed: 6200 mm/s
  power_source: electric
  power: 250 W
  controller: ABB IRC5 Compact (RAPID)
  programming: [teach pendant (FlexPendant), offline (RobotStudio, RAPID)]
  applications: [material_handling, assembly, inspection]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: axis1, type: R, d: 290, a: 0,   alpha: -90, offset: 0,   limits: [-165, 165], velocity: 250}
        - {name: axis2, type: R, d: 0,   a: 270, alpha: 0,   offset: -90, limits: [-110, 110], velocity: 250}
        - {name: axis3, type: R, d: 0,   a: 70,  alpha: -90, offset: 0,   limits: [-110, 70],  velocity: 250}
        - {name: axis4, type: R, d: 302, a: 0,   alpha: 90,  offset: 0,   limits: [-160, 160], velocity: 320}
        - {name: axis5, type: R, d: 0,   a: 0,   alpha: -90, offset: 0,   limits: [-120, 120], velocity: 320}
        - {name: axis6, type: R, d: 72,  a: 0,   alpha: 0,   offset: 180, limits: [-400, 400], velocity: 420}
