#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/DepthCamera.h"
#include "ompl_deform/estimation/DepthImage.h"
#include "ompl_deform/estimation/DepthImageFile.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/PointCloudFile.h"
#include "ompl_deform/estimation/ProbeCsvFile.h"
#include "ompl_deform/estimation/SamplesFile.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

namespace {

// A 3 x 2 16-bit grayscale PNG made by an independent encoder (Python's zlib and struct) with
// the values {1000, 0, 2500; 65535, 400, 1234}.
const char kPng16[] =
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x03\x00\x00\x00"
    "\x02\x10\x00\x00\x00\x00\xe8\x8f\xe5\x85\x00\x00\x00\x16\x49\x44\x41\x54\x78\x9c\x63\x60\x7e"
    "\xc1\xc0\xc0\x79\x84\xe1\xff\x7f\xc6\x09\x2c\x97\x00\x1f\x09\x05\x1e\x3d\xdd\x89\x19\x00\x00"
    "\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
// The same encoder's 2 x 1 8-bit grayscale PNG.
const char kPng8[] =
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02\x00\x00\x00"
    "\x01\x08\x00\x00\x00\x00\xd1\x49\x20\x56\x00\x00\x00\x0b\x49\x44\x41\x54\x78\x9c\x63\x60\x64"
    "\x02\x00\x00\x07\x00\x04\x76\x49\xe3\x28\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";

void writeBytes(const std::string& path, const char* data, size_t size) {
  std::ofstream(path, std::ios::binary).write(data, static_cast<std::streamsize>(size));
}

const char kIntrinsics[] =
    "format: ompl_deform-depth-camera\nfx: 2\nfy: 4\ncx: 1.5\ncy: 1\n"
    "pose: [1, 2, 3, 0, 0, 0, 1]  # 180 degrees about z\n";

}  // namespace

TEST(DepthImageFile, ReadsAnIndependentlyEncoded16BitPng) {
  TempPath png("depth.png"), yaml("depth.yaml");
  ASSERT_EQ(DepthImageFile::companionPath(png.path), yaml.path);
  writeBytes(png.path, kPng16, sizeof(kPng16) - 1);
  yaml.write(kIntrinsics);
  const DepthImage image = DepthImageFile::read(png.path);
  ASSERT_EQ(image.width(), 3);
  ASSERT_EQ(image.height(), 2);
  EXPECT_DOUBLE_EQ(image.depth(0, 0), 1.0);
  EXPECT_EQ(image.depth(1, 0), 0.0);  // 0: no depth
  EXPECT_DOUBLE_EQ(image.depth(2, 0), 2.5);
  EXPECT_EQ(image.depth(0, 1), 0.0);  // 65.535 m: beyond max_range
  EXPECT_DOUBLE_EQ(image.depth(1, 1), 0.4);
  EXPECT_DOUBLE_EQ(image.depth(2, 1), 1.234);
  // Pixel (2, 0) at 2.5 m: camera ((2.5 - 1.5) / 2, (0.5 - 1) / 4, 1) * 2.5, rotated by pi
  // about z and moved by (1, 2, 3).
  const auto pts = image.points();
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_TRUE(pts[1].isApprox(Eigen::Vector3d(1 - 1.25, 2 + 0.3125, 3 + 2.5), 1e-12)) << pts[1];
}

