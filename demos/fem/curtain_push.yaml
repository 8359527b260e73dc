# A curtain-like slab hanging from its rod, pushed sideways in its middle (dynamic, implicit).
# Run: ompl-deform simulate demos/fem/curtain_push.yaml --out curtain.vtu   (open in ParaView)
mesh:
  box: {size: [1.0, 0.04, 1.2], cells: [10, 1, 12], center: [0, 0, 0]}
material:
  youngs_modulus: {value: 20, unit: N/dm^2}
  poisson_ratio: 0.3
  density: 150
  mass_damping: 4.0
  stiffness_damping: 0.002
fixed:
  - plane: {axis: z, value: 0.6}
loads:
  - box: {min: [-0.15, -1, -0.15], max: [0.15, 1, 0.15]}
    force: [0, 5.0, 0]

solve:
  mode: dynamic
  integrator: backward_euler
  time_step: 0.005
  duration: 2.0
