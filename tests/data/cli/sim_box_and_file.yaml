mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
  file: cube.obj
fixed:
  - plane: {axis: x, value: 0.0}
