format: ompl_deform-material
version: 1
youngs_modulus: 1e4
poisson_ratio: 0.45
density: 100
