# expect: CP107
obstacles:
  - {name: machine, kind: mesh, file: meshes/broken.stl}
