mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
material:
  youngs_modulus: 1.0e6
  youngs_modulus: 2.0e6
fixed:
  - plane: {axis: x, value: 0.0}
