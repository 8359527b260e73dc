# mesh.box.cells beyond the box mesher limit (before: cast to int, undefined behaviour).
mesh:
  box: {size: [1.0, 0.04, 1.2], cells: [1e10, 1, 12]}
material: {youngs_modulus: 1000, poisson_ratio: 0.3, density: 100}
