mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [2.5, 1, 1]}
fixed:
  - plane: {axis: x, value: 0.0}
