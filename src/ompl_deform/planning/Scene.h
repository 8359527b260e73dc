#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_deform::planning {

/** \brief Robot models of a scene; each maps to one OMPL state space. */
enum class RobotKind {
  Point,      ///< point robot: R^2 (dimension 2) or R^3 (dimension 3), radius 0
  Sphere,     ///< sphere of a radius: R^2 or R^3 (a disc in the plane for dimension 2)
  Disc,       ///< disc (vertical cylinder) robot in SE(2); dimension 2 only
  RigidBody,  ///< box-shaped rigid body in SE(3); dimension 3 only
  Urdf        ///< serial arm read from URDF (arm module): its joint space; dimension 3 only
};

/** \brief The arm of a `robot: {type: urdf}` scene (docs/scene-format.md). */
struct UrdfRobotSpec {
  /** \brief URDF file (absolute; resolved against the scene's folder). */
  std::string file;
  /** \brief Base link of the chain ("" = the URDF's root link). */
  std::string baseLink;
  /** \brief Tip link of the chain. */
  std::string tipLink;
  /** \brief World pose of the base link. */
  Eigen::Isometry3d basePose = Eigen::Isometry3d::Identity();
  /** \brief Body points along the link shapes (false: the end effector only). */
  bool bodyPointsAlongShapes = true;
  /** \brief Largest distance in m between body points on a shape's axis. */
  double bodyPointSpacing = 0.1;
  /** \brief Most body points (0: no limit). */
  int maxBodyPoints = 0;
  /** \brief Polyline pieces per body point and edge in Eq. 6.3 (1: the chord). */
  int edgePieces = 1;
  /** \brief Link pairs excluded from self-collision (as an SRDF's disable_collisions). */
  std::vector<std::pair<std::string, std::string>> disableCollisions;
};

/** \brief The robot of a scene. */
struct RobotSpec {
  /** \brief Model, and so the state space. */
  RobotKind kind = RobotKind::Point;
  /** \brief Radius in m (Sphere, Disc); 0 for Point. */
  double radius = 0;
  /** \brief Full side lengths of the box in m (RigidBody). */
  Eigen::Vector3d boxSize = Eigen::Vector3d::Zero();
  /** \brief Height in m of the cylinder used for collision checks of Disc and of Sphere and
      Point robots in dimension 2 (centred at Scene::planeHeight). */
  double height = 0.1;
  /** \brief The arm (Urdf). */
  UrdfRobotSpec urdf;
};

/** \brief Roadmap parameters of a scene (YAML `roadmap`; 0 = not given, the tool's default):
    the thesis's arm roadmap is 1,000 milestones, 50 nearest neighbours, 50 collision checks
    per edge. */
struct RoadmapSpec {
  /** \brief Milestones to grow before the query. */
  unsigned milestones = 0;
  /** \brief Nearest neighbours a new milestone is connected to. */
  unsigned neighbors = 0;
  /** \brief Least number of configurations checked per edge (arms: on top of the certified
      sweep bound of arm::ArmMotionValidator). */
  unsigned edgeChecks = 0;
};

/** \brief Shapes of rigid obstacles. */
enum class ShapeKind { Box, Sphere, Cylinder, Mesh };

/** \brief A rigid obstacle. In dimension 2 the shapes are still 3D: boxes and cylinders
    given with 2D data are extruded over Scene::extrusionHeight around the plane. */
struct RigidObstacle {
  /** \brief Name for messages (the YAML key `name`, else "obstacle <index>"). */
  std::string name;
  /** \brief Shape. */
  ShapeKind kind = ShapeKind::Box;
  /** \brief World pose of the shape's centre (cylinders: axis along the local z). */
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /** \brief Full side lengths of a box in m. */
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /** \brief Radius of a sphere or cylinder in m. */
  double radius = 0;
  /** \brief Full height of a cylinder in m. */
  double height = 0;
  /** \brief Mesh vertices in the shape's frame (Mesh; scale applied). */
  std::vector<Eigen::Vector3d> vertices;
  /** \brief Mesh triangles as vertex indices (Mesh). */
  std::vector<Eigen::Vector3i> triangles;
};

