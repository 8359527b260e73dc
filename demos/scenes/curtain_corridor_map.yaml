# Navigation scene of thesis Figures 6.9 and 6.16: the corridor map (demos/maps/corridor.yaml,
# shaped like Figure 6.9c) with two curtains hanging across the 3 m corridor at x = 4 m, each
# 1 m wide, with a 0.2 m gap between them (narrower than the 0.3 m robot). Below the lower
# curtain 0.2 m stay free (too narrow to pass), above the upper one 0.6 m (a way around).
# Straight from start to goal runs through the middle of the lower curtain.
# Format: docs/scene-format.md ("Navigation scenes"). Plan: ompl-deform navigate-plan.
dimension: 2
map: ../maps/corridor.yaml
bounds: {min: [0, 0], max: [8, 5]}
robot: {type: disc, radius: 0.15, height: 0.1}   # the curtain model's robot: r = 0.15 m
deformables:
  # cost_weight: price of 1 J of curtain deformation in metres of travel.
  - {name: curtain_lower, model: ../models/curtain_2d.gpm, object: curtain,
     position: [4.0, 1.8], yaw_deg: 90, cost_weight: 0.5}
  - {name: curtain_upper, model: ../models/curtain_2d.gpm, object: curtain,
     position: [4.0, 3.0], yaw_deg: 90, cost_weight: 0.5}
start: [0.8, 1.8, 0]
goal: [7.2, 1.8, 0]
goal_tolerance: 0.05
