#pragma once
// The Bullet 3.24 deformable world both Bullet peers (bench_fem_vs_bullet,
// bench_contact_vs_bullet) build, and the TetGen text that hands our mesh to Bullet.
#include <btBulletDynamicsCommon.h>

#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>

#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::bench {

/** \brief btDeformableBodySolver keeps its Newton and Krylov settings protected; this exposes
    them. */
class TunedDeformableSolver : public btDeformableBodySolver {
 public:
  /** \brief Run exactly \p newtonIterations Newton iterations; Krylov cap and tolerance. With
      projection Bullet uses preconditioned CG that stops when r.M^-1 r < tol * b.M^-1 b (for
      b.M^-1 b < 1, always the case here): \p krylovTolerance is a squared relative residual. */
  void configure(int newtonIterations, int krylovIterations, double krylovTolerance) {
    m_maxNewtonIterations = newtonIterations;
    m_newtonTolerance = 0;  // run all Newton iterations asked for
    m_cg.m_maxIterations = m_cr.m_maxIterations = krylovIterations;
    m_cg.m_tolerance = krylovTolerance;
  }
};

/** \brief A btDeformableMultiBodyDynamicsWorld with the objects it needs, owned together and
    destroyed after whatever the owner declares later (soft bodies, forces, rigid bodies). */
struct BulletDeformableWorld {
  /** \brief World whose solver runs \p newton Newton and at most \p krylovIterations CG
      iterations to the squared relative tolerance \p krylovTolerance. */
  BulletDeformableWorld(int newton, int krylovIterations, double krylovTolerance)
      : collisionConfig(std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>()),
        dispatcher(std::make_unique<btCollisionDispatcher>(collisionConfig.get())),
        broadphase(std::make_unique<btDbvtBroadphase>()),
        solver(std::make_unique<TunedDeformableSolver>()),
        constraintSolver(std::make_unique<btDeformableMultiBodyConstraintSolver>()) {
    solver->configure(newton, krylovIterations, krylovTolerance);
    constraintSolver->setDeformableSolver(solver.get());
    world = std::make_unique<btDeformableMultiBodyDynamicsWorld>(
        dispatcher.get(), broadphase.get(), constraintSolver.get(), collisionConfig.get(),
        solver.get());
  }
  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> collisionConfig;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<TunedDeformableSolver> solver;
  std::unique_ptr<btDeformableMultiBodyConstraintSolver> constraintSolver;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world;
};

/** \brief TetGen .node and .ele text of \p mesh for btSoftBodyHelpers::CreateFromTetGenData
    (17 significant digits). */
inline std::pair<std::string, std::string> tetgenText(const fem::TetMesh& mesh) {
  std::ostringstream n, e;
  n.precision(17);
  n << mesh.numNodes() << " 3 0 0\n";
  for (int i = 0; i < mesh.numNodes(); ++i) {
    const auto& p = mesh.nodes()[i];
    n << i << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  e << mesh.numTets() << " 4 0\n";
  for (int t = 0; t < mesh.numTets(); ++t) {
    const auto& q = mesh.tets()[t];
    e << t << ' ' << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  }
  return {n.str(), e.str()};
}

}  // namespace ompl_deform::bench
