#include <gtest/gtest.h>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/MaterialFile.h"
#include "ompl_deform/estimation/SamplesFile.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

TEST(MaterialFile, RoundTrip) {
  TempPath file("material.yaml");
  MaterialEstimate m;
  m.material.youngsModulus = 12345.678;
  m.material.poissonRatio = 0.2875;
  m.material.density = 42;
  m.youngsModulusInterval << 12000, 12700;
  m.poissonRatioInterval << 0.25, 0.32;
  MaterialFile::write(file.path, m);
  const MaterialEstimate r = MaterialFile::read(file.path);
  EXPECT_EQ(r.material.youngsModulus, m.material.youngsModulus);
  EXPECT_EQ(r.material.poissonRatio, m.material.poissonRatio);
  EXPECT_EQ(r.material.density, m.material.density);
  EXPECT_EQ(r.youngsModulusInterval, m.youngsModulusInterval);
  EXPECT_EQ(r.poissonRatioInterval, m.poissonRatioInterval);
  // Without intervals they stay unknown.
  m.youngsModulusInterval.setConstant(NAN);
  m.poissonRatioInterval.setConstant(NAN);
  MaterialFile::write(file.path, m);
  EXPECT_TRUE(std::isnan(MaterialFile::read(file.path).youngsModulusInterval[0]));
}

TEST(MaterialFile, ErrorsNameFileAndLine) {
  TempPath file("bad_material.yaml");
  const std::string head = "format: ompl_deform-material\nversion: 1\n";
  const std::string rest = "poisson_ratio: 0.3\ndensity: 100\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {head + "youngs_modulus: -5\n" + rest, ":3: youngs_modulus must be > 0"},
      {head + "youngs_modulus: abc\n" + rest, ":3: youngs_modulus: 'abc' is not a finite number"},
      {head + "youngs_modulus: 1e4\npoisson_ratio: 0.7\ndensity: 100\n",
       ":4: poisson_ratio must lie in [0, 0.5)"},
      {head + "youngs_modulus: 1e4\n" + rest + "colour: red\n", ":6: unknown key 'colour'"},
      {head + "youngs_modulus: 1e4\nyoungs_modulus: 2e4\n" + rest,
       ":4: key 'youngs_modulus' repeats the one at line 3"},
      {head + "youngs_modulus: 1e4\nyoungs_modulus_ci95: [2, 1]\n" + rest,
       ":4: youngs_modulus_ci95: low is above high"},
      {head + "youngs_modulus: 1e4\nyoungs_modulus_ci95: [2 3\n" + rest,
       ":4: youngs_modulus_ci95: expected [low, high]"},
      // Found by fuzz_material: an interval given as one number was read past its end.
      {head + "youngs_modulus: 1e4\nyoungs_modulus_ci95: 1\n" + rest,
       ":4: youngs_modulus_ci95: expected [low, high]"},
      {head + "youngs_modulus: [1e4, 2e4]\n" + rest, ":3: youngs_modulus: expected one number"},
      {"format: ompl_deform-material\nversion: 2\n", ":2: version 2 is not supported"},
      {head + rest, ": missing key 'youngs_modulus'"},
      {"youngs_modulus: 1e4\n", ":1: the first key must be 'format: ompl_deform-material'"},
      {"", ": missing key 'format'"},
  };
  for (const Case& c : cases) {
    file.write(c.text);
    const std::string what = errorOf([&] { MaterialFile::read(file.path); });
    EXPECT_NE(what.find(file.path + c.expected), std::string::npos)
        << "got: " << what << "\nexpected: " << c.expected;
  }
  EXPECT_NE(errorOf([&] { MaterialFile::read(file.path + ".missing"); }), "");
}

TEST(SamplesFile, RoundTrip) {
  const auto model = cube(3, 3);
  NoiseModel noise = NoiseModel::all(4);
  const auto s = samples(model, {5, 10}, noise);
  TempPath file("samples.txt");
  SamplesFile::write(file.path, s);
  const auto r = SamplesFile::read(file.path);
  ASSERT_EQ(r.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(r[k].points, s[k].points);
    EXPECT_EQ(r[k].force, s[k].force);
    EXPECT_EQ(r[k].contact, s[k].contact);
  }
  EXPECT_EQ(r[1].name,
            file.path + ":" + std::to_string(3 + 5 + s[0].points.size()) + " (sample 2)");
}

TEST(SamplesFile, ErrorsNameFileLineAndRecord) {
  TempPath file("bad_samples.txt");
  const std::string head = "ompl_deform-samples 1\nsamples 1\n";
  const std::string one = "sample\nforce 0 0 -5\ncontact 0 0 0.2\npoints 2\n0 0 0.2\n0.1 0 0.2\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"ompl_deform-samples 2\n", ":1: version 2 is not supported"},
      {"something\n", ":1: expected the header"},
      {"ompl_deform-samples 1\nsamples 2\n" + one,
       ":8: the file holds 1 samples but line 2 declares 2"},
      {head + one + one, ":9: more samples than the 1 declared at line 2"},
      {head + "sample\nforce 0 0 -5\ncontact 0 0 0.2\npoints 3\n0 0 0.2\n0.1 0 0.2\n",
       ":8: unexpected end of file, expected point 3 of 3 of " + file.path + ":3 (sample 1)"},
      {head + "sample\nforce 0 0 -5\ncontact 0 0 0.2\npoints 2\n0 nan 0.2\n0.1 0 0.2\n", ":7:"},
      {head + "sample\nforce 0 0\ncontact 0 0 0.2\npoints 0\n", ":4:"},
      {head + "sample\ncontact 0 0 0.2\n", ":4: expected 'force', got 'contact'"},
  };
  for (const Case& c : cases) {
    file.write(c.text);
    const std::string what = errorOf([&] { SamplesFile::read(file.path); });
    EXPECT_NE(what.find(file.path + c.expected), std::string::npos)
        << "got: " << what << "\nexpected: " << c.expected;
  }
  // Semantic errors found later name the record read from the file.
  file.write(head + "sample\nforce 0 0 0\ncontact 0 0 0.2\npoints 1\n0 0 0.2\n");
  const auto s = SamplesFile::read(file.path);
  const auto model = cube(3, 3);
  EXPECT_NE(
      errorOf([&] { model->checkSample(s[0]); }).find(file.path + ":3 (sample 1): force is zero"),
      std::string::npos);
}
