#include "ompl_deform/planning/Scene.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/YamlReader.h"

namespace fs = std::filesystem;

namespace ompl_deform::planning {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

using Reader = util::YamlReader;

Eigen::Matrix3d rpyMatrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/** Orientation from `yaw_deg` (any dimension) or `rpy_deg` (dimension 3); identity if none. */
Eigen::Matrix3d readOrientation(const Reader& r, const YAML::Node& node, const std::string& ctx,
                                int dimension) {
  const YAML::Node yaw = node["yaw_deg"];
  const YAML::Node rpy = node["rpy_deg"];
  if (yaw && rpy) r.fail(rpy, ctx + ".rpy_deg", "cannot be given together with yaw_deg");
  if (yaw) return rpyMatrix(0, 0, r.number(yaw, ctx + ".yaw_deg") * kDegToRad);
  if (rpy) {
    if (dimension == 2) r.fail(rpy, ctx + ".rpy_deg", "is for dimension 3 (use yaw_deg)");
    const auto v = r.numbers(rpy, ctx + ".rpy_deg", {3});
    return rpyMatrix(v[0] * kDegToRad, v[1] * kDegToRad, v[2] * kDegToRad);
  }
  return Eigen::Matrix3d::Identity();
}

/** Position [x, y] (dimension 2, z = plane height; obstacles may also give z) or [x, y, z]. */
Eigen::Vector3d readPosition(const Reader& r, const YAML::Node& node, const std::string& key,
                             const Scene& s, bool allowZIn2d) {
  std::vector<double> v;
  if (s.dimension == 3)
    v = r.numbers(node, key, {3});
  else if (allowZIn2d)
    v = r.numbers(node, key, {2, 3});
  else
    v = r.numbers(node, key, {2});
  return {v[0], v[1], v.size() == 3 ? v[2] : s.planeHeight};
}

std::string lowerExtension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

/** Resolved path of the file named by string node \p node; throws if it does not exist. */
std::string existingFile(const Reader& r, const Scene& s, const YAML::Node& node,
                         const std::string& key) {
  const std::string path = s.resolve(r.string(node, key));
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) r.fail(node, key, "names a missing file '" + path + "'");
  return path;
}

void readBounds(const Reader& r, const YAML::Node& node, Scene& s) {
  r.checkKeys(node, "bounds", {"min", "max"});
  const size_t n = static_cast<size_t>(s.dimension);
  const auto lo = r.numbers(r.required(node, "min", "bounds"), "bounds.min", {n});
  const YAML::Node maxNode = r.required(node, "max", "bounds");
  const auto hi = r.numbers(maxNode, "bounds.max", {n});
  for (size_t i = 0; i < n; ++i) {
    if (!(lo[i] < hi[i])) {
      std::ostringstream msg;
      msg << "must exceed bounds.min on axis "
          << "xyz"[i] << " (min " << lo[i] << " >= max " << hi[i] << ")";
      r.fail(maxNode, "bounds.max", msg.str());
    }
    // Distances of larger scenes overflow (1e160 squared is infinite) and any robot scene is
    // far smaller.
    for (const double v : {lo[i], hi[i]})
      if (!(std::abs(v) <= Scene::kMaxCoordinate)) {
        std::ostringstream msg;
        msg << "axis "
            << "xyz"[i] << ": " << v << " is beyond +-" << Scene::kMaxCoordinate << " m";
        r.fail(v == lo[i] ? r.required(node, "min", "bounds") : maxNode,
               v == lo[i] ? "bounds.min" : "bounds.max", msg.str());
      }
    s.boundsMin[i] = lo[i];
    s.boundsMax[i] = hi[i];
  }
  if (s.dimension == 2) {
    s.boundsMin.z() = s.planeHeight - 0.5 * s.extrusionHeight;
    s.boundsMax.z() = s.planeHeight + 0.5 * s.extrusionHeight;
  }
}

/** A non-negative integer below 2^31. */
unsigned count(const Reader& r, const YAML::Node& node, const std::string& key) {
  const int v = r.integer(node, key);
  if (v < 0) r.fail(node, key, "must be >= 0");
  return static_cast<unsigned>(v);
}

