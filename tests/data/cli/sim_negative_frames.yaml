mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
fixed:
  - plane: {axis: x, value: 0.0}
solve:
  mode: dynamic
  time_step: 0.01
  duration: 0.1
  frames: -3
