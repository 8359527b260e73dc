// Contact-trajectory throughput against Bullet 3.24's deformable solver (issue #3): the
// trajectories our data-set generator simulates for the curtain (2D, vertical cylinder robot)
// and the foam mat (3D, sphere robot), simulated per second by ours (cost::ContactSimulator,
// serial and on 2 threads, as bench_generate) and, in the same invocation, by Bullet's
// btDeformableMultiBodyDynamicsWorld on the identical tet mesh, material, Rayleigh damping,
// fixed nodes, FEM time step and robot motion (kinematic btRigidBody). Bullet runs exactly the
// FEM steps ours ran for each trajectory (same first step, same count), so both simulate the
// same time span; its physics is compared with ours through the elastic energy.
//
//   bench_contact_vs_bullet [--count N (8)] [--reps R (1)] [--objects curtain,foam_mat] ...
//   (see --help; run under `timeout`, each Bullet trajectory also has its own wall-clock guard)
//
// Bullet runs every trajectory in a forked child process that is killed after
// --bullet-timeout seconds, so a Bullet hang or crash is counted, not fatal. The soft body needs
// tetra links (see BulletScene): without them Bullet 3.24 loops forever in rebuildNodeTree.
// Example (about 30 s on an idle 2-core machine):
//   timeout 600 build/benchmarks/cost/bench_contact_vs_bullet --count 8 --reps 3
#include <btBulletDynamicsCommon.h>

#include <CLI/CLI.hpp>

#include "../common/BulletDeformableWorld.h"
#include "../common/StdoutSilencer.h"

#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableLinearElasticityForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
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
#include <sstream>
#include <string>
#include <vector>

#include "GeneratorTiming.h"
#include "ompl_deform/cost/DataSetGenerator.h"

using namespace ompl_deform;
using bench::Clock;
using bench::cpuSeconds;
using bench::median;
using bench::seconds;

namespace {

struct Options {
  int count = 8;
  int reps = 1;
  int threads = 2;
  std::vector<std::string> objects{"curtain", "foam_mat"};
  double bulletTimeout = 60;  // wall seconds per Bullet trajectory before the child is killed
  double margin = 0.001;      // soft-body collision margin (m); Bullet's default is 0.25 m
  double sdfVoxel = 0;        // sparse-SDF voxel (m); 0: robot radius / 10
  int newton = 1;             // Bullet Newton iterations per step (1 = linearised BE like ours)
  int krylov = 300;           // Bullet CG iteration cap (its default)
  double krylovTol = 0;       // Bullet CG squared relative tolerance; 0 = ours^2
  bool faces = false;         // also face contacts (SDF_RDF) besides node contacts (SDF_RDN)
  // Bullet's deformable contact solver: split impulse off and full error reduction make it
  // remove each step's penetration in the velocity solve, closest to ours (which projects
  // penetrating nodes onto the robot every step); Bullet's defaults (split impulse on, erp
  // 0.06) leave nodes up to 12 cm inside the curtain's 15 cm cylinder.
  double erp = 1.0;            // btContactSolverInfo::m_deformable_erp (Bullet's default 0.06)
  int contactIterations = -1;  // btContactSolverInfo::m_numIterations; < 0 keeps Bullet's 10
  int splitImpulse = 0;        // btContactSolverInfo::m_splitImpulse (Bullet's default 1)
};

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 3) return NAN;
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : NAN;
}

/** ContactSimulator's schedule of one straight trajectory (ContactSimulator::run). */
struct Schedule {
  int steps = 0, substeps = 0;
  double dt = 0, scale = 0;
  Eigen::Vector3d a, b;
  Eigen::Vector3d at(int k) const { return a + (b - a) * (double(k) / steps); }
};