void readBodyPoints(const Reader& r, const YAML::Node& node, UrdfRobotSpec& arm) {
  const std::string ctx = "robot.body_points";
  r.checkKeys(node, ctx, {"spacing", "pieces", "max", "end_effector_only"});
  if (const YAML::Node n = node["spacing"]) arm.bodyPointSpacing = r.positive(n, ctx + ".spacing");
  if (const YAML::Node n = node["pieces"]) {
    arm.edgePieces = r.integer(n, ctx + ".pieces");
    if (arm.edgePieces < 1 || arm.edgePieces > 1000)
      r.fail(n, ctx + ".pieces", "must be in [1, 1000]");
  }
  if (const YAML::Node n = node["max"])
    arm.maxBodyPoints = static_cast<int>(count(r, n, ctx + ".max"));
  if (const YAML::Node n = node["end_effector_only"]) {
    const std::string v = r.string(n, ctx + ".end_effector_only");
    if (v != "true" && v != "false") r.fail(n, ctx + ".end_effector_only", "must be true or false");
    arm.bodyPointsAlongShapes = v == "false";
  }
}

void readUrdfRobot(const Reader& r, const YAML::Node& node, Scene& s) {
  r.checkKeys(node, "robot",
              {"type", "file", "base", "tip", "position", "yaw_deg", "rpy_deg", "body_points",
               "disable_collisions"});
  UrdfRobotSpec& arm = s.robot.urdf;
  arm.file = existingFile(r, s, r.required(node, "file", "robot"), "robot.file");
  if (const YAML::Node n = node["base"]) arm.baseLink = r.string(n, "robot.base");
  arm.tipLink = r.string(r.required(node, "tip", "robot"), "robot.tip");
  if (const YAML::Node n = node["position"])
    arm.basePose.translation() = readPosition(r, n, "robot.position", s, false);
  arm.basePose.linear() = readOrientation(r, node, "robot", s.dimension);
  if (const YAML::Node n = node["body_points"]) readBodyPoints(r, n, arm);
  if (const YAML::Node list = node["disable_collisions"]) {
    if (!list.IsSequence())
      r.fail(list, "robot.disable_collisions", "must be a list of [link, link] pairs");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "robot.disable_collisions[" + std::to_string(i) + "]";
      if (!list[i].IsSequence() || list[i].size() != 2)
        r.fail(list[i], key, "must be a pair [link, link]");
      arm.disableCollisions.emplace_back(r.string(list[i][0], key + "[0]"),
                                         r.string(list[i][1], key + "[1]"));
    }
  }
}

void readRobot(const Reader& r, const YAML::Node& node, Scene& s) {
  const YAML::Node typeNode = r.required(node, "type", "robot");
  const std::string type = r.string(typeNode, "robot.type");
  RobotSpec& robot = s.robot;
  if (type == "urdf") {
    if (s.dimension != 3) r.fail(typeNode, "robot.type", "'urdf' needs dimension 3");
    robot.kind = RobotKind::Urdf;
    readUrdfRobot(r, node, s);
    return;
  }
  r.checkKeys(node, "robot", {"type", "radius", "size", "height"});
  std::vector<std::string> keys;  // keys the type takes besides `type`
  if (type == "point") {
    robot.kind = RobotKind::Point;
  } else if (type == "sphere") {
    robot.kind = RobotKind::Sphere;
    keys = {"radius"};
  } else if (type == "disc") {
    if (s.dimension != 2) r.fail(typeNode, "robot.type", "'disc' needs dimension 2");
    robot.kind = RobotKind::Disc;
    keys = {"radius"};
  } else if (type == "rigid_body") {
    if (s.dimension != 3) r.fail(typeNode, "robot.type", "'rigid_body' needs dimension 3");
    robot.kind = RobotKind::RigidBody;
    keys = {"size"};
  } else {
    r.fail(
        typeNode, "robot.type",
        "has an unknown value '" + type + "' (expected point, sphere, disc, rigid_body or urdf)");
  }
  if (s.dimension == 2) keys.push_back("height");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "type" && std::find(keys.begin(), keys.end(), key) == keys.end())
      r.fail(kv.first, "robot." + key,
             "does not apply to robot type '" + type + "' in dimension " +
                 std::to_string(s.dimension));
  }
  if (robot.kind == RobotKind::Sphere || robot.kind == RobotKind::Disc)
    robot.radius = r.positive(r.required(node, "radius", "robot"), "robot.radius");
  if (robot.kind == RobotKind::RigidBody) {
    const YAML::Node sizeNode = r.required(node, "size", "robot");
    const auto v = r.numbers(sizeNode, "robot.size", {3});
    for (double x : v)
      if (!(x > 0)) r.fail(sizeNode, "robot.size", "must have positive entries");
    robot.boxSize = {v[0], v[1], v[2]};
  }
  if (node["height"]) robot.height = r.positive(node["height"], "robot.height");
}

