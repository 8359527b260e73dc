# A sphere robot passes a foam cube lying on a table, among a ball, a post and a pyramid.
# Format: docs/scene-format.md.
dimension: 3
bounds: {min: [-1, -1, 0], max: [1, 1, 1.2]}
robot: {type: sphere, radius: 0.05}    # the data set's robot: sphere r = 0.05 m
obstacles:
  - {name: table, type: box, position: [0, 0, 0.2], size: [0.8, 0.8, 0.4]}
  - {name: ball, type: sphere, position: [0.5, 0.5, 0.8], radius: 0.1}
  - {name: post, type: cylinder, position: [-0.6, 0.4, 0.5], radius: 0.05, height: 1.0}
  - {name: pyramid, type: mesh, file: pyramid.obj, position: [0.6, -0.6, 0.15],
     rpy_deg: [0, 0, 30], scale: 0.3}
deformables:
  - {name: cube, model: ../models/foam_cube_3d.gpm, object: foam_cube,
     position: [0, 0, 0.5], rpy_deg: [0, 0, 15]}
start: [-0.5, 0, 0.5]      # x, y, z
goal: [0.5, 0, 0.5]
goal_tolerance: 0.02
