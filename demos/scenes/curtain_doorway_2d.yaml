# A disc robot in the plane goes from one room to the other: through the curtain in the doorway
# (cheap to push aside) or round by the narrow gap at the right end of the wall.
# Format: docs/scene-format.md.
dimension: 2
bounds: {min: [0, 0], max: [4, 3]}
plane_height: 0.0          # the curtain's centre height; the robot moves in this plane
extrusion_height: 2.0      # walls given in 2D are 2 m high prisms
robot: {type: disc, radius: 0.15, height: 0.1}   # the data set's robot: cylinder r = 0.15 m
obstacles:
  - {name: wall_left, type: box, position: [0.75, 1.5], size: [1.5, 0.1]}
  - {name: wall_right, type: box, position: [3.05, 1.5], size: [1.1, 0.1]}
  - {name: pillar, type: cylinder, position: [1.0, 0.6], radius: 0.2}
deformables:
  - {name: curtain, model: ../models/curtain_2d.gpm, object: curtain, position: [2.0, 1.5],
     yaw_deg: 0}
start: [2.0, 0.5, 0.0]     # x, y, theta (rad)
goal: [2.0, 2.5, 0.0]
goal_tolerance: 0.05
