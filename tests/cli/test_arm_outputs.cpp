// The arm outputs of `ompl-deform plan`: a VTK frame holds the link origins of the forward
// kinematics and the body points, a time series thins long trajectories and names existing
// frame files, and the SVG has both projections and one trace per body point and path.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/ScratchFolder.h"
#include "ompl_deform/cli/ArmPicture.h"
#include "ompl_deform/cli/ArmTrajectoryVtk.h"
#include "ompl_deform/util/IoError.h"

namespace fs = std::filesystem;
using ompl_deform::arm::ArmGeometry;
using ompl_deform::arm::RobotModel;

namespace ompl_deform::cli {
namespace {

std::shared_ptr<const ArmGeometry> arm7(ompl::base::StateSpacePtr& space) {
  auto model = std::make_shared<const RobotModel>(RobotModel::readFile(
      std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/robots/arm7.urdf", "base_link", "tcp"));
  space = ArmGeometry::makeStateSpace(*model);
  return std::make_shared<const ArmGeometry>(model, space.get(),
                                             Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3)));
}

// The numbers of the first DataArray after <Points>.
std::vector<double> points(const std::string& vtp) {
  const auto at = vtp.find("<Points>");
  const auto begin = vtp.find('>', vtp.find("<DataArray", at)) + 1;
  std::istringstream in(vtp.substr(begin, vtp.find("</DataArray>", begin) - begin));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(ArmOutputs, VtkFrameHoldsTheLinkOriginsAndBodyPoints) {
  ompl::base::StateSpacePtr space;
  const auto arm = arm7(space);
  // Zero pose: straight up from the base at (1, 2, 3): joints at 0.2, 0.34, 0.54, 0.74, 0.94,
  // 1.14, 1.2 m, tool 1.24 m, tcp 1.30 m (demos/robots/arm7.urdf).
  const std::vector<double> heights{0, 0.2, 0.34, 0.54, 0.74, 0.94, 1.14, 1.2, 1.24, 1.30};
  const std::vector<double> v = points(ArmTrajectoryVtk::frame(*arm, std::vector<double>(7, 0)));
  const int nLinks = arm->model().numLinks();
  ASSERT_EQ(nLinks, 10);
  ASSERT_EQ(v.size(), 3u * (nLinks + arm->numBodyPoints()));
  for (int l = 0; l < nLinks; ++l) {
    EXPECT_NEAR(v[3 * l], 1, 1e-9);
    EXPECT_NEAR(v[3 * l + 1], 2, 1e-9);
    EXPECT_NEAR(v[3 * l + 2], 3 + heights[l], 1e-9) << "link " << l;
  }
  EXPECT_NEAR(v[3 * nLinks + 2], 3 + 1.30, 1e-9);  // body point 0: the end effector
}

TEST(ArmOutputs, TimeSeriesIsThinnedAndNamesItsFrames) {
  ompl::base::StateSpacePtr space;
  const auto arm = arm7(space);
  const fs::path dir = ompl_deform::test::processScratch().path() / "vtk";
  fs::create_directories(dir);
  std::vector<std::vector<double>> q;
  for (int k = 0; k < 1000; ++k) q.push_back(std::vector<double>(7, 0.001 * k));
  const std::string pvd = ArmTrajectoryVtk::write((dir / "arm").string(), *arm, q);
  std::ifstream in(pvd);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex file("file='([^']+)'");
  int frames = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), file); it != std::sregex_iterator();
       ++it, ++frames)
    EXPECT_TRUE(fs::is_regular_file(dir / (*it)[1].str())) << (*it)[1];
  EXPECT_GE(frames, 2);
  EXPECT_LE(frames, static_cast<int>(ArmTrajectoryVtk::kMaxFrames) + 1);
  EXPECT_THROW(ArmTrajectoryVtk::write((dir / "missing" / "arm").string(), *arm, q),
               ompl_deform::util::IoError);
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(ArmOutputs, PictureHasBothProjectionsAndOneTracePerBodyPoint) {
  ompl::base::StateSpacePtr space;
  const auto arm = arm7(space);
  planning::Scene scene;
  scene.dimension = 3;
  scene.boundsMin = {-1, -1, 0};
  scene.boundsMax = {3, 4, 5};
  scene.start = std::vector<double>(7, 0);
  scene.goal = std::vector<double>(7, 0.3);
  ArmPicture picture(scene, arm);
  picture.addPath("a", "#f00", {std::vector<double>(7, 0), std::vector<double>(7, 0.3)});
  picture.addPath("b", "#0f0", {});
  const std::string svg = picture.svg();
  EXPECT_NE(svg.find("top view (x, y)"), std::string::npos);
  EXPECT_NE(svg.find("side view (x, z)"), std::string::npos);
  EXPECT_NE(svg.find("b (no solution)"), std::string::npos);
  std::size_t traces = 0;
  for (auto p = svg.find("stroke='#f00' stroke-width"); p != std::string::npos;
       p = svg.find("stroke='#f00' stroke-width", p + 1))
    ++traces;
  // Per projection one polyline per body point, plus the legend line.
  EXPECT_EQ(traces, 2u * arm->numBodyPoints() + 1);
}

}  // namespace
}  // namespace ompl_deform::cli
