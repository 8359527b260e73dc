#include "ompl_deform/estimation/ProbeCsvFile.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <limits>
#include <map>

#include "ompl_deform/estimation/DepthImageFile.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/PointCloudFile.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/CsvLine.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/NumberParser.h"

namespace ompl_deform::estimation {

namespace {

const std::array<const char*, 6> kNumeric = {"contact_x", "contact_y", "contact_z",
                                             "force_x",   "force_y",   "force_z"};

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::vector<ProbeRecord> ProbeCsvFile::read(const std::string& path) {
  return asEstimationError([&] {
    util::InputFile::checkedSize(path, util::InputFile::kMaxConfigBytes, "probing CSV file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw EstimationError(path + ": cannot open the probing CSV file");
    auto fail = [&](int line, const std::string& m) -> EstimationError {
      return EstimationError(path + ":" + std::to_string(line) + ": " + m);
    };
    std::map<std::string, size_t> column;
    std::vector<ProbeRecord> out;
    std::string text;
    int line = 0;
    while (true) {
      const auto got = util::InputFile::getLine(in, text);
      if (got == util::InputFile::Line::End) break;
      ++line;
      if (got == util::InputFile::Line::TooLong) throw fail(line, "line too long");
      const std::string t = util::CsvLine::trim(text);
      if (t.empty() || t[0] == '#') continue;
      const std::vector<std::string> fields = util::CsvLine::split(t);
      if (column.empty()) {
        for (size_t i = 0; i < fields.size(); ++i) {
          const std::string& name = fields[i];
          if (std::find(kNumeric.begin(), kNumeric.end(), name) == kNumeric.end() &&
              name != "cloud")
            throw fail(line, "unknown column '" + name +
                                 "' (expected contact_x, contact_y, "
                                 "contact_z, force_x, force_y, force_z "
                                 "and optionally cloud)");
          if (!column.emplace(name, i).second)
            throw fail(line, "column '" + name + "' appears twice");
        }
        for (const char* name : kNumeric)
          if (!column.count(name)) throw fail(line, std::string("missing column '") + name + "'");
        continue;
      }
      if (fields.size() != column.size())
        throw fail(line, "expected " + std::to_string(column.size()) + " fields, got " +
                             std::to_string(fields.size()));
      ProbeRecord r;
      r.name =
          path + ":" + std::to_string(line) + " (sample " + std::to_string(out.size() + 1) + ")";
      double v[6];
      for (size_t k = 0; k < kNumeric.size(); ++k) {
        const std::string& f = fields[column[kNumeric[k]]];
        if (util::NumberParser::parseDouble(f, v[k]) != util::NumberParser::Status::Ok)
          throw fail(line, std::string(kNumeric[k]) + " '" + f + "' is not a finite number");
      }
      r.contact << v[0], v[1], v[2];
      r.force << v[3], v[4], v[5];
      if (!(r.force.norm() > 0)) throw fail(line, "the force has zero magnitude");
      if (column.count("cloud")) {
        r.cloud = fields[column["cloud"]];
        if (r.cloud.empty()) throw fail(line, "empty cloud name");
      }
      out.push_back(std::move(r));
    }
    if (column.empty()) throw EstimationError(path + ": no header line (the file is empty)");
    if (out.empty()) throw EstimationError(path + ": no samples after the header");
    return out;
  });
}

void ProbeCsvFile::write(const std::string& path, const std::vector<ProbeRecord>& records) {
  asEstimationError([&] {
    const bool clouds = std::any_of(records.begin(), records.end(),
                                    [](const ProbeRecord& r) { return !r.cloud.empty(); });
    for (const ProbeRecord& r : records)
      if ((clouds && r.cloud.empty()) || r.cloud.find_first_of(",\n\r") != std::string::npos)
        throw EstimationError(path + ": cloud name '" + r.cloud + "' of " + r.name +
                              " is empty or holds a comma or line break");
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "contact_x,contact_y,contact_z,force_x,force_y,force_z" << (clouds ? ",cloud" : "")
        << "\n";
    for (const ProbeRecord& r : records) {
      out << r.contact.x() << "," << r.contact.y() << "," << r.contact.z() << "," << r.force.x()
          << "," << r.force.y() << "," << r.force.z();
      if (clouds) out << "," << r.cloud;
      out << "\n";
    }
    file.commit();
  });
}

std::vector<Eigen::Vector3d> ProbeCsvFile::loadObservation(const std::string& cloud) {
  const std::string ext = lower(cloud.size() >= 4 ? cloud.substr(cloud.size() - 4) : "");
  if (ext == ".png") return DepthImageFile::read(cloud).points();
  return PointCloudFile::read(cloud);
}

std::vector<Sample> ProbeCsvFile::samples(const std::string& path,
                                          const std::vector<std::string>& clouds) {
  const std::vector<ProbeRecord> records = read(path);
  const bool inFile = !records.front().cloud.empty();
  if (inFile && !clouds.empty())
    throw EstimationError(path +
                          ": the file has a cloud column, so no separate clouds may be "
                          "given (" +
                          std::to_string(clouds.size()) + " were)");
  if (!inFile && clouds.size() != records.size())
    throw EstimationError(path + ": " + std::to_string(records.size()) + " samples but " +
                          std::to_string(clouds.size()) + " clouds given");
  std::vector<Sample> out;
  for (size_t k = 0; k < records.size(); ++k) {
    const ProbeRecord& r = records[k];
    std::string cloud = inFile ? r.cloud : clouds[k];
    if (inFile && cloud.front() != '/') cloud = folderOf(path) + cloud;
    Sample s;
    s.contact = r.contact;
    s.force = r.force;
    s.name = r.name;
    try {
      s.points = loadObservation(cloud);
    } catch (const EstimationError& e) {
      throw EstimationError(r.name + ": " + e.what());
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ompl_deform::estimation
