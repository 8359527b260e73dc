// Step throughput of one implicit step: ompl_deform's DynamicSimulator (backward Euler + CG)
// against Bullet 3.24's deformable solver (btDeformableMultiBodyDynamicsWorld with
// btDeformableLinearElasticityForce) on the identical box mesh, material, mass, damping, time
// step, gravity and fixed nodes. Validation comes first: both must give the static sag of the
// same cantilever within 5 % of each other (each settled dynamically at the timed step), and
// ours is also compared with our StaticSolver. Timings are refused when validation fails.
//
// Usage: bench_fem_vs_bullet [--dt S] [--rounds R] [--steps N] [--tol T] [--max-cg K]
//                            [--bullet-tol T] [--bullet-max-iter K] [--newton K]
//                            [--line-search 0|1] [--settle-time S]
//                            [--only ours|bullet|phases] [--profile-steps N]
//   --only ours|bullet  skip validation and just step one solver --profile-steps times
//                       (for perf/callgrind); prints no table.
//   --only phases       split of our step by phase (rotations, assembly, forces, CG).
#include <btBulletDynamicsCommon.h>

#include <CLI/CLI.hpp>

#include "../common/BulletDeformableWorld.h"
#include "../common/StdoutSilencer.h"

#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableLinearElasticityForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemModel.h"
#include "ompl_deform/fem/StaticSolver.h"

namespace fem = ompl_deform::fem;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  double dt = 1e-3;
  int rounds = 5;
  int steps = 200;
  double tol = 1e-6;        // our CG relative residual
  int maxCg = 200;          // our CG iteration cap
  double bulletTol = 0;     // Bullet CG squared relative tolerance; 0 = tol^2 (comparable)
  int bulletMaxIter = 300;  // Bullet's default Krylov iteration cap
  int newton = 1;           // Bullet Newton iterations per step (1 = linearised BE like ours)
  bool lineSearch = false;
  std::string only;
  int profileSteps = 300;
  double settleTime = 4.0;  // max simulated seconds to settle in validation
};

// The benchmark scene: a cantilever of 34 x 5 x 4 cubes of edge 1/32 m (3,400 tets, 1,050
// nodes), fixed at x = 0, sagging in -z under gravity. The dyadic edge makes every node
// coordinate exactly representable in single precision, so Bullet's TetGen parser (which
// reads coordinates with %f) receives the identical nodes.
constexpr double kCell = 1.0 / 32.0;
const Eigen::Vector3i kCells(34, 5, 4);
const Eigen::Vector3d kGravity(0, 0, -9.81);

fem::Material benchMaterial() {
  fem::Material m;
  m.youngsModulus = 1.0e6;  // Pa, soft rubber / stiff foam
  m.poissonRatio = 0.3;
  m.density = 100.0;     // kg/m^3, foam
  m.massDamping = 20.0;  // 1/s: settles the first bending mode (about 1.8 Hz) within ~1 s
  m.stiffnessDamping = 0.0;
  return m;
}

struct Scene {
  fem::TetMeshConstPtr mesh;
  fem::FemModelConstPtr model;
  std::vector<int> fixed;
  std::vector<int> tip;
  double length = 0;
};

Scene makeScene() {
  Scene s;
  const Eigen::Vector3d size = kCell * kCells.cast<double>();
  s.length = size.x();
  s.mesh = std::make_shared<fem::TetMesh>(
      fem::BoxMesher::mesh(size, kCells, Eigen::Vector3d(size.x() / 2, 0, 0)));
  s.model =
      std::make_shared<fem::FemModel>(s.mesh, benchMaterial(), fem::Formulation::Corotational);
  s.fixed = s.mesh->nodesWhere([](const Eigen::Vector3d& p) { return std::abs(p.x()) < 1e-9; });
  s.tip = s.mesh->nodesWhere(
      [&](const Eigen::Vector3d& p) { return std::abs(p.x() - s.length) < 1e-9; });
  return s;
}

/** Mean z displacement of the free end face (negative = down). */
double tipSag(const Scene& s, const Eigen::VectorXd& x) {
  double sum = 0;
  for (int i : s.tip) sum += x[3 * i + 2] - s.mesh->nodes()[i].z();
  return sum / s.tip.size();
}

