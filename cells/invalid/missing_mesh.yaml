# expect: CP106
obstacles:
  - {name: machine, kind: mesh, file: meshes/does_not_exist.stl}
