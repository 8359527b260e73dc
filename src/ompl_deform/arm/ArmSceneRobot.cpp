#include "ompl_deform/arm/ArmSceneRobot.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <sstream>

#include "ompl_deform/arm/ArmMotionValidator.h"
#include "ompl_deform/arm/ArmValidityChecker.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::arm {
namespace {

RobotModelConstPtr readModel(const planning::Scene& scene, const std::string& source) {
  if (scene.robot.kind != planning::RobotKind::Urdf)
    throw planning::PlanningError(source + ": 'robot.type' is not urdf");
  const planning::UrdfRobotSpec& u = scene.robot.urdf;
  try {
    return std::make_shared<const RobotModel>(RobotModel::readFile(u.file, u.baseLink, u.tipLink));
  } catch (const std::exception& e) {
    throw planning::PlanningError(source + ": 'robot.file': " + e.what());
  }
}

}  // namespace

ArmSceneRobot::ArmSceneRobot(const planning::Scene& scene)
    : source_(scene.source.empty() ? "scene" : scene.source),
      pieces_(scene.robot.urdf.edgePieces),
      edgeChecks_(scene.roadmap.edgeChecks) {
  const RobotModelConstPtr model = readModel(scene, source_);
  const planning::UrdfRobotSpec& u = scene.robot.urdf;
  for (const auto& [a, b] : u.disableCollisions)
    for (const std::string& link : {a, b})
      if (model->linkIndex(link) < 0)
        throw planning::PlanningError(source_ + ": 'robot.disable_collisions': link '" + link +
                                      "' is not on the chain of " + u.file);
  BodyPointOptions options;
  options.alongShapes = u.bodyPointsAlongShapes;
  options.spacing = u.bodyPointSpacing;
  options.maxPoints = u.maxBodyPoints;
  if (pieces_ < 1)
    throw planning::PlanningError(source_ + ": 'robot.body_points.pieces' must be >= 1");
  try {
    space_ = ArmGeometry::makeStateSpace(*model);
    space_->setName("scene_arm_" + model->name());
    space_->setup();
    arm_ = std::make_shared<const ArmGeometry>(model, space_.get(), u.basePose, options,
                                               u.disableCollisions);
  } catch (const std::exception& e) {
    throw planning::PlanningError(source_ + ": 'robot': " + e.what());
  }
}

void ArmSceneRobot::setState(const std::vector<double>& values, const std::string& what,
                             ob::State* state) const {
  const RobotModel& m = arm_->model();
  if (static_cast<int>(values.size()) != m.numVariables())
    throw planning::PlanningError(what + " has " + std::to_string(values.size()) +
                                  " joint values, the arm '" + m.name() + "' has " +
                                  std::to_string(m.numVariables()) + " joints");
  for (int v = 0; v < m.numVariables(); ++v) {
    const KinematicJoint& j = m.variableJoint(v);
    const bool bounded = j.type != KinematicJoint::Type::Continuous;
    if (!std::isfinite(values[v]) || (bounded && (values[v] < j.lower || values[v] > j.upper))) {
      std::ostringstream msg;
      msg << what << ": joint '" << j.name << "' = " << values[v];
      if (bounded)
        msg << " is outside its limits [" << j.lower << ", " << j.upper << "]";
      else
        msg << " is not finite";
      throw planning::PlanningError(msg.str());
    }
  }
  arm_->setConfiguration(state, values.data());
}

void ArmSceneRobot::attachCollisionChecking(const ob::SpaceInformationPtr& si,
                                            const planning::Scene& collisionScene,
                                            const std::string& backend) const {
  si->setStateValidityChecker(
      std::make_shared<ArmValidityChecker>(si, arm_, collisionScene, backend));
  auto grown =
      std::make_shared<const ArmValidityChecker>(si, arm_, collisionScene, backend, kMotionMargin);
  si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, grown, edgeChecks_));
}

}  // namespace ompl_deform::arm
