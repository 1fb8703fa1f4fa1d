# expect: CP105
# Two feeders placed relative to each other: neither has a position in the world.
feeders:
  - {name: a, kind: fixture_table, pose: {xyz: [100, 0, 0], relative_to: b}, picks: [{xyz: [0, 0, 0]}]}
  - {name: b, kind: fixture_table, pose: {xyz: [0, 100, 0], relative_to: a}, picks: [{xyz: [0, 0, 0]}]}
