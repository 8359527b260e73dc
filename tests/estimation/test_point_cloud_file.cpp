#include <gtest/gtest.h>

#include <cstring>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/PointCloudFile.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

namespace {
std::string cloudErrorOf(const std::string& path) {
  try {
    PointCloudFile::read(path);
  } catch (const EstimationError& e) {
    return e.what();
  }
  return "";
}
template <class T>
void put(std::string& s, T v, bool big = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}
}  // namespace

TEST(PointCloudFile, ReadsAsciiAndBinaryPly) {
  TempPath file("cloud.ply");
  file.write(
      "ply\nformat ascii 1.0\ncomment test\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 0\nproperty list uchar int "
      "vertex_indices\n"
      "end_header\n1 2 3 255\n-0.5 0.25 4 0\n");
  auto pts = PointCloudFile::read(file.path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1], Eigen::Vector3d(-0.5, 0.25, 4));
  for (bool big : {false, true}) {
    std::string s =
        std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
        " 1.0\nelement vertex 2\nproperty double z\nproperty short s\nproperty float x\n"
        "property float y\nend_header\n";
    put(s, 3.5, big);
    put(s, static_cast<short>(-2), big);
    put(s, 1.0f, big);
    put(s, 2.0f, big);
    put(s, -1.25, big);
    put(s, static_cast<short>(7), big);
    put(s, 0.5f, big);
    put(s, 0.0f, big);
    file.write(s);
    pts = PointCloudFile::read(file.path);
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_EQ(pts[0], Eigen::Vector3d(1, 2, 3.5));
    EXPECT_EQ(pts[1], Eigen::Vector3d(0.5, 0, -1.25));
  }
}

TEST(PointCloudFile, ReadsAsciiAndBinaryPcd) {
  TempPath file("cloud.pcd");
  const std::string head =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 8 2\nTYPE F F F U\n"
      "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n";
  file.write(head + "DATA ascii\n1 2 3 9\n4 5 6 9\n");
  auto pts = PointCloudFile::read(file.path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1], Eigen::Vector3d(4, 5, 6));
  std::string s = head + "DATA binary\n";
  put(s, 1.5f);
  put(s, -2.0f);
  put(s, 0.125);
  put(s, static_cast<unsigned short>(3));
  put(s, 0.0f);
  put(s, 1.0f);
  put(s, 2.0);
  put(s, static_cast<unsigned short>(3));
  file.write(s);
  pts = PointCloudFile::read(file.path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0], Eigen::Vector3d(1.5, -2, 0.125));
  EXPECT_EQ(pts[1], Eigen::Vector3d(0, 1, 2));
}

TEST(PointCloudFile, BadCloudsGiveClearErrors) {
  TempPath ply("bad.ply"), pcd("bad.pcd");
  const std::string plyHead =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  struct Case {
    const TempPath& file;
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {ply, plyHead + "1 2 3\nnan 0 0\n", ply.path + ":9: point 2 is not finite"},
      {ply, plyHead + "1 2 3\n", ply.path + ":8: unexpected end of file after 1 of 2 points"},
      {ply,
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n",
       ply.path + ": the point cloud has no points"},
      {ply,
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n",
       ply.path + ":6: no 'z' property"},
      {ply,
       "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\n"
       "property float y\nproperty float z\nend_header\nabc",
       ply.path + ": binary data holds 0 points, the header declares 5"},
      {ply, "solid x\n", ply.path + ":1: not a PLY file"},
      {pcd, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n",
       pcd.path + ":5: DATA binary_compressed is not supported"},
      {pcd, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA ascii\n1 2 3\nnan nan nan\n",
       pcd.path + ":7: point 2 is not finite"},
      {pcd, "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n", pcd.path + ":5: no 'z'"},
  };
  for (const Case& c : cases) {
    c.file.write(c.text);
    const std::string what = cloudErrorOf(c.file.path);
    EXPECT_NE(what.find(c.expected), std::string::npos)
        << "got: " << what << "\nexpected: " << c.expected;
  }
  EXPECT_NE(cloudErrorOf(ply.path + ".xyz"), "");
  EXPECT_NE(cloudErrorOf("/nonexistent/cloud.ply"), "");
}