Schedule schedule(const cost::ContactSettings& st, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b) {
  Schedule s;
  s.a = a;
  s.b = b;
  const double length = (b - a).norm();
  s.steps = std::max(1, static_cast<int>(std::ceil(length / st.stepLength - 1e-9)));
  const double step = length / s.steps;
  s.scale = step / st.referenceStep;
  s.substeps = std::max(1, static_cast<int>(std::ceil(step / (st.speed * st.maxTimeStep) - 1e-9)));
  s.dt = step / st.speed / s.substeps;
  return s;
}

/** ContactSimulator's test for the first simulated step: the robot's box at \p p overlaps the
    object's rest bounding box (margin 1e-9, as ContactSimulator::run). */
bool robotNearObject(const cost::ContactSimulator& sim, const Eigen::Vector3d& p) {
  const auto [lo, hi] = sim.object().mesh.bounds();
  const Eigen::Vector3d h = sim.robot().halfExtents() + Eigen::Vector3d::Constant(1e-9);
  const auto [zLo, zHi] = sim.robot().zRange();
  const Eigen::Vector3d rlo(p.x() - h.x(), p.y() - h.y(), p.z() + zLo - 1e-9);
  const Eigen::Vector3d rhi(p.x() + h.x(), p.y() + h.y(), p.z() + zHi + 1e-9);
  return (rlo.array() <= hi.array()).all() && (rhi.array() >= lo.array()).all();
}

// ------------------------------------------------------------------------------ Bullet
/** Outcome of one Bullet trajectory; plain data, sent from the child process through a pipe. */
struct BulletRun {
  enum Status : int { Ok = 0, NonFinite, Escaped, SubstepMismatch, Hung, Crashed };
  int status = Ok;
  int femSteps = 0;            // FEM steps done
  int contactSteps = 0;        // robot steps with at least one node-rigid contact
  double setup = 0;            // s: world and soft body construction
  double stepping = 0;         // s: stepSimulation calls (and the robot update)
  double cpu = 0;              // CPU s of setup + stepping (energy evaluation excluded)
  double peakOurs = 0;         // peak of our (corotational) elastic energy of Bullet's nodes, J
  double costOurs = 0;         // cost (ContactSimulator's sum) of that energy, J
  double peakBullet = 0;       // peak of btDeformableLinearElasticityForce::totalElasticEnergy, J
  double maxDisplacement = 0;  // m, largest node displacement from rest seen
  double maxPenetration = 0;   // m, deepest free node inside the robot after a robot step
  double nodeMismatch = 0;     // m, largest difference of Bullet's rest nodes from ours
};

const char* statusName(int s) {
  static const char* names[] = {
      "ok", "non-finite", "node escaped", "substeps != 1", "timed out (killed)", "crashed"};
  return s >= 0 && s <= BulletRun::Crashed ? names[s] : "?";
}

