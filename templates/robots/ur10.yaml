# Universal Robots UR10 (CB3).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (CB3 table, standard DH); the same values as the ur10_robot.urdf of
# the ROS ur_description package. Payload 10 kg, reach 1300 mm, base and
# shoulder 120°/s, other joints 180°/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 10 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  controller: UR CB3 control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 127.3,   a: 0,      alpha: 90,  limits: [-360, 360], velocity: 120}
        - {name: shoulder_lift, type: R, d: 0,       a: -612,   alpha: 0,   limits: [-360, 360], velocity: 120}
        - {name: elbow,         type: R, d: 0,       a: -572.3, alpha: 0,   limits: [-180, 180], velocity: 180}
        - {name: wrist_1,       type: R, d: 163.941, a: 0,      alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 115.7,   a: 0,      alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 92.2,    a: 0,      alpha: 0,   limits: [-360, 360], velocity: 180}
