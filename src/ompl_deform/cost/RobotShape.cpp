#include "ompl_deform/cost/RobotShape.h"
#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/util/NumberParser.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ompl_deform::cost {

namespace {
void requirePositive(double v, const std::string& what) {
  if (!(v > 0) || !std::isfinite(v)) throw CostError(what + " must be finite and > 0");
}
}  // namespace

RobotShape RobotShape::sphere(double radius) {
  requirePositive(radius, "robot sphere radius");
  RobotShape s;
  s.type_ = Type::Sphere;
  s.radius_ = radius;
  return s;
}

RobotShape RobotShape::cylinder(double radius, double zMin, double zMax) {
  requirePositive(radius, "robot cylinder radius");
  if (!(zMax > zMin) || !std::isfinite(zMin) || !std::isfinite(zMax))
    throw CostError("robot cylinder needs finite zMin < zMax");
  RobotShape s;
  s.type_ = Type::Cylinder;
  s.radius_ = radius;
  s.zMin_ = zMin;
  s.zMax_ = zMax;
  return s;
}

RobotShape RobotShape::box(const Eigen::Vector3d& halfExtents) {
  for (int a = 0; a < 3; ++a) requirePositive(halfExtents[a], "robot box half extent");
  RobotShape s;
  s.type_ = Type::Box;
  s.half_ = halfExtents;
  return s;
}

RobotShape RobotShape::capsule(double radius, double halfLength) {
  requirePositive(radius, "robot capsule radius");
  if (!(halfLength >= 0) || !std::isfinite(halfLength))
    throw CostError("robot capsule half length must be finite and >= 0");
  RobotShape s;
  s.type_ = Type::Capsule;
  s.radius_ = radius;
  s.zMin_ = -halfLength;
  s.zMax_ = halfLength;
  return s;
}

RobotShape RobotShape::parse(const std::string& spec, const std::string& field) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  auto num = [&](size_t i) {
    double v = 0;  // infinities reach the shape's own checks
    if (util::NumberParser::parseDouble(parts.at(i), v, true) != util::NumberParser::Status::Ok)
      throw CostError(field + ": '" + spec + "': expected a number in position " +
                      std::to_string(i));
    return v;
  };
  try {
    if (!parts.empty() && parts[0] == "sphere" && parts.size() == 2) return sphere(num(1));
    if (!parts.empty() && parts[0] == "cylinder" && parts.size() == 4)
      return cylinder(num(1), num(2), num(3));
    if (!parts.empty() && parts[0] == "box" && parts.size() == 4)
      return box({num(1), num(2), num(3)});
    if (!parts.empty() && parts[0] == "capsule" && parts.size() == 3)
      return capsule(num(1), num(2));
  } catch (const CostError& e) {
    const std::string what = e.what();
    throw CostError(what.rfind(field, 0) == 0 ? what : field + ": " + what);
  }
  throw CostError(field + ": unknown robot shape '" + spec +
                  "' (use sphere:R, cylinder:R:ZMIN:ZMAX, box:HX:HY:HZ or capsule:R:H)");
}

std::string RobotShape::toString() const {
  std::ostringstream s;
  s.precision(17);
  if (type_ == Type::Sphere) s << "sphere:" << radius_;
  if (type_ == Type::Cylinder) s << "cylinder:" << radius_ << ":" << zMin_ << ":" << zMax_;
  if (type_ == Type::Box) s << "box:" << half_.x() << ":" << half_.y() << ":" << half_.z();
  if (type_ == Type::Capsule) s << "capsule:" << radius_ << ":" << zMax_;
  return s.str();
}

double RobotShape::boundingRadius() const {
  if (type_ == Type::Sphere) return radius_;
  if (type_ == Type::Cylinder)
    return std::hypot(radius_, std::max(std::abs(zMin_), std::abs(zMax_)));
  if (type_ == Type::Capsule) return zMax_ + radius_;
  return half_.norm();
}

Eigen::Vector3d RobotShape::halfExtents() const {
  if (type_ == Type::Sphere) return Eigen::Vector3d::Constant(radius_);
  if (type_ == Type::Cylinder)
    return {radius_, radius_, std::max(std::abs(zMin_), std::abs(zMax_))};
  if (type_ == Type::Capsule) return {radius_, radius_, zMax_ + radius_};
  return half_;
}

std::pair<double, double> RobotShape::zRange() const {
  if (type_ == Type::Cylinder) return {zMin_, zMax_};
  const double h = halfExtents().z();
  return {-h, h};
}

double RobotShape::planarRadius() const {
  if (type_ == Type::Box) return half_.head<2>().norm();
  return radius_;
}

bool RobotShape::pushOut(Eigen::Vector3d& p, Eigen::Vector3d* normal) const {
  Eigen::Vector3d n;
  if (type_ == Type::Sphere) {
    const double d = p.norm();
    if (d >= radius_) return false;
    n = d > 1e-12 ? Eigen::Vector3d(p / d) : Eigen::Vector3d::UnitX();
    p = radius_ * n;
  } else if (type_ == Type::Cylinder) {
    if (p.z() <= zMin_ || p.z() >= zMax_) return false;
    const double r = p.head<2>().norm();
    if (r >= radius_) return false;
    // Leave through the nearest of the mantle, the top and the bottom cap.
    const double side = radius_ - r, top = zMax_ - p.z(), bottom = p.z() - zMin_;
    if (side <= top && side <= bottom) {
      n = r > 1e-12 ? Eigen::Vector3d(p.x() / r, p.y() / r, 0) : Eigen::Vector3d::UnitX();
      p.head<2>() = radius_ * n.head<2>();
    } else {
      n = Eigen::Vector3d(0, 0, top < bottom ? 1 : -1);
      p.z() = top < bottom ? zMax_ : zMin_;
    }
  } else if (type_ == Type::Capsule) {
    // Leave radially from the closest point of the segment.
    const Eigen::Vector3d axis(0, 0, std::clamp(p.z(), zMin_, zMax_));
    const Eigen::Vector3d d = p - axis;
    const double r = d.norm();
    if (r >= radius_) return false;
    n = r > 1e-12 ? Eigen::Vector3d(d / r) : Eigen::Vector3d::UnitX();
    p = axis + radius_ * n;
  } else {
    const Eigen::Vector3d gap = half_ - p.cwiseAbs();
    if ((gap.array() <= 0).any()) return false;
    int axis;
    gap.minCoeff(&axis);
    n = Eigen::Vector3d::Zero();
    n[axis] = p[axis] >= 0 ? 1 : -1;
    p[axis] = n[axis] * half_[axis];
  }
  if (normal) *normal = n;
  return true;
}

}  // namespace ompl_deform::cost