// ---------------------------------------------------------------------------------- ours
std::unique_ptr<fem::DynamicSimulator> makeOurs(const Scene& s, const Options& o, double tol) {
  fem::DynamicSettings set;
  set.timeStep = o.dt;
  set.integrator = fem::Integrator::BackwardEuler;
  set.gravity = kGravity;
  set.solverTolerance = tol;
  set.maxSolverIterations = o.maxCg;
  auto sim = std::make_unique<fem::DynamicSimulator>(s.model, set);
  sim->fixNodes(s.fixed);
  return sim;
}

// -------------------------------------------------------------------------------- Bullet
/** Bullet's linear elasticity force, counting its force-differential evaluations: one per
    Krylov iteration plus one for the initial residual of each solve. */
class CountingElasticityForce : public btDeformableLinearElasticityForce {
 public:
  using btDeformableLinearElasticityForce::btDeformableLinearElasticityForce;
  void addScaledElasticForceDifferential(btScalar scale, const TVStack& dx, TVStack& df) override {
    ++calls;
    btDeformableLinearElasticityForce::addScaledElasticForceDifferential(scale, dx, df);
  }
  long calls = 0;
};

/** One Bullet deformable world holding the benchmark bar. */
class BulletBar {
 public:
  BulletBar(const Scene& s, const Options& o)
      : dt_(o.dt),
        newton_(o.newton),
        bw_(o.newton, o.bulletMaxIter, o.bulletTol > 0 ? o.bulletTol : o.tol * o.tol) {
    const btVector3 g(kGravity.x(), kGravity.y(), kGravity.z());
    world_->setGravity(g);
    world_->getWorldInfo().m_gravity = g;
    world_->setImplicit(true);
    world_->setLineSearch(o.lineSearch);
    solver_->setImplicit(true);
    solver_->setLineSearch(o.lineSearch);
    // Implicit stepping must use the projection (CG) path: in Bullet 3.24 the default
    // Lagrange-multiplier / conjugate-residual path leaves every node at rest under gravity
    // (even a free-falling cube), so it cannot be validated.
    world_->setUseProjection(true);
    solver_->m_useProjection = true;

    const auto [nodes, ele] = ompl_deform::bench::tetgenText(*s.mesh);
    {
      const ompl_deform::bench::StdoutSilencer
          quiet;  // CreateFromTetGenData prints counts on stdout
      body_ = btSoftBodyHelpers::CreateFromTetGenData(world_->getWorldInfo(), ele.c_str(), nullptr,
                                                      nodes.c_str(), false, false, false);
    }
    btSoftBodyHelpers::generateBoundaryFaces(body_);
    // Identical lumped masses (density * V / 4 per node); fixed nodes get mass 0 (pinned).
    const Eigen::VectorXd& m = s.model->lumpedMass();
    for (int i = 0; i < s.mesh->numNodes(); ++i) body_->setMass(i, m[3 * i]);
    for (int i : s.fixed) body_->setMass(i, 0);
    // Damping only through the Rayleigh terms of the elasticity force, as in ours. (Air drag
    // m_cfg.drag is no substitute under the implicit solver: it settles to a wrong sag.)
    body_->m_cfg.drag = 0;
    body_->m_cfg.kDF = 0;  // friction coefficient; irrelevant without contacts
    body_->m_sleepingThreshold = 0;
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_->addSoftBody(body_);
    gravity_ = std::make_unique<btDeformableGravityForce>(g);
    // Identical Rayleigh damping D = alpha M + beta K (Bullet's damping_alpha, damping_beta).
    const fem::Material mat = s.model->material();
    elastic_ = std::make_unique<CountingElasticityForce>(mat.mu(), mat.lambda(), mat.massDamping,
                                                         mat.stiffnessDamping);
    world_->addForce(body_, gravity_.get());
    world_->addForce(body_, elastic_.get());

    double maxDiff = 0;
    for (int i = 0; i < s.mesh->numNodes(); ++i)
      for (int k = 0; k < 3; ++k)
        maxDiff =
            std::max(maxDiff, std::abs(double(body_->m_nodes[i].m_x[k]) - s.mesh->nodes()[i][k]));
    nodeMismatch_ = maxDiff;
  }
  ~BulletBar() {
    world_->removeSoftBody(body_);
    delete body_;
  }
  /** One implicit step; returns the number of substeps Bullet took (must be 1). */
  int step() {
    ++steps_;
    return world_->stepSimulation(btScalar(dt_), 1, btScalar(dt_));
  }
  /** Mean Krylov iterations per step so far. */
  double krylovIterationsPerStep() const {
    return steps_ ? double(elastic_->calls - steps_ * newton_) / steps_ : 0;
  }
  Eigen::VectorXd positions() const {
    Eigen::VectorXd x(3 * body_->m_nodes.size());
    for (int i = 0; i < body_->m_nodes.size(); ++i)
      for (int k = 0; k < 3; ++k) x[3 * i + k] = body_->m_nodes[i].m_x[k];
    return x;
  }
  bool finite() const {
    for (int i = 0; i < body_->m_nodes.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(double(body_->m_nodes[i].m_x[k]))) return false;
    return true;
  }
  double nodeMismatch() const { return nodeMismatch_; }
  int numTets() const { return body_->m_tetras.size(); }

