// `ompl-deform predict` run as a user runs it: its predictions equal gp::CostModel::predict on
// the same rows (read back with full precision), and bad input exits 1 naming file and line
// without writing the output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/ScratchFolder.h"
#include "ompl_deform/gp/CostModel.h"

namespace ompl_deform {
namespace {

namespace fs = std::filesystem;

std::string dir() { return test::processScratch().path().string(); }

std::string write(const std::string& name, const std::string& text) {
  const std::string p = dir() + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string readAll(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/** Run `ompl-deform predict ARGS`; returns the exit status, \p output gets stdout + stderr. */
int predict(const std::string& args, std::string& output) {
  const std::string log = dir() + "/log.txt";
  const std::string cmd =
      std::string("'") + OMPL_DEFORM_EXE + "' predict " + args + " > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  output = readAll(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::vector<double>> readCsv(const std::string& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line, f;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    rows.emplace_back();
    while (std::getline(ls, f, ',')) rows.back().push_back(std::stod(f));
  }
  return rows;
}

void checkModel(const std::string& model, const std::string& rowsText, int dim, int n) {
  const std::string in = write("rows" + std::to_string(dim) + ".csv", rowsText);
  const std::string out = dir() + "/pred" + std::to_string(dim) + ".csv";
  std::string log;
  ASSERT_EQ(predict("--model '" + model + "' --in '" + in + "' --out '" + out + "'", log), 0)
      << log;
  EXPECT_NE(log.find("predicted " + std::to_string(n) + " rows"), std::string::npos) << log;
  std::string header;
  const auto rows = readCsv(out, header);
  EXPECT_EQ(header,
            dim == 2 ? "theta_s,theta_e,l,mean,sd" : "theta_s,phi_s,theta_e,phi_e,l,mean,sd");
  ASSERT_EQ(static_cast<int>(rows.size()), n);
  const gp::CostModelPtr m = gp::CostModel::read(model);
  const int d = dim == 2 ? 3 : 5;
  for (const auto& r : rows) {
    ASSERT_EQ(static_cast<int>(r.size()), d + 2);
    const gp::Prediction p = m->predict(r.data());
    EXPECT_EQ(r[d], p.mean);  // bitwise: 17 significant digits round-trip
    EXPECT_EQ(r[d + 1], std::sqrt(p.variance));
  }
}

TEST(CliPredict, EqualsCostModelPredictIn2dAnd3d) {
  const std::string models = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/models/";
  checkModel(models + "curtain_2d.gpm",
             "theta_s,theta_e,l\n0,3.14159,0.5\n1.2,4.5,0.8\n\n6.0,2.0,0.1\n", 2, 3);
  checkModel(models + "foam_cube_3d.gpm", "0.5,0.1,3.6,-0.2,0.3\n2,-1,5,1,0.05\n", 3, 2);
}

TEST(CliPredict, BadInputExitsOneAndWritesNothing) {
  const std::string model = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/models/curtain_2d.gpm";
  const std::string out = dir() + "/never.csv";
  std::string log;
  const std::string cols = write("cols.csv", "0,1,0.5\n0,1\n");
  EXPECT_EQ(predict("--model '" + model + "' --in '" + cols + "' --out '" + out + "'", log), 1);
  EXPECT_NE(log.find(cols + ":2: expected 3 columns (theta_s,theta_e,l), found 2"),
            std::string::npos)
      << log;
  const std::string nan = write("nan.csv", "0,1,0.5\n0,1,0.5\n0,nan,0.5\n");
  EXPECT_EQ(predict("--model '" + model + "' --in '" + nan + "' --out '" + out + "'", log), 1);
  EXPECT_NE(log.find(nan + ":3: column 2 is NaN or infinite"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  // The output is checked before any work: never an input, never a non-regular file.
  const std::string good = write("good.csv", "0,1,0.5\n");
  const std::string before = readAll(good);
  EXPECT_EQ(predict("--model '" + model + "' --in '" + good + "' --out '" + good + "'", log), 1);
  EXPECT_NE(log.find("is the input --in"), std::string::npos) << log;
  EXPECT_EQ(readAll(good), before);
  EXPECT_EQ(predict("--model '" + model + "' --in '" + good + "' --out /dev/null", log), 1);
  EXPECT_NE(log.find("/dev/null: output exists and is a character device"), std::string::npos)
      << log;
  EXPECT_EQ(predict("--model '" + model + "' --in '" + good + "' --out '" + model + "'", log), 1);
  EXPECT_NE(log.find("is the input --model"), std::string::npos) << log;
}

TEST(CliPredict, HelpNamesTheColumnsAndDefaults) {
  std::string log;
  EXPECT_EQ(predict("--help", log), 0);
  EXPECT_NE(log.find("theta_s,theta_e,l"), std::string::npos) << log;
  EXPECT_NE(log.find("--threads"), std::string::npos) << log;
  EXPECT_NE(log.find("--threads INT=0"), std::string::npos) << log;  // its default
}

}  // namespace
}  // namespace ompl_deform
