#include "ompl_deform/gp/Strategy.h"

#include <algorithm>
#include <cctype>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

std::string toString(Strategy s) {
  switch (s) {
    case Strategy::Full:
      return "gpf";
    case Strategy::Decomposition:
      return "gpd";
    case Strategy::LocalOptimisation:
      return "gpo";
    case Strategy::InverseDistance:
      return "idw";
  }
  return "?";
}

Strategy strategyFromString(const std::string& s) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  if (l == "gpf") return Strategy::Full;
  if (l == "gpd") return Strategy::Decomposition;
  if (l == "gpo") return Strategy::LocalOptimisation;
  if (l == "idw") return Strategy::InverseDistance;
  throw GpError("unknown strategy '" + s + "' (gpf, gpd, gpo, idw)");
}

}  // namespace ompl_deform::gp
