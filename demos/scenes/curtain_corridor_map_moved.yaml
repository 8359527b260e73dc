# Thesis Figure 6.17: the scene of curtain_corridor_map.yaml with both curtains moved 0.4 m
# along +y (lower curtain 1.7-2.7 m, upper 2.9-3.9 m): now 0.6 m stay free below the lower
# curtain and 0.2 m above the upper one. Start and goal are unchanged.
# Format: docs/scene-format.md ("Navigation scenes"). Plan: ompl-deform navigate-plan.
dimension: 2
map: ../maps/corridor.yaml
bounds: {min: [0, 0], max: [8, 5]}
robot: {type: disc, radius: 0.15, height: 0.1}   # the curtain model's robot: r = 0.15 m
deformables:
  # cost_weight: price of 1 J of curtain deformation in metres of travel.
  - {name: curtain_lower, model: ../models/curtain_2d.gpm, object: curtain,
     position: [4.0, 2.2], yaw_deg: 90, cost_weight: 0.5}
  - {name: curtain_upper, model: ../models/curtain_2d.gpm, object: curtain,
     position: [4.0, 3.4], yaw_deg: 90, cost_weight: 0.5}
start: [0.8, 1.8, 0]
goal: [7.2, 1.8, 0]
goal_tolerance: 0.05
