mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
material:
  youngs_modulus: {value: 148.9, unit: N/dm^2}
  poisson_ratio: 0.5
