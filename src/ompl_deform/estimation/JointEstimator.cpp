#include "ompl_deform/estimation/JointEstimator.h"

#include <Eigen/Dense>
#include <cmath>
#include <memory>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/SampleObjective.h"

namespace ompl_deform::estimation {

namespace {

// Objective of every sample at one parameter point, with the linearisation (normal
// equations in (ln E, nu) with each sample's rigid registration eliminated).
struct Linearisation {
  double cost = 0;       // sum of squared point residuals over all samples
  double meanError = 0;  // mean of the per-sample Eq. 4.5 errors
  Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Jtr = Eigen::Vector2d::Zero();
  long long rows = 0;
};

class Problem {
 public:
  Problem(const ProbeModel& model, const std::vector<Sample>& samples, const SurfaceError& error)
      : model_(model), error_(error) {
    if (samples.empty()) throw EstimationError("joint estimate: no samples");
    for (const Sample& s : samples)
      objectives_.push_back(std::make_unique<SampleObjective>(model, s, error));
  }
  // Objective at (E, nu); with jacobian also J^T J and J^T r in (ln E, nu).
  Linearisation evaluate(double E, double nu, bool jacobian, int& solves) {
    Linearisation L;
    for (auto& obj : objectives_) {
      const int before = obj->solves();
      const Eigen::VectorXd Q = obj->displacement(E, nu);
      const PointIndex simulated(model_.surfacePositions(Q));
      const SurfaceError::Result r = error_.evaluate(obj->sample().points, simulated);
      L.cost += r.error * static_cast<double>(obj->sample().points.size());
      L.meanError += r.error / static_cast<double>(objectives_.size());
      L.rows += 3 * static_cast<long long>(obj->sample().points.size());
      if (jacobian) {
        const Eigen::VectorXd dLnE = model_.surfaceDisplacements(-Q);
        const Eigen::VectorXd dNu = model_.surfaceDisplacements(model_.nuSensitivity(E, nu, Q));
        ++solves;
        // Normal equations in (ln E, nu) and a small rigid motion (rotation w, translation t)
        // of the registration; eliminating the rigid block (Schur complement) accounts for the
        // registration following the parameters.
        Eigen::Matrix2d Hpp = Eigen::Matrix2d::Zero();
        Eigen::Matrix<double, 2, 6> Hpr = Eigen::Matrix<double, 2, 6>::Zero();
        Eigen::Matrix<double, 6, 6> Hrr = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Vector2d gp = Eigen::Vector2d::Zero();
        Eigen::Matrix<double, 6, 1> gr = Eigen::Matrix<double, 6, 1>::Zero();
        const auto& pts = obj->sample().points;
        for (size_t i = 0; i < pts.size(); ++i) {
          const int j = r.icp.correspondences[i];
          const Eigen::Vector3d x = r.icp.transform * pts[i];
          const Eigen::Vector3d res = x - simulated.points()[j];
          Eigen::Matrix<double, 3, 2> Jp;  // d res / d(ln E, nu) = -d q_j / d(ln E, nu)
          Jp.col(0) = -dLnE.segment<3>(3 * j);
          Jp.col(1) = -dNu.segment<3>(3 * j);
          Eigen::Matrix<double, 3, 6> Jr;  // d res / d(w, t): w x x + t
          Jr.leftCols<3>() << 0, x.z(), -x.y(), -x.z(), 0, x.x(), x.y(), -x.x(), 0;
          Jr.rightCols<3>().setIdentity();
          Hpp += Jp.transpose() * Jp;
          Hpr += Jp.transpose() * Jr;
          Hrr += Jr.transpose() * Jr;
          gp += Jp.transpose() * res;
          gr += Jr.transpose() * res;
        }
        const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> rr(Hrr);
        L.JtJ += Hpp - Hpr * rr.solve(Hpr.transpose());
        L.Jtr += gp - Hpr * rr.solve(gr);
      }
      solves += obj->solves() - before;
    }
    return L;
  }

 private:
  const ProbeModel& model_;
  const SurfaceError& error_;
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
  TrimmedIcp check(options.icp);
}

Estimate JointEstimator::estimate(const ProbeModel& model, const std::vector<Sample>& samples,
                                  const Progress& progress) const {
  const SurfaceError error(options_.icp);
  Problem problem(model, samples, error);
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
      const Linearisation T = problem.evaluate(std::exp(trialLnE), trialNu, false, est.solves);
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
  Problem problem(model, samples, error);
  int solves = 0;
  fillIntervals(problem.evaluate(est.youngsModulus, est.poissonRatio, true, solves), est);
}

}  // namespace ompl_deform::estimation
