// gp::PredictionFile: the rows and predictions CSV files of `ompl-deform predict`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "Synthetic.h"
#include "common/ScratchFolder.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/PredictionFile.h"

namespace ompl_deform::gp {
namespace {

namespace fs = std::filesystem;

std::string tempFile(const std::string& name, const std::string& text) {
  const std::string p = ompl_deform::test::processScratch().file(name);
  test::writeAll(p, text);
  return p;
}

std::string errorOf(const std::string& path, int dim = 2) {
  try {
    PredictionFile::readRows(path, dim, 1.0);
  } catch (const GpError& e) {
    return e.what();
  }
  return "";
}

TEST(PredictionFile, ReadsRowsWithOrWithoutHeader) {
  const std::string a = tempFile("a.csv", "theta_s,theta_e,l\n0.5,1.5,0.25\n\n 6.25 , 0, 2\r\n");
  const Eigen::MatrixXd x = PredictionFile::readRows(a, 2, 1.0);
  ASSERT_EQ(x.rows(), 2);
  ASSERT_EQ(x.cols(), 3);
  EXPECT_EQ(x(0, 0), 0.5);
  EXPECT_EQ(x(0, 1), 1.5);
  EXPECT_EQ(x(0, 2), 0.25);
  EXPECT_EQ(x(1, 0), 6.25);
  EXPECT_EQ(x(1, 2), 2.0);
  const std::string b = tempFile("b.csv", "0.1,-0.2,3,1.5,0.5\n");
  const Eigen::MatrixXd y = PredictionFile::readRows(b, 3, 1.0);
  ASSERT_EQ(y.rows(), 1);
  EXPECT_EQ(y(0, 1), -0.2);
}

TEST(PredictionFile, BadRowsNameFileAndLine) {
  struct Case {
    const char* text;
    std::string message;
  };
  const Case cases[] = {
      {"0.5,1.5\n", ":1: expected 3 columns (theta_s,theta_e,l), found 2"},
      {"theta_s,theta_e,l\n0.5,1.5,0.2\n0.5,1.5,0.2,4\n", ":3: expected 3 columns"},
      {"0.5,nan,0.2\n", ":1: column 2 is NaN or infinite"},
      {"0.5,1,inf\n", ":1: column 3 is NaN or infinite"},
      {"0.5,1.5,0.2\n0.5,x,0.2\n", ":2: column 2 'x' is not a number"},
      {"0.5,1.5,\n", ":1: column 3 '' is not a number"},
      {"0.5,1.5,1e999\n", ":1: column 3 '1e999' is not a number"},
      {"7,1.5,0.2\n", ":1: theta_s = 7.000000 is outside [0, 2 pi]"},
      {"1,1.5,2.5\n", ":1: l = 2.500000 is outside [0, 2 radius]"},
      {"ts,te,l\n1,1,1\n", ":1: header 'ts,te,l' does not name the 3 input columns"},
      {"\n\n", ": no rows"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string p = tempFile("bad" + std::to_string(k++) + ".csv", c.text);
    const std::string e = errorOf(p);
    EXPECT_EQ(e.rfind(p + c.message, 0), 0u) << e;
  }
  EXPECT_EQ(errorOf(tempFile("dim3.csv", "1,1,1\n"), 3)
                .rfind(tempFile("dim3.csv", "1,1,1\n") + ":1: expected 5 columns", 0),
            0u);
  EXPECT_NE(errorOf("/no/such/rows.csv").find("/no/such/rows.csv"), std::string::npos);
}

TEST(PredictionFile, WritesEveryValueSoItReadsBackExactly) {
  Eigen::MatrixXd x(2, 3);
  x << 0.1, 1.0 / 3, 0.7, 2.0, 3.0, 1e-17;
  Eigen::VectorXd mean(2), var(2);
  mean << 0.123456789012345678, 0;
  var << 2.0, 1e-30;
  const std::string p = tempFile("pred.csv", "");
  PredictionFile::write(p, 2, x, mean, var);
  std::ifstream in(p);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "theta_s,theta_e,l,mean,sd");
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(std::getline(in, line));
    std::vector<double> v;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 5u);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(v[j], x(i, j));
    EXPECT_EQ(v[3], mean[i]);
    EXPECT_EQ(v[4], std::sqrt(var[i]));
  }
  EXPECT_FALSE(std::getline(in, line));
}

}  // namespace
}  // namespace ompl_deform::gp
