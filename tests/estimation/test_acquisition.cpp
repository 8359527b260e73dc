#include <gtest/gtest.h>

#include <cmath>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/ModelAcquisition.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

namespace {

// Acquire \p object (standing on z = 0) from simulated noisy scans and compare the mesh with
// the object's own volume (relative \p volumeTolerance) and bounding box (size within
// \p boxTolerance per axis, centre within 2 cm).
void expectAcquired(const fem::SurfaceMesh& object, double volumeTolerance, double boxTolerance) {
  ModelAcquisition::ScanSetup
      setup;  // 8 ring views + 1 top, 2.5 mm depth, 5 mm / 0.01 rad pose noise
  const auto scans = ModelAcquisition::simulateScans(object, setup);
  ModelAcquisition::Options o;
  o.cellSize = 0.005;
  const auto result = ModelAcquisition(o).acquire(scans);
  const double truth = object.signedVolume();
  EXPECT_NEAR(result.mesh->volume(), truth, volumeTolerance * truth)
      << "volume " << result.mesh->volume() << " vs " << truth;
  const auto [lo, hi] = result.mesh->bounds();
  const auto [tlo, thi] = object.bounds();
  // The size of the box; its place carries the error of the reference scan's pose (5 mm and
  // 0.01 rad at 0.75 m), which no registration can remove.
  EXPECT_LT(((hi - lo) - (thi - tlo)).cwiseAbs().maxCoeff(), boxTolerance) << (hi - lo).transpose();
  EXPECT_LT((0.5 * (lo + hi - tlo - thi)).norm(), 0.02) << lo.transpose() << " " << hi.transpose();
  EXPECT_EQ(result.scans.size(), scans.size());
  EXPECT_LT(result.voxels.droppedCubes, result.voxels.keptCubes / 100);  // few specks
}

}  // namespace

TEST(ModelAcquisition, TriangulationJoinsOnlyCloseNeighbours) {
  // A 3 x 2 image: a near plane on the left two columns and a far pixel column on the right.
  DepthCamera::Options o;
  o.width = 3;
  o.height = 2;
  o.fx = o.fy = 10;
  o.cx = 1.5;
  o.cy = 1;
  const DepthImage image(o, Eigen::Isometry3d::Identity(), {1, 1, 2.5, 1, 1, 2.5});
  const auto near = ModelAcquisition::triangulate(image, 0.5);
  EXPECT_EQ(near.numTriangles(), 2);  // the 1 m column pair only: the 1.5 m jump is cut
  EXPECT_EQ(ModelAcquisition::triangulate(image, 10).numTriangles(), 4);
  // Triangles face the camera (normals towards -z in the camera frame).
  for (const auto& t : near.triangles()) {
    const auto& v = near.vertices();
    EXPECT_LT((v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).z(), 0);
  }
  EXPECT_EQ(ModelAcquisition::triangulate(image, 10, 1.5).numTriangles(), 0);  // minZ drops
}

TEST(ModelAcquisition, IcpRecoversAKnownTransformOfANoisyPartialScan) {
  const auto box =
      fem::SurfaceMesh::box(Eigen::Vector3d(0.2, 0.3, 0.15), Eigen::Vector3d(0, 0, 0.075));
  ModelAcquisition::ScanSetup setup;
  setup.poseSigmaTranslation = setup.poseSigmaRotation = 0;
  auto scans = ModelAcquisition::simulateScans(box, setup);
  // Scan 8 sees two sides and the top of the box (a partial view) with 2.5 mm depth noise; its
  // reported pose is off by 2 cm and 3 degrees. It is registered to scans 1 to 7.
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  error.linear() =
      Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).matrix();
  error.translation() << 0.02, -0.01, 0.005;
  scans[7] = DepthImage(scans[7].intrinsics(), error * scans[7].pose(), scans[7].depths());
  scans.erase(scans.begin() + 8, scans.end());
  ModelAcquisition::Options o;
  o.trimRatio = 0.8;  // 50 % leaves the yaw of a box free at this error (ModelAcquisition.h)
  const auto result = ModelAcquisition(o).acquire(scans);
  const Eigen::Isometry3d expected = error.inverse();
  const Eigen::Isometry3d got = result.scans[7].correction;
  EXPECT_LT((got.translation() - expected.translation()).norm(), 0.003)
      << got.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(got.linear() * expected.linear().transpose()).angle(),
            1.0 * M_PI / 180);
  EXPECT_GT(result.scans[7].icpIterations, 1);
}

TEST(ModelAcquisition, BoxFromNoisyScansMatchesVolumeAndBounds) {
  expectAcquired(
      fem::SurfaceMesh::box(Eigen::Vector3d(0.2, 0.3, 0.15), Eigen::Vector3d(0.01, -0.02, 0.075)),
      0.05, 0.015);
}

TEST(ModelAcquisition, CylinderFromNoisyScansMatchesVolumeAndBounds) {
  expectAcquired(fem::SurfaceMesh::cylinder(0.08, 0.2, 64, Eigen::Vector3d(0, 0, 0.1)), 0.05,
                 0.015);
}

TEST(ModelAcquisition, RejectsBadInput) {
  EXPECT_THROW(ModelAcquisition().acquire({}), EstimationError);
  ModelAcquisition::Options o;
  o.cellSize = 0;
  EXPECT_THROW(ModelAcquisition{o}, EstimationError);
  // A scan that sees only the table keeps no points above it; the error names the scan.
  DepthCamera::Options c;
  c.width = c.height = 4;
  const DepthImage flat(c,
                        DepthCamera::lookAt(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::UnitY()),
                        std::vector<double>(16, 1.0), "flat.png");
  EXPECT_NE(errorOf([&] { ModelAcquisition().acquire({flat}); }).find("flat.png: keeps 0 points"),
            std::string::npos);
}
