#include "ompl_deform/estimation/JointEstimator.h"

#include <Eigen/Dense>
#include <cmath>
#include <memory>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/SampleObjective.h"

namespace ompl_deform::estimation {

namespace {

// Objective of every sample at one parameter point, with the linearisation: normal
// equations in (ln E, nu) with each sample's local parameters (rigid motion w, t of the
// registration and two contact offsets) eliminated.
using Local = Eigen::Matrix<double, 8, 1>;
struct SampleBlock {
  Eigen::Matrix<double, 8, 2> Hlp = Eigen::Matrix<double, 8, 2>::Zero();
  Eigen::Matrix<double, 8, 8> Hll = Eigen::Matrix<double, 8, 8>::Zero();
  Local gl = Local::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();  // contact axes
};
struct Linearisation {
  double cost = 0;       // sum of squared point residuals over all samples
  double meanError = 0;  // mean of the per-sample Eq. 4.5 errors
  Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Jtr = Eigen::Vector2d::Zero();
  long long rows = 0;
  std::vector<SampleBlock> blocks;
};

class Problem {
 public:
  Problem(const ProbeModel& model, const std::vector<Sample>& samples, const SurfaceError& error,
          bool contacts)
      : model_(model), contacts_(contacts) {
    if (samples.empty()) throw EstimationError("joint estimate: no samples");
    for (const Sample& s : samples)
      objectives_.push_back(std::make_unique<SampleObjective>(model, s, error));
  }
  std::vector<std::unique_ptr<SampleObjective>>& objectives() { return objectives_; }

  // Objective at (E, nu); with jacobian also the reduced normal equations.
  Linearisation evaluate(double E, double nu, bool jacobian, int& solves) {
    Linearisation L;
    for (auto& obj : objectives_) {
      const int before = obj->solves();
      const Eigen::VectorXd Q = obj->displacement(E, nu);
      std::vector<Eigen::Vector3d> simulated;
      const SurfaceError::Result r = obj->evaluate(E, nu, &simulated);
      L.cost += r.error * static_cast<double>(obj->sample().points.size());
      L.meanError += r.error / static_cast<double>(objectives_.size());
      L.rows += 3 * static_cast<long long>(obj->sample().points.size());
      solves += obj->solves() - before;
      if (jacobian) L.blocks.push_back(linearise(*obj, E, nu, Q, r, simulated, L, solves));
    }
    return L;
  }

 private:
  SampleBlock linearise(SampleObjective& obj, double E, double nu, const Eigen::VectorXd& Q,
                        const SurfaceError::Result& r,
                        const std::vector<Eigen::Vector3d>& simulated, Linearisation& L,
                        int& solves) {
    SampleBlock B;
    const Eigen::VectorXd dLnE = model_.surfaceDisplacements(-Q);
    const Eigen::VectorXd dNu = model_.surfaceDisplacements(model_.nuSensitivity(E, nu, Q));
    ++solves;
    Eigen::VectorXd dU, dV;
    if (contacts_) {
      // Contact offsets along two axes perpendicular to the force; the barycentric load is
      // linear in the contact point within a triangle, so the central difference is exact.
      const Eigen::Vector3d d = obj.sample().force.normalized();
      B.u = d.unitOrthogonal();
      B.v = d.cross(B.u);
      const double h = 1e-6;
      auto loadDerivative = [&](const Eigen::Vector3d& axis) {
        const Eigen::VectorXd lp =
            model_.contactLoad(obj.contact() + h * axis, obj.sample().force, obj.sample().name);
        const Eigen::VectorXd lm =
            model_.contactLoad(obj.contact() - h * axis, obj.sample().force, obj.sample().name);
        return model_.surfaceDisplacements(model_.solveLoads(E, nu, (lp - lm) / (2 * h)));
      };
      dU = loadDerivative(B.u);
      dV = loadDerivative(B.v);
      solves += 2;
    }
    Eigen::Matrix2d Hpp = Eigen::Matrix2d::Zero();
    Eigen::Vector2d gp = Eigen::Vector2d::Zero();
    const auto& pts = obj.sample().points;
    for (size_t i = 0; i < pts.size(); ++i) {
      const int j = r.icp.correspondences[i];
      const Eigen::Vector3d x = r.icp.transform * pts[i];
      const Eigen::Vector3d res = x - simulated[j];
      Eigen::Matrix<double, 3, 2> Jp;  // d res / d(ln E, nu) = -d q_j / d(ln E, nu)
      Jp.col(0) = -dLnE.segment<3>(3 * j);
      Jp.col(1) = -dNu.segment<3>(3 * j);
      Eigen::Matrix<double, 3, 8> Jl = Eigen::Matrix<double, 3, 8>::Zero();
      Jl.leftCols<3>() << 0, x.z(), -x.y(), -x.z(), 0, x.x(), x.y(), -x.x(), 0;  // w x x
      Jl.middleCols<3>(3).setIdentity();                                         // t
      if (contacts_) {
        Jl.col(6) = -dU.segment<3>(3 * j);
        Jl.col(7) = -dV.segment<3>(3 * j);
      }
      Hpp += Jp.transpose() * Jp;
      gp += Jp.transpose() * res;
      B.Hlp += Jl.transpose() * Jp;
      B.Hll += Jl.transpose() * Jl;
      B.gl += Jl.transpose() * res;
    }
    if (!contacts_) B.Hll.bottomRightCorner<2, 2>().setIdentity();  // offsets fixed at zero
    const Eigen::LDLT<Eigen::Matrix<double, 8, 8>> ll(B.Hll);
    L.JtJ += Hpp - B.Hlp.transpose() * ll.solve(B.Hlp);
    L.Jtr += gp - B.Hlp.transpose() * ll.solve(B.gl);
    return B;
  }

