#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/cost/MovingBody.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/cost/RobotShape.h"
#include "ompl_deform/fem/DynamicSimulator.h"

namespace ompl_deform::cost {

class PoseTrack;
class SpatialHash;

/** \brief How nodes inside the robot are moved out of it. */
enum class ContactResponse {
  /** \brief Frictionless sliding: the node is put on the robot's tangent plane at its closest
      surface point and is free to slide along it during the step, so the elastic forces
      decide where it goes (as in the thesis's predict-and-project scheme, 3.1.2). A thin
      object hit edge-on is pushed aside as a whole. */
  Sliding,
  /** \brief Held: the node is moved to its closest surface point and held there for the
      step (the first release). Each node leaves by its own closest point, so a thin slab hit
      edge-on is split between its faces (benchmarks/cost/contact_edge_on). */
  Held
};

/** \brief Name of a contact response ("sliding", "held"). */
const char* contactResponseName(ContactResponse r);
/** \brief Contact response from its name; throws CostError for unknown names. */
ContactResponse contactResponseFromName(const std::string& name);

/** \brief Settings of the robot-object contact simulation. */
struct ContactSettings {
  /** \brief How nodes inside the robot are moved out of it. */
  ContactResponse response = ContactResponse::Sliding;
  /** \brief Robot advance per discrete step in m (thesis 5.1: configurations zeta_i). Halving
      it from the 1 cm default changes a cost by less than 3 % (tests/cost/test_contact.cpp,
      foam cube, 4 cm sphere robot); the robot should be wider than the mesh's elements. */
  double stepLength = 0.01;
  /** \brief Step length the cost is normalised to: cost = (stepLength / referenceStep) *
      sum_i Lambda(zeta_i). With stepLength == referenceStep this is exactly Eq. 5.1; for
      smaller steps it converges to the path integral of the energy divided by referenceStep. */
  double referenceStep = 0.01;
  /** \brief Robot speed in m/s. */
  double speed = 0.25;
  /** \brief Largest FEM time step in s; each robot step is split into
      ceil(stepLength / (speed * maxTimeStep)) FEM steps, so the time discretisation stays
      fixed while the step length shrinks. */
  double maxTimeStep = 0.005;
  /** \brief Rayleigh mass damping (1/s) used for the object; negative keeps the material's. */
  double massDamping = 2.0;
  /** \brief Rayleigh stiffness damping (s) used for the object; negative keeps the material's.
      It damps the element-scale vibrations that would otherwise make the sampled energy
      depend on the step length. */
  double stiffnessDamping = 0.01;
  /** \brief CG tolerance of the implicit step. */
  double solverTolerance = 1e-5;
  /** \brief Once the robot cannot touch the object any more, stop when elastic plus kinetic
      energy fell below this fraction of its peak (the rest of the sum is negligible); 0
      simulates to the end of the trajectory. */
  double settleTolerance = 1e-6;
  /** \brief Throws CostError naming the field if a value is invalid. */
  void validate() const;
};

/** \brief Result of simulating one straight trajectory or polyline path. */
struct TrajectoryResult {
  /** \brief Distance travelled from the start after each step (m). */
  std::vector<double> arcLength;
  /** \brief Deformation cost accumulated up to each step (J, normalised as in ContactSettings). */
  std::vector<double> cumulativeCost;
  /** \brief Total deformation cost of the trajectory. */
  double cost = 0;
  /** \brief Steps in which at least one node was pushed by the robot. */
  int contactSteps = 0;
  /** \brief Largest elastic energy seen (J). */
  double peakEnergy = 0;
  /** \brief FEM steps actually simulated (steps before first possible contact are skipped). */
  int simulatedSteps = 0;
  /** \brief Cost accumulated up to distance \p l (steps with arc length <= l). */
  double costAt(double l) const;
};

/** \brief Simulates a kinematic rigid robot moving on a straight line, a polyline or (a
    MovingBody of several shapes) through a sequence of poses through a deformable object, and
    its deformation cost (thesis 3.1, 5.1).

    Per FEM step: nodes are hashed (SpatialHash); nodes inside the robot get a frictionless
    contact on its tangent plane at their closest surface point (or, with
    ContactResponse::Held, are held at that point) for this step (with a kinematic robot the
    contact response acts on the object only, thesis 3.1.2); then the implicit FEM step runs.
    Limits: only nodes are tested, so a robot thinner than the mesh's elements can slip between
    nodes; there is no friction and no self-collision of the object; a node inside two shapes
    of a body is moved out of the later one. All three kinds of motion share one stepping loop
    (the same contact, energy and settling rules). simulate(), simulatePath() and
    simulateBody() are const and thread safe. */
class ContactSimulator {
 public:
  /** \brief Simulator for \p object pushed by \p robot. */
  ContactSimulator(DeformableObjectConstPtr object, const RobotShape& robot,
                   const ContactSettings& settings = {});
  /** \brief Conservative geometric test: false only if the robot moving from \p a to \p b
      (object frame) cannot touch the object, whose cost is then exactly 0. */
  bool mayTouch(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /** \brief Simulate the robot moving from \p a to \p b (object frame); optional \p frames
      receives the node positions after every step. */
  TrajectoryResult simulate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            std::vector<Eigen::VectorXd>* frames = nullptr) const;
  /** \brief Simulate the robot following the polyline \p points (object frame, >= 2 points)
      continuously: one FEM state for the whole path, carried across corners (no reset).

      The path is cut into ceil(length / stepLength) steps of equal arc length and the cost is
      summed over them exactly as in simulate(); corners may fall inside a step, whose FEM
      sub-steps then follow the polyline. simulatePath({a, b}) equals simulate(a, b) bitwise.
      Once the object has settled (as in simulate()) while the robot is away from it, it is
      reset to rest until the robot comes near again, so long excursions cost no FEM steps;
      the energy this drops is below settleTolerance times the peak. Throws
      CostError for fewer than 2 points or non-finite points. */
  TrajectoryResult simulatePath(const std::vector<Eigen::Vector3d>& points,
                                std::vector<Eigen::VectorXd>* frames = nullptr) const;
  /** \brief Simulate \p body following the waypoints \p shapePoses: shapePoses[w][i] is
      the pose of shape i at waypoint w (object frame; for example the links' poses at
      successive configurations of an arm, MovingBody::place()). Between waypoints each shape
      translates linearly and rotates by slerp. One FEM state for the whole motion, stepped as
      simulatePath(): the motion's length is, per waypoint interval, the largest distance a
      point of a shape can move (translation plus rotation angle times the shape's bounding
      radius), cut into steps of equal length (TrajectoryResult::arcLength counts this
      length), each step's elastic energy weighted by the distance the fastest shape's
      reference point travels in it / referenceStep (a step that only turns shapes in place:
      by its length). For one shape with identity rotations this is simulatePath()
      of the shape's positions. Throws CostError for an empty body, fewer than 2 waypoints,
      a waypoint with another number of poses than shapes, or a pose that is not finite or
      not a rotation. */
  TrajectoryResult simulateBody(const MovingBody& body,
                                const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses,
                                std::vector<Eigen::VectorXd>* frames = nullptr) const;
  /** \brief Robot position after each step of simulatePath(\p points) (object frame, one per
      entry of TrajectoryResult::arcLength): the configurations whose elastic energies the cost
      sums. Throws CostError as simulatePath(). */
  std::vector<Eigen::Vector3d> stepPoints(const std::vector<Eigen::Vector3d>& points) const;
  /** \brief The object. */
  const DeformableObject& object() const { return *object_; }
  /** \brief The robot. */
  const RobotShape& robot() const { return robot_; }
  /** \brief The settings. */
  const ContactSettings& settings() const { return settings_; }
  /** \brief The FEM model of the object. */
  const fem::FemModelConstPtr& model() const { return model_; }

 private:
  bool nearObject(const std::vector<RobotShape>& shapes,
                  const std::vector<Eigen::Isometry3d>& poses, double margin) const;
  bool mayTouchSegment(const RobotShape& shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       bool upright) const;
  bool mayTouchPath(const std::vector<RobotShape>& shapes, const PoseTrack& track,
                    std::size_t segment, const std::vector<Eigen::Isometry3d>& from) const;
  bool pushNodes(const std::vector<RobotShape>& shapes, const std::vector<Eigen::Isometry3d>& poses,
                 const SpatialHash& hash, std::vector<int>& candidates,
                 fem::DynamicSimulator& sim) const;
  TrajectoryResult run(const std::vector<RobotShape>& shapes, const PoseTrack& track,
                       std::vector<Eigen::VectorXd>* frames) const;
  DeformableObjectConstPtr object_;
  RobotShape robot_;
  ContactSettings settings_;
  fem::FemModelConstPtr model_;
  Eigen::Vector3d lo_, hi_;  // rest bounding box of the object
  double maxEdge_ = 0;       // longest surface edge
};

/** \brief Shared pointer to a contact simulator. */
using ContactSimulatorConstPtr = std::shared_ptr<const ContactSimulator>;

}  // namespace ompl_deform::cost