/** Bullet world with the object's soft body and the robot as a kinematic rigid body. */
class BulletScene {
 public:
  BulletScene(const cost::ContactSimulator& sim, const Options& o, double dt)
      : bw_(o.newton, o.krylov,
            o.krylovTol > 0 ? o.krylovTol
                            : sim.settings().solverTolerance * sim.settings().solverTolerance) {
    const cost::DeformableObject& obj = sim.object();
    const fem::FemModel& model = *sim.model();
    const fem::Material& mat = model.material();  // with ContactSettings' damping applied
    // No gravity: ContactSimulator's DynamicSettings keep the default zero gravity.
    world_->setGravity(btVector3(0, 0, 0));
    world_->getWorldInfo().m_gravity = btVector3(0, 0, 0);
    world_->setImplicit(true);
    world_->setLineSearch(false);
    solver_->setImplicit(true);
    solver_->setLineSearch(false);
    // The projection (CG) path; the default Lagrange-multiplier path does not move nodes in
    // Bullet 3.24 (bench_fem_vs_bullet).
    world_->setUseProjection(true);
    solver_->m_useProjection = true;
    btContactSolverInfo& solverInfo = world_->getSolverInfo();
    solverInfo.m_deformable_erp = btScalar(o.erp);
    if (o.contactIterations >= 0) solverInfo.m_numIterations = o.contactIterations;
    solverInfo.m_splitImpulse = o.splitImpulse;
    const double voxel = o.sdfVoxel > 0 ? o.sdfVoxel : 0.1 * sim.robot().planarRadius();
    world_->getWorldInfo().m_sparsesdf.Initialize();
    world_->getWorldInfo().m_sparsesdf.setDefaultVoxelsz(btScalar(voxel));
    world_->getWorldInfo().m_sparsesdf.Reset();

    const auto [nodes, ele] = bench::tetgenText(obj.mesh);
    // Tetra links are needed: btSoftBody::rebuildNodeTree (called by initializeFaceTree when
    // rigid contact is on) pairs nodes along links, and without links its bottom-up tree build
    // never terminates. The deformable world applies no link forces.
    {
      const bench::StdoutSilencer quiet;  // CreateFromTetGenData prints counts on stdout
      body_ = btSoftBodyHelpers::CreateFromTetGenData(world_->getWorldInfo(), ele.c_str(), nullptr,
                                                      nodes.c_str(), false, true, false);
    }
    if (!body_ || body_->m_nodes.size() != obj.mesh.numNodes() ||
        body_->m_tetras.size() != obj.mesh.numTets())
      throw std::runtime_error("Bullet: CreateFromTetGenData did not reproduce the mesh");
    btSoftBodyHelpers::generateBoundaryFaces(body_);
    const Eigen::VectorXd& m = model.lumpedMass();
    for (int i = 0; i < obj.mesh.numNodes(); ++i) body_->setMass(i, btScalar(m[3 * i]));
    for (int i : obj.fixedNodes) body_->setMass(i, 0);
    body_->m_cfg.drag = 0;
    body_->m_cfg.kDF = 0;  // frictionless, as ours
    body_->m_cfg.collisions = btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDN;
    if (o.faces) body_->m_cfg.collisions |= btSoftBody::fCollision::SDF_RDF;
    body_->getCollisionShape()->setMargin(btScalar(o.margin));
    body_->m_sleepingThreshold = 0;
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_->addSoftBody(body_);
    // Corotated linear elasticity, as our FemModel (Formulation::Corotational); Bullet's
    // damping_alpha * M + damping_beta * K is our Rayleigh damping.
    elastic_ = std::make_unique<btDeformableLinearElasticityForce>(
        btScalar(mat.mu()), btScalar(mat.lambda()), btScalar(mat.massDamping),
        btScalar(mat.stiffnessDamping));
    world_->addForce(body_, elastic_.get());
    for (int i = 0; i < obj.mesh.numNodes(); ++i)
      for (int k = 0; k < 3; ++k)
        nodeMismatch_ = std::max(
            nodeMismatch_, std::abs(double(body_->m_nodes[i].m_x[k]) - obj.mesh.nodes()[i][k]));

    // The robot: a kinematic, frictionless rigid body, moved by setting its transform and
    // velocity before every step.
    const cost::RobotShape& robot = sim.robot();
    if (robot.type() == cost::RobotShape::Type::Cylinder) {
      const auto [zLo, zHi] = robot.zRange();
      shape_ = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(robot.planarRadius()),
                                                            btScalar(robot.planarRadius()),
                                                            btScalar(0.5 * (zHi - zLo))));
      offset_ = Eigen::Vector3d(0, 0, 0.5 * (zLo + zHi));
    } else if (robot.type() == cost::RobotShape::Type::Sphere) {
      shape_ = std::make_unique<btSphereShape>(btScalar(robot.boundingRadius()));
    } else {
      throw std::runtime_error("Bullet: robot " + robot.toString() + " is not supported");
    }
    shape_->setMargin(btScalar(std::min(0.001, 0.5 * robot.planarRadius())));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape_.get());
    robot_ = std::make_unique<btRigidBody>(info);
    robot_->setCollisionFlags(robot_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    robot_->setActivationState(DISABLE_DEACTIVATION);
    robot_->setFriction(0);
    world_->addRigidBody(robot_.get());
    dt_ = dt;
  }
  ~BulletScene() {
    world_->removeRigidBody(robot_.get());
    world_->removeSoftBody(body_);
    delete body_;
  }
  /** Put the robot's reference point at \p p at rest (no velocity). */
  void placeRobot(const Eigen::Vector3d& p) {
    const btTransform t = transform(p);
    robot_->setWorldTransform(t);
    robot_->setInterpolationWorldTransform(t);
    robot_->setLinearVelocity(btVector3(0, 0, 0));
    world_->updateSingleAabb(robot_.get());
    at_ = p;
  }
  /** One FEM step of dt with the robot moving from its position to \p p; returns Bullet's
      substep count (must be 1). */
  int step(const Eigen::Vector3d& p) {
    const Eigen::Vector3d v = (p - at_) / dt_;
    robot_->setInterpolationWorldTransform(transform(at_));
    robot_->setWorldTransform(transform(p));
    robot_->setLinearVelocity(btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())));
    at_ = p;
    return world_->stepSimulation(btScalar(dt_), 1, btScalar(dt_));
  }
  int rigidContacts() const { return body_->m_nodeRigidContacts.size(); }
  Eigen::VectorXd positions() const {
    Eigen::VectorXd x(3 * body_->m_nodes.size());
    for (int i = 0; i < body_->m_nodes.size(); ++i)
      for (int k = 0; k < 3; ++k) x[3 * i + k] = body_->m_nodes[i].m_x[k];
    return x;
  }
  /** Bullet's own elastic energy of the current nodes (its deformation scratches are
      recomputed for the current positions and restored afterwards, so stepping is
      unaffected). */
  double bulletEnergy() {
    btAlignedObjectArray<btSoftBody::TetraScratch> saved;
    saved.copyFromArray(body_->m_tetraScratches);
    body_->updateDeformation();
    const double e = elastic_->totalElasticEnergy(btScalar(dt_));
    body_->m_tetraScratches.copyFromArray(saved);
    return e;
  }
  double nodeMismatch() const { return nodeMismatch_; }

 private:
  btTransform transform(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = p + offset_;
    return btTransform(btQuaternion::getIdentity(),
                       btVector3(btScalar(c.x()), btScalar(c.y()), btScalar(c.z())));
  }
  bench::BulletDeformableWorld bw_;  // first: destroyed after the bodies below
  btDeformableMultiBodyDynamicsWorld* world_ = bw_.world.get();
  bench::TunedDeformableSolver* solver_ = bw_.solver.get();
  std::unique_ptr<btDeformableLinearElasticityForce> elastic_;
  std::unique_ptr<btConvexShape> shape_;
  std::unique_ptr<btRigidBody> robot_;
  btSoftBody* body_ = nullptr;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero(), at_ = Eigen::Vector3d::Zero();
  double dt_ = 0;
  double nodeMismatch_ = 0;
};