RigidObstacle readObstacle(const Reader& r, const YAML::Node& node, const std::string& ctx,
                           const Scene& s, size_t index) {
  r.checkKeys(node, ctx,
              {"name", "type", "position", "size", "radius", "height", "yaw_deg", "rpy_deg", "file",
               "scale"});
  RigidObstacle o;
  o.name =
      node["name"] ? r.string(node["name"], ctx + ".name") : "obstacle " + std::to_string(index);
  const YAML::Node typeNode = r.required(node, "type", ctx);
  const std::string type = r.string(typeNode, ctx + ".type");
  std::vector<std::string> keys{"name", "type", "position"};
  if (type == "box") {
    o.kind = ShapeKind::Box;
    keys.insert(keys.end(), {"size", "yaw_deg", "rpy_deg"});
  } else if (type == "sphere") {
    o.kind = ShapeKind::Sphere;
    keys.insert(keys.end(), {"radius"});
  } else if (type == "cylinder") {
    o.kind = ShapeKind::Cylinder;
    keys.insert(keys.end(), {"radius", "height", "yaw_deg", "rpy_deg"});
  } else if (type == "mesh") {
    o.kind = ShapeKind::Mesh;
    keys.insert(keys.end(), {"file", "scale", "yaw_deg", "rpy_deg"});
  } else {
    r.fail(typeNode, ctx + ".type",
           "has an unknown value '" + type + "' (expected box, sphere, cylinder or mesh)");
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      r.fail(kv.first, ctx + "." + key, "does not apply to obstacle type '" + type + "'");
  }
  o.pose.translation() =
      readPosition(r, r.required(node, "position", ctx), ctx + ".position", s, true);
  o.pose.linear() = readOrientation(r, node, ctx, s.dimension);
  switch (o.kind) {
    case ShapeKind::Box: {
      const YAML::Node sizeNode = r.required(node, "size", ctx);
      auto v = s.dimension == 2 ? r.numbers(sizeNode, ctx + ".size", {2, 3})
                                : r.numbers(sizeNode, ctx + ".size", {3});
      if (v.size() == 2) v.push_back(s.extrusionHeight);
      for (double x : v)
        if (!(x > 0)) r.fail(sizeNode, ctx + ".size", "must have positive entries");
      o.size = {v[0], v[1], v[2]};
      break;
    }
    case ShapeKind::Sphere:
      o.radius = r.positive(r.required(node, "radius", ctx), ctx + ".radius");
      break;
    case ShapeKind::Cylinder:
      o.radius = r.positive(r.required(node, "radius", ctx), ctx + ".radius");
      if (s.dimension == 2 && !node["height"])
        o.height = s.extrusionHeight;
      else
        o.height = r.positive(r.required(node, "height", ctx), ctx + ".height");
      break;
    case ShapeKind::Mesh: {
      const YAML::Node fileNode = r.required(node, "file", ctx);
      const std::string path = existingFile(r, s, fileNode, ctx + ".file");
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (const YAML::Node sc = node["scale"]) {
        if (sc.IsSequence()) {
          const auto v = r.numbers(sc, ctx + ".scale", {3});
          scale = {v[0], v[1], v[2]};
          if (!(scale.minCoeff() > 0)) r.fail(sc, ctx + ".scale", "must have positive entries");
        } else {
          scale.setConstant(r.positive(sc, ctx + ".scale"));
        }
      }
      fem::SurfaceMesh mesh;
      try {
        mesh = fem::SurfaceMesh::read(path);
      } catch (const std::exception& e) {
        r.fail(fileNode, ctx + ".file", std::string("cannot be read: ") + e.what());
      }
      if (mesh.empty()) r.fail(fileNode, ctx + ".file", "has no triangles ('" + path + "')");
      for (const auto& v : mesh.vertices()) o.vertices.push_back(v.cwiseProduct(scale));
      for (const auto& t : mesh.triangles()) o.triangles.emplace_back(t[0], t[1], t[2]);
      break;
    }
  }
  return o;
}

