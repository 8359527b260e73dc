# Verlet far above its stability limit for a short run (it used to end with 1e39 m and exit 0).
mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1], center: [0.5, 0, 0]}
material:
  youngs_modulus: 1.0e6
  density: 100
fixed:
  - plane: {axis: x, value: 0.0}
loads:
  - plane: {axis: x, value: 1.0}
    force: [0, 0, -1.0]
solve:
  mode: dynamic
  integrator: verlet
  time_step: 0.01
  duration: 0.5
