# Universal Robots UR10e (e-Series).
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (support article, standard DH, e-Series table) and the UR10e
# technical specifications: payload 12.5 kg, reach 1300 mm, joint ranges ±360°,
# base and shoulder 120°/s, other joints 180°/s, typical TCP speed 1 m/s.
units: {length: mm, angle: deg}
robot:
  manufacturer: Universal Robots
  payload: 12.5 kg
  max_tcp_speed: 1000 mm/s
  power_source: electric
  power: 615 W
  controller: UR e-Series control box (PolyScope)
  programming: [teach pendant (PolyScope), offline (URScript)]
  applications: [material_handling, palletizing, assembly, tool_manipulation]
  kinematics:
    dh:
      convention: standard
      joints:
        - {name: shoulder_pan,  type: R, d: 180.7,  a: 0,       alpha: 90,  limits: [-360, 360], velocity: 120}
        - {name: shoulder_lift, type: R, d: 0,      a: -612.7,  alpha: 0,   limits: [-360, 360], velocity: 120}
        - {name: elbow,         type: R, d: 0,      a: -571.55, alpha: 0,   limits: [-360, 360], velocity: 180}
        - {name: wrist_1,       type: R, d: 174.15, a: 0,       alpha: 90,  limits: [-360, 360], velocity: 180}
        - {name: wrist_2,       type: R, d: 119.85, a: 0,       alpha: -90, limits: [-360, 360], velocity: 180}
        - {name: wrist_3,       type: R, d: 116.55, a: 0,       alpha: 0,   limits: [-360, 360], velocity: 180}
