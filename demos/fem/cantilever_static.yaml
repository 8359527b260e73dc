# Cantilever 1 m x 0.1 m x 0.1 m under a tip load, static corotational solve.
# Beam theory (nu = 0): tip deflection P L^3 / (3 E I) = 0.04 m for P = 1 N, E = 1e6 Pa.
# Linear (4-node) tets are too stiff in bending on coarse meshes: this 40x4x4 mesh gives
# 0.0354 m (12 % short). Within 1 % takes refining both ways: cells [240, 8, 8] give 0.0397 m
# (0.9 % short), [120, 12, 12] 0.0397 m (0.7 %); with 4 cells across, any number along the
# length stays 5 % short (docs/performance.md has the series and the command).
# `ompl-deform simulate` writes the deformed positions as the VTK points (rest + displacement)
# with the point array "displacement" (Warp By Vector at scale -1 shows the rest shape) and
# the cell array "energy".
mesh:
  box: {size: [1.0, 0.1, 0.1], cells: [40, 4, 4], center: [0.5, 0, 0]}
material:
  youngs_modulus: 1.0e6
  poisson_ratio: 0.0
  density: 100
formulation: corotational
fixed:
  - plane: {axis: x, value: 0.0}
loads:
  - plane: {axis: x, value: 1.0}
    force: [0, 0, -1.0]
solve:
  mode: static
