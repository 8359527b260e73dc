#include "ompl_deform/arm/RobotModel.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "ompl_deform/arm/ArmError.h"
#include "ompl_deform/util/InputFile.h"

namespace ompl_deform::arm {
namespace {

/** Collects urdfdom's error messages (it reports through console_bridge, not exceptions). */
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/** \p model, released link by link: urdfdom's links own their child links through shared_ptr,
    so a joint cycle in the file (an error the reader reports) would leak them as a cycle. */
urdf::ModelInterfaceSharedPtr releasingLinks(urdf::ModelInterfaceSharedPtr model) {
  urdf::ModelInterface* raw = model.get();
  return urdf::ModelInterfaceSharedPtr(raw, [model](urdf::ModelInterface*) mutable {
    for (auto& entry : model->links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
    model.reset();
  });
}

/** Parse URDF text; on failure the error carries urdfdom's own messages. */
urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& text, const std::string& source) {
  static std::mutex mutex;  // the console_bridge handler is process-wide
  std::lock_guard<std::mutex> lock(mutex);
  CaptureHandler capture;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (model) return releasingLinks(model);
  std::string why = !thrown.empty() ? thrown : capture.text();
  throw ArmError(source + ": invalid URDF" + (why.empty() ? std::string() : ": " + why));
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  const urdf::Rotation& r = p.rotation;
  T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return T;
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

/** Turns a parsed urdfdom model into a RobotModel, validating what urdfdom leaves unchecked. */
class UrdfReader {
 public:
  UrdfReader(std::string source, std::string meshDir)
      : source_(std::move(source)), meshDir_(std::move(meshDir)) {}

  RobotModel read(const std::string& text, const std::string& baseLink,
                  const std::string& tipLink) const {
    const urdf::ModelInterfaceSharedPtr model = parseUrdf(text, source_);
    if (!model->getRoot()) throw ArmError(source_ + ": URDF has no root link");
    for (const auto& [name, joint] : model->joints_) checkJoint(*joint);
    const std::string base = baseLink.empty() ? model->getRoot()->name : baseLink;
    if (!model->getLink(base)) throw ArmError(source_ + ": base link '" + base + "' not found");
    if (!model->getLink(tipLink))
      throw ArmError(source_ + ": tip link '" + tipLink + "' not found");

    // Walk from the tip to the base.
    std::vector<urdf::LinkConstSharedPtr> links;
    for (urdf::LinkConstSharedPtr l = model->getLink(tipLink);;) {
      links.insert(links.begin(), l);
      if (l->name == base) break;
      if (!l->parent_joint)
        throw ArmError(source_ + ": no chain from base link '" + base + "' to tip link '" +
                       tipLink + "' (the base is not an ancestor of the tip)");
      const std::string& parent = l->parent_joint->parent_link_name;
      l = model->getLink(parent);
      if (!l)
        throw ArmError(where("joint", links.front()->parent_joint->name) + ": parent link '" +
                       parent + "' not found");
      if (links.size() > model->links_.size())
        throw ArmError(source_ + ": the joints from tip link '" + tipLink +
                       "' towards the root form a cycle (at link '" + l->name + "')");
    }
    RobotModel m;
    m.source_ = source_;
    m.name_ = model->getName();
    for (size_t i = 0; i < links.size(); ++i) {
      m.linkNames_.push_back(links[i]->name);
      m.shapes_.push_back(readShapes(*links[i]));
      if (i == 0) continue;
      KinematicJoint j = toJoint(*links[i]->parent_joint);
      if (j.type != KinematicJoint::Type::Fixed) {
        j.variable = static_cast<int>(m.variableJoints_.size());
        m.variableJoints_.push_back(static_cast<int>(m.joints_.size()));
      }
      m.joints_.push_back(j);
    }
    // Links off the chain are validated too: a bad file is rejected as a whole.
    for (const auto& [name, link] : model->links_)
      if (m.linkIndex(name) < 0) readShapes(*link);
    return m;
  }

 private:
  std::string where(const std::string& kind, const std::string& name) const {
    return source_ + ": " + kind + " '" + name + "'";
  }

  void checkJoint(const urdf::Joint& j) const {
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::PRISMATIC) return;
    if (!j.limits) throw ArmError(where("joint", j.name) + ": missing <limit>");
    const double lo = j.limits->lower, hi = j.limits->upper;
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
      std::ostringstream s;
      s << where("joint", j.name) << ": limit lower " << lo << " > upper " << hi;
      if (!std::isfinite(lo) || !std::isfinite(hi)) s << " or not finite";
      throw ArmError(s.str());
    }
  }

  KinematicJoint toJoint(const urdf::Joint& u) const {
    KinematicJoint j;
    j.name = u.name;
    j.origin = toEigen(u.parent_to_joint_origin_transform);
    switch (u.type) {
      case urdf::Joint::REVOLUTE:
        j.type = KinematicJoint::Type::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = KinematicJoint::Type::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = KinematicJoint::Type::Prismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = KinematicJoint::Type::Fixed;
        return j;
      default:
        throw ArmError(where("joint", u.name) +
                       ": unsupported type (need revolute, continuous, prismatic or fixed)");
    }
    const Eigen::Vector3d axis(u.axis.x, u.axis.y, u.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-12)
      throw ArmError(where("joint", u.name) + ": zero or invalid axis");
    j.axis = axis.normalized();
    if (j.type == KinematicJoint::Type::Continuous) {
      j.lower = -M_PI;
      j.upper = M_PI;
    } else {
      j.lower = u.limits->lower;
      j.upper = u.limits->upper;
    }
    return j;
  }