DeformableInstance readDeformable(const Reader& r, const YAML::Node& node, const std::string& ctx,
                                  const Scene& s) {
  std::vector<std::string> keys{"name", "model", "object", "position", "yaw_deg", "cost_weight"};
  if (s.dimension == 3) keys.push_back("rpy_deg");
  r.checkKeys(node, ctx, keys);
  DeformableInstance d;
  d.name = r.string(r.required(node, "name", ctx), ctx + ".name");
  if (const YAML::Node m = node["model"]) d.modelFile = existingFile(r, s, m, ctx + ".model");
  const YAML::Node objNode = r.required(node, "object", ctx);
  const std::string obj = r.string(objNode, ctx + ".object");
  if (cost::ObjectLibrary::has(obj)) {
    d.object = obj;
  } else {
    d.object = s.resolve(obj);
    std::error_code ec;
    if (!fs::is_regular_file(d.object, ec)) {
      std::string names;
      for (const auto& n : cost::ObjectLibrary::names()) names += (names.empty() ? "" : ", ") + n;
      r.fail(objNode, ctx + ".object",
             "'" + obj + "' is neither a built-in object (" + names + ") nor an existing file ('" +
                 d.object + "')");
    }
  }
  d.pose.translation() =
      readPosition(r, r.required(node, "position", ctx), ctx + ".position", s, false);
  d.pose.linear() = readOrientation(r, node, ctx, s.dimension);
  if (const YAML::Node w = node["cost_weight"]) {
    d.costWeight = r.number(w, ctx + ".cost_weight");
    if (!(d.costWeight >= 0 && d.costWeight <= DeformableInstance::kMaxCostWeight))
      r.fail(w, ctx + ".cost_weight",
             "must be in [0, " +
                 std::to_string(static_cast<int>(DeformableInstance::kMaxCostWeight)) +
                 "] (larger weights would overflow the objective)");
  }
  return d;
}

/** Number of state values of the scene's robot: R2 2, SE2 3, R3 3, SE3 7. */
size_t stateSize(const Scene& s) {
  if (s.robot.kind == RobotKind::RigidBody) return 7;
  if (s.robot.kind == RobotKind::Disc) return 3;
  return s.dimension == 2 ? 2 : 3;
}

std::vector<double> readState(const Reader& r, const YAML::Node& node, const std::string& key,
                              const Scene& s) {
  if (s.robot.kind == RobotKind::Urdf) {  // joint values; their count is the arm's to check
    if (!node.IsSequence() || node.size() == 0) r.fail(node, key, "must be a list of joint values");
    std::vector<double> q;
    for (std::size_t i = 0; i < node.size(); ++i)
      q.push_back(r.number(node[i], key + "[" + std::to_string(i) + "]"));
    return q;
  }
  const auto v = r.numbers(node, key, {stateSize(s)});
  for (int i = 0; i < s.dimension; ++i) {
    if (v[i] < s.boundsMin[i] || v[i] > s.boundsMax[i]) {
      std::ostringstream msg;
      msg << "is outside the bounds: "
          << "xyz"[i] << " = " << v[i] << " not in [" << s.boundsMin[i] << ", " << s.boundsMax[i]
          << "]";
      r.fail(node, key, msg.str());
    }
  }
  if (v.size() == 7 && Eigen::Vector4d(v[3], v[4], v[5], v[6]).norm() < 1e-9)
    r.fail(node, key, "has a zero quaternion (qx qy qz qw)");
  return v;
}

/** Rest surface of a deformable's object in the object frame. */
void restSurface(const DeformableInstance& d, const Scene& s, RigidObstacle& o) {
  try {
    if (cost::ObjectLibrary::has(d.object)) {
      const cost::DeformableObject obj = cost::ObjectLibrary::make(d.object);
      o.vertices = obj.mesh.nodes();
      for (const auto& t : obj.mesh.surface()) o.triangles.emplace_back(t[0], t[1], t[2]);
      return;
    }
    const std::string ext = lowerExtension(d.object);
    if (ext == ".obj" || ext == ".stl") {
      // The exact surface, centred like ObjectLibrary::fromFile centres its voxel mesh.
      const fem::SurfaceMesh mesh = fem::SurfaceMesh::read(d.object);
      const auto [lo, hi] = mesh.bounds();
      const Eigen::Vector3d c = 0.5 * (lo + hi);
      for (const auto& v : mesh.vertices()) o.vertices.push_back(v - c);
      for (const auto& t : mesh.triangles()) o.triangles.emplace_back(t[0], t[1], t[2]);
      return;
    }
    const cost::DeformableObject obj =
        cost::ObjectLibrary::fromFile(d.object, fem::Material{}, cost::AnchorRule::None);
    o.vertices = obj.mesh.nodes();
    for (const auto& t : obj.mesh.surface()) o.triangles.emplace_back(t[0], t[1], t[2]);
  } catch (const std::exception& e) {
    throw PlanningError((s.source.empty() ? std::string("scene") : s.source) +
                        ": rigid view of deformable '" + d.name + "': " + e.what());
  }
}

