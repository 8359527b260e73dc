mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1]}
loads:
  - nodes: [0]
    force: [0, 0, 1]