/** \brief A placed deformable object: a trained cost model and a pose. The same model file may
    be placed many times. */
struct DeformableInstance {
  /** \brief Unique name in the scene. */
  std::string name;
  /** \brief GP model file (gp::CostModel), absolute or resolved against the scene file's
      folder; empty when the instance is only simulated. */
  std::string modelFile;
  /** \brief Object for simulation and for the rigid view: a cost::ObjectLibrary name or a
      mesh file (resolved like modelFile). */
  std::string object;
  /** \brief Pose of the object frame (the frame of the model's bounding sphere / circle) in
      the world. Dimension 2: translation (x, y, planeHeight) and a yaw about z. */
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /** \brief Price of this object's deformation per J in the planning objective (YAML
      `cost_weight`, default 1, at most kMaxCostWeight): how dear a deformation of it is next
      to 1 m of travel. */
  double costWeight = 1.0;
  /** \brief Largest accepted cost_weight: weights of 1e308 made the objective overflow to
      infinity (no plan at all); 1e6 J per m leaves room for the summed costs of any path. */
  static constexpr double kMaxCostWeight = 1e6;
};

/** \brief A planning problem with deformable objects, read from a YAML scene file (format:
    docs/scene-format.md). A plain value type. */
struct Scene {
  /** \brief Largest |coordinate| in m of the bounds (1e6: larger scenes overflow distances). */
  static constexpr double kMaxCoordinate = 1e6;
  /** \brief File the scene was read from ("" if built in code); relative paths in it are
      resolved against its folder. */
  std::string source;
  /** \brief 2 (planar robot) or 3. */
  int dimension = 2;
  /** \brief Lower corner of the workspace bounds (dimension 2: z ignored). */
  Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero();
  /** \brief Upper corner of the workspace bounds. */
  Eigen::Vector3d boundsMax = Eigen::Vector3d::Ones();
  /** \brief Height z of the plane a planar robot moves in. */
  double planeHeight = 0;
  /** \brief Height over which 2D obstacle shapes are extruded, centred at planeHeight. */
  double extrusionHeight = 2.0;
  /** \brief The robot. */
  RobotSpec robot;
  /** \brief Rigid obstacles. */
  std::vector<RigidObstacle> obstacles;
  /** \brief Deformable objects. */
  std::vector<DeformableInstance> deformables;
  /** \brief Roadmap parameters. */
  RoadmapSpec roadmap;
  /** \brief Start state: x y [theta] (R^2 / SE(2)), x y z [qx qy qz qw] (R^3 / SE(3)) or
      the joint values of an arm (Urdf; their number is checked against the URDF by the arm
      module). */
  std::vector<double> start;
  /** \brief Goal state, same layout as start. */
  std::vector<double> goal;
  /** \brief Goal tolerance of OMPL's GoalState (m). */
  double goalTolerance = 1e-6;
  /** \brief Occupancy grid map (ROS map_server YAML, absolute path) of a navigation scene
      (dimension 2; YAML key `map`), planned on by the navigation module; "" for none.
      SceneSetup refuses scenes with a map (their static world is the grid). */
  std::string map;

  /** \brief Read \p path; errors (PlanningError) name the file, line and key. Unknown keys and
      bad values are errors. */
  static Scene read(const std::string& path);
  /** \brief Parse YAML \p text; \p sourceName names it in errors and its folder resolves
      relative paths. */
  static Scene parse(const std::string& text, const std::string& sourceName);
  /** \brief Absolute path of \p file relative to the scene's folder. */
  std::string resolve(const std::string& file) const;
  /** \brief The scene in which every deformable is a rigid mesh obstacle (the "rigid view"
      baseline): its rest surface mesh, posed. */
  Scene rigidView() const;
  /** \brief The scene without deformables (the "ignore deformables" baseline). */
  Scene withoutDeformables() const;
};

}  // namespace ompl_deform::planning