/** Scene::parse() without the translation of reader errors into PlanningError. */
Scene parseYaml(const std::string& text, const std::string& sourceName) {
  const Reader r(sourceName);
  const YAML::Node root = r.parse(text);
  if (!root || root.IsNull()) throw PlanningError(sourceName + ": empty scene file");
  r.checkKeys(root, "",
              {"dimension", "bounds", "plane_height", "extrusion_height", "robot", "obstacles",
               "deformables", "start", "goal", "goal_tolerance", "map", "roadmap"});
  Scene s;
  s.source = sourceName;
  const YAML::Node dimNode = r.required(root, "dimension", "");
  s.dimension = r.integer(dimNode, "dimension");
  if (s.dimension != 2 && s.dimension != 3)
    r.fail(dimNode, "dimension", "must be 2 or 3 (got " + dimNode.Scalar() + ")");
  if (const YAML::Node n = root["plane_height"]) {
    if (s.dimension != 2) r.fail(n, "plane_height", "is for dimension 2");
    s.planeHeight = r.number(n, "plane_height");
  }
  if (const YAML::Node n = root["extrusion_height"]) {
    if (s.dimension != 2) r.fail(n, "extrusion_height", "is for dimension 2");
    s.extrusionHeight = r.positive(n, "extrusion_height");
  }
  if (const YAML::Node n = root["map"]) {
    if (s.dimension != 2) r.fail(n, "map", "is for dimension 2");
    s.map = existingFile(r, s, n, "map");
  }
  readBounds(r, r.required(root, "bounds", ""), s);
  readRobot(r, r.required(root, "robot", ""), s);
  if (const YAML::Node obs = root["obstacles"]) {
    if (!obs.IsSequence()) r.fail(obs, "obstacles", "must be a list");
    for (size_t i = 0; i < obs.size(); ++i)
      s.obstacles.push_back(readObstacle(r, obs[i], "obstacles[" + std::to_string(i) + "]", s, i));
  }
  if (const YAML::Node defs = root["deformables"]) {
    if (!defs.IsSequence()) r.fail(defs, "deformables", "must be a list");
    std::set<std::string> names;
    for (size_t i = 0; i < defs.size(); ++i) {
      const std::string ctx = "deformables[" + std::to_string(i) + "]";
      s.deformables.push_back(readDeformable(r, defs[i], ctx, s));
      if (!names.insert(s.deformables.back().name).second)
        r.fail(defs[i]["name"], ctx + ".name",
               "repeats the deformable name '" + s.deformables.back().name + "'");
    }
  }
  if (const YAML::Node n = root["roadmap"]) {
    r.checkKeys(n, "roadmap", {"milestones", "neighbors", "edge_checks"});
    if (n["milestones"]) s.roadmap.milestones = count(r, n["milestones"], "roadmap.milestones");
    if (n["neighbors"]) s.roadmap.neighbors = count(r, n["neighbors"], "roadmap.neighbors");
    if (n["edge_checks"]) s.roadmap.edgeChecks = count(r, n["edge_checks"], "roadmap.edge_checks");
  }
  s.start = readState(r, r.required(root, "start", ""), "start", s);
  s.goal = readState(r, r.required(root, "goal", ""), "goal", s);
  if (const YAML::Node n = root["goal_tolerance"])
    s.goalTolerance = r.positive(n, "goal_tolerance");
  return s;
}

}  // namespace

Scene Scene::read(const std::string& path) {
  std::string text;
  try {
    text = util::InputFile::readAll(path, util::InputFile::kMaxConfigBytes, "scene file");
  } catch (const util::IoError& e) {
    throw PlanningError(e.what());
  }
  return parse(text, path);
}

Scene Scene::parse(const std::string& text, const std::string& sourceName) {
  return util::rethrowAs<PlanningError>([&] { return parseYaml(text, sourceName); });
}

std::string Scene::resolve(const std::string& file) const {
  fs::path p(file);
  if (p.is_relative() && !source.empty()) p = fs::path(source).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

Scene Scene::rigidView() const {
  Scene s = withoutDeformables();
  for (const auto& d : deformables) {
    RigidObstacle o;
    o.name = "deformable " + d.name;
    o.kind = ShapeKind::Mesh;
    o.pose = d.pose;
    restSurface(d, *this, o);
    s.obstacles.push_back(std::move(o));
  }
  return s;
}

Scene Scene::withoutDeformables() const {
  Scene s = *this;
  s.deformables.clear();
  return s;
}

}  // namespace ompl_deform::planning
