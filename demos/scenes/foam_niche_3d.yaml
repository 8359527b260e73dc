# A goal inside a niche whose opening a foam cube closes (glued to the niche floor): the only way
# in is through the foam, which a rigid view of it forbids. Sphere robot r = 0.05 m, the robot of
# the foam cube's data set. Format: docs/scene-format.md.
dimension: 3
bounds: {min: [-1, -1, 0], max: [1, 1, 1]}
robot: {type: sphere, radius: 0.05}
obstacles:   # the niche: x 0.35 .. 0.85, y -0.12 .. 0.12, z 0.38 .. 0.62, open towards -x
  - {name: niche_top, type: box, position: [0.6, 0, 0.635], size: [0.5, 0.3, 0.03]}
  - {name: niche_floor, type: box, position: [0.6, 0, 0.365], size: [0.5, 0.3, 0.03]}
  - {name: niche_left, type: box, position: [0.6, 0.135, 0.5], size: [0.5, 0.03, 0.3]}
  - {name: niche_right, type: box, position: [0.6, -0.135, 0.5], size: [0.5, 0.03, 0.3]}
  - {name: niche_back, type: box, position: [0.865, 0, 0.5], size: [0.03, 0.3, 0.3]}
  - {name: post, type: cylinder, position: [-0.2, 0.3, 0.5], radius: 0.05, height: 1.0}
deformables:
  - {name: foam, model: ../models/foam_cube_3d.gpm, object: foam_cube, position: [0.45, 0, 0.5],
     cost_weight: 0.01}
start: [-0.6, 0, 0.5]
goal: [0.72, 0, 0.5]
goal_tolerance: 0.01
