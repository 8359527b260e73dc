# A 7-DOF arm reaches behind a foam mat mounted on a rigid stand in front of it (thesis 6.5.1,
# Figures 6.6 and 6.13): the goal pose rests the forearm on the mat's top edge, the tool
# behind it, so it is out of reach if the mat is rigid; ignoring the mat pushes straight
# through it, the deformation-aware plan comes over its free top edge. Format:
# docs/scene-format.md.
dimension: 3
bounds: {min: [-0.8, -1.3, -0.1], max: [1.2, 1.3, 1.6]}   # drawing extent; the arm is bounded by its joint limits
robot:
  type: urdf
  file: ../robots/arm7.urdf
  base: base_link
  tip: tcp
  position: [0, 0, 0]
  body_points: {spacing: 0.1, pieces: 2}
  disable_collisions: [[base_link, link2], [link5, link7]]   # as an SRDF of the arm would list them
roadmap: {milestones: 1000, neighbors: 50, edge_checks: 50}   # the thesis's arm roadmap
obstacles:
  - {name: table, type: box, position: [0.2, 0, -0.055], size: [1.6, 1.6, 0.05]}   # 3 cm below the base
  - {name: mount, type: box, position: [0.45, 0, 0.125], size: [0.05, 0.8, 0.25]}
deformables:
  - {name: mat, model: ../models/foam_mat_3d.gpm, object: foam_mat,
     position: [0.45, 0, 0.5], yaw_deg: 90}   # 0.8 m wide (y), 0.05 m thick (x), 0.5 m high
start: [0, -0.2, 0, 2.0, 0, 0.9, 0]   # joints a1..a7 in rad: tool in front of the mat's middle
goal: [0, 0.45, 0, 0.78, 0, 1.04, 0]   # forearm on the mat's top edge, tool behind the mat