/** Simulate one trajectory with Bullet: ContactSimulator's schedule from its first simulated
    robot step, \p femSteps FEM steps (what ours ran), energy sampled after every robot step. */
BulletRun runBullet(const cost::ContactSimulator& sim, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b, int femSteps, const Options& o) {
  BulletRun r;
  const double cpu0 = cpuSeconds();
  const Schedule s = schedule(sim.settings(), a, b);
  const auto t0 = Clock::now();
  BulletScene scene(sim, o, s.dt);
  r.setup = seconds(t0, Clock::now());
  r.cpu = cpuSeconds() - cpu0;
  r.nodeMismatch = scene.nodeMismatch();
  const fem::FemModel& model = *sim.model();
  fem::RotationState rot = model.identityRotations();
  const Eigen::VectorXd& rest = model.restPositions();
  const double escape = 2 * sim.object().boundingRadius();
  const std::vector<int>& fixed = sim.object().fixedNodes;  // sorted; ours never pushes them
  bool started = false;
  for (int k = 0; k < s.steps && r.femSteps < femSteps; ++k) {
    const Eigen::Vector3d p0 = s.at(k), p1 = s.at(k + 1);
    if (!started) {
      if (!robotNearObject(sim, p1)) continue;
      started = true;
      scene.placeRobot(p0);
    }
    bool contact = false;
    const auto c0 = Clock::now();
    const double cpu1 = cpuSeconds();
    for (int j = 1; j <= s.substeps; ++j) {
      if (scene.step(p0 + (p1 - p0) * (double(j) / s.substeps)) != 1) {
        r.status = BulletRun::SubstepMismatch;
        break;
      }
      ++r.femSteps;
      contact = contact || scene.rigidContacts() > 0;
    }
    r.stepping += seconds(c0, Clock::now());
    r.cpu += cpuSeconds() - cpu1;
    if (r.status != BulletRun::Ok) break;
    if (contact) ++r.contactSteps;
    const Eigen::VectorXd x = scene.positions();
    if (!x.allFinite()) {
      r.status = BulletRun::NonFinite;
      break;
    }
    for (int i = 0; i < x.size() / 3; ++i)
      r.maxDisplacement =
          std::max(r.maxDisplacement, (x.segment<3>(3 * i) - rest.segment<3>(3 * i)).norm());
    for (int i = 0; i < x.size() / 3; ++i) {
      const Eigen::Vector3d local = x.segment<3>(3 * i) - p1;
      Eigen::Vector3d out = local;
      if (!std::binary_search(fixed.begin(), fixed.end(), i) && sim.robot().pushOut(out))
        r.maxPenetration = std::max(r.maxPenetration, (out - local).norm());
    }
    if (r.maxDisplacement > escape) {
      r.status = BulletRun::Escaped;
      break;
    }
    model.updateRotations(x, rot);
    const double e = model.energy(x, rot);
    r.peakOurs = std::max(r.peakOurs, e);
    r.costOurs += s.scale * e;
    r.peakBullet = std::max(r.peakBullet, scene.bulletEnergy());
  }
  return r;
}

