# The demo cantilever with a loose static tolerance: Newton stops after two iterations.
mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [40, 4, 4], center: [0.5, 0, 0]}
material:
  youngs_modulus: 1.0e6
  poisson_ratio: 0.0
  density: 100
fixed:
  - plane: {axis: x, value: 0.0}
loads:
  - plane: {axis: x, value: 1.0}
    force: [0, 0, -1.0]
solve:
  mode: static
  solver_tolerance: 1.0e-2
