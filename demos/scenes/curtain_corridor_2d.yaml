# The curtain corridor of thesis Figures 6.16-6.17: a wall across a corridor whose opening is
# closed by two curtains hanging side by side with a 0.2 m gap between them, narrower than the
# robot (0.3 m). Straight from start to goal runs through the middle of the left curtain; the
# cheapest deformation is between the curtains, where both are pushed aside at their edges.
# Format: docs/scene-format.md. Main demo: scripts/demo.sh.
dimension: 2
bounds: {min: [0, 0], max: [4, 3]}
plane_height: 0.0
extrusion_height: 2.0
robot: {type: disc, radius: 0.15, height: 0.1}   # the data set's robot: cylinder r = 0.15 m
obstacles:
  - {name: wall_left, type: box, position: [0.45, 1.5], size: [0.9, 0.1]}
  - {name: wall_right, type: box, position: [3.55, 1.5], size: [0.9, 0.1]}
deformables:
  # cost_weight: price of 1 J of curtain deformation in metres of travel (1 kJ ~ 1 m).
  - {name: curtain_left, model: ../models/curtain_2d.gpm, object: curtain,
     position: [1.4, 1.5], cost_weight: 0.001}
  - {name: curtain_right, model: ../models/curtain_2d.gpm, object: curtain,
     position: [2.6, 1.5], cost_weight: 0.001}
start: [1.4, 0.4, 1.5708]
goal: [1.4, 2.6, 1.5708]
goal_tolerance: 0.05
