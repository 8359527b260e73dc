#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "TempFolderTest.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/OccupancyGrid.h"

namespace fs = std::filesystem;
using ompl_deform::navigation::NavigationError;
using ompl_deform::navigation::OccupancyGrid;
using Cell = OccupancyGrid::Cell;

namespace {

class MapFiles : public TempFolderTest {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  /** The message of the NavigationError load() throws for \p yaml ("" if none). */
  std::string loadError(const std::string& yaml) const {
    try {
      OccupancyGrid::read(path(yaml));
    } catch (const NavigationError& e) {
      return e.what();
    }
    return "";
  }
};

OccupancyGrid randomMap(unsigned w, unsigned h, std::mt19937& rng) {
  OccupancyGrid g(w, h, 0.05, {1.5, -2.25, 0.0});
  std::uniform_int_distribution<int> pick(0, 2);
  for (unsigned iy = 0; iy < h; ++iy)
    for (unsigned ix = 0; ix < w; ++ix) {
      const int k = pick(rng);
      g.set(ix, iy, k == 0 ? Cell::Free : k == 1 ? Cell::Occupied : Cell::Unknown);
    }
  return g;
}

const std::string kYaml =
    "image: m.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

}  // namespace

TEST_F(MapFiles, RoundTripKeepsCellsAndFields) {
  std::mt19937 rng(7);
  for (bool negate : {false, true}) {
    OccupancyGrid g = randomMap(37, 23, rng);
    g.setNegate(negate);
    g.setThresholds(0.7, 0.1);
    g.write(path("map.yaml"));
    const OccupancyGrid r = OccupancyGrid::read(path("map.yaml"));
    EXPECT_EQ(r.width(), 37u);
    EXPECT_EQ(r.height(), 23u);
    EXPECT_EQ(r.resolution(), 0.05);
    EXPECT_EQ(r.origin(), g.origin());
    EXPECT_EQ(r.negate(), negate);
    EXPECT_EQ(r.occupiedThresh(), 0.7);
    EXPECT_EQ(r.freeThresh(), 0.1);
    EXPECT_TRUE(r.cells() == g.cells());
    EXPECT_FALSE(fs::exists(path("map.yaml.tmp")));
    EXPECT_FALSE(fs::exists(path("map.pgm.tmp")));
  }
}

TEST_F(MapFiles, ReadsMapServerImagesRowsFromTheTop) {
  // P2, 3 x 2, maxval 255: the first image row is the top (iy = 1) row of the map.
  write("m.pgm", "P2\n# a comment\n3 2\n255\n0 254 205\n254 254 0\n");
  write("m.yaml", kYaml);
  const OccupancyGrid g = OccupancyGrid::read(path("m.yaml"));
  EXPECT_EQ(g.at(0, 1), Cell::Occupied);
  EXPECT_EQ(g.at(1, 1), Cell::Free);
  EXPECT_EQ(g.at(2, 1), Cell::Unknown);
  EXPECT_EQ(g.at(0, 0), Cell::Free);
  EXPECT_EQ(g.at(2, 0), Cell::Occupied);
  // negate: 0 is free, 255 occupied.
  write("n.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n");
  const OccupancyGrid n = OccupancyGrid::read(path("n.yaml"));
  EXPECT_EQ(n.at(0, 1), Cell::Free);
  EXPECT_EQ(n.at(1, 1), Cell::Occupied);
  // 16-bit binary image: maxval 1000, big-endian.
  write("w.pgm", std::string("P5 2 1 1000\n") + '\x03' + '\xe8' + '\x00' + '\x00');
  write("w.yaml", "image: w.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n");
  const OccupancyGrid w = OccupancyGrid::read(path("w.yaml"));
  EXPECT_EQ(w.at(0, 0), Cell::Free);
  EXPECT_EQ(w.at(1, 0), Cell::Occupied);
}

