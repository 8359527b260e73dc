// Data-set (version 2) and model (version 4) files: standard FNV-1a checksums over the bytes as
// written, a checksum over the model header, validated fields, counts checked against the file
// size before allocation; the previous versions (shipped demos) are still read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ModelFileTestUtil.h"
#include "Synthetic.h"
#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/GpError.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;
using test::expectLoadError;
using test::fnv1aHex;
using test::readAll;
using test::replaced;
using test::withHeaderChecksum;
using test::writeAll;

namespace {

const std::string kDemo = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/models/";

/* A version 2 data-set file with the given header fields (JSON members without braces), row
   lines and checksum (default: standard FNV-1a over the row lines as given). */
std::string dataSetText(const std::string& fields, const std::string& rows, int n,
                        const std::string& checksum = "") {
  const std::string sum = checksum.empty() ? fnv1aHex(rows) : checksum;
  return "ompl_deform_dataset 2\n{\"checksum\":\"" + sum +
         "\",\"density\":15.0,\"dim\":2,\"input_names\":[\"theta_s\",\"theta_e\",\"l\"],"
         "\"object\":\"hand\",\"poisson_ratio\":0.3," +
         fields +
         ",\"seed\":1,\"trajectories_discarded\":0,\"trajectories_drawn\":2,"
         "\"youngs_modulus\":2000.0}\nrows " +
         std::to_string(n) + "\n" + rows + "end\n";
}

std::string loadError(const std::string& path) {
  try {
    dataset::DataSet::read(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/* A GPD model with M = 10 on 120 synthetic 2D rows of seed \p seed. */
CostModelPtr smallGpd(unsigned seed) {
  CostModelOptions o;
  o.strategy = Strategy::Decomposition;
  o.neighbors = 10;
  o.maxTrainSamples = 120;
  o.train.restarts = 1;
  return CostModel::fit(test::syntheticDataSet(120, 2, seed), o);
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST(DataSetFormat, ChecksumIsStandardFnv1aOverTheRowsAsWritten) {
  const std::string path = tempPath("hand.ds");
  // Rows written by hand, not in the %.17g form the writer uses.
  const std::string rows = "0 1.0 2.50 0.5 3.0\n1 0.25 1.5e0 1 0\n";
  writeAll(path, dataSetText("\"radius\":1.0", rows, 2));
  const dataset::DataSet ds = dataset::DataSet::read(path);
  EXPECT_EQ(ds.size(), 2);
  EXPECT_EQ(ds.inputs(0, 1), 2.5);
  EXPECT_EQ(ds.inputs(1, 1), 1.5);
  // The checksum of the reader's re-rendering is not the file's checksum.
  const std::string canonical = "0 1 2.5 0.5 3\n1 0.25 1.5 1 0\n";
  writeAll(path, dataSetText("\"radius\":1.0", rows, 2, fnv1aHex(canonical)));
  EXPECT_NE(loadError(path).find(":2: checksum mismatch"), std::string::npos) << loadError(path);
  // A saved file carries the standard hash of its own row bytes.
  ds.write(path);
  const std::string text = readAll(path);
  EXPECT_EQ(text.rfind("ompl_deform_dataset 2\n", 0), 0u);
  const std::size_t begin = text.find("\nrows 2\n") + 8, end = text.rfind("end\n");
  EXPECT_NE(text.find("\"checksum\":\"" + fnv1aHex(text.substr(begin, end - begin)) + "\""),
            std::string::npos);
  EXPECT_EQ(ds.checksum(), fnv1aHex(text.substr(begin, end - begin)));
  std::remove(path.c_str());
}

TEST(DataSetFormat, ShippedVersion1FilesAreStillRead) {
  for (const char* name : {"curtain_2d.ds", "foam_cube_3d.ds"}) {
    const std::string text = readAll(kDemo + name);
    ASSERT_EQ(text.rfind("ompl_deform_dataset 1\n", 0), 0u) << name;
    const dataset::DataSet ds = dataset::DataSet::read(kDemo + name);
    EXPECT_GT(ds.size(), 1000) << name;
    // Corrupting a row of a version 1 file is still caught (legacy checksum).
    std::string bad = text;
    const std::size_t row = bad.find("\nrows ") + 1;
    const std::size_t digit = bad.find_first_of("123456789", bad.find('\n', row) + 3);
    bad[digit] = bad[digit] == '1' ? '2' : '1';
    const std::string path = tempPath(name);
    writeAll(path, bad);
    EXPECT_NE(loadError(path).find("checksum mismatch"), std::string::npos) << loadError(path);
    std::remove(path.c_str());
  }
}

TEST(DataSetFormat, RadiusAndRowValuesOutsideTheParametrisationAreRefused) {
  const std::string path = tempPath("range.ds");
  const std::string good = "0 1.0 2.0 0.5 3.0\n";
  struct Case {
    std::string radius, row, message;
  };
  for (const Case& c : std::vector<Case>{
           {"0", good, ":2: header field 'radius' must be a finite number > 0, is 0"},
           {"-1.0", good, ":2: header field 'radius' must be a finite number > 0, is -1.0"},
           {"1.0", "0 -999999 2.0 0.5 3.0\n", ":4: theta_s = -999999.000000 is outside [0, 2 pi]"},
           {"1.0", "0 1.0 7.0 0.5 3.0\n", ":4: theta_e = 7.000000 is outside [0, 2 pi]"},
           {"1.0", "0 1.0 2.0 -5 3.0\n", ":4: l = -5.000000 is outside [0, 2 radius]"},
           {"1.0", "0 1.0 2.0 2.5 3.0\n", ":4: l = 2.500000 is outside [0, 2 radius]"}}) {
    writeAll(path, dataSetText("\"radius\":" + c.radius, c.row, 1));
    const std::string msg = loadError(path);
    EXPECT_NE(msg.find(path + c.message), std::string::npos) << msg;
  }
  // dim 3: the elevation must lie in [-pi/2, pi/2].
  std::string text = dataSetText("\"radius\":1.0", "0 1 2 1 0.5 0.5 1\n", 1);
  text = replaced(replaced(text, "\"dim\":2", "\"dim\":3"), "[\"theta_s\",\"theta_e\",\"l\"]",
                  "[\"theta_s\",\"phi_s\",\"theta_e\",\"phi_e\",\"l\"]");
  writeAll(path, text);
  EXPECT_NE(loadError(path).find(":4: phi_s = 2.000000 is outside [-pi/2, pi/2]"),
            std::string::npos)
      << loadError(path);
  std::remove(path.c_str());
}

TEST(DataSetFormat, RowCountsAreCheckedAgainstTheFileSizeBeforeAllocating) {
  const std::string path = tempPath("count.ds");
  writeAll(path, dataSetText("\"radius\":1.0", "0 1.0 2.0 0.5 3.0\n", 100000000));
  std::string msg = loadError(path);
  EXPECT_NE(msg.find(":3: header says 100000000 rows, but the 22 bytes after it hold at most 2"),
            std::string::npos)
      << msg;
  // A sparse 2 GiB file whose header's count would fit: the first row (zero bytes, no line
  // end) fails at the line cap instead of being read whole.
  writeAll(path, replaced(dataSetText("\"radius\":1.0", "", 100000000), "end\n", ""));
  ASSERT_EQ(::truncate(path.c_str(), 2ll << 30), 0);
  msg = loadError(path);
  EXPECT_NE(msg.find(":4: line longer than 16777216 bytes"), std::string::npos) << msg;
  std::remove(path.c_str());
}

TEST(ModelFormat, Version4ChecksumsTheHeaderWithStandardFnv1a) {
  const std::string path = tempPath("model.gpm");
  smallGpd(3)->write(path);
  const std::string text = readAll(path);
  ASSERT_EQ(text.rfind("ompl_deform_gp_model 4\n", 0), 0u);
  const std::size_t e2 = text.find('\n', text.find('\n') + 1);
  EXPECT_EQ(text.substr(e2 + 1, 32), "header_checksum " + fnv1aHex(text.substr(0, e2 + 1)));
  // The payload checksum is the standard bytewise hash of the payload as written.
  const std::size_t e3 = text.find('\n', e2 + 1);
  const std::string payload = text.substr(e3 + 1, text.size() - 5 - (e3 + 1));
  EXPECT_NE(text.find("\"payload_checksum\":\"" + fnv1aHex(payload) + "\""), std::string::npos);
  EXPECT_EQ(CostModel::read(path)->neighbors(), 10);
  // One byte of the radius changed: refused before the field is used.
  writeAll(path, replaced(text, "\"radius\":1.0", "\"radius\":9.0"));
  expectLoadError(path, "header checksum mismatch (lines 1-2 corrupt)");
  writeAll(path, replaced(text, "header_checksum ", "header_check "));
  expectLoadError(path, "line 3: expected 'header_checksum <16 hex digits>'");
  std::remove(path.c_str());
}

TEST(ModelFormat, HeaderFieldsAreValidatedNamingTheField) {
  const std::string path = tempPath("fields.gpm");
  smallGpd(4)->write(path);
  const std::string text = readAll(path);
  struct Case {
    std::string from, to, message;
  };
  for (const Case& c : std::vector<Case>{
           {"\"neighbors\":10", "\"neighbors\":0",
            "header field 'neighbors' must be an integer "
            "in [1, 1000], is 0"},
           {"\"neighbors\":10", "\"neighbors\":-1",
            "header field 'neighbors' must be an integer "
            "in [1, 1000], is -1"},
           {"\"neighbors\":10", "\"neighbors\":1000000000",
            "header field 'neighbors' must be an integer in [1, 1000], is 1000000000"},
           {"\"neighbors\":10", "\"neighbors\":1e9", "header field 'neighbors' must be an integer"},
           {"\"radius\":1.0", "\"radius\":0.0",
            "header field 'radius' must be a finite number > 0"},
           {"\"radius\":1.0", "\"radius\":-0.5",
            "header field 'radius' must be a finite number > 0"},
           {"\"local_iterations\":20", "\"local_iterations\":-1",
            "header field 'local_iterations' must be an integer in [0, 10000]"},
           {"\"rows\":", "\"rows\":1000000000,\"x\":",
            "header field 'rows' = 1000000000 needs more "
            "than the"},
           {"\"feature_dim\":", "\"feature_dim\":1000000000,\"y\":",
            "kernel: field 'feature_dim' must be an integer in [1, 64]"}}) {
    writeAll(path, withHeaderChecksum(replaced(text, c.from, c.to)));
    expectLoadError(path, c.message);
  }
  std::remove(path.c_str());
}

TEST(ModelFormat, ShippedVersion3ModelsLoadAndRoundTripBitwise) {
  const std::string path = tempPath("demo_v4.gpm");
  for (const char* name : {"curtain_2d.gpm", "foam_cube_3d.gpm"}) {
    ASSERT_EQ(readAll(kDemo + name).rfind("ompl_deform_gp_model 3\n", 0), 0u) << name;
    const auto v3 = CostModel::read(kDemo + name);
    v3->write(path);
    const auto v4 = CostModel::read(path);
    const auto q = test::syntheticDataSet(30, v3->dim(), 11);
    for (int t = 0; t < q.size(); ++t) {
      Eigen::VectorXd x = q.inputs.row(t).transpose();
      x[x.size() - 1] *= v3->radius();  // l within the model's circle or sphere
      EXPECT_EQ(v3->predict(x).mean, v4->predict(x).mean) << name << " " << t;
      EXPECT_EQ(v3->predict(x).variance, v4->predict(x).variance) << name << " " << t;
    }
    // Field checks apply to version 3 files too (they have no header checksum).
    writeAll(path, replaced(readAll(kDemo + name), "\"neighbors\":", "\"neighbors\":-1,\"n\":"));
    expectLoadError(path, "header field 'neighbors' must be an integer in [1, 1000], is -1");
  }
  std::remove(path.c_str());
}

TEST(ModelFormat, TrainingRefusesARadiusThatIsNotPositive) {
  auto train = test::syntheticDataSet(50, 2, 5);
  CostModelOptions o;
  o.strategy = Strategy::InverseDistance;
  o.neighbors = 5;
  for (double r : {0.0, -1.0, std::nan("")}) {
    train.info.radius = r;
    try {
      CostModel::fit(train, o);
      ADD_FAILURE() << "radius " << r << " accepted";
    } catch (const GpError& e) {
      EXPECT_NE(std::string(e.what()).find("radius must be a finite number > 0"), std::string::npos)
          << e.what();
    }
  }
  train.info.radius = 1.0;
  o.neighbors = 1001;
  EXPECT_THROW(CostModel::fit(train, o), GpError);
}
