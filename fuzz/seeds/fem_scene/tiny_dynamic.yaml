# Small dynamic box (fast to mesh).
mesh:
  box: {size: [0.2, 0.2, 0.2], cells: [1, 1, 2]}
material: {youngs_modulus: 20000, poisson_ratio: 0.4, density: 50, mass_damping: 1, stiffness_damping: 0.01}
fixed:
  - box: {min: [-1, -1, -1], max: [1, 1, -0.09]}
loads:
  - plane: {axis: z, value: 0.1, tolerance: 0.001}
    force: [1, 0, 0]
solve: {mode: dynamic, integrator: verlet, time_step: 0.001, duration: 0.5, frames: 5}
