# Small static box (fast to mesh): fixed end, tip load.
mesh:
  box: {size: [0.4, 0.1, 0.1], cells: [2, 1, 1], center: [0, 0, 0]}
material: {youngs_modulus: {value: 1, unit: MPa}, poisson_ratio: 0.3, density: 100}
formulation: linear
fixed:
  - plane: {axis: x, value: -0.2}
  - nodes: [0, 1]
loads:
  - box: {min: [0.19, -1, -1], max: [1, 1, 1]}
    force: [0, 0, -1]
gravity: [0, 0, -9.81]
solve: {mode: static, solver_tolerance: 1e-8}
