#include "ompl_deform/cli/ArmTrajectoryVtk.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::cli {
namespace {

void dataArray(std::ostream& out, const char* type, const char* name, int components,
               const std::vector<double>& values) {
  out << "<DataArray type='" << type << "'" << (name ? std::string(" Name='") + name + "'" : "")
      << " NumberOfComponents='" << components << "' format='ascii'>\n";
  for (std::size_t i = 0; i < values.size(); ++i)
    out << values[i] << ((i + 1) % 12 == 0 ? "\n" : " ");
  out << "\n</DataArray>\n";
}

}  // namespace

std::string ArmTrajectoryVtk::frame(const arm::ArmGeometry& arm, const std::vector<double>& q) {
  const int nLinks = arm.model().numLinks(), nPoints = arm.numBodyPoints();
  std::vector<Eigen::Isometry3d> links(nLinks);
  arm.linkPoses(q.data(), links.data());
  std::vector<double> xyz, linkIndex, vertIds, vertOffsets, lineIds;
  for (int l = 0; l < nLinks; ++l) {
    for (int k = 0; k < 3; ++k) xyz.push_back(links[l].translation()(k));
    linkIndex.push_back(l);
    lineIds.push_back(l);
  }
  for (int b = 0; b < nPoints; ++b) {
    const auto& def = arm.bodyPointDefinitions()[b];
    const Eigen::Vector3d p = links[def.link] * def.local;
    for (int k = 0; k < 3; ++k) xyz.push_back(p(k));
    linkIndex.push_back(def.link);
    vertIds.push_back(nLinks + b);
    vertOffsets.push_back(b + 1);
  }
  std::ostringstream s;
  s << std::setprecision(9);
  s << "<?xml version='1.0'?>\n<VTKFile type='PolyData' version='0.1' "
       "byte_order='LittleEndian'>\n<PolyData>\n<Piece NumberOfPoints='"
    << nLinks + nPoints << "' NumberOfVerts='" << nPoints
    << "' NumberOfLines='1' NumberOfStrips='0' NumberOfPolys='0'>\n<PointData Scalars='link'>\n";
  dataArray(s, "Int32", "link", 1, linkIndex);
  s << "</PointData>\n<Points>\n";
  dataArray(s, "Float64", nullptr, 3, xyz);
  s << "</Points>\n<Verts>\n";
  dataArray(s, "Int32", "connectivity", 1, vertIds);
  dataArray(s, "Int32", "offsets", 1, vertOffsets);
  s << "</Verts>\n<Lines>\n";
  dataArray(s, "Int32", "connectivity", 1, lineIds);
  dataArray(s, "Int32", "offsets", 1, {static_cast<double>(nLinks)});
  s << "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return s.str();
}

std::string ArmTrajectoryVtk::write(const std::string& prefix, const arm::ArmGeometry& arm,
                                    const std::vector<std::vector<double>>& configurations) {
  const std::size_t n = configurations.size();
  const std::size_t step = n > kMaxFrames ? (n + kMaxFrames - 1) / kMaxFrames : 1;
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < n; i += step) frames.push_back(i);
  if (n > 0 && frames.back() != n - 1) frames.push_back(n - 1);
  std::ostringstream pvd;
  pvd << std::setprecision(9)
      << "<?xml version='1.0'?>\n<VTKFile type='Collection' version='0.1'>\n<Collection>\n";
  double time = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k > 0) {
      const auto &a = configurations[frames[k - 1]], &b = configurations[frames[k]];
      double d2 = 0;
      for (std::size_t v = 0; v < a.size(); ++v) d2 += (b[v] - a[v]) * (b[v] - a[v]);
      time += std::sqrt(d2);
    }
    std::ostringstream name;
    name << prefix << "_" << std::setw(4) << std::setfill('0') << k << ".vtp";
    const std::string doc = frame(arm, configurations[frames[k]]);
    util::AtomicFileWriter::write(name.str(), [&](std::ostream& out) { out << doc; });
    pvd << "<DataSet timestep='" << time << "' group='' part='0' file='"
        << std::filesystem::path(name.str()).filename().string() << "'/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  const std::string path = prefix + ".pvd";
  const std::string doc = pvd.str();
  util::AtomicFileWriter::write(path, [&](std::ostream& out) { out << doc; });
  return path;
}

}  // namespace ompl_deform::cli
