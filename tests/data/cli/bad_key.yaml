mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
material:
  young: 1.0e6