  const ProbeModel& model_;
  bool contacts_;
  std::vector<std::unique_ptr<SampleObjective>> objectives_;
};

// 95 % half widths from sigma^2 (J^T J)^-1 with sigma^2 = cost / (rows - 2), and the mse.
void fillIntervals(const Linearisation& L, Estimate& est) {
  const Eigen::Matrix2d cov =
      L.JtJ.inverse() * (L.cost / std::max<double>(1.0, static_cast<double>(L.rows - 2)));
  est.youngsModulusHalfWidth = 1.96 * est.youngsModulus * std::sqrt(std::max(0.0, cov(0, 0)));
  est.poissonRatioHalfWidth = 1.96 * std::sqrt(std::max(0.0, cov(1, 1)));
  est.mse = L.meanError;
}

}  // namespace

JointEstimator::JointEstimator(const Options& options) : options_(options) {
  checkEstimatorStart("joint estimate", options.initialE, options.initialNu, options.nuMin,
                      options.nuMax, options.maxIterations);
  if (!(options.maxContactStep > 0))
    throw EstimationError("joint estimate: maxContactStep must be > 0");
  TrimmedIcp check(options.icp);
}

Estimate JointEstimator::estimate(const ProbeModel& model, const std::vector<Sample>& samples,
                                  const Progress& progress) const {
  const SurfaceError error(options_.icp);
  Problem problem(model, samples, error, options_.refineContacts);
  Estimate est;
  double lnE = std::log(options_.initialE), nu = options_.initialNu;
  Linearisation L = problem.evaluate(std::exp(lnE), nu, true, est.solves);
  double lambda = 1e-3;
  for (est.iterations = 1; est.iterations <= options_.maxIterations; ++est.iterations) {
    bool accepted = false;
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    for (int tries = 0; tries < 20 && !accepted; ++tries) {
      Eigen::Matrix2d A = L.JtJ;
      A.diagonal() *= 1 + lambda;
      step = A.ldlt().solve(-L.Jtr);
      if (!step.allFinite()) break;
      const double trialLnE = lnE + std::clamp(step[0], -1.0, 1.0);
      const double trialNu = std::clamp(nu + step[1], options_.nuMin, options_.nuMax);
      step = Eigen::Vector2d(trialLnE - lnE, trialNu - nu);
      // The contact offsets that go with the step (back-substitution of the elimination).
      std::vector<Eigen::Vector3d> previous;
      auto& objectives = problem.objectives();
      if (options_.refineContacts)
        for (size_t s = 0; s < objectives.size(); ++s) {
          const SampleBlock& B = L.blocks[s];
          const Local dl = -B.Hll.ldlt().solve(B.gl + B.Hlp * step);
          Eigen::Vector3d move = dl[6] * B.u + dl[7] * B.v;
          if (move.norm() > options_.maxContactStep) move *= options_.maxContactStep / move.norm();
          previous.push_back(objectives[s]->contact());
          try {
            objectives[s]->setContact(objectives[s]->contact() + move);
          } catch (const EstimationError&) {
            // The move would leave the surface: keep this sample's contact point.
          }
        }
      const Linearisation T = problem.evaluate(std::exp(trialLnE), trialNu, false, est.solves);
      if (T.cost > L.cost)
        for (size_t s = 0; s < previous.size(); ++s) objectives[s]->setContact(previous[s]);
      if (T.cost <= L.cost) {
        lnE = trialLnE;
        nu = trialNu;
        lambda = std::max(lambda / 10, 1e-12);
        accepted = true;
      } else {
        lambda *= 10;
      }
    }
    const bool small =
        std::abs(step[0]) < options_.stepTolerance && std::abs(step[1]) < options_.stepTolerance;
    if (accepted) L = problem.evaluate(std::exp(lnE), nu, true, est.solves);
    est.history.emplace_back(std::exp(lnE), nu, L.meanError);
    if (progress) progress(est.iterations, std::exp(lnE), nu, L.meanError);
    if (!accepted || small) {
      est.converged = true;
      break;
    }
  }
  est.iterations = std::min(est.iterations, options_.maxIterations);
  est.youngsModulus = std::exp(lnE);
  est.poissonRatio = nu;
  fillIntervals(L, est);
  return est;
}

void JointEstimator::intervals(const ProbeModel& model, const std::vector<Sample>& samples,
                               Estimate& est) const {
  const SurfaceError error(options_.icp);
  Problem problem(model, samples, error, options_.refineContacts);
  int solves = 0;
  fillIntervals(problem.evaluate(est.youngsModulus, est.poissonRatio, true, solves), est);
}

}  // namespace ompl_deform::estimation