 private:
  double dt_;
  int newton_;
  long steps_ = 0;
  ompl_deform::bench::BulletDeformableWorld bw_;  // before the bodies: destroyed after them
  btDeformableMultiBodyDynamicsWorld* world_ = bw_.world.get();
  ompl_deform::bench::TunedDeformableSolver* solver_ = bw_.solver.get();
  std::unique_ptr<btDeformableGravityForce> gravity_;
  std::unique_ptr<CountingElasticityForce> elastic_;
  btSoftBody* body_ = nullptr;
  double nodeMismatch_ = 0;
};

// ------------------------------------------------------------------------------- helpers
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/** CPU time of the calling thread in s (excludes time the thread waited for a core). */
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/** Step until the tip sag changes by less than 1e-6 relative over 0.05 s of simulated time. */
template <class StepFn, class SagFn>
double settle(StepFn stepFn, SagFn sagFn, const Options& o, int* stepsOut, bool* ok) {
  const int window = std::max(1, static_cast<int>(std::lround(0.05 / o.dt)));
  const int maxSteps = static_cast<int>(std::lround(o.settleTime / o.dt));
  double prev = 0;
  int n = 0;
  *ok = false;
  while (n < maxSteps) {
    for (int k = 0; k < window; ++k, ++n)
      if (!stepFn()) return NAN;
    const double sag = sagFn();
    if (!std::isfinite(sag)) return NAN;
    if (n > window && std::abs(sag - prev) <= 1e-6 * std::abs(sag)) {
      *ok = true;
      break;
    }
    prev = sag;
  }
  *stepsOut = n;
  return sagFn();
}

/* Command line (CLI11); returns the exit code to stop with, or -1 to run. */
int parse(int argc, char** argv, Options& o) {
  CLI::App app{"bench_fem_vs_bullet: implicit step throughput, ompl_deform FEM vs Bullet " +
               std::to_string(BT_BULLET_VERSION)};
  const auto atLeastOne = CLI::Range(1, 100000000);
  app.add_option("--dt", o.dt, "time step, s")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--rounds", o.rounds, "timing rounds")->check(atLeastOne)->capture_default_str();
  app.add_option("--steps", o.steps, "steps per round")->check(atLeastOne)->capture_default_str();
  app.add_option("--tol", o.tol, "our CG relative residual")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-cg", o.maxCg, "our CG iteration cap")
      ->check(atLeastOne)
      ->capture_default_str();
  app.add_option("--bullet-tol", o.bulletTol, "Bullet CG squared tolerance (0: tol^2)")
      ->capture_default_str();
  app.add_option("--bullet-max-iter", o.bulletMaxIter, "Bullet CG iteration cap")
      ->check(atLeastOne)
      ->capture_default_str();
  app.add_option("--newton", o.newton, "Bullet Newton iterations per step")
      ->check(atLeastOne)
      ->capture_default_str();
  app.add_option("--line-search", o.lineSearch, "Bullet line search 0|1")->capture_default_str();
  app.add_option("--settle-time", o.settleTime, "max simulated seconds to settle in validation")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--only", o.only, "one solver only (profiling)")
      ->check(CLI::IsMember({"ours", "bullet", "phases"}));
  app.add_option("--profile-steps", o.profileSteps, "steps of the phase profile")
      ->check(atLeastOne)
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return -1;
}

}  // namespace

