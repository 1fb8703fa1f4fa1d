# Where should the left arm's pedestal stand? Its base x from -800 to -400 mm and the
# arm (UR5e or UR10e), scored by reach; the best keeps every task pose reachable with
# the largest joint margin. `cellplan sweep cells/studies/left_base.yaml`
study:
  cell: ../dual_arm_conveyor.yaml
  vary:
    robots.left.base.xyz[0]: {from: -800, to: -400, step: 50}
    robots.left.model: [ur5e, ur10e]
  linked:
    obstacles.pedestal_left.pose.xyz[0]: robots.left.base.xyz[0]
  metrics: [reachable, worst_joint_margin, worst_manipulability]
  constraints: [all_reachable]
  objectives:
    - maximize: worst_joint_margin
  search: {method: grid}
