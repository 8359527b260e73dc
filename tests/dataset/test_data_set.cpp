#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "../gp/Synthetic.h"
#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/dataset/DataSetError.h"

using ompl_deform::dataset::DataSet;
using ompl_deform::dataset::DataSetError;

namespace {

using ompl_deform::gp::test::readAll;
using ompl_deform::gp::test::writeAll;

void expectError(const std::string& path, const std::string& fragment) {
  try {
    DataSet::read(path);
    FAIL() << "expected an error containing '" << fragment << "'";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(fragment), std::string::npos) << w;
    EXPECT_EQ(w.rfind(path, 0), 0u) << "error must name the file: " << w;
  }
}

/* Replace the \p k-th line (0-based) of \p text. */
std::string replaceLine(const std::string& text, int k, const std::string& with) {
  size_t b = 0;
  for (int i = 0; i < k; ++i) b = text.find('\n', b) + 1;
  const size_t e = text.find('\n', b);
  return text.substr(0, b) + with + text.substr(e);
}

}  // namespace

TEST(DataSet, SaveLoadRoundTripIsExact) {
  for (int dim : {2, 3}) {
    auto ds = ompl_deform::gp::test::syntheticDataSet(50, dim, 1, 5);
    ds.info.simulation = {{"robot", "sphere"}, {"step", 0.01}};
    ds.info.youngsModulus = 1.5e4;
    const std::string path = ::testing::TempDir() + "/ds_rt.txt";
    ds.write(path);
    const DataSet r = DataSet::read(path);
    EXPECT_EQ(r.info.object, "synthetic");
    EXPECT_EQ(r.info.dim, dim);
    EXPECT_EQ(r.info.simulation, ds.info.simulation);
    EXPECT_EQ(r.info.youngsModulus, 1.5e4);
    EXPECT_EQ(r.inputs, ds.inputs);
    EXPECT_EQ(r.costs, ds.costs);
    EXPECT_EQ(r.trajectoryIds, ds.trajectoryIds);
    EXPECT_EQ(r.checksum(), ds.checksum());
    const std::string text = readAll(path);
    EXPECT_EQ(text.rfind("ompl_deform_dataset 2\n", 0), 0u);
    EXPECT_NE(text.find("\"input_names\""), std::string::npos);
    std::remove(path.c_str());
  }
}

TEST(DataSet, LoadErrorsNameFileAndLine) {
  const auto ds = ompl_deform::gp::test::syntheticDataSet(10, 2, 2);
  const std::string path = ::testing::TempDir() + "/ds_bad.txt";
  ds.write(path);
  const std::string good = readAll(path);
  writeAll(path, replaceLine(good, 0, "ompl_deform_dataset 7"));
  expectError(path, ":1: data-set format version 7, this build reads 1 and 2");
  writeAll(path, replaceLine(good, 0, "something else"));
  expectError(path, ":1: not an ompl_deform data set");
  writeAll(path, good.substr(0, good.find("end\n")));
  expectError(path, "truncated");
  size_t cut = 0;
  for (int i = 0; i < 10; ++i) cut = good.find('\n', cut) + 1;  // header + 7 of 10 rows
  writeAll(path, good.substr(0, cut));
  expectError(path, ":11: truncated: header says 10 rows, found 7");
  writeAll(path, replaceLine(good, 5, "2 0.5 nan 1.0 3.0"));
  expectError(path, ":6: row holds a NaN or infinite value");
  writeAll(path, replaceLine(good, 6, "2 0.5 1.0 3.0"));
  expectError(path, ":7: expected 5 columns");
  writeAll(path, replaceLine(good, 4, "1 0.25 1.0 1.5 2.0"));
  expectError(path, "checksum mismatch");
  writeAll(path, replaceLine(good, 2, "rows 12"));
  expectError(path, "'end' after 10 rows, header says 12");
  std::string noField = good;
  noField.replace(noField.find("\"density\""), 9, "\"densiti\"");
  writeAll(path, noField);
  expectError(path, ":2: header field 'density' is missing");
  std::remove(path.c_str());
}

// Crashed fuzz/fuzz_dataset (out of memory): a header claiming 10^8 rows allocated 2.4 GB before
// failing.
TEST(DataSet, RowCountBeyondTheFileIsRejectedBeforeAllocating) {
  const auto ds = ompl_deform::gp::test::syntheticDataSet(10, 2, 2);
  const std::string path = ::testing::TempDir() + "/ds_rows.txt";
  ds.write(path);
  const std::string good = readAll(path);
  writeAll(path, replaceLine(good, 2, "rows 100000000"));
  expectError(path, ":3: header says 100000000 rows, but the ");
  writeAll(path, replaceLine(good, 2, "rows 9223372036854775807"));
  expectError(path, ":3: header says 9223372036854775807 rows");
  // Crashed fuzz/fuzz_dataset (UBSan): a real where an integer belongs was cast to uint64.
  std::string realSeed = good;
  const std::size_t at = realSeed.find("\"seed\":") + 7;
  realSeed.replace(at, realSeed.find(',', at) - at, "1.5e100");
  writeAll(path, realSeed);
  expectError(path, ":2: header field 'seed' must be an integer");
  std::remove(path.c_str());
}

TEST(DataSet, AppendSumsCounts) {
  auto a = ompl_deform::gp::test::syntheticDataSet(10, 3, 1);
  const auto b = ompl_deform::gp::test::syntheticDataSet(5, 3, 2);
  a.append(b);
  EXPECT_EQ(a.size(), 15);
  EXPECT_EQ(a.info.trajectoriesDrawn, 15u);
  auto c = ompl_deform::gp::test::syntheticDataSet(5, 2, 2);
  EXPECT_THROW(a.append(c), DataSetError);
}

TEST(DataSet, SubsetKeepsRowsInOrderAndInfo) {
  const auto d = ompl_deform::gp::test::syntheticDataSet(10, 3, 1);
  const std::vector<int> rows = {7, 2, 2, 9};
  const DataSet s = d.subset(rows);
  ASSERT_EQ(s.size(), 4);
  EXPECT_EQ(s.info.toJson(), d.info.toJson());
  for (int i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.inputs.row(i), d.inputs.row(rows[i]));
    EXPECT_EQ(s.costs[i], d.costs[rows[i]]);
    EXPECT_EQ(s.trajectoryIds[i], d.trajectoryIds[rows[i]]);
  }
  EXPECT_THROW(d.subset({0, 10}), DataSetError);
  EXPECT_THROW(d.subset({-1}), DataSetError);
}