/** runBullet in a forked child, killed after \p timeout wall seconds (status Hung) or counted
    as Crashed if it dies. */
BulletRun runBulletGuarded(const cost::ContactSimulator& sim, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, int femSteps, const Options& o) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fd[0]);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    alarm(static_cast<unsigned>(o.bulletTimeout) + 5);  // backstop if the parent's kill fails
    BulletRun r;
    try {
      r = runBullet(sim, a, b, femSteps, o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "Bullet trajectory failed: %s\n", e.what());
      _exit(3);
    }
    const ssize_t n = write(fd[1], &r, sizeof r);
    _exit(n == static_cast<ssize_t>(sizeof r) ? 0 : 4);
  }
  close(fd[1]);
  BulletRun r;
  size_t got = 0;
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.bulletTimeout));
  bool hung = false;
  while (got < sizeof r) {
    const int left = static_cast<int>(1e3 * seconds(Clock::now(), deadline));
    if (left <= 0) {
      hung = true;
      break;
    }
    pollfd p{fd[0], POLLIN, 0};
    const int ready = poll(&p, 1, left);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = read(fd[0], reinterpret_cast<char*>(&r) + got, sizeof r - got);
    if (n <= 0) break;  // child exited without a full result
    got += n;
  }
  close(fd[0]);
  if (hung) kill(pid, SIGKILL);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  if (hung) {
    BulletRun h;
    h.status = BulletRun::Hung;
    return h;
  }
  if (got < sizeof r || !WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) {
    BulletRun c;
    c.status = BulletRun::Crashed;
    return c;
  }
  return r;
}