/** Per-phase wall time of our implicit step, measured through the public FemModel API on the
    simulator's own states (the phases of DynamicSimulator::stepBackwardEuler). */
void profilePhases(const Scene& scene, const Options& o) {
  auto sim = makeOurs(scene, o, o.tol);
  const fem::FemModel& model = *scene.model;
  const int rotIt = sim->settings().rotationIterations;
  const double rotTol = sim->settings().rotationTolerance;
  fem::RotationState rot = model.identityRotations();
  fem::FemModel::SparseMatrix K = model.stiffnessPattern();
  Eigen::VectorXd f, y;
  double tRot = 0, tRot1 = 0, tRot2 = 0, tAsm = 0, tForce = 0, tSpmv = 0, tStep = 0;
  double rotErr1 = 0, rotErr2 = 0;
  long cg = 0;
  const int n = o.profileSteps, spmvRepeats = 10;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd x = sim->positions(), v = sim->velocities();
    fem::RotationState r1 = rot, r2 = rot;
    auto t0 = Clock::now();
    model.updateRotations(x, rot, rotIt, rotTol);
    auto t1 = Clock::now();
    model.assembleStiffness(rot, K);
    auto t2 = Clock::now();
    model.elasticForces(x, rot, f);
    auto t3 = Clock::now();
    for (int rep = 0; rep < spmvRepeats; ++rep) y.noalias() = K * v;
    auto t4 = Clock::now();
    sim->step();
    auto t5 = Clock::now();
    model.updateRotations(x, r1, 1, rotTol);
    auto t6 = Clock::now();
    model.updateRotations(x, r2, 2, rotTol);
    auto t7 = Clock::now();
    for (size_t e = 0; e < rot.rotations.size(); ++e) {
      rotErr1 = std::max(rotErr1, rot.rotations[e].angularDistance(r1.rotations[e]));
      rotErr2 = std::max(rotErr2, rot.rotations[e].angularDistance(r2.rotations[e]));
    }
    tRot += seconds(t1 - t0);
    tAsm += seconds(t2 - t1);
    tForce += seconds(t3 - t2);
    tSpmv += seconds(t4 - t3) / spmvRepeats;
    tStep += seconds(t5 - t4);
    tRot1 += seconds(t6 - t5);
    tRot2 += seconds(t7 - t6);
    cg += sim->lastSolverIterations();
  }
  const double it = double(cg) / n, step = tStep / n * 1e3;
  const double rotMs = tRot / n * 1e3, asmMs = tAsm / n * 1e3, forceMs = tForce / n * 1e3;
  const double spmvMs = tSpmv / n * 1e3;
  // Inside the step: the phases above, one SpMV for K v, and the CG solve (one SpMV per
  // iteration plus the initial residual) with its setup (scaling, Dirichlet rows and columns).
  const double restMs = std::max(0.0, step - rotMs - asmMs - forceMs - spmvMs);
  std::printf(
      "phase split of our step (DynamicSimulator::step, %d steps from rest, %.1f CG "
      "iterations/step, %d nonzeros, dt %.6g s):\n",
      n, it, int(K.nonZeros()), o.dt);
  std::printf("| phase | ms/step | share |\n|---|---|---|\n");
  auto row = [&](const char* name, double ms) {
    std::printf("| %s | %.3f | %.0f %% |\n", name, ms, 100 * ms / step);
  };
  char rotName[96];
  std::snprintf(rotName, sizeof rotName,
                "rotation extraction (updateRotations, max %d it., tol %.0e rad)", rotIt, rotTol);
  row(rotName, rotMs);
  row("stiffness assembly (assembleStiffness)", asmMs);
  row("elastic forces (elasticForces)", forceMs);
  row("K v product (one SpMV)", spmvMs);
  row("CG solve + its setup (rest of the step)", restMs);
  std::printf("| whole step | %.3f | 100 %% |\n", step);
  std::printf(
      "one SpMV %.3f ms: the %.1f CG iterations need >= %.3f ms of SpMV, i.e. %.0f %% of "
      "the rest is SpMV\n",
      spmvMs, it, spmvMs * (it + 1), 100 * spmvMs * (it + 1) / std::max(restMs, 1e-9));
  std::printf(
      "rotation extraction capped at 1 / 2 iterations: %.3f / %.3f ms per step (vs %.3f "
      "at %d), max deviation from the %d-iteration rotations %.2g / %.2g rad\n",
      tRot1 / n * 1e3, tRot2 / n * 1e3, rotMs, rotIt, rotIt, rotErr1, rotErr2);
}

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse(argc, argv, o); rc >= 0) return rc;
  Eigen::setNbThreads(1);
  std::string command = "bench_fem_vs_bullet";
  if (sizeof(btScalar) == 8) command += "_f64";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];

  const Scene scene = makeScene();
  const int tets = scene.mesh->numTets();
  const fem::Material mat = scene.model->material();
  const char* precision = sizeof(btScalar) == 8 ? "double" : "single";

  if (!o.only.empty()) {  // profiling mode: one solver, fixed number of steps from rest
    if (o.only == "phases") {
      profilePhases(scene, o);
      return 0;
    }
    const auto t0 = Clock::now();
    long cg = 0;
    double bulletIt = 0;
    if (o.only == "ours") {
      auto sim = makeOurs(scene, o, o.tol);
      for (int k = 0; k < o.profileSteps; ++k) {
        sim->step();
        cg += sim->lastSolverIterations();
      }
    } else if (o.only == "bullet") {
      BulletBar bar(scene, o);
      for (int k = 0; k < o.profileSteps; ++k) bar.step();
      bulletIt = bar.krylovIterationsPerStep();
    } else {
      std::fprintf(stderr, "--only takes ours, phases or bullet\n");
      return 2;
    }
    const double s = seconds(Clock::now() - t0);
    std::printf(
        "%s: %d steps in %.3f s = %.0f steps/s, %.3f M tet-steps/s, %.1f CG "
        "iterations/step\n",
        o.only.c_str(), o.profileSteps, s, o.profileSteps / s, o.profileSteps * tets / s * 1e-6,
        o.only == "ours" ? double(cg) / o.profileSteps : bulletIt);
    return 0;
  }

  const double bulletTol = o.bulletTol > 0 ? o.bulletTol : o.tol * o.tol;
  std::printf("# FEM step benchmark: ompl_deform vs Bullet %d (%s precision btScalar)\n",
              BT_BULLET_VERSION, precision);
  std::printf("mesh: box %dx%dx%d cubes of %.5f m, %d tets, %d nodes, %zu fixed (x = 0)\n",
              kCells.x(), kCells.y(), kCells.z(), kCell, tets, scene.mesh->numNodes(),
              scene.fixed.size());
  std::printf(
      "material: E = %.3g Pa, nu = %.2f (Bullet mu = %.6g, lambda = %.6g), "
      "rho = %.0f kg/m^3, Rayleigh alpha = %.3g 1/s, beta = %.3g s, g = %.2f m/s^2\n",
      mat.youngsModulus, mat.poissonRatio, mat.mu(), mat.lambda(), mat.density, mat.massDamping,
      mat.stiffnessDamping, -kGravity.z());
  std::printf(
      "time step %.6g s; ours: corotational, backward Euler, CG preconditioned by a lagged sparse "
      "Cholesky factor, |r| < %.1e |b| "
      "(max %d); Bullet: btDeformableLinearElasticityForce + btDeformableGravityForce, "
      "implicit, projection on, %d Newton it., line search %s, mass-preconditioned CG "
      "r.z < %.1e b.z (max %d)\n",
      o.dt, o.tol, o.maxCg, o.newton, o.lineSearch ? "on" : "off", bulletTol, o.bulletMaxIter);

  // ---------------------------------------------------------------- validation
  fem::StaticSolver statics(scene.model);
  statics.fixNodes(scene.fixed);
  statics.setGravity(kGravity);
  const fem::StaticSolver::Result st = statics.solve();
  const double sagStatic = tipSag(scene, scene.model->restPositions() + st.displacement);
  const double I = kCell * kCells.y() * std::pow(kCell * kCells.z(), 3) / 12;
  const double q = mat.density * (-kGravity.z()) * kCell * kCells.y() * kCell * kCells.z();
  const double sagBeam = -q * std::pow(scene.length, 4) / (8 * mat.youngsModulus * I);

  std::printf(
      "\n## Validation: static sag of the free end under gravity (mean z of x = L face), "
      "each solver settled dynamically at dt = %.6g s\n",
      o.dt);
  std::printf("ours StaticSolver (corotational, Newton):  %.6f m (%d iterations)\n", sagStatic,
              st.iterations);
  std::printf(
      "Euler-Bernoulli q L^4 / (8 E I), context only (coarse linear tets are stiffer): "
      "%.6f m\n",
      sagBeam);
  bool valid = true;
  int settleSteps = 0;
  bool settled = false;
  double sagOurs;
  {
    auto sim = makeOurs(scene, o, o.tol);
    sagOurs = settle(
        [&] {
          sim->step();
          return true;
        },
        [&] { return tipSag(scene, sim->positions()); }, o, &settleSteps, &settled);
  }
  const double relStatic = std::abs(sagOurs - sagStatic) / std::abs(sagStatic);
  std::printf(
      "ours dynamic:                             %.6f m after %d steps%s; vs static "
      "%.3f %%\n",
      sagOurs, settleSteps, settled ? "" : " (NOT settled)", 100 * relStatic);
  valid = valid && settled && std::isfinite(sagOurs) && relStatic <= 0.05;
  double sagBullet = NAN;
  {
    BulletBar bar(scene, o);
    bool oneSubstep = true;
    settleSteps = 0;
    sagBullet = settle(
        [&] {
          oneSubstep = oneSubstep && bar.step() == 1;
          return bar.finite();
        },
        [&] { return tipSag(scene, bar.positions()); }, o, &settleSteps, &settled);
    const double rel = std::abs(sagOurs - sagBullet) / std::abs(sagOurs);
    std::printf(
        "Bullet dynamic:                           %.6f m after %d steps%s%s (nodes fed: "
        "max coordinate difference %.3g m); vs ours %.3f %%\n",
        sagBullet, settleSteps, settled ? "" : " (NOT settled)",
        oneSubstep ? "" : " (substeps != 1)", bar.nodeMismatch(), 100 * rel);
    valid = valid && settled && oneSubstep && std::isfinite(sagBullet) && rel <= 0.05;
  }
  if (!valid) {
    std::printf(
        "FAIL: validation failed (sags must be finite, settled and within 5 %% of each "
        "other and of our static solution); refusing to report timings\n");
    return 1;
  }

  // ---------------------------------------------------------------- timing
  // Each round restarts every contestant from rest (the bar released under gravity: the
  // transient a planner sees) and times every step; the order rotates between rounds. A
  // tight-tolerance run of ours gives the reference end state to compare accuracy.
  Eigen::VectorXd reference;
  {
    auto ref = makeOurs(scene, o, 1e-12);
    for (int k = 0; k < o.steps; ++k) ref->step();
    reference = ref->positions();
  }
  auto devFromRef = [&](const Eigen::VectorXd& x) {
    double m = 0;
    for (int i = 0; i < scene.mesh->numNodes(); ++i)
      m = std::max(m, (x.segment<3>(3 * i) - reference.segment<3>(3 * i)).norm());
    return m;
  };
  struct Contestant {
    std::string name;
    int kind;  // 0 ours, 1 Bullet
    std::vector<double> rate, cpuRate, medianStep, iterations;
    double deviation = 0;
  };
  std::vector<Contestant> cs(2);
  cs[0].name = "ours";
  cs[0].kind = 0;
  cs[1].name = "Bullet";
  cs[1].kind = 1;
  std::vector<double> cgAll;
  for (int r = 0; r < o.rounds; ++r) {
    for (size_t p = 0; p < cs.size(); ++p) {
      Contestant& c = cs[(p + r) % cs.size()];
      std::vector<double> times(o.steps);
      Eigen::VectorXd end;
      double iterations = 0;
      const double cpu0 = threadCpuSeconds();
      if (c.kind == 0) {
        auto sim = makeOurs(scene, o, o.tol);
        long cg = 0;
        for (int k = 0; k < o.steps; ++k) {
          const auto t0 = Clock::now();
          sim->step();
          times[k] = seconds(Clock::now() - t0);
          cg += sim->lastSolverIterations();
          cgAll.push_back(sim->lastSolverIterations());
        }
        iterations = double(cg) / o.steps;
        end = sim->positions();
      } else {
        BulletBar bar(scene, o);
        for (int k = 0; k < o.steps; ++k) {
          const auto t0 = Clock::now();
          bar.step();
          times[k] = seconds(Clock::now() - t0);
        }
        if (!bar.finite()) {
          std::printf("FAIL: Bullet became non-finite during timing\n");
          return 1;
        }
        iterations = bar.krylovIterationsPerStep();
        end = bar.positions();
      }
      const double cpu = threadCpuSeconds() - cpu0;
      c.rate.push_back(o.steps * tets / std::accumulate(times.begin(), times.end(), 0.0));
      c.cpuRate.push_back(o.steps * tets / cpu);
      c.medianStep.push_back(median(times));
      c.iterations.push_back(iterations);
      c.deviation = std::max(c.deviation, devFromRef(end));
    }
  }
  std::printf("\n## Timing: %d rounds x %d steps from rest, order rotated per round, one thread\n",
              o.rounds, o.steps);
  for (const Contestant& c : cs) {
    std::printf("%-24s", c.name.c_str());
    for (int r = 0; r < o.rounds; ++r) std::printf(" %.3f", c.rate[r] * 1e-6);
    std::printf(
        "  M tet-steps/s per round (wall); median step %.3f ms; %.1f CG it/step; by "
        "thread CPU time %.3f M tet-steps/s; max node deviation after %d steps from ours "
        "at CG tol 1e-12: %.3g m\n",
        median(c.medianStep) * 1e3, median(c.iterations), median(c.cpuRate) * 1e-6, o.steps,
        c.deviation);
  }
  const double ours = median(cs[0].rate), bullet = median(cs[1].rate);
  std::printf("reference tip sag after %d steps: %.4g m\n", o.steps,
              std::abs(tipSag(scene, reference)));
  std::printf(
      "median: ours %.3f M tet-steps/s (%.1f steps/s; CG it/step median %.0f, mean "
      "%.1f); Bullet %.3f M tet-steps/s (%.1f steps/s; CG it/step %.1f); ratio "
      "ours/Bullet %.2f x\n",
      ours * 1e-6, ours / tets, median(cgAll),
      std::accumulate(cgAll.begin(), cgAll.end(), 0.0) / cgAll.size(), bullet * 1e-6, bullet / tets,
      median(cs[1].iterations), ours / bullet);
  std::printf(
      "by thread CPU time (robust to other load on the machine): ours %.3f, Bullet %.3f M "
      "tet-steps/s, ratio %.2f x\n",
      median(cs[0].cpuRate) * 1e-6, median(cs[1].cpuRate) * 1e-6,
      median(cs[0].cpuRate) / median(cs[1].cpuRate));
  std::printf(
      "targets: >= 1 M tet-steps/s: %s; >= 5x Bullet: %s; thesis anchor 3,390 tets at "
      "17 Hz = 0.058 M tet-steps/s\n",
      ours >= 1e6 ? "met" : "NOT met", ours >= 5 * bullet ? "met" : "NOT met");
  const double oursCpu = median(cs[0].cpuRate), bulletCpu = median(cs[1].cpuRate);
  std::printf(
      "\n| mesh | dt (s) | tip sag ours / Bullet / static (mm) | CG it/step ours / Bullet | "
      "ours (M tet-steps/s, wall / CPU) | Bullet %.2f %s (M tet-steps/s, wall / CPU) | "
      "ours/Bullet (wall / CPU) |\n",
      BT_BULLET_VERSION / 100.0, precision);
  std::printf("|---|---|---|---|---|---|---|\n");
  std::printf(
      "| %d tets | %.6g | %.2f / %.2f / %.2f | %.0f / %.0f | %.3f / %.3f | %.3f / %.3f | "
      "%.2f x / %.2f x |\n",
      tets, o.dt, -1e3 * sagOurs, -1e3 * sagBullet, -1e3 * sagStatic, median(cgAll),
      median(cs[1].iterations), ours * 1e-6, oursCpu * 1e-6, bullet * 1e-6, bulletCpu * 1e-6,
      ours / bullet, oursCpu / bulletCpu);
  std::printf("\ncommand: %s\n", command.c_str());
  return 0;
}
