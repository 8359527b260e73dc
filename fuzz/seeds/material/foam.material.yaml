format: ompl_deform-material
version: 1
youngs_modulus: 14890  # Pa
youngs_modulus_ci95: [13170, 16610]
poisson_ratio: 0.3
poisson_ratio_ci95: [0.28, 0.32]
density: 30