TEST_F(MapFiles, BadFilesNameFileAndField) {
  write("m.pgm", "P5\n2 2\n255\n" + std::string(4, '\xfe'));
  auto expectError = [&](const std::string& yaml, const std::string& part) {
    write("bad.yaml", yaml);
    const std::string e = loadError("bad.yaml");
    EXPECT_NE(e.find(part), std::string::npos) << "message: '" << e << "' lacks '" << part << "'";
  };
  expectError("resolution: 0.1\norigin: [0, 0, 0]\n", "missing field 'image'");
  expectError("image: gone.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n", "'image' names a missing");
  expectError("image: m.pgm\nresolution: 0\norigin: [0, 0, 0]\n", "'resolution' must be positive");
  expectError("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "bad.yaml:2: 'resolution'");
  expectError(kYaml + "mode: scale\n", "'mode'");
  expectError("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
              "'occupied_thresh' must lie in [0, 1]");
  expectError("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: -0.1\n",
              "'free_thresh' must lie in [0, 1]");
  expectError("image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n", "'origin' must be a list");
  expectError(kYaml + "colour: red\n", "unknown field 'colour'");
  // Image errors name the image.
  write("m.pgm", "P6\n2 2\n255\n" + std::string(12, '\0'));
  expectError(kYaml, "m.pgm: wrong magic 'P6'");
  write("m.pgm", "P5\n2 2\n255\n" + std::string(3, '\0'));
  expectError(kYaml, "m.pgm: size mismatch");
  write("m.pgm", "P5\n2 2\n255\n" + std::string(5, '\0'));
  expectError(kYaml, "m.pgm: size mismatch");
  write("m.pgm", "P2\n2 2\n255\n0 0 0\n");
  expectError(kYaml, "m.pgm: size mismatch");
  write("m.pgm", "P2\n2 2\n100\n0 0 0 101\n");
  expectError(kYaml, "exceeds maxval");
  write("m.pgm", "");
  expectError(kYaml, "wrong magic");
}

TEST_F(MapFiles, FailedSaveLeavesNoFile) {
  OccupancyGrid g(4, 4, 0.1);
  EXPECT_THROW(g.write(path("no_such_dir/map.yaml")), NavigationError);
  fs::create_directories(path("adir.yaml"));
  EXPECT_THROW(g.write(path("adir.yaml"), path("img.pgm")), NavigationError);
  EXPECT_FALSE(fs::exists(path("img.pgm")));
  EXPECT_THROW(OccupancyGrid(0, 3, 0.1), NavigationError);
  EXPECT_THROW(OccupancyGrid(3, 3, 0.0), NavigationError);
  EXPECT_THROW(g.setThresholds(0.2, 0.3), NavigationError);
}

TEST(OccupancyGridGeometry, CellsAndWorldPointsAgree) {
  OccupancyGrid g(10, 5, 0.2, {1.0, 2.0, M_PI / 2});
  long ix = 0, iy = 0;
  for (unsigned y = 0; y < 5; ++y)
    for (unsigned x = 0; x < 10; ++x) {
      ASSERT_TRUE(g.cellOf(g.cellCentre(x, y), ix, iy));
      EXPECT_EQ(ix, static_cast<long>(x));
      EXPECT_EQ(iy, static_cast<long>(y));
    }
  // Rotated by 90 degrees: the map's x axis is the world's y axis.
  EXPECT_NEAR(g.cellCentre(0, 0).x(), 1.0 - 0.1, 1e-12);
  EXPECT_NEAR(g.cellCentre(0, 0).y(), 2.0 + 0.1, 1e-12);
  EXPECT_FALSE(g.cellOf({1.1, 1.9}, ix, iy));
}

TEST(OccupancyGridGeometry, DistanceTransformMatchesBruteForce) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyGrid g(1 + rng() % 30, 1 + rng() % 30, 0.1);
    for (unsigned iy = 0; iy < g.height(); ++iy)
      for (unsigned ix = 0; ix < g.width(); ++ix)
        if (rng() % 23 == 0) g.set(ix, iy, rng() % 2 ? Cell::Occupied : Cell::Unknown);
    const std::vector<double> d = g.distanceToObstacles();
    for (unsigned iy = 0; iy < g.height(); ++iy)
      for (unsigned ix = 0; ix < g.width(); ++ix) {
        double best = std::numeric_limits<double>::infinity();
        for (unsigned oy = 0; oy < g.height(); ++oy)
          for (unsigned ox = 0; ox < g.width(); ++ox)
            if (g.at(ox, oy) != Cell::Free)
              best = std::min(best, (g.cellCentre(ix, iy) - g.cellCentre(ox, oy)).norm());
        if (std::isinf(best))
          EXPECT_TRUE(std::isinf(d[g.index(ix, iy)]));
        else
          EXPECT_NEAR(d[g.index(ix, iy)], best, 1e-9) << ix << " " << iy;
      }
  }
}

TEST(OccupancyGridGeometry, InflationClearsTheRobotDisc) {
  std::mt19937 rng(5);
  OccupancyGrid g(40, 30, 0.05);
  for (int k = 0; k < 25; ++k) g.set(rng() % 40, rng() % 30, Cell::Occupied);
  const double r = 0.12;
  const OccupancyGrid inf = g.inflated(r);
  // Every free cell of the inflated map: its centre is at least r from every occupied square
  // of the map (distance of a point to an axis-aligned square).
  for (unsigned iy = 0; iy < 30; ++iy)
    for (unsigned ix = 0; ix < 40; ++ix) {
      if (!inf.isFree(ix, iy)) continue;
      for (unsigned oy = 0; oy < 30; ++oy)
        for (unsigned ox = 0; ox < 40; ++ox) {
          if (g.at(ox, oy) == Cell::Free) continue;
          const Eigen::Vector2d c = g.cellCentre(ix, iy), o = g.cellCentre(ox, oy);
          const double dx = std::max(std::abs(c.x() - o.x()) - 0.025, 0.0);
          const double dy = std::max(std::abs(c.y() - o.y()) - 0.025, 0.0);
          EXPECT_GE(std::hypot(dx, dy), r);
        }
    }
  // And it does not inflate beyond radius + sqrt(2) cells: a cell whose centre is farther from
  // every occupied centre (brute force) stays free.
  int kept = 0;
  for (unsigned iy = 0; iy < 30; ++iy)
    for (unsigned ix = 0; ix < 40; ++ix) {
      double best = 1e9;
      for (unsigned oy = 0; oy < 30; ++oy)
        for (unsigned ox = 0; ox < 40; ++ox)
          if (g.at(ox, oy) != Cell::Free)
            best = std::min(best, (g.cellCentre(ix, iy) - g.cellCentre(ox, oy)).norm());
      if (best >= r + std::sqrt(2.0) * 0.05 + 1e-9) {
        EXPECT_TRUE(inf.isFree(ix, iy));
        ++kept;
      }
    }
  EXPECT_GT(kept, 100);
  EXPECT_THROW(g.inflated(-1), NavigationError);
}
