#include "ompl_deform/fem/VtkWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "ompl_deform/fem/AtomicFileWriter.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

namespace {

constexpr int kVtkTetra = 10;

std::string lowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void validate(const std::string& path, const TetMesh& mesh,
              const std::vector<Eigen::Vector3d>* displacement, const std::vector<double>* energy) {
  if (displacement) {
    if (displacement->size() != mesh.nodes().size()) {
      std::ostringstream s;
      s << path << ": displacement has " << displacement->size() << " entries, the mesh has "
        << mesh.numNodes() << " nodes";
      throw FemError(s.str());
    }
    for (std::size_t i = 0; i < displacement->size(); ++i)
      if (!(*displacement)[i].allFinite())
        throw FemError(path + ": displacement of node " + std::to_string(i) + " is not finite");
  }
  if (energy) {
    if (energy->size() != mesh.tets().size()) {
      std::ostringstream s;
      s << path << ": energy has " << energy->size() << " entries, the mesh has " << mesh.numTets()
        << " tetrahedra";
      throw FemError(s.str());
    }
    for (std::size_t t = 0; t < energy->size(); ++t)
      if (!std::isfinite((*energy)[t]))
        throw FemError(path + ": energy of tetrahedron " + std::to_string(t) + " is not finite");
  }
}

Eigen::Vector3d point(const TetMesh& mesh, const std::vector<Eigen::Vector3d>* displacement,
                      int i) {
  return displacement ? Eigen::Vector3d(mesh.nodes()[i] + (*displacement)[i]) : mesh.nodes()[i];
}

void writeXml(std::ostream& o, const TetMesh& mesh,
              const std::vector<Eigen::Vector3d>* displacement, const std::vector<double>* energy) {
  const int n = mesh.numNodes(), m = mesh.numTets();
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- ompl_deform tet mesh: points = rest + displacement -->\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m << "\">\n";
  if (displacement) {
    o << "      <PointData Vectors=\"displacement\">\n"
      << "        <DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
    for (const Eigen::Vector3d& d : *displacement)
      o << "          " << d.x() << ' ' << d.y() << ' ' << d.z() << '\n';
    o << "        </DataArray>\n"
      << "      </PointData>\n";
  }
  if (energy) {
    o << "      <CellData Scalars=\"energy\">\n"
      << "        <DataArray type=\"Float64\" Name=\"energy\" format=\"ascii\">\n";
    for (double e : *energy) o << "          " << e << '\n';
    o << "        </DataArray>\n"
      << "      </CellData>\n";
  }
  o << "      <Points>\n"
    << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = point(mesh, displacement, i);
    o << "          " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  o << "        </DataArray>\n"
    << "      </Points>\n"
    << "      <Cells>\n"
    << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Tet& t : mesh.tets())
    o << "          " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
  o << "        </DataArray>\n"
    << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int c = 0; c < m; ++c) o << "          " << 4 * (c + 1) << '\n';
  o << "        </DataArray>\n"
    << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int c = 0; c < m; ++c) o << "          " << kVtkTetra << '\n';
  o << "        </DataArray>\n"
    << "      </Cells>\n"
    << "    </Piece>\n"
    << "  </UnstructuredGrid>\n"
    << "</VTKFile>\n";
}

void writeLegacy(std::ostream& o, const TetMesh& mesh,
                 const std::vector<Eigen::Vector3d>* displacement,
                 const std::vector<double>* energy) {
  const int n = mesh.numNodes(), m = mesh.numTets();
  o << "# vtk DataFile Version 3.0\n"
    << "ompl_deform tet mesh: points = rest + displacement\n"
    << "ASCII\n"
    << "DATASET UNSTRUCTURED_GRID\n"
    << "POINTS " << n << " double\n";
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = point(mesh, displacement, i);
    o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  o << "CELLS " << m << ' ' << 5 * m << '\n';
  for (const Tet& t : mesh.tets())
    o << "4 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
  o << "CELL_TYPES " << m << '\n';
  for (int c = 0; c < m; ++c) o << kVtkTetra << '\n';
  if (energy) {
    o << "CELL_DATA " << m << '\n'
      << "SCALARS energy double 1\n"
      << "LOOKUP_TABLE default\n";
    for (double e : *energy) o << e << '\n';
  }
  if (displacement) {
    o << "POINT_DATA " << n << '\n' << "VECTORS displacement double\n";
    for (const Eigen::Vector3d& d : *displacement)
      o << d.x() << ' ' << d.y() << ' ' << d.z() << '\n';
  }
}

}  // namespace

void VtkWriter::write(const std::string& path, const TetMesh& mesh,
                      const std::vector<Eigen::Vector3d>* displacement,
                      const std::vector<double>* energy) {
  const std::string ext = lowerExtension(path);
  if (ext != ".vtu" && ext != ".vtk")
    throw FemError(path + ": unknown VTK file extension '" + ext + "' (use .vtu or .vtk)");
  validate(path, mesh, displacement, energy);
  AtomicFileWriter file(path);
  std::ostream& o = file.stream();
  o << std::setprecision(17);
  if (ext == ".vtu")
    writeXml(o, mesh, displacement, energy);
  else
    writeLegacy(o, mesh, displacement, energy);
  file.commit();
}

}  // namespace ompl_deform::fem
