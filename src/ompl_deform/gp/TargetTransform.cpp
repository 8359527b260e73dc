#include "ompl_deform/gp/TargetTransform.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

TargetTransform::TargetTransform(Kind kind, double scale, BackTransform back)
    : kind_(kind), scale_(kind == Kind::None ? 1.0 : scale), back_(back) {
  if (kind_ == Kind::Log && !(scale_ > 0 && std::isfinite(scale_)))
    throw GpError("option 'target_scale' of the log target must be finite and > 0, got " +
                  std::to_string(scale));
}

TargetTransform::Kind TargetTransform::kindFromString(const std::string& s) {
  if (s == "none") return Kind::None;
  if (s == "log") return Kind::Log;
  throw GpError("option 'target' must be 'none' or 'log', got '" + s + "'");
}

TargetTransform::BackTransform TargetTransform::backTransformFromString(const std::string& s) {
  if (s == "median") return BackTransform::Median;
  if (s == "mean") return BackTransform::Mean;
  throw GpError("option 'back_transform' must be 'median' or 'mean', got '" + s + "'");
}

TargetTransform TargetTransform::fit(const std::string& target, const std::string& back,
                                     const Eigen::VectorXd& costs, double scale) {
  const Kind kind = kindFromString(target);
  const BackTransform b = backTransformFromString(back);
  if (kind == Kind::None) return TargetTransform(kind, 1.0, b);
  if (scale <= 0) {
    std::vector<double> pos;
    for (Eigen::Index i = 0; i < costs.size(); ++i) {
      if (costs[i] < 0)
        throw GpError("option 'target' = 'log' needs non-negative costs, row " + std::to_string(i) +
                      " has " + std::to_string(costs[i]));
      if (costs[i] > 0) pos.push_back(costs[i]);
    }
    if (pos.empty()) throw GpError("option 'target' = 'log': no training cost is positive");
    const std::size_t h = pos.size() / 2;
    std::nth_element(pos.begin(), pos.begin() + h, pos.end());
    scale = pos[h];
    if (pos.size() % 2 == 0)
      scale = 0.5 * (scale + *std::max_element(pos.begin(), pos.begin() + h));
  }
  return TargetTransform(kind, scale, b);
}

double TargetTransform::forward(double y) const {
  return kind_ == Kind::Log ? std::log1p(y / scale_) : y;
}

}  // namespace ompl_deform::gp
