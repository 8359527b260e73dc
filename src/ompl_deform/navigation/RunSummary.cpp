#include "ompl_deform/navigation/RunSummary.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace ompl_deform::navigation {

RunSummary RunSummary::of(const std::vector<NavigationSimulation::Run>& runs) {
  RunSummary s;
  s.runs = static_cast<unsigned>(runs.size());
  double timeSum = 0;
  for (const auto& r : runs) {
    s.reached += r.reachedGoal;
    s.collisions += r.collisions;
    s.runsWithCollision += r.collisions > 0;
    s.stops += r.stops;
    s.needlessStops += r.needlessStops;
    s.runsWithNeedlessStop += r.needlessStops > 0;
    s.replans += r.replans;
    if (r.reachedGoal) {
      timeSum += r.time;
      s.maxTime = std::max(s.maxTime, r.time);
    }
    s.curtainError += r.curtainError;
    s.curtainErrorAllBeams += r.curtainErrorAllBeams;
    s.curtainMaxError = std::max(s.curtainMaxError, r.curtainMaxError);
    s.curtainMaxErrorAllBeams = std::max(s.curtainMaxErrorAllBeams, r.curtainMaxErrorAllBeams);
    s.deformableHits += r.deformableHits;
    s.deformableBeams += r.deformableBeams;
    s.falseDeformable += r.falseDeformable;
    s.otherBeams += r.otherBeams;
  }
  if (s.reached > 0) s.meanTime = timeSum / s.reached;
  if (s.runs > 0) {
    s.curtainError /= s.runs;
    s.curtainErrorAllBeams /= s.runs;
  }
  return s;
}

std::string RunSummary::header() {
  std::ostringstream o;
  o << std::left << std::setw(24) << "scenario" << std::right << std::setw(6) << "runs"
    << std::setw(6) << "goal" << std::setw(7) << "coll." << std::setw(7) << "stops" << std::setw(10)
    << "needless" << std::setw(8) << "replans" << std::setw(14) << "time s (max)" << std::setw(20)
    << "loc. err. filtered" << std::setw(20) << "loc. err. all beams" << std::setw(10) << "def. ok"
    << std::setw(10) << "false def.";
  return o.str();
}

std::string RunSummary::row(const std::string& label) const {
  auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * a / b : 0.0; };
  auto pair = [](double a, double b, int precision) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(precision) << a << " (" << b << ")";
    return o.str();
  };
  std::ostringstream needless;
  needless << runsWithNeedlessStop << " " << std::fixed << std::setprecision(0)
           << pct(runsWithNeedlessStop, runs) << "%";
  std::ostringstream o;
  o << std::left << std::setw(24) << label << std::right << std::setw(6) << runs << std::setw(6)
    << reached << std::setw(7) << collisions << std::setw(7) << stops << std::setw(10)
    << needless.str() << std::setw(8) << replans << std::setw(14) << pair(meanTime, maxTime, 1)
    << std::setw(20) << pair(curtainError, curtainMaxError, 3) << std::setw(20)
    << pair(curtainErrorAllBeams, curtainMaxErrorAllBeams, 3) << std::fixed << std::setprecision(1)
    << std::setw(9) << pct(deformableHits, deformableBeams) << "%" << std::setw(9)
    << pct(falseDeformable, otherBeams) << "%";
  return o.str();
}

}  // namespace ompl_deform::navigation
