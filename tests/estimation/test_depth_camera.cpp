#include <gtest/gtest.h>

#include "ompl_deform/estimation/DepthCamera.h"
#include "ompl_deform/estimation/EstimationError.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;

namespace {
DepthCamera::Options noiseFree() {
  DepthCamera::Options o;
  o.depthSigma = 0;
  return o;
}
// Camera 1 m above the origin looking straight down.
Eigen::Isometry3d above() {
  return DepthCamera::lookAt(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::UnitY());
}
}  // namespace

// The top face of a box seen from above: every pixel inside its projection has the face's
// depth, the pixel count matches the projected area, and the points lie on the face.
TEST(DepthCamera, RendersABoxTopAtTheRightDepth) {
  const fem::SurfaceMesh box =
      fem::SurfaceMesh::box(Eigen::Vector3d(0.4, 0.2, 0.2), Eigen::Vector3d(0, 0, 0.1));
  const DepthCamera cam(noiseFree(), above());
  const auto pts = cam.pointCloud(box);
  // The top face (z = 0.2) is 0.8 m away: 0.4 x 0.2 m project to 75 x 37.5 pixels.
  EXPECT_NEAR(static_cast<double>(pts.size()), 75 * 37.5, 2 * (75 + 37.5));
  for (const auto& p : pts) {
    EXPECT_NEAR(p.z(), 0.2, 1e-9);
    EXPECT_LE(std::abs(p.x()), 0.2 + 1e-9);
    EXPECT_LE(std::abs(p.y()), 0.1 + 1e-9);
  }
}

TEST(DepthCamera, NearerSurfacesOccludeAndRangeLimitsDrop) {
  fem::SurfaceMesh scene = fem::SurfaceMesh::box(Eigen::Vector3d(1, 1, 0.1));  // floor, top 0.05
  scene.append(fem::SurfaceMesh::box(Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Vector3d(0, 0, 0.15)));
  const DepthCamera cam(noiseFree(), above());
  const auto depth = cam.depthImage(scene);
  EXPECT_NEAR(depth[60 * 160 + 80], 0.75, 1e-9);  // centre pixel sees the small box top
  EXPECT_NEAR(depth[60 * 160 + 5], 0.95, 1e-9);   // the floor beside it
  DepthCamera::Options o = noiseFree();
  o.maxRange = 0.9;  // the floor is out of range
  const auto limited = DepthCamera(o, above()).pointCloud(scene);
  for (const auto& p : limited) EXPECT_NEAR(p.z(), 0.25, 1e-9);
  EXPECT_GT(limited.size(), 0u);
}

TEST(DepthCamera, DepthNoiseHasTheGivenSigma) {
  const fem::SurfaceMesh floor = fem::SurfaceMesh::box(Eigen::Vector3d(2, 2, 0.1));
  DepthCamera::Options o;
  o.depthSigma = 0.0025;
  const auto pts = DepthCamera(o, above()).pointCloud(floor);
  ASSERT_EQ(pts.size(), 160u * 120u);
  double sum = 0, sq = 0;
  for (const auto& p : pts) {
    sum += p.z() - 0.05;
    sq += (p.z() - 0.05) * (p.z() - 0.05);
  }
  EXPECT_NEAR(sum / pts.size(), 0, 1e-4);
  EXPECT_NEAR(std::sqrt(sq / pts.size()), 0.0025, 1e-4);
  o.width = 0;
  EXPECT_THROW(DepthCamera(o, above()), EstimationError);
}

// A floor that extends behind a camera looking horizontally: every triangle has a vertex behind
// the camera, yet the visible part is rendered (clipped at the near plane) and every pixel's
// depth equals the analytic ray-plane intersection.
TEST(DepthCamera, ClipsSurfacesThatPassBehindTheCamera) {
  const double h = 0.5;
  const Eigen::Isometry3d pose = DepthCamera::lookAt(
      Eigen::Vector3d(0, 0, h), Eigen::Vector3d(1, 0, h), Eigen::Vector3d::UnitZ());
  const fem::SurfaceMesh floor({{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}},
                               {{0, 1, 2}, {0, 2, 3}});
  const DepthCamera::Options o = noiseFree();
  const auto depth = DepthCamera(o, pose).depthImage(floor);
  int seen = 0, expectedSeen = 0;
  for (int v = 0; v < o.height; ++v)
    for (int u = 0; u < o.width; ++u) {
      // Camera ray with camera-frame z = 1, in the world; it meets z = 0 at depth t.
      const Eigen::Vector3d ray((u + 0.5 - o.cx) / o.fx, (v + 0.5 - o.cy) / o.fy, 1.0);
      const Eigen::Vector3d world = pose.linear() * ray;
      const double t = world.z() < 0 ? h / -world.z() : INFINITY;
      const Eigen::Vector3d hit = pose.translation() + t * world;
      const bool valid =
          t >= o.minRange && t <= o.maxRange && std::abs(hit.x()) <= 5 && std::abs(hit.y()) <= 5;
      const double d = depth[static_cast<size_t>(v) * o.width + u];
      if (d > 0) {
        ++seen;
        EXPECT_NEAR(d, t, 1e-9 * t) << "pixel " << u << ", " << v;
      }
      expectedSeen += valid;
    }
  EXPECT_GT(expectedSeen, 1000);
  // Pixels exactly on a triangle's edge may fall to either side: allow one row's worth.
  EXPECT_NEAR(seen, expectedSeen, o.width);
}