/* Command line (CLI11); returns the exit code to stop with, or -1 to run. */
int parse(int argc, char** argv, Options& o) {
  CLI::App app{"bench_contact_vs_bullet: contact trajectories per second, ours vs Bullet " +
               std::to_string(BT_BULLET_VERSION) + " deformable"};
  app.add_option("--count", o.count, "trajectories per object (the generator's first N kept)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--reps", o.reps, "timing repetitions (medians reported)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--threads", o.threads, "threads of our parallel run")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--objects", o.objects, "built-in objects")->delimiter(',')->capture_default_str();
  app.add_option("--bullet-timeout", o.bulletTimeout,
                 "wall seconds per Bullet trajectory before it is killed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--margin", o.margin, "Bullet soft-body collision margin, m")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--sdf-voxel", o.sdfVoxel, "Bullet sparse-SDF voxel, m (0: robot radius / 10)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--newton", o.newton, "Bullet Newton iterations per step")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--bullet-max-iter", o.krylov, "Bullet CG iteration cap")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--bullet-tol", o.krylovTol,
                 "Bullet CG squared relative tolerance (0: our CG tolerance squared)")
      ->capture_default_str();
  app.add_flag("--faces", o.faces, "also Bullet face contacts (SDF_RDF)");
  app.add_option("--erp", o.erp, "Bullet deformable contact error reduction (Bullet: 0.06)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--contact-iterations", o.contactIterations,
                 "Bullet contact solver iterations (< 0: Bullet's 10)")
      ->capture_default_str();
  app.add_option("--split-impulse", o.splitImpulse, "Bullet split impulse 0|1 (Bullet: 1)")
      ->check(CLI::Range(0, 1))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (o.objects.empty()) {
    std::fprintf(stderr, "--objects: give at least one object\n");
    return 2;
  }
  return -1;
}

