# 2.2e9 steps: more than a 32-bit counter holds.
mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1], center: [0.5, 0, 0]}
fixed:
  - plane: {axis: x, value: 0.0}
solve:
  mode: dynamic
  time_step: 1.0e-9
  duration: 2.2