TEST(DepthImageFile, RoundTripsARenderedImage) {
  DepthCamera::Options o;
  o.depthSigma = 0.002;
  const DepthCamera cam(
      o, DepthCamera::lookAt(Eigen::Vector3d(0.6, -0.4, 0.5), Eigen::Vector3d(0, 0, 0.1)));
  const DepthImage image =
      cam.image(fem::SurfaceMesh::box(Eigen::Vector3d(0.2, 0.3, 0.2), Eigen::Vector3d(0, 0, 0.1)));
  ASSERT_GT(image.validPixels(), 500);
  TempPath png("rt.png"), yaml("rt.yaml");
  DepthImageFile::write(png.path, image, 1e-4);
  const DepthImage back = DepthImageFile::read(png.path);
  ASSERT_EQ(back.validPixels(), image.validPixels());
  for (size_t k = 0; k < image.depths().size(); ++k)
    ASSERT_NEAR(back.depths()[k], image.depths()[k], 0.5e-4 + 1e-12) << k;
  EXPECT_TRUE(back.pose().isApprox(image.pose(), 1e-12));
  EXPECT_DOUBLE_EQ(back.intrinsics().fx, o.fx);
  EXPECT_DOUBLE_EQ(back.intrinsics().cy, o.cy);
  // A depth beyond 16 bits at this scale is refused and writes nothing.
  TempPath far("far.png");
  EXPECT_NE(errorOf([&] { DepthImageFile::write(far.path, image, 1e-5); }).find("16 bits"),
            std::string::npos);
  EXPECT_FALSE(std::ifstream(far.path).good());
}

TEST(DepthImageFile, BadInputNamesTheFileAndKey) {
  TempPath png("bad.png"), yaml("bad.yaml");
  writeBytes(png.path, kPng16, sizeof(kPng16) - 1);
  auto withYaml = [&](const std::string& text) {
    yaml.write(text);
    return errorOf([&] { DepthImageFile::read(png.path); });
  };
  EXPECT_NE(withYaml("format: ompl_deform-depth-camera\nfx: 2\nfy: 4\ncx: 1\n").find("'cy'"),
            std::string::npos);
  EXPECT_NE(withYaml("format: ompl_deform-depth-camera\nfx: .nan\nfy: 4\ncx: 1\ncy: 1\n")
                .find(yaml.path + ":2"),
            std::string::npos);
  EXPECT_NE(withYaml(std::string(kIntrinsics) + "fz: 1\n").find("fz"), std::string::npos);
  EXPECT_NE(withYaml(std::string(kIntrinsics) + "min_range: 3\nmax_range: 4\n").find("no pixel"),
            std::string::npos);
  yaml.write(kIntrinsics);
  writeBytes(png.path, kPng16, 40);  // truncated
  EXPECT_NE(errorOf([&] { DepthImageFile::read(png.path); }).find(png.path + ": not a readable"),
            std::string::npos);
  writeBytes(png.path, kPng8, sizeof(kPng8) - 1);
  EXPECT_NE(errorOf([&] { DepthImageFile::read(png.path); }).find("bit depth 8"),
            std::string::npos);
  writeBytes(png.path, "GIF89a", 6);
  EXPECT_NE(errorOf([&] { DepthImageFile::read(png.path); }).find(png.path), std::string::npos);
}

TEST(ProbeCsvFile, ReadsColumnsInAnyOrderAndRoundTrips) {
  TempPath csv("probe.csv");
  csv.write(
      "# probing\nforce_z, contact_x,contact_y,contact_z,force_x,force_y\n"
      "-3,0,0,0.2,0,0\n\n-6.5,0.01,-0.02,0.2,0.5,0\n");
  const auto r = ProbeCsvFile::read(csv.path);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].contact, Eigen::Vector3d(0.01, -0.02, 0.2));
  EXPECT_EQ(r[1].force, Eigen::Vector3d(0.5, 0, -6.5));
  EXPECT_EQ(r[1].name, csv.path + ":5 (sample 2)");
  TempPath out("probe_out.csv");
  std::vector<ProbeRecord> w = r;
  w[0].cloud = "a.ply";
  w[1].cloud = "b.pcd";
  ProbeCsvFile::write(out.path, w);
  const auto back = ProbeCsvFile::read(out.path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].force, w[1].force);
  EXPECT_EQ(back[1].cloud, "b.pcd");
}