struct Row {
  std::string name;
  int dim = 0, tets = 0, nodes = 0, count = 0;
  double femSteps = 0;                        // mean FEM steps per trajectory (ours)
  double ours1 = 0, ours2 = 0, oursCpu1 = 0;  // trajectories/s (wall) and per CPU-s
  double bullet = 0, bulletCpu = 0, bulletSetupMs = 0;
  int bulletOk = 0;
  std::vector<int> failures = std::vector<int>(BulletRun::Crashed + 1, 0);
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse(argc, argv, o); rc >= 0) return rc;
  Eigen::setNbThreads(1);
  std::string command = "bench_contact_vs_bullet";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  std::printf(
      "# Contact trajectories: ompl_deform ContactSimulator vs Bullet %d deformable (%s "
      "btScalar)\n",
      BT_BULLET_VERSION, sizeof(btScalar) == 8 ? "double" : "single");
  std::vector<Row> rows;
  for (const auto& name : o.objects) {
    const bool curtain = name.rfind("curtain", 0) == 0;
    const int dim = curtain ? 2 : 3;
    std::shared_ptr<cost::DeformableObject> obj;
    try {
      obj = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(name));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
    cost::GeneratorSettings gs;
    gs.dim = dim;
    gs.count = o.count;
    gs.seed = 1;
    cost::DataSetGenerator gen(obj, gs);
    const cost::ContactSimulator& sim = gen.simulator();
    const fem::Material& mat = sim.model()->material();
    const Schedule s0 = schedule(sim.settings(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
    std::printf(
        "\n## %s (dim %d): %d tets, %d nodes, %zu fixed; robot %s; E %.4g Pa, nu %.3g, rho "
        "%.4g kg/m^3, Rayleigh alpha %.3g 1/s, beta %.3g s; %d FEM steps of ~%.4g s per %.3g m "
        "robot step at %.3g m/s\n",
        name.c_str(), dim, obj->mesh.numTets(), obj->mesh.numNodes(), obj->fixedNodes.size(),
        sim.robot().toString().c_str(), mat.youngsModulus, mat.poissonRatio, mat.density,
        mat.massDamping, mat.stiffnessDamping, s0.substeps, s0.dt, sim.settings().stepLength,
        sim.settings().speed);
    std::fflush(stdout);

    // Ours, per trajectory (for the physics comparison and Bullet's step counts).
    std::vector<cost::TrajectoryResult> ours;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> ends;
    for (auto id : gen.keptIds()) {
      const auto c = gen.sampler().candidate(id);
      ends.emplace_back(c.start, c.end);
      ours.push_back(sim.simulate(c.start, c.end));
    }
    Row row;
    row.name = name;
    row.dim = dim;
    row.tets = obj->mesh.numTets();
    row.nodes = obj->mesh.numNodes();
    row.count = static_cast<int>(ours.size());
    for (const auto& r : ours) row.femSteps += double(r.simulatedSteps) / ours.size();

    // Ours, timed as bench_generate: DataSetGenerator::run on 1 and T threads.
    for (int threads : {1, o.threads}) {
      const bench::GeneratorRates rate = bench::timeGenerator(obj, gs, threads, o.reps);
      (threads == 1 ? row.ours1 : row.ours2) = rate.wall;
      if (threads == 1) row.oursCpu1 = rate.cpu;
    }

    // Bullet, serial, every trajectory in its own guarded child process.
    std::vector<BulletRun> bullet(ours.size());
    std::vector<double> rates, cpuRates, setups;
    for (int rep = 0; rep < o.reps; ++rep) {
      double wall = 0, cpu = 0;
      int ok = 0;
      for (size_t i = 0; i < ours.size(); ++i) {
        const BulletRun r =
            runBulletGuarded(sim, ends[i].first, ends[i].second, ours[i].simulatedSteps, o);
        if (rep == 0) bullet[i] = r;
        if (r.status == BulletRun::Ok) {
          wall += r.setup + r.stepping;
          cpu += r.cpu;
          setups.push_back(r.setup);
          ++ok;
        }
        if (rep == 0 && r.status != BulletRun::Ok)
          std::printf("  Bullet trajectory %zu (id %llu): %s after %d of %d FEM steps\n", i,
                      static_cast<unsigned long long>(gen.keptIds()[i]), statusName(r.status),
                      r.femSteps, ours[i].simulatedSteps);
        std::fflush(stdout);
      }
      if (ok > 0) {
        rates.push_back(ok / wall);
        cpuRates.push_back(ok / cpu);
      }
    }
    row.bullet = median(rates);
    row.bulletCpu = median(cpuRates);
    row.bulletSetupMs = 1e3 * median(setups);
    for (const auto& r : bullet) {
      ++row.failures[r.status];
      if (r.status == BulletRun::Ok) ++row.bulletOk;
    }

    // Physics: per trajectory, ours vs Bullet (rep 0), where both ran to the end.
    std::printf(
        "| traj | id | FEM steps | contact steps ours / Bullet | peak E ours (J) | peak E "
        "Bullet, our functional (J) | Bullet's own energy (J) | cost ours / Bullet (J) | max "
        "disp. Bullet (m) | max free-node penetration Bullet (m) | Bullet "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> pO, pB, pBo, cO, cB, peakRatio, costRatio, ownRatio;
    double mismatch = 0;
    for (size_t i = 0; i < ours.size(); ++i) {
      const auto& a = ours[i];
      const auto& b = bullet[i];
      mismatch = std::max(mismatch, b.nodeMismatch);
      std::printf(
          "| %zu | %llu | %d | %d / %d | %.4g | %.4g | %.4g | %.4g / %.4g | %.3g | %.3g | %s |\n",
          i, static_cast<unsigned long long>(gen.keptIds()[i]), a.simulatedSteps, a.contactSteps,
          b.contactSteps, a.peakEnergy, b.peakOurs, b.peakBullet, a.cost, b.costOurs,
          b.maxDisplacement, b.maxPenetration, statusName(b.status));
      if (b.status != BulletRun::Ok || !(a.peakEnergy > 0)) continue;  // untouched: 0 = 0
      pO.push_back(a.peakEnergy);
      pB.push_back(b.peakOurs);
      pBo.push_back(b.peakBullet);
      cO.push_back(a.cost);
      cB.push_back(b.costOurs);
      if (a.peakEnergy > 0) {
        peakRatio.push_back(b.peakOurs / a.peakEnergy);
        ownRatio.push_back(b.peakBullet / a.peakEnergy);
      }
      if (a.cost > 0) costRatio.push_back(b.costOurs / a.cost);
    }
    auto range = [](const std::vector<double>& v) {
      char buf[96];
      if (v.empty()) return std::string("n/a");
      std::snprintf(buf, sizeof buf, "%.3g [%.3g, %.3g]", median(v),
                    *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
      return std::string(buf);
    };
    std::printf(
        "physics over the %zu trajectories ours deforms and Bullet finished (Bullet nodes fed "
        "within %.2g m of ours):\n"
        "  Bullet/ours peak elastic energy (our corotational functional on Bullet's nodes): "
        "median [min, max] %s, Pearson r %.3f\n"
        "  Bullet/ours cost (same sum over robot steps): %s, Pearson r %.3f\n"
        "  Bullet's own totalElasticEnergy peak / ours: %s, Pearson r %.3f (Bullet's energy "
        "uses the unrotated small strain, so it also counts rotation)\n",
        pO.size(), mismatch, range(peakRatio).c_str(), pearson(pO, pB), range(costRatio).c_str(),
        pearson(cO, cB), range(ownRatio).c_str(), pearson(pO, pBo));
    std::fflush(stdout);
    rows.push_back(row);
  }

  std::printf(
      "\n## Throughput (trajectories/s, wall, median over %d rep(s); Bullet over its ok "
      "trajectories, setup included)\n"
      "| object | dim | tets | traj | FEM steps/traj | ours 1 thr | ours %d thr | Bullet 1 thr "
      "| ours/Bullet (1 thr, wall / CPU) | Bullet setup (ms) | Bullet ok / failed (reasons) "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|\n",
      o.reps, o.threads);
  for (const auto& r : rows) {
    std::string reasons;
    for (int s = 1; s <= BulletRun::Crashed; ++s)
      if (r.failures[s])
        reasons += std::string(reasons.empty() ? "" : ", ") + statusName(s) + " " +
                   std::to_string(r.failures[s]);
    std::printf(
        "| %s | %d | %d | %d | %.0f | %.3f | %.3f | %.3f | %.2f x / %.2f x | %.1f | %d / %d%s%s%s "
        "|\n",
        r.name.c_str(), r.dim, r.tets, r.count, r.femSteps, r.ours1, r.ours2, r.bullet,
        r.ours1 / r.bullet, r.oursCpu1 / r.bulletCpu, r.bulletSetupMs, r.bulletOk,
        r.count - r.bulletOk, reasons.empty() ? "" : " (", reasons.c_str(),
        reasons.empty() ? "" : ")");
  }
  std::printf(
      "\nBullet: btDeformableMultiBodyDynamicsWorld, btDeformableLinearElasticityForce "
      "(corotated linear, as ours), implicit, projection on, %d Newton it., CG squared tol "
      "%.1e (max %d), node-rigid contact SDF_RD|SDF_RDN%s (split impulse %d, erp %.3g, %s contact "
      "iterations), soft margin %.3g m, sparse-SDF voxel %s, frictionless kinematic robot, no "
      "gravity\n",
      o.newton,
      o.krylovTol > 0 ? o.krylovTol : std::pow(cost::ContactSettings{}.solverTolerance, 2),
      o.krylov, o.faces ? "|SDF_RDF" : "", o.splitImpulse, o.erp,
      o.contactIterations >= 0 ? std::to_string(o.contactIterations).c_str() : "10 (default)",
      o.margin, o.sdfVoxel > 0 ? std::to_string(o.sdfVoxel).c_str() : "robot radius / 10");
  std::printf("command: %s\n", command.c_str());
  return 0;
}
