// Every fem writer (VTK, TetGen, OBJ, STL) refuses an existing non-regular target - a FIFO, a
// directory, a symlink to a FIFO, /dev/null - with a FemError naming it, and leaves it as it was;
// a huge or non-regular mesh input fails from its size or type, before it is read.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/fem/VtkWriter.h"

namespace fs = std::filesystem;
using namespace ompl_deform::fem;

namespace {

std::string femError(const std::function<void()>& f) {
  try {
    f();
  } catch (const FemError& e) {
    return e.what();
  }
  return "";
}

struct Dir {
  fs::path path = fs::temp_directory_path() / ("ompl_deform_fem_out_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
  std::string operator/(const std::string& n) const { return (path / n).string(); }
};

bool isFifo(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

}  // namespace

TEST(OutputFiles, WritersRefuseFifosDirectoriesAndDevNull) {
  Dir d;
  const TetMesh mesh = BoxMesher::mesh({1, 1, 1}, {1, 1, 1});
  const SurfaceMesh surface = SurfaceMesh::icosphere(1.0, 0);
  ASSERT_EQ(::mkfifo((d / "f.vtu").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.obj").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.stl").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((d / "f.node").c_str(), 0600), 0);
  fs::create_symlink(d / "f.vtu", d / "link.vtu");
  fs::create_directories(d / "dir.vtu");
  const struct {
    std::string path, kind;
    std::function<void()> write;
  } cases[] = {
      {d / "f.vtu", "a FIFO", [&] { VtkWriter::write(d / "f.vtu", mesh); }},
      {d / "link.vtu", "a FIFO", [&] { VtkWriter::write(d / "link.vtu", mesh); }},
      {d / "dir.vtu", "a directory", [&] { VtkWriter::write(d / "dir.vtu", mesh); }},
      {d / "f.obj", "a FIFO", [&] { surface.writeObj(d / "f.obj"); }},
      {d / "f.stl", "a FIFO", [&] { surface.writeStlBinary(d / "f.stl"); }},
      {d / "f.node", "a FIFO", [&] { TetGenReader::write(d / "f", mesh); }},
  };
  for (const auto& c : cases) {
    const std::string msg = femError(c.write);
    EXPECT_NE(msg.find(c.path + ": output exists and is " + c.kind), std::string::npos)
        << c.path << ": " << msg;
  }
  EXPECT_TRUE(isFifo(d / "f.vtu") && isFifo(d / "f.obj") && isFifo(d / "f.stl") &&
              isFifo(d / "f.node"));
  EXPECT_TRUE(fs::is_directory(d / "dir.vtu"));
  const std::string null = femError([&] { surface.writeObj("/dev/null"); });
  EXPECT_NE(null.find("/dev/null: output exists and is a character device"), std::string::npos)
      << null;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // Regular targets are written atomically; no temporary file is left.
  surface.writeObj(d / "ok.obj");
  EXPECT_EQ(SurfaceMesh::readObj(d / "ok.obj").numTriangles(), surface.numTriangles());
  EXPECT_FALSE(fs::exists(d / ("ok.obj.tmp." + std::to_string(::getpid()))));
}

TEST(OutputFiles, HugeOrNonRegularMeshInputsFailBeforeReading) {
  Dir d;
  for (const char* name : {"big.obj", "big.stl", "big.node", "big.msh"}) {
    std::ofstream(d / name).put('s');
    ASSERT_EQ(::truncate((d / name).c_str(), 3ll << 30), 0);  // sparse
  }
  const std::string size = " is 3221225472 bytes, larger than the limit of 1073741824 bytes";
  EXPECT_NE(femError([&] { SurfaceMesh::read(d / "big.obj"); }).find("OBJ file" + size),
            std::string::npos);
  EXPECT_NE(femError([&] { SurfaceMesh::read(d / "big.stl"); }).find("STL file" + size),
            std::string::npos);
  EXPECT_NE(femError([&] { TetGenReader::read(d / "big"); }).find(d / "big.node: file" + size),
            std::string::npos);
  EXPECT_NE(femError([&] { GmshReader::read(d / "big.msh"); }).find(d / "big.msh: file" + size),
            std::string::npos);
  // Within the cap: a sparse (all zero bytes) file fails at its first line's length cap.
  ASSERT_EQ(::truncate((d / "big.msh").c_str(), 100ll << 20), 0);
  EXPECT_NE(femError([&] {
              GmshReader::read(d / "big.msh");
            }).find(d / "big.msh:1: line longer than 16777216 bytes"),
            std::string::npos);
  // A binary STL whose triangle count does not match its size fails before it is read.
  ASSERT_EQ(::truncate((d / "big.stl").c_str(), 500ll << 20), 0);
  EXPECT_NE(femError([&] {
              SurfaceMesh::read(d / "big.stl");
            }).find("binary STL declares 0 triangles (84 bytes) but the file has 524288000"),
            std::string::npos);
  ASSERT_EQ(::mkfifo((d / "fifo.obj").c_str(), 0600), 0);
  EXPECT_NE(femError([&] { SurfaceMesh::read(d / "fifo.obj"); }).find("is not a regular file"),
            std::string::npos);
}