TEST(ProbeCsvFile, BadRowsNameTheLine) {
  TempPath csv("bad.csv");
  const std::string header = "contact_x,contact_y,contact_z,force_x,force_y,force_z\n";
  auto err = [&](const std::string& text) {
    csv.write(text);
    return errorOf([&] { ProbeCsvFile::read(csv.path); });
  };
  EXPECT_NE(err(header + "0,0,0.2,0,0,-1\n0,0,nan,0,0,-1\n").find(csv.path + ":3: contact_z"),
            std::string::npos);
  EXPECT_NE(err(header + "0,0,0.2,0,0,0\n").find(":2: the force has zero magnitude"),
            std::string::npos);
  EXPECT_NE(err(header + "0,0,0.2,0,0\n").find(":2: expected 6 fields, got 5"), std::string::npos);
  EXPECT_NE(err("contact_x,contact_y,force_x,force_y,force_z\n").find("missing column 'contact_z'"),
            std::string::npos);
  EXPECT_NE(err("contact_x,contact_x\n").find("appears twice"), std::string::npos);
  EXPECT_NE(err(header).find("no samples"), std::string::npos);
  EXPECT_NE(err("# nothing\n").find("empty"), std::string::npos);
  EXPECT_NE(err("contact_x,contact_y,contact_z,force_x,force_y,force_z,cloud\n0,0,0,0,0,1, \n")
                .find(":2: empty cloud name"),
            std::string::npos);
}

TEST(ProbeCsvFile, SamplesLoadTheirCloudsAndCheckCounts) {
  TempPath csv("with.csv"), ply("with_scan.ply");
  ply.write(
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0.2\n0.1 0 0.2\n");
  const std::string name = ply.path.substr(ply.path.find_last_of('/') + 1);
  csv.write("contact_x,contact_y,contact_z,force_x,force_y,force_z,cloud\n0,0,0.2,0,0,-2," + name +
            "\n");
  auto s = ProbeCsvFile::samples(csv.path);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].points.size(), 2u);
  EXPECT_EQ(s[0].points[1], Eigen::Vector3d(0.1, 0, 0.2));
  EXPECT_EQ(s[0].force, Eigen::Vector3d(0, 0, -2));
  EXPECT_NE(errorOf([&] { ProbeCsvFile::samples(csv.path, {ply.path}); }).find("cloud column"),
            std::string::npos);
  csv.write(
      "contact_x,contact_y,contact_z,force_x,force_y,force_z\n0,0,0.2,0,0,-2\n"
      "0,0,0.2,0,0,-4\n");
  EXPECT_NE(errorOf([&] {
              ProbeCsvFile::samples(csv.path, {ply.path});
            }).find("2 samples but 1 clouds given"),
            std::string::npos);
  EXPECT_EQ(ProbeCsvFile::samples(csv.path, {ply.path, ply.path}).size(), 2u);
  // A missing cloud names the record.
  EXPECT_NE(errorOf([&] {
              ProbeCsvFile::samples(csv.path, {ply.path, ply.path + ".x.ply"});
            }).find(csv.path + ":3 (sample 2)"),
            std::string::npos);
}

TEST(ProbeCsvFile, RealDataPathReproducesTheSamples) {
  // Simulated samples exported as PLY clouds plus a CSV read back equal the originals.
  const auto model = cube(2, 2);
  const auto original = samples(model, {5, 10});
  TempPath csv("real.csv"), a("real_1.ply"), b("real_2.ply");
  PointCloudFile::writePly(a.path, original[0].points);
  PointCloudFile::writePly(b.path, original[1].points);
  std::vector<ProbeRecord> rows(2);
  for (int k = 0; k < 2; ++k) {
    rows[k].contact = original[k].contact;
    rows[k].force = original[k].force;
    rows[k].name = "row";
  }
  rows[0].cloud = a.path;                                       // absolute
  rows[1].cloud = b.path.substr(b.path.find_last_of('/') + 1);  // relative to the CSV
  ProbeCsvFile::write(csv.path, rows);
  const auto back = ProbeCsvFile::samples(csv.path);
  ASSERT_EQ(back.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].force, original[k].force);
    EXPECT_EQ(back[k].contact, original[k].contact);
    ASSERT_EQ(back[k].points.size(), original[k].points.size());
    for (size_t i = 0; i < back[k].points.size(); ++i)
      ASSERT_EQ(back[k].points[i], original[k].points[i]);
    EXPECT_NO_THROW(model->checkSample(back[k]));
  }
}