  std::vector<CollisionShape> readShapes(const urdf::Link& link) const {
    std::vector<CollisionShape> shapes;
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry)
        throw ArmError(where("link", link.name) + ": collision without geometry");
      shapes.push_back(readShape(link.name, *c));
    }
    return shapes;
  }

  CollisionShape readShape(const std::string& linkName, const urdf::Collision& c) const {
    CollisionShape s;
    s.origin = toEigen(c.origin);
    const std::string at = where("link", linkName) + " collision";
    switch (c.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*c.geometry).dim;
        s.type = CollisionShape::Type::Box;
        s.size = Eigen::Vector3d(d.x, d.y, d.z);
        if (!positive(d.x) || !positive(d.y) || !positive(d.z))
          throw ArmError(at + " <box>: size must be positive");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& g = static_cast<const urdf::Cylinder&>(*c.geometry);
        s.type = CollisionShape::Type::Cylinder;
        s.size = Eigen::Vector3d(g.radius, g.length, 0);
        if (!positive(g.radius) || !positive(g.length))
          throw ArmError(at + " <cylinder>: radius and length must be positive");
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& g = static_cast<const urdf::Sphere&>(*c.geometry);
        s.type = CollisionShape::Type::Sphere;
        s.size = Eigen::Vector3d(g.radius, 0, 0);
        if (!positive(g.radius)) throw ArmError(at + " <sphere>: radius must be positive");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& g = static_cast<const urdf::Mesh&>(*c.geometry);
        s.type = CollisionShape::Type::Mesh;
        s.size = Eigen::Vector3d(g.scale.x, g.scale.y, g.scale.z);
        if (!positive(s.size.x()) || !positive(s.size.y()) || !positive(s.size.z()))
          throw ArmError(at + " <mesh> '" + g.filename + "': scale must be positive");
        s.mesh = std::make_shared<const fem::SurfaceMesh>(readMesh(at, g.filename, s.size));
        break;
      }
    }
    return s;
  }

  fem::SurfaceMesh readMesh(const std::string& at, const std::string& filename,
                            const Eigen::Vector3d& scale) const {
    std::string path = filename;
    if (path.rfind("package://", 0) == 0)
      throw ArmError(at + " <mesh> '" + filename +
                     "': package:// names are not supported (use a path relative to the URDF)");
    if (path.rfind("file://", 0) == 0) path = path.substr(7);
    if (path.empty()) throw ArmError(at + " <mesh>: empty filename");
    std::filesystem::path p(path);
    if (p.is_relative()) p = std::filesystem::path(meshDir_) / p;
    fem::SurfaceMesh mesh;
    try {
      mesh = fem::SurfaceMesh::read(p.string());
    } catch (const std::exception& e) {
      throw ArmError(at + " <mesh> '" + filename + "': " + e.what());
    }
    if (mesh.empty()) throw ArmError(at + " <mesh> '" + filename + "': no triangles");
    std::vector<Eigen::Vector3d> v = mesh.vertices();
    for (auto& x : v) x = x.cwiseProduct(scale);
    return fem::SurfaceMesh(std::move(v), mesh.triangles(), mesh.source());
  }

  std::string source_;
  std::string meshDir_;
};

RobotModel RobotModel::readFile(const std::string& path, const std::string& baseLink,
                                const std::string& tipLink) {
  std::string text;
  try {
    text = util::InputFile::readAll(path, util::InputFile::kMaxConfigBytes, "URDF file");
  } catch (const std::exception& e) {
    throw ArmError(e.what());
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse(text, path, baseLink, tipLink, dir.empty() ? "." : dir);
}

RobotModel RobotModel::parse(const std::string& text, const std::string& source,
                             const std::string& baseLink, const std::string& tipLink,
                             const std::string& meshDir) {
  return UrdfReader(source, meshDir).read(text, baseLink, tipLink);
}

int RobotModel::linkIndex(const std::string& name) const {
  for (int i = 0; i < numLinks(); ++i)
    if (linkNames_[i] == name) return i;
  return -1;
}

Eigen::Isometry3d RobotModel::jointMotion(const KinematicJoint& j, double value) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  switch (j.type) {
    case KinematicJoint::Type::Revolute:
    case KinematicJoint::Type::Continuous:
      M.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      break;
    case KinematicJoint::Type::Prismatic:
      M.translation() = value * j.axis;
      break;
    case KinematicJoint::Type::Fixed:
      break;
  }
  return M;
}

void RobotModel::linkPoses(const double* q, Eigen::Isometry3d* poses) const {
  poses[0].setIdentity();
  for (size_t i = 0; i < joints_.size(); ++i) {
    const KinematicJoint& j = joints_[i];
    poses[i + 1] = poses[i] * j.origin;
    if (j.variable >= 0) poses[i + 1] = poses[i + 1] * jointMotion(j, q[j.variable]);
  }
}

Eigen::Isometry3d RobotModel::tipPose(const double* q) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (const KinematicJoint& j : joints_) {
    T = T * j.origin;
    if (j.variable >= 0) T = T * jointMotion(j, q[j.variable]);
  }
  return T;
}

}  // namespace ompl_deform::arm
