# Universal Robots UR5 (CB3).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (CB3 table, standard DH); the same values as the ur5_robot.urdf of
# the ROS ur_description package (see ../shared/data/robots/README.md).
# Payload 5 kg, reach 850 mm, joint ranges ±360°, joint speeds 180°/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 5 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  controller: UR CB3 control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 89.159, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: shoulder_lift, type: R, d: 0,      a: -425,    alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: elbow,         type: R, d: 0,      a: -392.25, alpha: 0,   limits: [-180, 180], velocity: 180}
        - {name: wrist_1,       type: R, d: 109.15, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 94.65,  a: 0,       alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 82.3,   a: 0,       alpha: 0,   limits: [-360, 360], velocity: 180}
