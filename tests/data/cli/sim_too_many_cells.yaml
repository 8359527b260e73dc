mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [10000, 1000, 10]}
fixed:
  - plane: {axis: x, value: 0.0}
